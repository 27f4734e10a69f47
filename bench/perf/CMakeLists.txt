# Speed and memory benchmarks (see README.md here).
#   geoskel_stage_benchmarks  Google Benchmark micro-benchmarks, one per stage
#   geoskel_make_cloud        writes the benchmark tree with N points as binary PLY
#   geoskel_stage_times       per-stage wall times of one end-to-end run (used by scaling.sh)
find_package(benchmark REQUIRED)

# The benchmark tree and its binary PLY writer, shared by the programs below.
add_library(geoskel_perf_support STATIC tree_cloud.cpp)
target_include_directories(geoskel_perf_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(geoskel_perf_support PUBLIC geoskel PRIVATE geoskel_test_support
                                                                  geoskel_warnings)

add_executable(geoskel_stage_benchmarks stage_benchmarks.cpp)
# detail/spatial_order.hpp: the stages are measured on the points in Morton order, as run.
target_include_directories(geoskel_stage_benchmarks PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(geoskel_stage_benchmarks PRIVATE geoskel_perf_support geoskel
                                                       benchmark::benchmark OpenMP::OpenMP_CXX
                                                       geoskel_warnings)

add_executable(geoskel_make_cloud make_cloud.cpp)
target_link_libraries(geoskel_make_cloud PRIVATE geoskel_perf_support geoskel_warnings)

# The CLI's allocator setting too, so the stage times add up to the CLI's.
add_executable(geoskel_stage_times stage_times.cpp ${PROJECT_SOURCE_DIR}/cli/reuse_freed_memory.cpp)
target_include_directories(geoskel_stage_times PRIVATE ${PROJECT_SOURCE_DIR}/src
                                                       ${PROJECT_SOURCE_DIR}/cli)
target_link_libraries(geoskel_stage_times PRIVATE geoskel OpenMP::OpenMP_CXX geoskel_warnings)
