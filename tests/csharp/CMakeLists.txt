# The C# binding (bindings/csharp/AcLight.cs, docs/c-api.md "C#"): run_csharp.cmake installs this
# build into a temporary prefix, compiles the installed AcLight.cs and AcLightTest.cs with mcs and
# runs the test with mono, finding libaclight.so once through LD_LIBRARY_PATH and once through a
# dllmap. scripts/install-deps.sh installs mono-mcs and mono-runtime; when either is missing the
# test is still registered and fails saying so, so that a missing install step cannot pass unseen.
# -DACLIGHT_CSHARP_TESTS=OFF leaves it out on purpose.
option(ACLIGHT_CSHARP_TESTS "Test the C# binding with Mono (mono-mcs, mono-runtime)" ON)
if(NOT ACLIGHT_CSHARP_TESTS)
  return()
endif()
find_program(ACLIGHT_MCS mcs)
find_program(ACLIGHT_MONO mono)
if(NOT ACLIGHT_MCS OR NOT ACLIGHT_MONO)
  message(WARNING "mcs or mono not found: the csharp_binding test will fail "
                  "(run scripts/install-deps.sh, or configure with -DACLIGHT_CSHARP_TESTS=OFF)")
endif()
add_test(NAME csharp_binding
  COMMAND ${CMAKE_COMMAND}
    -DACLIGHT_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/csharp_work
    -DC_COMPILER=${CMAKE_C_COMPILER}
    -DMCS=${ACLIGHT_MCS}
    -DMONO=${ACLIGHT_MONO}
    -DVERSION=${PROJECT_VERSION}
    -DSANITIZE=${ACLIGHT_SANITIZE}
    -DDOC=${PROJECT_SOURCE_DIR}/docs/c-api.md
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_csharp.cmake)
set_tests_properties(csharp_binding PROPERTIES TIMEOUT 300)
