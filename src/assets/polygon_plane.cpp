// CPolygon::make_plane (docs/assets.md "Polygons and triangles"): the plane retail computes at
// load, which makes counter-clockwise corners (seen from the positive side) the front.
#include <cmath>

#include "aclight/polygon.hpp"

namespace aclight {

Plane polygon_plane(std::span<const Vertex> vertices, const Polygon& polygon) {
  const std::size_t n = polygon.vertex_ids.size();
  if (n < 3) return {};
  for (std::uint16_t id : polygon.vertex_ids)
    if (id >= vertices.size()) return {};
  const Vec3 v0 = vertices[polygon.vertex_ids[0]].position;
  Vec3 sum;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Vec3 a = vertices[polygon.vertex_ids[i]].position;
    const Vec3 b = vertices[polygon.vertex_ids[i + 1]].position;
    const Vec3 e1{a.x - v0.x, a.y - v0.y, a.z - v0.z};
    const Vec3 e2{b.x - v0.x, b.y - v0.y, b.z - v0.z};
    sum.x += e1.y * e2.z - e1.z * e2.y;
    sum.y += e1.z * e2.x - e1.x * e2.z;
    sum.z += e1.x * e2.y - e1.y * e2.x;
  }
  const float len = std::sqrt(sum.x * sum.x + sum.y * sum.y + sum.z * sum.z);
  if (!(len > 0.0f)) return {};
  Plane plane;
  plane.n = Vec3{sum.x / len, sum.y / len, sum.z / len};
  float dot_sum = 0.0f;
  for (std::uint16_t id : polygon.vertex_ids) {
    const Vec3 v = vertices[id].position;
    dot_sum += plane.n.x * v.x + plane.n.y * v.y + plane.n.z * v.z;
  }
  plane.d = -(dot_sum / static_cast<float>(n));
  return plane;
}

}  // namespace aclight
