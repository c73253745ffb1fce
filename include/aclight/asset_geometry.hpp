// Geometry value types the asset records share (docs/assets.md "Shared structures"): texture
// coordinates, quaternions (stored w first), frames, spheres, cylinders and placed static
// objects, plus the frame maths the retail client uses to place parts (Frame::cache,
// Frame::combine). Vec3 and Plane (n·p + d = 0) come from aclight/types.hpp. Every struct is a
// plain aggregate whose defaults are the identity (unit quaternion, zero origin), so records are
// easy to build by hand.
#pragma once

#include <array>
#include <cstdint>

#include "aclight/export.hpp"
#include "aclight/types.hpp"

namespace aclight {

// One texture coordinate set of a vertex (Vec2Duv: f32 u, f32 v).
struct Uv {
  float u = 0.0f, v = 0.0f;
  friend bool operator==(const Uv&, const Uv&) = default;
};

// A rotation, stored in the file as f32 w, x, y, z (w first).
struct Quaternion {
  float w = 1.0f, x = 0.0f, y = 0.0f, z = 0.0f;
  friend bool operator==(const Quaternion&, const Quaternion&) = default;
};

// Frame (28 bytes): origin, then orientation. Maps local coordinates into the parent's.
struct Frame {
  Vec3 origin;
  Quaternion orientation;
  friend bool operator==(const Frame&, const Frame&) = default;
};

struct Sphere {
  Vec3 center;
  float radius = 0.0f;
  friend bool operator==(const Sphere&, const Sphere&) = default;
};

// CCylSphere: a vertical cylinder standing on low_point.
struct CylSphere {
  Vec3 low_point;
  float radius = 0.0f;
  float height = 0.0f;
  friend bool operator==(const CylSphere&, const CylSphere&) = default;
};

// A placed static object ("stab") of an EnvCell or a LandBlockInfo: a Setup or GfxObj id and
// its frame in landblock coordinates.
struct StaticObject {
  std::uint32_t id = 0;
  Frame frame;
  friend bool operator==(const StaticObject&, const StaticObject&) = default;
};

// Frame::IsValid: no component is NaN and |w² + x² + y² + z² − 1| <= 0.001. Retail keeps the
// previous rotation when a frame fails this; decoders keep such frames as stored.
ACLIGHT_API bool frame_is_valid(const Frame& frame);

// Frame::cache: the rotation matrix of q, column-major, m[3c + r] = R[r][c] (column-vector
// convention). The doubled products are formed in double from the float components and each
// element is rounded to float, as retail does.
ACLIGHT_API std::array<float, 9> rotation_matrix(const Quaternion& q);

// R·v with the matrix above (Frame::localtoglobalvec), summed in float in the order
// m[r]·v.x + m[3 + r]·v.y + m[6 + r]·v.z.
ACLIGHT_API Vec3 rotate_vector(const Quaternion& q, Vec3 v);

// The Hamilton product a ⊗ b (rotate by b, then by a).
ACLIGHT_API Quaternion quaternion_multiply(const Quaternion& a, const Quaternion& b);

// Frame::combine as CPartArray::UpdateParts uses it: the child's origin is scaled component-wise
// by `scale`, rotated by the parent and offset by the parent's origin; the orientation is
// parent ⊗ child.
ACLIGHT_API Frame combine_frames(const Frame& parent, const Frame& child,
                                 Vec3 scale = Vec3{1.0f, 1.0f, 1.0f});

// A point in frame-local coordinates mapped to the parent's: origin + R·p.
ACLIGHT_API Vec3 local_to_global(const Frame& frame, Vec3 point);

}  // namespace aclight
