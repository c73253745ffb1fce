// AdjPlanes (docs/terrain.md) and the normal pass of
// CLandBlockStruct::calc_lighting (docs/lighting.md "retail-terrain").
#include <cmath>

#include "aclight/terrain.hpp"

namespace aclight {

void compute_planes_and_normals(TerrainBlock& block) {
  block.planes.resize(block.triangles.size());
  for (std::size_t p = 0; p < block.triangles.size(); ++p) {
    const auto& t = block.triangles[p];
    block.planes[p] =
        make_plane(block.positions[t[0]], block.positions[t[1]], block.positions[t[2]]);
  }
  // Step 1: unweighted float sums of the plane normals of this block's own polygons, in polygon
  // order, each add rounded to float. Edge vertices see one side only
  // (CLandBlockStruct::calc_lighting, docs/lighting.md "retail-terrain"). The sums are made in
  // vertex_normals itself (no scratch allocation per block), then normalised in place.
  std::vector<Vec3>& acc = block.vertex_normals;
  acc.assign(block.positions.size(), Vec3{});
  for (std::size_t p = 0; p < block.triangles.size(); ++p) {
    const Vec3 n = block.planes[p].n;
    for (std::uint16_t v : block.triangles[p]) {
      acc[v].x += n.x;
      acc[v].y += n.y;
      acc[v].z += n.z;
    }
  }
  // Step 2: length in double summed x, y, z; below float 0.0002 the normal is +Z; otherwise
  // each component is float((1.0/len)·component) with the inverse in double.
  for (Vec3& a : acc) {
    const double len = std::sqrt(static_cast<double>(a.x) * a.x + static_cast<double>(a.y) * a.y +
                                 static_cast<double>(a.z) * a.z);
    if (len < static_cast<double>(0.0002f)) {
      a = Vec3{0.0f, 0.0f, 1.0f};
      continue;
    }
    const double inv = 1.0 / len;
    a = Vec3{static_cast<float>(inv * a.x), static_cast<float>(inv * a.y),
             static_cast<float>(inv * a.z)};
  }
}

}  // namespace aclight
