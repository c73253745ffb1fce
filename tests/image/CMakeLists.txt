aclight_add_test(test_image delta_e2000_test.cpp image_diff_test.cpp png_bit_depth_test.cpp
  diff_mask_heatmap_test.cpp)
target_link_libraries(test_image PRIVATE PNG::PNG)
if(TARGET aclight_cli)
  # The CLI as a user runs it (the path of the built program is compiled in).
  aclight_add_test(test_diff_cli diff_cli_test.cpp)
  target_link_libraries(test_diff_cli PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(test_diff_cli PRIVATE ACLIGHT_CLI="$<TARGET_FILE:aclight_cli>")
  add_dependencies(test_diff_cli aclight_cli)
endif()
