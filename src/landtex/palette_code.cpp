// The palette code and the integer rules around it (docs/terrain-texture.md "Palette code",
// "Alpha-map choice", "Output size"): CLandBlockStruct::GetCellRotation's code and single-texture
// flag, TexMerge's code rotation and alpha-map hash, and the output edge chosen by
// TexMerge::MakeNewSurface from Render.LandscapeTextureDetail.
#include <algorithm>

#include "aclight/landtex.hpp"
#include "common/check.hpp"

namespace aclight {

std::uint32_t pcode_size_for(int cells_per_side) {
  return cells_per_side == 8 ? 1u : 4u;
}

std::uint32_t palette_code(const std::array<std::uint16_t, 4>& w, std::uint32_t size) {
  const auto road = [](std::uint16_t x) { return static_cast<std::uint32_t>(x & 3u); };
  const auto type = [](std::uint16_t x) { return static_cast<std::uint32_t>((x >> 2) & 0x1Fu); };
  // The fields never overlap, so retail's sums of multiples of 32 and 4 equal this OR.
  return (size << 28) | (road(w[0]) << 26) | (road(w[1]) << 24) | (road(w[2]) << 22) |
         (road(w[3]) << 20) | (type(w[0]) << 15) | (type(w[1]) << 10) | (type(w[2]) << 5) |
         type(w[3]);
}

std::uint32_t palette_code(const Landblock& block, int cx, int cy, int cells_per_side) {
  ACLIGHT_CHECK(
      cells_per_side == 1 || cells_per_side == 2 || cells_per_side == 4 || cells_per_side == 8,
      "cells_per_side must be 1, 2, 4 or 8");
  ACLIGHT_CHECK(cx >= 0 && cy >= 0 && cx < cells_per_side && cy < cells_per_side,
                "the cell must lie in the block");
  const int k = 8 / cells_per_side;
  const int at = k * (9 * cx + cy);
  const auto word = [&](int i) { return block.terrain[static_cast<std::size_t>(i)]; };
  return palette_code({word(at), word(at + 9 * k), word(at + 10 * k), word(at + k)},
                      pcode_size_for(cells_per_side));
}

PcodeFields pcode_fields(std::uint32_t pcode) {
  PcodeFields f;
  f.type = {(pcode >> 15) & 0x1Fu, (pcode >> 10) & 0x1Fu, (pcode >> 5) & 0x1Fu, pcode & 0x1Fu};
  f.road = {(pcode >> 26) & 3u, (pcode >> 24) & 3u, (pcode >> 22) & 3u, (pcode >> 20) & 3u};
  f.size = pcode >> 28;
  return f;
}

bool single_texture(std::uint32_t pcode) {
  const PcodeFields f = pcode_fields(pcode);
  const bool roads_equal =
      f.road[0] == f.road[1] && f.road[1] == f.road[2] && f.road[2] == f.road[3];
  if (f.road[0] != 0) return roads_equal;
  const bool types_equal =
      f.type[0] == f.type[1] && f.type[1] == f.type[2] && f.type[2] == f.type[3];
  return roads_equal && types_equal;
}

std::uint32_t rotate_code(std::uint32_t code) {
  const std::uint32_t c = code * 2u;
  return c >= 16u ? c - 15u : c;
}

std::uint32_t alpha_hash(std::uint32_t pcode) {
  return 0x523AA99Eu * pcode + 0xAE3618B6u;
}

std::uint32_t alpha_index(std::uint32_t pcode, std::uint32_t n) {
  return static_cast<std::uint32_t>((std::uint64_t{alpha_hash(pcode)} * n) >> 32);
}

std::uint32_t cell_texture_size(std::uint32_t base_tex_size, std::uint32_t pcode,
                                const TextureDetail& detail) {
  const std::uint32_t image_shift[4] = {0, 1, 2, detail.eighth_shift};
  const int scale = std::clamp(detail.landscape_texture_detail - 1, 0, 3);
  const std::uint32_t shift = std::min<std::uint32_t>(image_shift[scale], 31);
  const std::uint32_t size = std::max<std::uint32_t>(pcode >> 28, 1);
  return std::max<std::uint32_t>(8, (base_tex_size >> shift) / size);  // ImgTex::min_tex_size
}

const char* terrain_type_name(std::uint32_t type) {
  static const char* const kNames[33] = {"BarrenRock",
                                         "Grassland",
                                         "Ice",
                                         "LushGrass",
                                         "MarshSparseSwamp",
                                         "MudRichDirt",
                                         "ObsidianPlain",
                                         "PackedDirt",
                                         "PatchyDirt",
                                         "PatchyGrassland",
                                         "SandYellow",
                                         "SandGrey",
                                         "SandRockStrewn",
                                         "SedimentaryRock",
                                         "SemiBarrenRock",
                                         "Snow",
                                         "WaterRunning",
                                         "WaterStandingFresh",
                                         "WaterShallowSea",
                                         "WaterShallowStillSea",
                                         "WaterDeepSea",
                                         "ForestFloor",
                                         "FauxWaterRunning",
                                         "SeaSlime",
                                         "Argila",
                                         "Volcano1",
                                         "Volcano2",
                                         "BlueIce",
                                         "Moss",
                                         "DarkMoss",
                                         "Olthoi",
                                         "DesolateLands",
                                         "RoadType"};
  return type < 33 ? kNames[type] : "";
}

}  // namespace aclight
