# Lighting: presets, per-frame constants, the scalar reference and the batch kernels (issue 2).
target_sources(aclight PRIVATE
  lighting_model.cpp
  frame_lighting.cpp
  light_vertex.cpp
  light_vertices.cpp
  light_kernels.cpp)

if(ACLIGHT_BUILD_FUZZ)
  # No fuzz target lights vertices, and clang's UBSan over Highway's per-target kernels cost
  # ~100 s of the 2-core CI build (ASan alone: ~20 s). In the fuzz build the kernels keep ASan;
  # the asan preset's tests run them under ASan and UBSan both.
  set_source_files_properties(light_kernels.cpp TARGET_DIRECTORY aclight
                              PROPERTIES COMPILE_OPTIONS -fno-sanitize=undefined)
endif()
