# Installs this build into a temporary prefix and builds tests/package/consumer against the
# installed tree twice, with find_package(aclight) and with pkg-config, then runs the programs
# (docs/install.md). Needs every target built first (ctest runs after the build).
find_program(ACLIGHT_PKG_CONFIG NAMES pkg-config pkgconf REQUIRED)
add_test(NAME package_consumer
  COMMAND ${CMAKE_COMMAND}
    -DACLIGHT_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_work
    -DGENERATOR=${CMAKE_GENERATOR}
    -DC_COMPILER=${CMAKE_C_COMPILER}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DPKG_CONFIG=${ACLIGHT_PKG_CONFIG}
    -DSANITIZE=${ACLIGHT_SANITIZE}
    -DEXPECT_GL=$<TARGET_EXISTS:aclight_gl>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
# Under ASan the GL consumer meets Mesa's process-lifetime allocations, suppressed as in test_gl.
# In the sanitizer build, as for test_gl, leak detection is off for it (llvmpipe JIT frames cannot
# be named by a suppression); every other ASan/UBSan check stays on.
if(ACLIGHT_SANITIZE)
  set(ACLIGHT_CONSUMER_ENV "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
else()
  set(ACLIGHT_CONSUMER_ENV "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0")
endif()
set_tests_properties(package_consumer PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE
  ENVIRONMENT "${ACLIGHT_CONSUMER_ENV}")

# libaclight.so exports the C API and the ACLIGHT_API C++ API only (hidden visibility).
add_test(NAME shared_library_exports
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.py $<TARGET_FILE:aclight_shared>)
