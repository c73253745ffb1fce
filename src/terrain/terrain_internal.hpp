// The steps of CLandBlockStruct::generate, one per file (docs/terrain.md).
#pragma once

#include "aclight/terrain.hpp"

namespace aclight::detail {

void construct_vertices(TerrainBlock& out, const Landblock& block,
                        std::span<const float, 256> height_table);
void trans_adjust(TerrainBlock& out, const Landblock& block,
                  std::span<const float, 256> height_table, BlockDirection dir);
void construct_polygons(TerrainBlock& out);

}  // namespace aclight::detail
