# The installed package as its users see it: `cmake --install` into a fresh prefix, then a
# consumer built with find_package(geoskel) and one built with pkg-config. They install the
# whole build, so they run after it (ctest does not build). Not under the sanitizers: the
# instrumented library cannot link into a consumer built without them.
if(GEOSKEL_SANITIZE)
  return()
endif()
foreach(mode cmake pkg-config)
  add_test(NAME package_${mode}_consumer
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${mode}_consumer -DMODE=${mode}
                   -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DCXX=${CMAKE_CXX_COMPILER}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consume_installed.cmake)
  set_tests_properties(package_${mode}_consumer PROPERTIES TIMEOUT 300 LABELS package)
endforeach()
