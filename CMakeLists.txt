cmake_minimum_required(VERSION 3.20)

project(geoskel VERSION 0.1.0 DESCRIPTION "Skeletal curves from 3D scattered data" LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(GEOSKEL_TOP_LEVEL ON)
else()
  set(GEOSKEL_TOP_LEVEL OFF)
endif()

option(GEOSKEL_BUILD_TESTS "Build the GoogleTest suite" ${GEOSKEL_TOP_LEVEL})
option(GEOSKEL_BUILD_BENCH "Build the benchmarks under bench/" ${GEOSKEL_TOP_LEVEL})
option(GEOSKEL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GEOSKEL_BUILD_FUZZERS "Build the libFuzzer targets under fuzz/ (clang)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(nanoflann REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(liblzf CONFIG REQUIRED)  # PCD's binary_compressed data

# Warnings are set per target so that a consumer of the library never inherits them.
add_library(geoskel_warnings INTERFACE)
target_compile_options(geoskel_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                  -Wno-sign-conversion)

if(GEOSKEL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

configure_file(include/geoskel/version.hpp.in ${PROJECT_BINARY_DIR}/include/geoskel/version.hpp @ONLY)

# One folder a pipeline stage; see docs/ and include/geoskel/ for the order.
# After the pipeline: the tree cut into branches, measurements, tubes and pictures of the result.
set(GEOSKEL_STAGES read downsample outliers neighborhood geodesic source levels sections link refine smooth write pipeline
                   evaluate branches measure tubes view render)
set(GEOSKEL_SOURCES)
foreach(stage IN LISTS GEOSKEL_STAGES)
  file(GLOB stage_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${stage}/*.cpp)
  list(APPEND GEOSKEL_SOURCES ${stage_sources})
endforeach()

add_library(geoskel STATIC ${GEOSKEL_SOURCES})  # cmake/install.cmake adds the shared twin
add_library(geoskel::geoskel ALIAS geoskel)
target_include_directories(geoskel
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
         $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
# Header-only and build-only dependencies stay out of the installed package (BUILD_INTERFACE).
target_link_libraries(geoskel PRIVATE $<BUILD_INTERFACE:nanoflann::nanoflann>
                                      $<BUILD_INTERFACE:Eigen3::Eigen> OpenMP::OpenMP_CXX
                                      liblzf::liblzf $<BUILD_INTERFACE:geoskel_warnings>)

file(GLOB GEOSKEL_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cli/*.cpp)
add_executable(geoskel_cli ${GEOSKEL_CLI_SOURCES})
set_target_properties(geoskel_cli PROPERTIES OUTPUT_NAME geoskel RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(geoskel_cli PRIVATE geoskel CLI11::CLI11 OpenMP::OpenMP_CXX geoskel_warnings)

include(cmake/install.cmake)  # shared library, headers, CLI, CMake and pkg-config packages
include(cmake/view_assets.cmake)  # three.js inlined into the viewer page; zlib

if(GEOSKEL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(examples)
endif()

add_subdirectory(python)  # the Python module, when GEOSKEL_BUILD_PYTHON

if(GEOSKEL_BUILD_BENCH AND GEOSKEL_BUILD_TESTS)
  add_subdirectory(bench)  # uses the synthetic-shape generator of tests/support
endif()

if(GEOSKEL_BUILD_FUZZERS OR GEOSKEL_BUILD_TESTS)
  add_subdirectory(fuzz)  # libFuzzer targets, or (tests only) their seed corpora replayed
endif()
