# Installs this build into a temporary prefix and builds tests/package/consumer against the
# installed tree twice, with find_package(aclight) and with pkg-config, then runs the programs
# (docs/install.md). Needs every target built first (ctest runs after the build).
# The release build only: what users install is an optimised build, and the consumer test is a
# packaging check (CMake config, pkg-config, headers), not a memory-safety one; the sanitizer
# build's own tests run the same library code (docs/building.md "Build time").
if(NOT ACLIGHT_SANITIZE)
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
    -DDOCS_DIR=${PROJECT_SOURCE_DIR}/docs
    -DEXPECT_GL=$<TARGET_EXISTS:aclight_gl>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(package_consumer PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0")
endif()

# libaclight.so exports the C API and the ACLIGHT_API C++ API only (hidden visibility).
add_test(NAME shared_library_exports
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.py $<TARGET_FILE:aclight_shared>)
