// CLandBlockStruct::ConstructPolygons (docs/terrain.md): two triangles per
// cell, the diagonal chosen by the split hash on global cell coordinates.
#include "terrain/terrain_internal.hpp"

namespace aclight::detail {

void construct_polygons(TerrainBlock& out) {
  const int spc = out.side_cell_count;
  const int svc = out.side_vertex_count;
  // block_x = byte3·8, block_y = byte2·8 (CLandBlockStruct::ConstructPolygons, docs/terrain.md). A
  // coarse block's (i, j) are still added as if they were fine cells.
  const std::uint32_t block_x = ((out.block_id >> 24) & 0xFFu) * 8u;
  const std::uint32_t block_y = ((out.block_id >> 16) & 0xFFu) * 8u;
  out.sw_to_ne_cut.assign(static_cast<std::size_t>(spc) * spc, 0);
  out.triangles.resize(static_cast<std::size_t>(2) * spc * spc);
  auto V = [svc](int x, int y) { return static_cast<std::uint16_t>(x * svc + y); };
  for (int i = 0; i < spc; ++i) {
    for (int j = 0; j < spc; ++j) {
      const bool cut = sw_to_ne_cut(block_x + static_cast<std::uint32_t>(i),
                                    block_y + static_cast<std::uint32_t>(j));
      const int c = j + i * spc;
      out.sw_to_ne_cut[c] = cut ? 1 : 0;
      const std::uint16_t sw = V(i, j), se = V(i + 1, j), nw = V(i, j + 1), ne = V(i + 1, j + 1);
      if (cut) {
        out.triangles[2 * c] = {sw, se, ne};
        out.triangles[2 * c + 1] = {sw, ne, nw};
      } else {
        out.triangles[2 * c] = {sw, se, nw};
        out.triangles[2 * c + 1] = {ne, nw, se};
      }
    }
  }
}

}  // namespace aclight::detail
