// CLandBlockStruct::generate (docs/terrain.md) followed by the normal pass of
// CLandBlockStruct::calc_lighting (docs/lighting.md "retail-terrain").
#include "common/check.hpp"
#include "terrain/terrain_internal.hpp"

namespace aclight {

void build_terrain_block(TerrainBlock& out, const Landblock& block,
                         std::span<const float, 256> height_table, int poly_size,
                         BlockDirection trans_dir) {
  // The vertex and cell arrays are sized from 8 / poly_size: any other value indexes past them.
  ACLIGHT_CHECK(poly_size == 1 || poly_size == 2 || poly_size == 4 || poly_size == 8,
                "poly_size must be 1, 2, 4 or 8");
  out.block_id = block.id;
  out.poly_size = poly_size;
  out.side_cell_count = 8 / poly_size;
  out.side_vertex_count = out.side_cell_count + 1;
  detail::construct_vertices(out, block, height_table);
  // TransAdjust only for 1 < cells < 8 with a direction (CLandBlockStruct::generate,
  // docs/terrain.md).
  if (trans_dir != BlockDirection::kInViewerBlock && out.side_cell_count > 1 &&
      out.side_cell_count < 8) {
    detail::trans_adjust(out, block, height_table, trans_dir);
  }
  detail::construct_polygons(out);
  compute_planes_and_normals(out);
}

TerrainBlock build_terrain_block(const Landblock& block, std::span<const float, 256> height_table,
                                 int poly_size, BlockDirection trans_dir) {
  TerrainBlock out;
  build_terrain_block(out, block, height_table, poly_size, trans_dir);
  return out;
}

}  // namespace aclight
