# What retail draws and in which order, on the CPU (docs/gpu.md): the sky pass state and the
# terrain LOD ring.
target_sources(aclight PRIVATE
  sky_pass.cpp
  scene_objects.cpp
  lod_window.cpp)
