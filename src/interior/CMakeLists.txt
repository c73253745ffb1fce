# Interior lighting (issue 12): lights and frames, the static-light bake (scalar reference, SIMD
# kernels, batches), light lists and hardware slots, the object-sun cache, D3D fixed-function
# lighting and its uniform block. docs/interior.md.
target_sources(aclight PRIVATE
  local_frame.cpp
  static_light.cpp
  bake_reference.cpp
  bake_kernels.cpp
  bake_batch.cpp
  light_list.cpp
  light_slots.cpp
  light_selection.cpp
  light_device.cpp
  sun_cache.cpp
  world_ambient.cpp
  hardware_light.cpp
  materials.cpp
  hardware_lighting_ubo.cpp
  d3d_vertex_lighting.cpp
  interior_cell.cpp)
