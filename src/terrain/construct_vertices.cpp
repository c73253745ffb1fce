// CLandBlockStruct::ConstructVertices (docs/terrain.md).
#include "terrain/terrain_internal.hpp"

namespace aclight::detail {

void construct_vertices(TerrainBlock& out, const Landblock& block,
                        std::span<const float, 256> height_table) {
  const int svc = out.side_vertex_count;
  const int step = 8 / out.side_cell_count;
  // poly_size = float(192.0f / (double)side_polygon_count) (CLandBlockStruct::ConstructVertices,
  // docs/terrain.md).
  const float poly_len = static_cast<float>(192.0f / static_cast<double>(out.side_cell_count));
  out.positions.resize(static_cast<std::size_t>(svc) * svc);
  out.terrain_type.resize(out.positions.size());
  for (int x = 0; x < svc; ++x) {
    for (int y = 0; y < svc; ++y) {
      const int v = x * svc + y;
      const int sample = step * (9 * x + y);  // the full-resolution vertex (step·x, step·y)
      out.positions[v] = Vec3{static_cast<float>(static_cast<double>(x) * poly_len),
                              static_cast<float>(static_cast<double>(y) * poly_len),
                              height_table[block.height[sample]]};
      out.terrain_type[v] = static_cast<std::uint8_t>(block.type(sample));
    }
  }
}

}  // namespace aclight::detail
