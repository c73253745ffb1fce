// LocalFrame (Frame::cache and the frame conversions), LIGHTINFO::convert_to_local, the record
// colour and the player light, against hand-worked values (docs/interior.md "Lights and frames").
#include <gtest/gtest.h>

#include <cmath>

#include "aclight/static_light.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

// 180° about +z: q = (w, x, y, z) = (0, 0, 0, 1). Frame::cache gives m0 = 1 − 2(y² + z²) = −1,
// m4 = 1 − 2(x² + z²) = −1, m8 = 1, every other element 0: (x, y, z) → (−x, −y, z), exactly.
LocalFrame half_turn(Vec3 origin) {
  LocalFrame f;
  f.origin = origin;
  f.qw = 0.0f;
  f.qz = 1.0f;
  return f;
}

TEST(LocalFrame, HalfTurnAboutZ) {
  const LocalFrame f = half_turn(Vec3{10, 0, 0});
  const LocalFrame::Rotation r = f.rotation();
  const float want[9] = {-1, 0, 0, 0, -1, 0, 0, 0, 1};
  for (int i = 0; i < 9; ++i) EXPECT_EQ(r.m[i], want[i]) << i;
  EXPECT_EQ(f.to_parent_point(Vec3{1, 2, 3}), (Vec3{9, -2, 3}));
  EXPECT_EQ(f.from_parent_point(Vec3{9, -2, 3}), (Vec3{1, 2, 3}));
  EXPECT_EQ(f.heading(), (Vec3{0, -1, 0}));
}

TEST(LocalFrame, QuarterTurnMapsYToMinusX) {
  // 90° about +z: q = (√½, 0, 0, √½). heading = (m3, m4, m5) = (2(xy − wz), 1 − 2(x² + z²),
  // 2(yz + wx)) = (−1, 0, 0): local +Y points west, a compass heading of 270°.
  LocalFrame f;
  f.qw = 0.70710678f;
  f.qz = 0.70710678f;
  const Vec3 h = f.heading();
  EXPECT_NEAR(h.x, -1.0f, 1e-6f);
  EXPECT_NEAR(h.y, 0.0f, 1e-6f);
  EXPECT_EQ(h.z, 0.0f);
  const Vec3 x = f.to_parent_vector(Vec3{1, 0, 0});  // +X → +Y
  EXPECT_NEAR(x.x, 0.0f, 1e-6f);
  EXPECT_NEAR(x.y, 1.0f, 1e-6f);
}

TEST(ConvertToLocal, OwnerThenMesh) {
  // A light 1 east, 2 north, 3 up of its owner, shining along the owner's +Y. The owner is at
  // (10, 0, 0) turned 180°: world position (−1, −2, 3) + (10, 0, 0) = (9, −2, 3), world
  // direction (0, −1, 0).
  PlacedLight info;
  info.type = LightType::kDirectional;
  info.offset.origin = Vec3{1, 2, 3};
  info.color = Vec3{1.0f, 0.5f, 0.25f};
  info.intensity = 2.0f;
  info.falloff = 7.0f;
  info.cone_angle = 1.5f;
  const LocalFrame owner = half_turn(Vec3{10, 0, 0});
  // A mesh at (5, 5, 0), unrotated: (9, −2, 3) − (5, 5, 0) = (4, −7, 3).
  LocalFrame mesh;
  mesh.origin = Vec3{5, 5, 0};
  StaticLight l = convert_to_local(info, owner, mesh);
  EXPECT_EQ(l.position, (Vec3{4, -7, 3}));
  EXPECT_EQ(l.direction, (Vec3{0, -1, 0}));
  EXPECT_EQ(l.type, LightType::kDirectional);
  EXPECT_EQ(l.color, info.color);
  EXPECT_EQ(l.intensity, 2.0f);
  EXPECT_EQ(l.falloff, 7.0f);
  EXPECT_EQ(l.cone_angle, 1.5f);
  // The same mesh turned 180° too: Rᵀ·(4, −7, 3) = (−4, 7, 3), direction (0, 1, 0).
  l = convert_to_local(info, owner, half_turn(Vec3{5, 5, 0}));
  EXPECT_EQ(l.position, (Vec3{-4, 7, 3}));
  EXPECT_EQ(l.direction, (Vec3{0, 1, 0}));
}

TEST(LightColor, SetColor32) {
  // 0xAARRGGBB; alpha ignored. float(255·f255) = float(1.0000000591) = 1; 0 → 0; and every byte
  // survives trunc(c·255) (the lossless round trip of RGBColor::SetColor32).
  const Vec3 c = light_color_from_argb(0x12FF8000u);
  EXPECT_EQ(c.x, 1.0f);
  EXPECT_EQ(c.z, 0.0f);
  EXPECT_EQ(static_cast<int>(static_cast<double>(c.y) * 255.0), 128);
  EXPECT_NEAR(c.y, 128.0f / 255.0f, 1e-7f);
}

TEST(PlayerLight, WhitePointTwoAbove) {
  const StaticLight l = player_light(Vec3{1, 2, 3});
  EXPECT_EQ(l.type, LightType::kPoint);
  EXPECT_EQ(l.position, (Vec3{1, 2, 5}));
  EXPECT_EQ(l.color, (Vec3{1, 1, 1}));
  EXPECT_EQ(l.intensity, 2.25f);  // 0.5 · 4.5
  EXPECT_EQ(l.falloff, 10.0f);
  EXPECT_EQ(kPlayerLightId, 0u);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
