# `aclight view` (docs/view.md): its endpoints against the commands they stand for, and the page
# driven in headless Chromium through the DevTools protocol. Both need the GL build of the CLI.
if(NOT TARGET aclight_cli OR NOT TARGET aclight_gl)
  return()
endif()
add_test(NAME view_endpoints
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/view_endpoints_test.py
          $<TARGET_FILE:aclight_cli> ${CMAKE_CURRENT_BINARY_DIR}/endpoints)
set_tests_properties(view_endpoints PROPERTIES TIMEOUT 300)
# The browser test: Debian's chromium (scripts/install-deps.sh). Registered even when it is
# missing, and then failing saying so, so that a missing install step cannot pass unseen. The
# screenshot goes to the build tree; docs/images/view.png is a copy of one.
find_program(ACLIGHT_CHROMIUM NAMES chromium chromium-browser)
if(NOT ACLIGHT_CHROMIUM)
  message(WARNING "chromium not found: the view_browser test will fail (run scripts/install-deps.sh)")
  set(ACLIGHT_CHROMIUM chromium-not-found)
endif()
add_test(NAME view_browser
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/view_browser_test.py
          $<TARGET_FILE:aclight_cli> ${ACLIGHT_CHROMIUM} ${CMAKE_CURRENT_BINARY_DIR}/browser
          ${CMAKE_CURRENT_BINARY_DIR}/view.png)
set_tests_properties(view_browser PROPERTIES TIMEOUT 300)
# The server draws through llvmpipe: in the sanitizer build, leak detection is off for it as for
# the GL tests (docs/gpu.md "Sanitizer build and llvmpipe"); every other check stays on.
if(ACLIGHT_SANITIZE)
  set_tests_properties(view_endpoints view_browser PROPERTIES
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
