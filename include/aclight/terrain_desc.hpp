// The Region's TerrainDesc: the terrain types and the LandSurf / TexMerge / TerrainTex records
// that drive terrain texturing (docs/terrain-texture.md "Region parts"; retail CTerrainDesc,
// LandSurf, TexMerge, TMTerrainDesc and TerrainTex UnPack/Pack). Always present in a Region,
// after SceneDesc and before RegionMisc; no parts_mask bit guards it.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "aclight/export.hpp"
#include "aclight/result.hpp"

namespace aclight {

inline constexpr std::uint32_t kRoadTerrainType = 32;  // TMTerrainDesc type of the road texture
inline constexpr std::uint32_t kInvalidDataId = 0;     // TerrainTex default for the two ids

// CTerrainType. The list is indexed by position (entry i describes terrain type i). Name and
// colour are never read by rendering.
struct TerrainType {
  std::string name;                        // PString, raw code-page-1252 bytes
  std::uint32_t color = 0;                 // 0xAARRGGBB (file bytes B, G, R, A)
  std::vector<std::uint32_t> scene_types;  // indices into SceneDesc::scene_types, ~0u = none
  friend bool operator==(const TerrainType&, const TerrainType&) = default;
};

// TerrainAlphaMap (8 bytes): a corner or side alpha mask and the corner code it covers.
struct TerrainAlphaMap {
  std::uint32_t tcode = 0;
  std::uint32_t texture_id = 0;  // SurfaceTexture (0x05xxxxxx)
  friend bool operator==(const TerrainAlphaMap&, const TerrainAlphaMap&) = default;
};

// RoadAlphaMap (8 bytes).
struct RoadAlphaMap {
  std::uint32_t rcode = 0;
  std::uint32_t texture_id = 0;  // SurfaceTexture (0x05xxxxxx)
  friend bool operator==(const RoadAlphaMap&, const RoadAlphaMap&) = default;
};

// TerrainTex (10 x u32 in file order). Only tex_gid and tex_tiling drive the merge; the detail
// pair is read by list position for the first four descriptors; the six vertex fields are unused.
struct TerrainTex {
  std::uint32_t tex_gid = kInvalidDataId;
  std::uint32_t tex_tiling = 0;
  std::uint32_t max_vert_bright = 0;
  std::uint32_t min_vert_bright = 0;
  std::uint32_t max_vert_saturate = 0;
  std::uint32_t min_vert_saturate = 0;
  std::uint32_t max_vert_hue = 0;
  std::uint32_t min_vert_hue = 0;
  std::uint32_t detail_tex_tiling = 0;
  std::uint32_t detail_tex_gid = kInvalidDataId;
  friend bool operator==(const TerrainTex&, const TerrainTex&) = default;
};

// TMTerrainDesc (44 bytes): terrain type 0..31, or 32 = road.
struct TMTerrainDesc {
  std::uint32_t terrain_type = 31;  // the constructor default before unpacking
  TerrainTex tex;
  friend bool operator==(const TMTerrainDesc&, const TMTerrainDesc&) = default;
};

struct TexMerge {
  std::uint32_t base_tex_size = 16;  // edge of a full-detail cell texture (constructor default)
  std::vector<TerrainAlphaMap> corner_terrain_maps;
  std::vector<TerrainAlphaMap> side_terrain_maps;
  std::vector<RoadAlphaMap> road_maps;
  std::vector<TMTerrainDesc> terrain_desc;  // list order matters: first match, else entry 0
  friend bool operator==(const TexMerge&, const TexMerge&) = default;
};

// LandSurf: selector 0 = TexMerge. Retail reads any non-zero selector as a legacy PalShift
// record, which aclight does not implement, so the decoder rejects it.
struct LandSurf {
  std::uint32_t selector = 0;
  TexMerge tex_merge;
  friend bool operator==(const LandSurf&, const LandSurf&) = default;
};

struct TerrainDesc {
  std::vector<TerrainType> terrain_types;
  LandSurf land_surf;
  friend bool operator==(const TerrainDesc&, const TerrainDesc&) = default;
};

// A TerrainDesc on its own (the bytes of that part of a Region record, 4-aligned at its start).
// Every byte must be used; errors name the field and the byte offset.
ACLIGHT_API Result<TerrainDesc> decode_terrain_desc(std::span<const std::uint8_t> bytes);
// encode_terrain_desc(decode_terrain_desc(x)) == x when the string pads are zero.
ACLIGHT_API std::vector<std::uint8_t> encode_terrain_desc(const TerrainDesc& desc);

}  // namespace aclight
