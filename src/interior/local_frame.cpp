// LocalFrame: the rotation of Frame::cache and the point/vector conversions between a frame and
// its parent (docs/interior.md "Lights and frames"). Products and sums in double (the x87
// evaluation), each stored component rounded to float.
#include "aclight/static_light.hpp"

namespace aclight {

namespace {

double d(float v) {
  return static_cast<double>(v);
}

// R·v with R stored column-major (m[3c + r] = R[r][c]).
Vec3 rotate(const LocalFrame::Rotation& r, double x, double y, double z) {
  const float* m = r.m;
  return Vec3{static_cast<float>(d(m[0]) * x + d(m[3]) * y + d(m[6]) * z),
              static_cast<float>(d(m[1]) * x + d(m[4]) * y + d(m[7]) * z),
              static_cast<float>(d(m[2]) * x + d(m[5]) * y + d(m[8]) * z)};
}

// Rᵀ·v.
Vec3 rotate_back(const LocalFrame::Rotation& r, double x, double y, double z) {
  const float* m = r.m;
  return Vec3{static_cast<float>(d(m[0]) * x + d(m[1]) * y + d(m[2]) * z),
              static_cast<float>(d(m[3]) * x + d(m[4]) * y + d(m[5]) * z),
              static_cast<float>(d(m[6]) * x + d(m[7]) * y + d(m[8]) * z)};
}

}  // namespace

LocalFrame::Rotation LocalFrame::rotation() const {
  // Frame::cache: the standard rotation matrix of the quaternion (w, x, y, z), column-major.
  const double w = qw, x = qx, y = qy, z = qz;
  Rotation r;
  r.m[0] = static_cast<float>(1.0 - 2.0 * (y * y + z * z));
  r.m[1] = static_cast<float>(2.0 * (x * y + w * z));
  r.m[2] = static_cast<float>(2.0 * (x * z - w * y));
  r.m[3] = static_cast<float>(2.0 * (x * y - w * z));
  r.m[4] = static_cast<float>(1.0 - 2.0 * (x * x + z * z));
  r.m[5] = static_cast<float>(2.0 * (y * z + w * x));
  r.m[6] = static_cast<float>(2.0 * (x * z + w * y));
  r.m[7] = static_cast<float>(2.0 * (y * z - w * x));
  r.m[8] = static_cast<float>(1.0 - 2.0 * (x * x + y * y));
  return r;
}

Vec3 LocalFrame::to_parent_vector(Vec3 v) const {
  return rotate(rotation(), v.x, v.y, v.z);
}

Vec3 LocalFrame::to_parent_point(Vec3 p) const {
  const Rotation r = rotation();
  const float* m = r.m;
  const double x = p.x, y = p.y, z = p.z;
  return Vec3{static_cast<float>(d(m[0]) * x + d(m[3]) * y + d(m[6]) * z + d(origin.x)),
              static_cast<float>(d(m[1]) * x + d(m[4]) * y + d(m[7]) * z + d(origin.y)),
              static_cast<float>(d(m[2]) * x + d(m[5]) * y + d(m[8]) * z + d(origin.z))};
}

Vec3 LocalFrame::from_parent_vector(Vec3 v) const {
  return rotate_back(rotation(), v.x, v.y, v.z);
}

Vec3 LocalFrame::from_parent_point(Vec3 p) const {
  return rotate_back(rotation(), d(p.x) - d(origin.x), d(p.y) - d(origin.y), d(p.z) - d(origin.z));
}

Vec3 LocalFrame::heading() const {
  const Rotation r = rotation();
  return Vec3{r.m[3], r.m[4], r.m[5]};
}

}  // namespace aclight
