aclight_add_test(test_lighting
  presets_test.cpp
  light_vertex_test.cpp
  to_byte_test.cpp
  batch_test.cpp
  precision_test.cpp)
