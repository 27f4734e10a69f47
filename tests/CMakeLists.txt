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

# The skeleton writers read back by independent readers (VTK's Python module, python3-vtk9;
# Python's csv and json). Debian's python3 first: VTK's module is installed for it, not for
# another python3 earlier on PATH. Skipped (77) where the module is missing.
find_program(GEOSKEL_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(GEOSKEL_SYSTEM_PYTHON3 python3)
if(GEOSKEL_SYSTEM_PYTHON3)
  add_test(NAME write.read_back_with_vtk
           COMMAND ${GEOSKEL_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/write/read_back_with_vtk.py
                   $<TARGET_FILE:geoskel_cli>)
  set_tests_properties(write.read_back_with_vtk PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

add_subdirectory(view)  # the viewer page in headless Chromium
add_subdirectory(package)  # the installed package, used through CMake and pkg-config
