# Skeleton quality benchmark (see README): geoskel's default against the paper's method on the
# seeded synthetic suite of tests/support and on the real scans of ../shared/data.
file(GLOB GEOSKEL_QUALITY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(quality_benchmark ${GEOSKEL_QUALITY_SOURCES})
target_link_libraries(quality_benchmark PRIVATE geoskel_test_support geoskel geoskel_warnings)
target_compile_definitions(quality_benchmark PRIVATE
  GEOSKEL_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
set_target_properties(quality_benchmark PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
