# The fuzz targets, one per reader and one for the whole pipeline (fuzz_*.cpp).
#
# GEOSKEL_BUILD_FUZZERS=ON (clang only): libFuzzer executables under AddressSanitizer and
# UndefinedBehaviorSanitizer, with the library instrumented for coverage; run one as
#   build-fuzz/fuzz/fuzz_read_ply -max_total_time=600 -rss_limit_mb=2048 build-fuzz/ply-corpus fuzz/corpus/fuzz_read_ply
# Otherwise (any compiler, with the tests): the same targets linked to replay_main.cpp, a plain
# program that runs the committed seed corpus (fuzz/corpus/<target>/) once, as a CTest test.
file(GLOB GEOSKEL_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)

if(GEOSKEL_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GEOSKEL_BUILD_FUZZERS needs clang (libFuzzer): "
                        "CC=clang CXX=clang++ cmake -DGEOSKEL_BUILD_FUZZERS=ON ...")
  endif()
  set(GEOSKEL_FUZZ_SANITIZERS address,undefined)
  # Coverage feedback needs the library instrumented too; UB is fatal so the fuzzer sees it.
  target_compile_options(geoskel PRIVATE -fsanitize=fuzzer-no-link,${GEOSKEL_FUZZ_SANITIZERS}
                                         -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
endif()

add_custom_target(geoskel_fuzzers)
foreach(source IN LISTS GEOSKEL_FUZZ_SOURCES)
  get_filename_component(target ${source} NAME_WE)
  if(GEOSKEL_BUILD_FUZZERS)
    add_executable(${target} ${source})
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer,${GEOSKEL_FUZZ_SANITIZERS}
                                             -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,${GEOSKEL_FUZZ_SANITIZERS})
  else()
    add_executable(${target} ${source} replay_main.cpp)
  endif()
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${target} PRIVATE geoskel geoskel_warnings)
  add_dependencies(geoskel_fuzzers ${target})
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  if(GEOSKEL_BUILD_TESTS AND IS_DIRECTORY ${corpus})
    # -runs=0: libFuzzer runs the corpus once and exits; replay_main skips options.
    add_test(NAME fuzz.${target}.corpus COMMAND ${target} -runs=0 ${corpus})
    set_tests_properties(fuzz.${target}.corpus PROPERTIES TIMEOUT 120)
  endif()
endforeach()
