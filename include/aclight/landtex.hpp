// Terrain texture choice (docs/terrain-texture.md): a land cell's palette code, the base and
// overlay choice, road codes, the pseudo-random alpha-map choice and its rotation, and the output
// size of the cell's composite (TexMerge). Everything here is pure integer arithmetic on the
// pcode and the Region's TexMerge; the merge itself is in aclight/landtex_merge.hpp.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "aclight/export.hpp"
#include "aclight/landblock.hpp"
#include "aclight/result.hpp"
#include "aclight/terrain_desc.hpp"

namespace aclight {

// Corner bit masks of terrain, road and alpha codes, and the corner order SW, SE, NE, NW.
inline constexpr std::uint32_t kCornerSW = 1, kCornerSE = 2, kCornerNE = 4, kCornerNW = 8;

// The pcode's size nibble: 1 for a full-resolution block, 4 for any LOD block (vertex step 2, 4
// or 8), as CLandBlockStruct::GetCellRotation writes it.
ACLIGHT_API std::uint32_t pcode_size_for(int cells_per_side);

// The palette code of cell (cx, cy) (x east, y north, 0..cells_per_side-1) of a block drawn with
// cells_per_side cells (8 full resolution; 4, 2 or 1 in the LOD rings). Corner words are read at
// k*(9cx+cy) (SW), +9k (SE), +10k (NE), +k (NW) with k = 8 / cells_per_side
// (CLandBlockStruct::GetCellRotation). cells_per_side must be 1, 2, 4 or 8.
ACLIGHT_API std::uint32_t palette_code(const Landblock& block, int cx, int cy,
                                       int cells_per_side = 8);
// The same from the four corner terrain words in the order SW, SE, NE, NW.
ACLIGHT_API std::uint32_t palette_code(const std::array<std::uint16_t, 4>& corner_words,
                                       std::uint32_t size);

// The fields of a pcode, corners in the order SW, SE, NE, NW.
struct PcodeFields {
  std::array<std::uint32_t, 4> type{};  // terrain types, 0..31
  std::array<std::uint32_t, 4> road{};  // road values, 0..3
  std::uint32_t size = 1;               // pcode >> 28
};
ACLIGHT_API PcodeFields pcode_fields(std::uint32_t pcode);

// The single-texture flag (the sampler's WRAP vs CLAMP, GetCellRotation): if the SW road is
// non-zero, "all four road values equal"; otherwise "all roads zero and all four types equal".
ACLIGHT_API bool single_texture(std::uint32_t pcode);

// rot(c): c*2, minus 15 if that is 16 or more (one corner step SW->SE->NE->NW->SW).
ACLIGHT_API std::uint32_t rotate_code(std::uint32_t code);

// The alpha-map hash h(pcode) = 0x523AA99E * pcode + 0xAE3618B6 (mod 2^32), and the start index
// floor(h * n / 2^32) for a list of n maps: retail's floor(double(h) * 2^-32 * n), exact in
// 53-bit x87 precision (TexMerge::FindTerrainAlpha / FindRoadAlpha).
ACLIGHT_API std::uint32_t alpha_hash(std::uint32_t pcode);
ACLIGHT_API std::uint32_t alpha_index(std::uint32_t pcode, std::uint32_t n);

// One overlay of TexMerge::GetTerrain: a terrain type and the corner code it covers.
struct TerrainOverlay {
  std::uint32_t terrain = 0;
  std::uint32_t code = 0;  // 1, 2, 4, 8 (corners), 6 (east side) or 12 (north side)
  friend bool operator==(const TerrainOverlay&, const TerrainOverlay&) = default;
};

// TexMerge::GetTerrain: the base type and up to three overlays, in merge order.
struct TerrainLayers {
  std::uint32_t base = 0;
  std::vector<TerrainOverlay> overlays;
  friend bool operator==(const TerrainLayers&, const TerrainLayers&) = default;
};
ACLIGHT_API TerrainLayers terrain_layers(std::uint32_t pcode);

// TexMerge::GetRoadCode: the road mask (SW 1, SE 2, NE 4, NW 8 for each non-zero road value),
// whether the cell is all road, and up to two road-layer codes in merge order.
struct RoadLayers {
  std::uint32_t mask = 0;
  bool full_road = false;
  std::vector<std::uint32_t> codes;
  friend bool operator==(const RoadLayers&, const RoadLayers&) = default;
};
ACLIGHT_API RoadLayers road_layers(std::uint32_t pcode);

// The first TMTerrainDesc whose type is `terrain`, else descriptor 0 (TexMerge::GetTerrainTex);
// nullptr when the list is empty. `fallback` is set when descriptor 0 stood in.
ACLIGHT_API const TMTerrainDesc* terrain_tex(const TexMerge& merge, std::uint32_t terrain,
                                             bool* fallback = nullptr);

// An alpha map chosen for one layer: its index in its list and the rotation that turns its code
// into the wanted one.
struct AlphaChoice {
  bool side = false;        // terrain overlays: from side_terrain_maps (else corner maps)
  std::uint32_t index = 0;  // into corner/side_terrain_maps or road_maps
  std::uint32_t rotation = 0;
  std::uint32_t texture_id = 0;
  friend bool operator==(const AlphaChoice&, const AlphaChoice&) = default;
};

// TexMerge::FindTerrainAlpha: codes 1, 2, 4, 8 use the corner list, others the side list; exactly
// one map, list[alpha_index(pcode, len)], is considered. An empty list, or a map no rotation
// turns into `code`, is an error (the whole build fails); it names the list, the map and its id.
ACLIGHT_API Result<AlphaChoice> find_terrain_alpha(const TexMerge& merge, std::uint32_t pcode,
                                                   std::uint32_t code);
// TexMerge::FindRoadAlpha: from s = alpha_index(pcode, len), the first map (cyclically) that a
// rotation turns into `code`; nullopt when none does (the layer is skipped, not an error).
ACLIGHT_API std::optional<AlphaChoice> find_road_alpha(const TexMerge& merge, std::uint32_t pcode,
                                                       std::uint32_t code);

// Everything TexMerge::GetTerrain, TexMerge::GetRoadCode (docs/terrain-texture.md "Layers, roads
// and alpha maps") choose for one pcode (the CLI's --json and the merge's plan). A terrain overlay
// whose alpha map cannot be chosen makes `error` hold why (the build then fails).
struct CellTextureChoice {
  std::uint32_t pcode = 0;
  std::uint32_t base = 0;  // terrain type of the base layer (32 = road when full_road)
  struct Overlay {
    TerrainOverlay layer;
    AlphaChoice alpha;
  };
  std::vector<Overlay> overlays;
  struct Road {
    std::uint32_t code = 0;
    AlphaChoice alpha;
  };
  std::vector<Road> roads;                        // road layers whose alpha map was found
  std::vector<std::uint32_t> skipped_road_codes;  // road layers with no matching map
  bool full_road = false;
  bool single_texture = false;
  std::optional<Error> error;
};
ACLIGHT_API CellTextureChoice choose_cell_texture(const TexMerge& merge, std::uint32_t pcode);

// The composite's edge N = max(8, (base_tex_size >> shift) / size) with size = pcode >> 28 and
// shift = ImageShift[max(0, detail - 1)] (Render.LandscapeTextureDetail 0..4: FULL, FULL, HALF,
// QUARTER, EIGHTH). ImageShift is {0, 1, 2, 4} in the retail data; eighth_shift switches its last
// entry (an open question, docs/terrain-texture.md). A size nibble of 0 counts as 1.
struct TextureDetail {
  int landscape_texture_detail = 0;  // 0 or 1 = FULL (the top preset)
  std::uint32_t eighth_shift = 4;
};
ACLIGHT_API std::uint32_t cell_texture_size(std::uint32_t base_tex_size, std::uint32_t pcode,
                                            const TextureDetail& detail = {});

// The DRW TerrainTextureType name of a type (0..32, 32 = "RoadType"); "" outside.
ACLIGHT_API const char* terrain_type_name(std::uint32_t type);

}  // namespace aclight
