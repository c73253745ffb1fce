# Lighting: presets, per-frame constants, the scalar reference and the batch kernels (issue 2).
target_sources(aclight PRIVATE
  lighting_model.cpp
  frame_lighting.cpp
  light_vertex.cpp
  light_vertices.cpp
  light_kernels.cpp)
