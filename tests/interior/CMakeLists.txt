aclight_add_test(test_interior
  local_frame_test.cpp
  bake_test.cpp
  bake_batch_test.cpp
  light_list_test.cpp
  light_slots_test.cpp
  sun_cache_test.cpp
  d3d_lighting_test.cpp)
