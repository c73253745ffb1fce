// CPolygon::make_plane for a triangle (docs/terrain.md). Retail evaluates on the x87 stack in
// double (docs/lighting.md "Float versus x87 double"); the casts to float below are exactly the
// storage points retail has, everything else stays double.
#include <cmath>

#include "aclight/terrain.hpp"

namespace aclight {

Plane make_plane(Vec3 v0, Vec3 v1, Vec3 v2) {
  // Step 1: a.x and a.y are stored to float; a.z and all of b stay double.
  const float ax = static_cast<float>(static_cast<double>(v1.x) - v0.x);
  const float ay = static_cast<float>(static_cast<double>(v1.y) - v0.y);
  const double az = static_cast<double>(v1.z) - v0.z;
  const double bx = static_cast<double>(v2.x) - v0.x;
  const double by = static_cast<double>(v2.y) - v0.y;
  const double bz = static_cast<double>(v2.z) - v0.z;
  // Step 2: the cross product, each component stored to float, in the printed order.
  const float cx = static_cast<float>(ay * bz - az * by);
  const float cy = static_cast<float>(az * bx - bz * ax);
  const float cz = static_cast<float>((by * ax - ay * bx) + 0.0);
  // Step 3: inverse length in double, summed z, y, x; invf is its float copy.
  const double inv = 1.0 / std::sqrt(static_cast<double>(cz) * cz + static_cast<double>(cy) * cy +
                                     static_cast<double>(cx) * cx);
  const float invf = static_cast<float>(inv);
  // Step 4: only x uses the unrounded inverse. No zero-length guard (retail has none).
  Plane p;
  p.n.x = static_cast<float>(inv * cx);
  p.n.y = static_cast<float>(static_cast<double>(invf) * cy);
  p.n.z = static_cast<float>(static_cast<double>(invf) * cz);
  // Step 5: d = -(mean of N·v_i), each term summed z, y, x from 0.
  double sum = 0.0;
  for (const Vec3& v : {v0, v1, v2}) {
    sum += ((0.0 + static_cast<double>(p.n.z) * v.z) + static_cast<double>(p.n.y) * v.y) +
           static_cast<double>(p.n.x) * v.x;
  }
  p.d = static_cast<float>(-sum / 3.0);
  return p;
}

}  // namespace aclight
