# Test and picture data that is not retail data (aclight/synthetic.hpp, aclight/builtin_terrain.hpp,
# aclight/synthetic_assets.hpp): a synthetic region and world, the builtin procedural landscape,
# and the synthetic portal and cell assets.
target_sources(aclight PRIVATE synthetic_region.cpp synthetic_landblock.cpp synthetic_world.cpp
                               builtin_terrain.cpp synthetic_assets.cpp asset_builder.cpp
                               asset_textures.cpp asset_sky.cpp asset_objects.cpp asset_dungeon.cpp)
# Terrain textures, alpha maps and road maps for a TexMerge (docs/terrain-texture.md).
target_sources(aclight PRIVATE synthetic_terrain_textures.cpp)
# The embedded parameters: a custom command's output is only visible to targets of its own
# directory, so the bytes are compiled in an object library here and linked into aclight.
add_library(aclight_terrain_data OBJECT)
aclight_embed(aclight_terrain_data builtin_terrain_json ${PROJECT_SOURCE_DIR}/data/builtin_terrain.json)
target_sources(aclight PRIVATE $<TARGET_OBJECTS:aclight_terrain_data>)
