aclight_add_test(test_interior
  local_frame_test.cpp
  bake_test.cpp
  bake_batch_test.cpp
  light_list_test.cpp
  light_slots_test.cpp
  sun_cache_test.cpp
  d3d_lighting_test.cpp)

if(TARGET aclight_gl)
  # The interior program on real OpenGL (llvmpipe through EGL); skips only without any EGL
  # device. Leak detection as for tests/gpu (docs/gpu.md "Sanitizer build and llvmpipe").
  add_executable(test_interior_gl interior_gl_test.cpp interior_cells_gl_test.cpp)
  target_link_libraries(test_interior_gl PRIVATE aclight_gl aclight GTest::gtest GTest::gtest_main)
  aclight_test_program(test_interior_gl)
  target_compile_definitions(test_interior_gl PRIVATE ACLIGHT_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}"
                                                     ACLIGHT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(ACLIGHT_SANITIZE)
    set(ACLIGHT_INTERIOR_GL_ENV "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  else()
    set(ACLIGHT_INTERIOR_GL_ENV "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0")
  endif()
  gtest_discover_tests(test_interior_gl DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 300 ENVIRONMENT "${ACLIGHT_INTERIOR_GL_ENV}")
endif()

# Cells from the dats and `aclight bake` (docs/interior.md "Cells from the dats").
aclight_add_test(test_interior_cells interior_cell_test.cpp)
target_link_libraries(test_interior_cells PRIVATE nlohmann_json::nlohmann_json)
if(TARGET aclight_cli)
  add_dependencies(test_interior_cells aclight_cli)
  target_compile_definitions(test_interior_cells PRIVATE ACLIGHT_CLI="$<TARGET_FILE:aclight_cli>")
endif()
