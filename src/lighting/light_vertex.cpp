// light_vertex (the scalar reference, the definition of every batch and GLSL path), to_rgba8
// (retail truncation, in float) and the packed-normal codec. Operation order: docs/lighting.md.
// The build has -ffp-contract=off, so no multiply-add below is fused.
#include <cmath>

#include "aclight/lighting.hpp"

namespace aclight {

Rgb light_vertex(const FrameLighting& f, Vec3 n) {
  // GLSL dot(a, b) on llvmpipe: a.x*b.x + (a.y*b.y + a.z*b.z), each product and sum rounded.
  const float yz = n.y * f.sun.y + n.z * f.sun.z;
  const float dot = n.x * f.sun.x + yz;
  // max(dot, floor) with the x86 maxps convention: the floor wins ties (so -0 becomes the floor)
  // and NaN.
  const float dd = dot > f.ndotl_floor ? dot : f.ndotl_floor;
  // One multiply, then one add, per channel; min with the x86 minps convention.
  float r = f.sun_rgb.x * dd + f.ambient_rgb.x;
  float g = f.sun_rgb.y * dd + f.ambient_rgb.y;
  float b = f.sun_rgb.z * dd + f.ambient_rgb.z;
  r = r < f.ceiling ? r : f.ceiling;
  g = g < f.ceiling ? g : f.ceiling;
  b = b < f.ceiling ? b : f.ceiling;
  return Rgb{r, g, b};
}

std::uint8_t to_byte(float c) {
  // Clamp to [0, 1]; NaN → 0.
  c = c > 0.0f ? c : 0.0f;
  c = c < 1.0f ? c : 1.0f;
  // Want floor(c·255) of the exact product, which is what retail's trunc(double(c)·255.0)
  // gives (c has 24 significant bits, 255 has 8: the double product is exact).
  // k = floor(float(c·255)) is that value or one more (rounding is monotone and k is an
  // integer, so the exact product is >= k − 1 and < k + 1). c·256 is exact (power of two) and
  // c·256 − k is exact (|result| < 2 and, once k >= 1, c·256 > 1 has an ulp >= 2^-23 which
  // divides k); so c·256 − k >= c decides exactly whether c·255 >= k. Proven over every float
  // in [0, 1] by the test ToByte.MatchesDoubleTruncation*.
  // floor of a non-negative float below 2^31 is its truncation toward zero (cvttss2si: no libm
  // call; GLSL writes floor()).
  const float k = static_cast<float>(static_cast<std::int32_t>(c * 255.0f));
  const float rem = c * 256.0f - k;
  const float byte = rem >= c ? k : k - 1.0f;
  return static_cast<std::uint8_t>(byte);
}

Rgba8 to_rgba8(Rgb c) {
  return Rgba8{to_byte(c.r), to_byte(c.g), to_byte(c.b), 255};
}

namespace {
constexpr float kInv127 = 0.0078740157f;  // float(1/127) = 0x3C010204
float snorm8(std::uint32_t bits) {
  // No clamp: -128 (never written by pack_normal) decodes to -128/127 = -1.0078740.
  return static_cast<float>(static_cast<std::int8_t>(static_cast<std::uint8_t>(bits))) * kInv127;
}
std::uint32_t to_snorm8(float v) {
  if (std::isnan(v)) v = 0.0f;
  v = v < 1.0f ? v : 1.0f;
  v = v > -1.0f ? v : -1.0f;
  const long q = std::lround(v * 127.0f);
  return static_cast<std::uint32_t>(static_cast<std::uint8_t>(static_cast<std::int8_t>(q)));
}
}  // namespace

Vec3 unpack_normal(std::uint32_t p) {
  return Vec3{snorm8(p), snorm8(p >> 8), snorm8(p >> 16)};
}

std::uint32_t pack_normal(Vec3 n) {
  return to_snorm8(n.x) | (to_snorm8(n.y) << 8) | (to_snorm8(n.z) << 16);
}

void light_vertices_scalar(const FrameLighting& frame, std::span<const Vec3> normals,
                           std::span<Rgb> out) {
  for (std::size_t i = 0; i < normals.size() && i < out.size(); ++i) {
    out[i] = light_vertex(frame, normals[i]);
  }
}

void light_vertices_scalar_packed(const FrameLighting& frame,
                                  std::span<const std::uint32_t> normals, std::span<Rgba8> out) {
  for (std::size_t i = 0; i < normals.size() && i < out.size(); ++i) {
    out[i] = to_rgba8(light_vertex(frame, unpack_normal(normals[i])));
  }
}

}  // namespace aclight
