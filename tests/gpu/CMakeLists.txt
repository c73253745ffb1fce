
if(TARGET aclight_gl)
  # GL tests: real OpenGL on llvmpipe through EGL (they skip only when no EGL device exists).
  add_executable(test_gl gl_program_test.cpp gl_parity_test.cpp gl_render_test.cpp gl_cli_test.cpp
    gl_fog_test.cpp gl_lod_test.cpp gl_sky_pass_test.cpp gl_objects_test.cpp gl_scene_cli_test.cpp
    scene_test_assets.cpp gl_terrain_texture_test.cpp shaders_cli_test.cpp
    gl_settings_cli_test.cpp)
  target_link_libraries(test_gl PRIVATE aclight_gl aclight GTest::gtest GTest::gtest_main)
  aclight_test_program(test_gl)
  target_compile_definitions(test_gl PRIVATE ACLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             ACLIGHT_BINARY_DIR="${PROJECT_BINARY_DIR}"
                                             ACLIGHT_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")
  if(TARGET aclight_cli)
    # The done-when check runs the real command line.
    add_dependencies(test_gl aclight_cli)
    target_compile_definitions(test_gl PRIVATE ACLIGHT_CLI="$<TARGET_FILE:aclight_cli>")
  endif()
  # Under ASan, Mesa's process-lifetime allocations are suppressed, not the tests. One 112-byte
  # indirect leak inside llvmpipe's JIT-compiled code has only unsymbolised frames, so no
  # suppression can name it: in the sanitizer build the GL tests keep every ASan/UBSan check but
  # run without leak detection (docs/gpu.md). Other test programs keep leak detection.
  if(ACLIGHT_SANITIZE)
    set(ACLIGHT_GL_TEST_ENV "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  else()
    set(ACLIGHT_GL_TEST_ENV "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0")
  endif()
  gtest_discover_tests(test_gl DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 600
    ENVIRONMENT "${ACLIGHT_GL_TEST_ENV}")

  # Every shader stage, every variant, through glslangValidator (after the #include splice).
  find_program(GLSLANG_VALIDATOR glslangValidator)
  if(GLSLANG_VALIDATOR)
    foreach(file IN LISTS ACLIGHT_SHADERS)
      if(file MATCHES "\\.(vert|frag)$")
        foreach(variant "" "ACLIGHT_TRUNCATE_BYTES" "ACLIGHT_PER_PIXEL" "ACLIGHT_UBO_LAYOUT_A")
          set(name "glslang.${file}")
          if(variant)
            set(name "${name}.${variant}")
          endif()
          add_test(NAME ${name}
            COMMAND ${CMAKE_COMMAND} -DVALIDATOR=${GLSLANG_VALIDATOR}
                    -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders -DSHADER=${file}
                    -DDEFINE=${variant} -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/glslang
                    -P ${PROJECT_SOURCE_DIR}/cmake/GlslCheck.cmake)
        endforeach()
      endif()
    endforeach()

    # `aclight shaders` (docs/gpu.md "Exporting the shaders"): what it writes compiles as written,
    # with each define set, and goes on through SPIR-V to HLSL and MSL (cmake/ShaderExportCheck.cmake).
    # One model per define set: retail-terrain truncates, legacy-mesh lights per pixel, Layout A;
    # the HLSL is compiled (glslang's HLSL front end) for retail-terrain only.
    if(TARGET aclight_cli)
      find_program(SPIRV_VAL spirv-val)
      set(ACLIGHT_SHADER_EXPORTS
        "retail-terrain|B|ACLIGHT_TRUNCATE_BYTES|--spirv,--hlsl,--msl|ON"
        "legacy-mesh|A|ACLIGHT_PER_PIXEL,ACLIGHT_UBO_LAYOUT_A|--hlsl,--msl|OFF"
        "retail-object|B|||OFF")
      foreach(export IN LISTS ACLIGHT_SHADER_EXPORTS)
        string(REPLACE "|" ";" fields "${export}")
        list(GET fields 0 model)
        list(GET fields 1 layout)
        list(GET fields 2 defines)
        list(GET fields 3 flags)
        list(GET fields 4 compile_hlsl)
        string(REPLACE "," ";" defines "${defines}")
        string(REPLACE "," ";" flags "${flags}")
        add_test(NAME shaders.export.${model}.${layout}
          COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:aclight_cli> -DVALIDATOR=${GLSLANG_VALIDATOR}
                  -DSPIRV_VAL=${SPIRV_VAL} -DMODEL=${model} -DLAYOUT=${layout}
                  "-DDEFINES=${defines}" "-DFLAGS=${flags}" -DCOMPILE_HLSL=${compile_hlsl}
                  -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/shaders_export/${model}.${layout}
                  -P ${PROJECT_SOURCE_DIR}/cmake/ShaderExportCheck.cmake)
      endforeach()
    endif()
  endif()
endif()
