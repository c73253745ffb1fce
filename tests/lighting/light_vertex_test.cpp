// light_vertex operation order and the packed-normal codec (docs/lighting.md). Expected values
// from python with float32 rounding f32(x) = struct.unpack('<f', struct.pack('<f', x))[0].
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>

#include "aclight/lighting.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

float from_bits(std::uint32_t b) {
  return std::bit_cast<float>(b);
}
std::uint32_t bits_of(float f) {
  return std::bit_cast<std::uint32_t>(f);
}

// The dot product is x·sx + (y·sy + z·sz). For these inputs the three possible associations
// give three different floats (python, products px, py, pz each rounded with f32):
//   f32(px + f32(py + pz)) = 0x3ef4f8e3   (ours, llvmpipe's dot)
//   f32(f32(px + py) + pz) = 0x3ef4f8e4
//   f32(f32(px + pz) + py) = 0x3ef4f8e2
// so this fails if the order regresses.
TEST(LightVertex, DotAssociationIsXPlusYZ) {
  FrameLighting f;
  f.sun = Vec3{from_bits(0x3d2d654eu), from_bits(0xbeb17c18u), from_bits(0xbf90b282u)};
  f.sun_rgb = Vec3{1.0f, 1.0f, 1.0f};
  f.ambient_rgb = Vec3{0.0f, 0.0f, 0.0f};
  const Vec3 n{from_bits(0x3f22fc89u), from_bits(0x3ef5a146u), from_bits(0xbf0be8cdu)};
  const Rgb c = light_vertex(f, n);
  EXPECT_EQ(bits_of(c.r), 0x3ef4f8e3u);
  EXPECT_EQ(bits_of(c.g), 0x3ef4f8e3u);
  EXPECT_EQ(bits_of(c.b), 0x3ef4f8e3u);
}

// sun_rgb·d + ambient is a multiply then an add, never fused: here
// f32(f32(sr·d) + amb) = 0x3ee0b8b8 while the fused f32(sr·d + amb) = 0x3ee0b8b9.
TEST(LightVertex, MultiplyThenAddNotFused) {
  FrameLighting f;
  f.sun = Vec3{0.0f, 0.0f, 1.0f};
  f.sun_rgb = Vec3{from_bits(0x3f5dd6ffu), 0.0f, 0.0f};
  f.ambient_rgb = Vec3{from_bits(0x3b52dd25u), 0.0f, 0.0f};
  const Rgb c = light_vertex(f, Vec3{0.0f, 0.0f, from_bits(0x3f00b654u)});
  EXPECT_EQ(bits_of(c.r), 0x3ee0b8b8u);
}

TEST(LightVertex, FloorAndCeiling) {
  FrameLighting f;
  f.sun = Vec3{0.0f, 0.0f, 1.0f};
  f.sun_rgb = Vec3{0.5f, 1.0f, 2.0f};
  f.ambient_rgb = Vec3{0.25f, 0.25f, 0.25f};
  f.ndotl_floor = 0.125f;
  f.ceiling = 1.0f;
  // dot = -1 → d = 0.125: (0.3125, 0.375, 0.5)
  EXPECT_EQ(light_vertex(f, Vec3{0, 0, -1}), (Rgb{0.3125f, 0.375f, 0.5f}));
  // dot = 0.5: (0.5, 0.75, 1.25 → 1)
  EXPECT_EQ(light_vertex(f, Vec3{0, 0, 0.5f}), (Rgb{0.5f, 0.75f, 1.0f}));
  // dot = -0 with floor 0 gives the floor (+0), not -0: sun_rgb·(+0) + 0 = +0.
  f.ndotl_floor = 0.0f;
  f.ambient_rgb = Vec3{};
  const Rgb z = light_vertex(f, Vec3{0, 0, -0.0f});
  EXPECT_EQ(bits_of(z.r), 0u);
  f.ceiling = std::numeric_limits<float>::infinity();
  EXPECT_EQ(light_vertex(f, Vec3{0, 0, 1.0f}).b, 2.0f);
}

// snorm8 packing: byte0 = x, byte1 = y, byte2 = z, byte3 = 0. 0.5·127 = 63.5 → 64 (ties away
// from zero); -1 → -127 = 0x81; 1 → 127 = 0x7f. Decoding: float(int8)·f32(1/127) with
// f32(1/127) = 0x3c010204: 127·that = 1.0 exactly? python: f32(127·f32(1/127)) = 1.0;
// f32(64·f32(1/127)) = 0.503937 (0x3f010204); -128 → f32(-128·f32(1/127)) = -1.0078740119934082
// (no clamp; pack_normal never writes -128).
TEST(PackedNormal, EncodingAndDecoding) {
  EXPECT_EQ(pack_normal(Vec3{0.5f, -1.0f, 1.0f}), 0x007f8140u);
  EXPECT_EQ(pack_normal(Vec3{0.0f, 0.0f, 1.0f}), 0x007f0000u);
  EXPECT_EQ(pack_normal(Vec3{2.0f, -3.0f, 0.0f}), 0x0000817fu);  // clamped
  const Vec3 v = unpack_normal(0xff7f8140u);                     // byte3 ignored
  EXPECT_EQ(bits_of(v.x), 0x3f010204u);
  EXPECT_EQ(v.y, -1.0f);
  EXPECT_EQ(v.z, 1.0f);
  EXPECT_EQ(unpack_normal(0x00000080u).x, -1.0078740119934082f);  // -128, not clamped
  for (std::uint32_t b = 0; b < 256; ++b) {
    // Round trip of every byte except -128 (which re-encodes as -127 after the clamp to -1).
    const std::uint32_t p = b | (b << 8) | (b << 16);
    if (b == 0x80) continue;
    EXPECT_EQ(pack_normal(unpack_normal(p)), p) << b;
  }
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
