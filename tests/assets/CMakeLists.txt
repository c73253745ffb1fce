aclight_add_test(test_assets asset_type_test.cpp)
# Textures and surfaces (docs/assets.md): libjpeg encodes the JPEG test images, libsquish is the
# independent DXT decoder, and the CLI cases run the built aclight program.
aclight_add_test(test_assets_textures palette_test.cpp surface_texture_test.cpp render_surface_test.cpp texture_decode_test.cpp texture_dxt_test.cpp texture_jpeg_test.cpp surface_test.cpp cli_texture_test.cpp)
find_package(JPEG REQUIRED)
# Debian 12's libsquish.pc has an empty prefix (its paths read /include, /lib/...): find it directly.
find_path(ACLIGHT_SQUISH_INCLUDE_DIR squish.h REQUIRED)
find_library(ACLIGHT_SQUISH_LIBRARY squish REQUIRED)
target_include_directories(test_assets_textures SYSTEM PRIVATE ${ACLIGHT_SQUISH_INCLUDE_DIR})
target_link_libraries(test_assets_textures PRIVATE JPEG::JPEG ${ACLIGHT_SQUISH_LIBRARY} nlohmann_json::nlohmann_json)
if(TARGET aclight_cli)
  add_dependencies(test_assets_textures aclight_cli)
  target_compile_definitions(test_assets_textures PRIVATE ACLIGHT_CLI="$<TARGET_FILE:aclight_cli>")
endif()
aclight_add_test(test_assets_geometry gfxobj_test.cpp bsp_test.cpp setup_test.cpp environment_test.cpp env_cell_test.cpp landblock_info_test.cpp triangulate_test.cpp show_geometry_cli_test.cpp)
# AssetCache (docs/assets.md "AssetCache"), over the `synth assets` dats.
aclight_add_test(test_asset_cache asset_cache_test.cpp)
