# An example cloud for the README's quick start, made by the same generator as the tests.
add_executable(make_example_cloud make_example_cloud.cpp)
target_link_libraries(make_example_cloud PRIVATE geoskel_test_support geoskel geoskel_warnings)
