// TerrainScene (several landblocks, each generated at its LOD with its own retail vertex normals)
// and the terrain albedo palette.
#include <algorithm>
#include <limits>

#include "aclight/gl_renderer.hpp"
#include "aclight/landtex.hpp"

namespace aclight {

TerrainScene make_terrain_scene(std::span<const Landblock> blocks,
                                std::span<const float, 256> height_table) {
  return make_terrain_scene(blocks, height_table, LodMode::kFull, -1, -1);
}

TerrainScene make_terrain_scene(std::span<const Landblock> blocks,
                                std::span<const float, 256> height_table, LodMode mode,
                                int viewer_block_x, int viewer_block_y) {
  TerrainScene s;
  s.lod = mode;
  s.viewer_block_x = viewer_block_x;
  s.viewer_block_y = viewer_block_y;
  std::vector<std::pair<const Landblock*, BlockOrient>> kept;
  for (const Landblock& b : blocks) {
    if (auto o = lod_orient(mode, viewer_block_x, viewer_block_y, b.block_x(), b.block_y()))
      kept.emplace_back(&b, *o);
  }
  if (kept.empty()) return s;
  int min_bx = 255, min_by = 255;
  for (const auto& [b, o] : kept) {
    min_bx = std::min(min_bx, b->block_x());
    min_by = std::min(min_by, b->block_y());
  }
  s.origin_x = static_cast<float>(min_bx) * kBlockLength;
  s.origin_y = static_cast<float>(min_by) * kBlockLength;
  constexpr float kInf = std::numeric_limits<float>::infinity();
  s.bounds.min = Vec3{kInf, kInf, kInf};
  s.bounds.max = Vec3{-kInf, -kInf, -kInf};
  for (const auto& [b, o] : kept) {
    TerrainBlock t = build_terrain_block(*b, height_table, o.poly_size, o.trans_dir);
    const float ox = t.origin_x() - s.origin_x, oy = t.origin_y() - s.origin_y;
    for (const Vec3& p : t.positions) {
      s.bounds.min = Vec3{std::min(s.bounds.min.x, ox + p.x), std::min(s.bounds.min.y, oy + p.y),
                          std::min(s.bounds.min.z, p.z)};
      s.bounds.max = Vec3{std::max(s.bounds.max.x, ox + p.x), std::max(s.bounds.max.y, oy + p.y),
                          std::max(s.bounds.max.z, p.z)};
    }
    std::vector<std::uint32_t>& codes = s.cell_pcodes.emplace_back();
    codes.resize(static_cast<std::size_t>(t.side_cell_count) * t.side_cell_count);
    for (int cx = 0; cx < t.side_cell_count; ++cx) {
      for (int cy = 0; cy < t.side_cell_count; ++cy) {
        codes[static_cast<std::size_t>(cy + cx * t.side_cell_count)] =
            palette_code(*b, cx, cy, t.side_cell_count);
      }
    }
    s.blocks.push_back(std::move(t));
  }
  return s;
}

Color8 terrain_albedo(int type) {
  // Type names: docs/terrain.md (DRW TerrainTextureType). Colours are this project's choice:
  // a plausible mean colour of each texture, so pictures read as landscapes.
  static constexpr Color8 kPalette[32] = {
      {128, 118, 104, 255},  // 0 BarrenRock
      {112, 148, 74, 255},   // 1 Grassland
      {214, 232, 240, 255},  // 2 Ice
      {82, 140, 60, 255},    // 3 LushGrass
      {96, 112, 72, 255},    // 4 MarshSparseSwamp
      {112, 86, 60, 255},    // 5 MudRichDirt
      {52, 48, 56, 255},     // 6 ObsidianPlain
      {150, 124, 92, 255},   // 7 PackedDirt
      {140, 122, 88, 255},   // 8 PatchyDirt
      {126, 146, 84, 255},   // 9 PatchyGrassland
      {222, 200, 140, 255},  // 10 SandYellow
      {180, 172, 156, 255},  // 11 SandGrey
      {176, 160, 130, 255},  // 12 SandRockStrewn
      {150, 130, 112, 255},  // 13 SedimentaryRock
      {138, 132, 110, 255},  // 14 SemiBarrenRock
      {244, 246, 250, 255},  // 15 Snow
      {70, 120, 170, 255},   // 16 WaterRunning
      {64, 110, 150, 255},   // 17 WaterStandingFresh
      {60, 118, 168, 255},   // 18 WaterShallowSea
      {66, 124, 160, 255},   // 19 WaterShallowStillSea
      {36, 72, 128, 255},    // 20 WaterDeepSea
      {84, 110, 56, 255},    // 21 ForestFloor
      {96, 100, 80, 255},    // 22 FauxWaterRunning
      {120, 110, 100, 255},  // 23 SeaSlime
      {150, 140, 110, 255},  // 24 Argila
      {140, 70, 50, 255},    // 25 Volcano1
      {120, 60, 46, 255},    // 26 Volcano2
      {160, 150, 130, 255},  // 27 BlueIce
      {100, 110, 90, 255},   // 28 Moss
      {130, 120, 80, 255},   // 29 DarkMoss
      {90, 80, 70, 255},     // 30 Olthoi
      {110, 96, 80, 255},    // 31 DesolateLands
  };
  return kPalette[type & 31];
}

}  // namespace aclight
