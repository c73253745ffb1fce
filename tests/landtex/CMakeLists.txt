aclight_add_test(test_landtex landtex_choice_test.cpp landtex_merge_test.cpp
                 land_surf_cache_test.cpp terrain_images_test.cpp cli_terrain_texture_test.cpp
                 synthetic_terrain_textures_test.cpp)
target_link_libraries(test_landtex PRIVATE nlohmann_json::nlohmann_json)
# The CLI cases run the built aclight program.
if(TARGET aclight_cli)
  add_dependencies(test_landtex aclight_cli)
  target_compile_definitions(test_landtex PRIVATE ACLIGHT_CLI="$<TARGET_FILE:aclight_cli>")
endif()
