# Retail terrain textures (docs/terrain-texture.md): the palette code and the layer and alpha
# choices (TexMerge::GetTerrain, GetRoadCode, FindTerrainAlpha, FindRoadAlpha), the merge walks
# (ImgTex::TileCSI, MergeTexture), the mip chain, the image sources and the LandSurf cache.
target_sources(aclight PRIVATE
  palette_code.cpp
  terrain_choice.cpp
  tex_merge.cpp
  mip_chain.cpp
  terrain_images.cpp
  land_surf_cache.cpp)
