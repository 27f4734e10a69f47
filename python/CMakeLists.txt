# The geoskel Python module (pybind11), built as build/python/geoskel.*.so, and its pytest
# suite as one CTest test. On by default for a top-level build when pybind11 and a Python
# with numpy are found; off under the sanitizers (an ASan runtime cannot be loaded by dlopen
# into an uninstrumented python).

# Debian's pybind11 and numpy belong to /usr/bin/python3; a python3 earlier on PATH (pyenv, a
# virtualenv) may lack numpy. Take the first interpreter that has it, unless one is given.
if(NOT DEFINED Python_EXECUTABLE)
  find_program(geoskel_path_python NAMES python3 NO_CACHE)
  foreach(candidate IN ITEMS ${geoskel_path_python} /usr/bin/python3)
    if(EXISTS "${candidate}")
      execute_process(COMMAND "${candidate}" -c "import numpy" RESULT_VARIABLE no_numpy
                      OUTPUT_QUIET ERROR_QUIET)
      if(no_numpy EQUAL 0)
        set(Python_EXECUTABLE "${candidate}" CACHE FILEPATH "Python for the geoskel module")
        break()
      endif()
    endif()
  endforeach()
endif()

set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)

set(geoskel_python_default OFF)
if(GEOSKEL_TOP_LEVEL AND pybind11_FOUND AND NOT GEOSKEL_SANITIZE)
  set(geoskel_python_default ON)
endif()
option(GEOSKEL_BUILD_PYTHON "Build the geoskel Python module" ${geoskel_python_default})
if(NOT GEOSKEL_BUILD_PYTHON)
  return()
endif()
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "GEOSKEL_BUILD_PYTHON is ON but pybind11 was not found "
                      "(scripts/install_dependencies.sh installs pybind11-dev)")
endif()

pybind11_add_module(geoskel_python MODULE NO_EXTRAS
  geoskel_module.cpp keyword_params.cpp numpy_arrays.cpp)
set_target_properties(geoskel_python PROPERTIES
  OUTPUT_NAME geoskel
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(geoskel_python PRIVATE geoskel geoskel_warnings)

set(GEOSKEL_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages"
    CACHE STRING "Where `cmake --install` puts the Python module, relative to the prefix")
install(TARGETS geoskel_python LIBRARY DESTINATION ${GEOSKEL_PYTHON_INSTALL_DIR})

if(GEOSKEL_BUILD_TESTS)
  # -p no:cacheprovider: no .pytest_cache written into the source tree.
  add_test(NAME python_tests
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_tests PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;GEOSKEL_CLI=$<TARGET_FILE:geoskel_cli>"
    TIMEOUT 300)
endif()
