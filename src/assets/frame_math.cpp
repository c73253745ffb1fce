// Frame maths used to place Setup parts and lights (Frame::IsValid, Frame::cache,
// Frame::localtoglobalvec, Frame::combine; docs/assets.md "Placing a Setup's parts").
#include <cmath>

#include "aclight/asset_geometry.hpp"

namespace aclight {

bool frame_is_valid(const Frame& frame) {
  const Quaternion& q = frame.orientation;
  const float parts[7] = {frame.origin.x, frame.origin.y, frame.origin.z, q.w, q.x, q.y, q.z};
  for (float f : parts)
    if (std::isnan(f)) return false;
  // Frame::IsValid allows 5 × 0.0002 of slack on the squared norm.
  const float norm2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  return std::fabs(norm2 - 1.0f) <= 0.001f;
}

std::array<float, 9> rotation_matrix(const Quaternion& q) {
  // The doubled products in double, each element rounded to float (Frame::cache).
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  const double xx = 2.0 * x * x, yy = 2.0 * y * y, zz = 2.0 * z * z;
  const double xy = 2.0 * x * y, xz = 2.0 * x * z, yz = 2.0 * y * z;
  const double wx = 2.0 * w * x, wy = 2.0 * w * y, wz = 2.0 * w * z;
  return {static_cast<float>(1.0 - (yy + zz)), static_cast<float>(xy + wz),
          static_cast<float>(xz - wy),         static_cast<float>(xy - wz),
          static_cast<float>(1.0 - (xx + zz)), static_cast<float>(yz + wx),
          static_cast<float>(xz + wy),         static_cast<float>(yz - wx),
          static_cast<float>(1.0 - (xx + yy))};
}

Vec3 rotate_vector(const Quaternion& q, Vec3 v) {
  const std::array<float, 9> m = rotation_matrix(q);
  return Vec3{m[0] * v.x + m[3] * v.y + m[6] * v.z, m[1] * v.x + m[4] * v.y + m[7] * v.z,
              m[2] * v.x + m[5] * v.y + m[8] * v.z};
}

Quaternion quaternion_multiply(const Quaternion& a, const Quaternion& b) {
  return Quaternion{
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

Vec3 local_to_global(const Frame& frame, Vec3 point) {
  const Vec3 r = rotate_vector(frame.orientation, point);
  return Vec3{frame.origin.x + r.x, frame.origin.y + r.y, frame.origin.z + r.z};
}

Frame combine_frames(const Frame& parent, const Frame& child, Vec3 scale) {
  const Vec3 scaled{child.origin.x * scale.x, child.origin.y * scale.y, child.origin.z * scale.z};
  return Frame{local_to_global(parent, scaled),
               quaternion_multiply(parent.orientation, child.orientation)};
}

}  // namespace aclight
