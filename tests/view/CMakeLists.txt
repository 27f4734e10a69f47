# The viewer page in a real browser (headless Chromium with SwiftShader's WebGL): see
# check_view_in_chromium.py. Skipped (exit 77) where no Chromium is installed.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME ViewPage.RendersInHeadlessChromium
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_view_in_chromium.py
                   $<TARGET_FILE:geoskel_cli> ${CMAKE_CURRENT_BINARY_DIR}/chromium_check)
  set_tests_properties(ViewPage.RendersInHeadlessChromium PROPERTIES SKIP_RETURN_CODE 77
                       TIMEOUT 300)
else()
  message(STATUS "python3 not found: the viewer's browser test is not registered")
endif()
