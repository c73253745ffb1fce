target_sources(aclight PRIVATE
  block_orient.cpp
  split_hash.cpp
  make_plane.cpp
  construct_vertices.cpp
  trans_adjust.cpp
  construct_polygons.cpp
  vertex_normals.cpp
  build_terrain_block.cpp)
target_sources(aclight PRIVATE builtin_terrain.cpp)
# The embedded parameters: a custom command's output is only visible to targets of its own
# directory, so the bytes are compiled in an object library here and linked into aclight.
add_library(aclight_terrain_data OBJECT)
aclight_embed(aclight_terrain_data builtin_terrain_json ${PROJECT_SOURCE_DIR}/data/builtin_terrain.json)
target_sources(aclight PRIVATE $<TARGET_OBJECTS:aclight_terrain_data>)
