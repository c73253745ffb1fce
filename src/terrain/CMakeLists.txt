# Retail terrain geometry (docs/terrain.md): CLandBlockStruct::generate and its steps, one per file.
target_sources(aclight PRIVATE
  block_orient.cpp
  split_hash.cpp
  make_plane.cpp
  construct_vertices.cpp
  trans_adjust.cpp
  construct_polygons.cpp
  vertex_normals.cpp
  build_terrain_block.cpp)
