// Terrain for pictures and tests when no cell dat is at hand (aclight render --terrain
// builtin|flat): a procedural landscape generated from the parameters in
// data/builtin_terrain.json (hills, a valley, a lake, water-coloured low ground), and level
// ground. Not retail data; the geometry built from it is retail (terrain.hpp).
#pragma once

#include <array>
#include <span>
#include <vector>

#include "aclight/export.hpp"
#include "aclight/landblock.hpp"
#include "aclight/region.hpp"
#include "aclight/result.hpp"

namespace aclight {

// A square of blocks: (block_x, block_y) is the south-west block, `blocks` per side.
struct TerrainArea {
  int block_x = 0xA9;
  int block_y = 0xB4;
  int blocks = 4;
};

// The area the parameters name (first_block, blocks).
ACLIGHT_API TerrainArea builtin_terrain_area();
// Checks 1 <= blocks <= 64 and that the area lies inside the 255 × 255 grid.
ACLIGHT_API Status validate_terrain_area(const TerrainArea& area);

// The landscape over `area`, heights as indices into `height_table` (nearest entry; the table
// must be non-decreasing). Neighbouring blocks agree on their shared edge vertices.
ACLIGHT_API Result<std::vector<Landblock>> builtin_terrain(
    const TerrainArea& area, std::span<const float, 256> height_table);
// Level ground: every height index 0, terrain type Grassland (1).
ACLIGHT_API Result<std::vector<Landblock>> flat_terrain(const TerrainArea& area);

// The region's height table when it is usable (non-decreasing, not all zero), otherwise
// synthetic_height_table().
ACLIGHT_API std::array<float, 256> terrain_height_table(const Region& region);

}  // namespace aclight
