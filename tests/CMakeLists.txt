find_package(GTest REQUIRED)
include(GoogleTest)

# The synthetic-shape generator and the centerline metrics, shared by tests and benchmarks.
file(GLOB GEOSKEL_TEST_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(geoskel_test_support STATIC ${GEOSKEL_TEST_SUPPORT_SOURCES})
target_include_directories(geoskel_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                       ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(geoskel_test_support PUBLIC geoskel PRIVATE geoskel_warnings)

# One test file per source file, in folders that mirror src/.
file(GLOB GEOSKEL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*_test.cpp)
add_executable(geoskel_tests ${GEOSKEL_TEST_SOURCES})
# Internal headers under src/ are visible to the tests so that stage helpers can be tested alone.
target_include_directories(geoskel_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(geoskel_tests PRIVATE geoskel_test_support geoskel GTest::gtest_main
                                            nanoflann::nanoflann OpenMP::OpenMP_CXX
                                            geoskel_warnings)
target_compile_definitions(geoskel_tests PRIVATE
  GEOSKEL_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  GEOSKEL_CLI_PATH="$<TARGET_FILE:geoskel_cli>")
add_dependencies(geoskel_tests geoskel_cli)
gtest_discover_tests(geoskel_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
