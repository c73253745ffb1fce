# `aclight view` (docs/view.md): its endpoints against the commands they stand for, and the page
# driven in headless Chromium through the DevTools protocol. Both need the GL build of the CLI.
if(NOT TARGET aclight_cli OR NOT TARGET aclight_gl)
  return()
endif()
add_test(NAME view_endpoints
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/view_endpoints_test.py
          $<TARGET_FILE:aclight_cli> ${CMAKE_CURRENT_BINARY_DIR}/endpoints)
set_tests_properties(view_endpoints PROPERTIES TIMEOUT 300)
