# The C API from a program written in C (built as C11, no C++ in it).
add_executable(test_capi_c capi_test.c capi_sky_state_test.c)
set_source_files_properties(capi_test.c capi_sky_state_test.c PROPERTIES LANGUAGE C)
target_compile_options(test_capi_c PRIVATE -Wall -Wextra -Wpedantic -Werror=implicit-function-declaration)
target_link_libraries(test_capi_c PRIVATE aclight)
set_target_properties(test_capi_c PROPERTIES LINKER_LANGUAGE CXX)
add_test(NAME capi_c COMMAND test_capi_c ${CMAKE_CURRENT_BINARY_DIR})
# The same program against libaclight.so (what P/Invoke and ctypes load).
add_executable(test_capi_c_shared capi_test.c capi_sky_state_test.c)
target_compile_options(test_capi_c_shared PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(test_capi_c_shared PRIVATE aclight_shared)
add_test(NAME capi_c_shared COMMAND test_capi_c_shared ${CMAKE_CURRENT_BINARY_DIR})
# The header is valid C++ as well.
add_executable(test_capi_header_cxx capi_header_cxx.cpp)
target_link_libraries(test_capi_header_cxx PRIVATE aclight)
add_test(NAME capi_header_cxx COMMAND test_capi_header_cxx)
# The interior-lighting functions from C, static and shared.
add_executable(test_capi_interior_c capi_interior_test.c)
target_compile_options(test_capi_interior_c PRIVATE -Wall -Wextra -Wpedantic -Werror=implicit-function-declaration)
target_link_libraries(test_capi_interior_c PRIVATE aclight)
set_target_properties(test_capi_interior_c PROPERTIES LINKER_LANGUAGE CXX)
add_test(NAME capi_interior_c COMMAND test_capi_interior_c)
add_executable(test_capi_interior_c_shared capi_interior_test.c)
target_compile_options(test_capi_interior_c_shared PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(test_capi_interior_c_shared PRIVATE aclight_shared)
add_test(NAME capi_interior_c_shared COMMAND test_capi_interior_c_shared)
# clang links the C++ half of UBSan's runtime only into C++ programs; these C programs use the
# instrumented C++ library through libaclight.so, so in a clang sanitizer build they link as C++.
if(ACLIGHT_SANITIZE AND CMAKE_C_COMPILER_ID STREQUAL "Clang")
  set_target_properties(test_capi_c_shared test_capi_interior_c_shared PROPERTIES LINKER_LANGUAGE CXX)
endif()
