// The static-light bake against values worked out by hand from the retail formula
// (calc_point_light / SetStaticLightingVertexColors, docs/interior.md "The static-light bake").
// Notation: f() = rounded to float; the vertex is at the origin unless said otherwise, N its
// normal, D = light − vertex, dist = |D|, range = f(falloff·1.3), s = (N·D + dist/2)/1.5,
// a = s/dist (dist² ≤ 1) or s/dist³, w = a·(1 − dist/range)·intensity, channel += min(w·c, c),
// byte = trunc(clamp01(sum)·255).
#include <gtest/gtest.h>

#include <vector>

#include "aclight/static_light_bake.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

StaticLight point(Vec3 at, Vec3 color, float intensity, float falloff) {
  StaticLight l;
  l.type = LightType::kPoint;
  l.position = at;
  l.color = color;
  l.intensity = intensity;
  l.falloff = falloff;
  return l;
}

StaticLight directional(Vec3 toward, Vec3 color, float intensity) {
  StaticLight l;
  l.type = LightType::kDirectional;
  l.direction = toward;
  l.color = color;
  l.intensity = intensity;
  return l;
}

Rgba8 bake1(Vec3 normal, std::vector<StaticLight> lights, Vec3 at = Vec3{}) {
  return bake_static_light_vertex(at, normal, lights);
}

constexpr Vec3 kUp{0.0f, 0.0f, 1.0f};

TEST(Bake, FacingLightAtDistanceTwo) {
  // Light 2 above, facing it, falloff 5, colour (1, 0.6, 0.3), intensity 1:
  //   dist² = 4, dist = 2, range = 6.5 (2 < 6.5: lit)
  //   s = (N·D + 0.5·2)/1.5 = (2 + 1)/1.5 = 2; dist² > 1 so a = 2/(4·2) = 0.25
  //   w = 0.25·(1 − 2/6.5)·1 = 0.25·0.6923077 = 0.1730769
  //   r = min(0.1730769·1, 1) = 0.1730769 → ·255 = 44.13 → 44
  //   g = 0.1730769·0.6 = 0.1038462 → 26.48 → 26;  b = 0.0519231 → 13.24 → 13.
  const Rgba8 got = bake1(kUp, {point(Vec3{0, 0, 2}, Vec3{1.0f, 0.6f, 0.3f}, 1.0f, 5.0f)});
  EXPECT_EQ(got, (Rgba8{44, 26, 13, 255}));
}

TEST(Bake, TranslatedVertexAndLightGiveTheSame) {
  // Only D = L − V matters: the same geometry 10 units east and 3 north (all exact in float).
  const Rgba8 got =
      bake1(kUp, {point(Vec3{10, 3, 7}, Vec3{1.0f, 0.6f, 0.3f}, 1.0f, 5.0f)}, Vec3{10, 3, 5});
  EXPECT_EQ(got, (Rgba8{44, 26, 13, 255}));
}

TEST(Bake, RangeIsFalloffTimesOnePointThreeAndStrict) {
  // falloff 10 → range = f(10·1.3) = 13.
  // At 12.5: s = (12.5 + 6.25)/1.5 = 12.5; a = 12.5/(156.25·12.5) = 0.0064;
  //   w = 0.0064·(1 − 12.5/13)·100 = 0.0064·0.0384615·100 = 0.0246154 → ·255 = 6.28 → 6.
  // At 13: dist < range fails (strict) → nothing. At 14 (inside the hardware range 15, not the
  // baked 13) → nothing.
  const Vec3 white{1, 1, 1};
  EXPECT_EQ(bake1(kUp, {point(Vec3{0, 0, 12.5f}, white, 100.0f, 10.0f)}), (Rgba8{6, 6, 6, 255}));
  EXPECT_EQ(bake1(kUp, {point(Vec3{0, 0, 13.0f}, white, 100.0f, 10.0f)}), (Rgba8{0, 0, 0, 255}));
  EXPECT_EQ(bake1(kUp, {point(Vec3{0, 0, 14.0f}, white, 100.0f, 10.0f)}), (Rgba8{0, 0, 0, 255}));
  // The float sum itself is exactly 0 at the edge (no contribution was added).
  EXPECT_EQ(bake_static_light_vertex_float(
                Vec3{}, kUp, std::vector{point(Vec3{0, 0, 13.0f}, white, 100.0f, 10.0f)})
                .r,
            0.0f);
}

TEST(Bake, InsideUnitDistanceDividesByDistOnly) {
  // Light 0.5 above: dist² = 0.25 ≤ 1, so a = s/dist (not s/dist³).
  //   s = (0.5 + 0.25)/1.5 = 0.5; a = 0.5/0.5 = 1 (s/dist³ would be 4)
  //   w = 1·(1 − 0.5/6.5)·0.2 = 0.9230769·0.2 = 0.1846154
  //   colour (1, 0.5, 0.25): 0.1846154·255 = 47.08 → 47; 0.0923077·255 = 23.54 → 23;
  //   0.0461538·255 = 11.77 → 11.
  const Rgba8 got = bake1(kUp, {point(Vec3{0, 0, 0.5f}, Vec3{1.0f, 0.5f, 0.25f}, 0.2f, 5.0f)});
  EXPECT_EQ(got, (Rgba8{47, 23, 11, 255}));
}

TEST(Bake, WrapTermLightsPerpendicularFacesAndStopsAtMinusHalf) {
  const Vec3 white{1, 1, 1};
  // N ⟂ D: N·D = 0, s = (0 + 1)/1.5 = 2/3; a = (2/3)/8 = 1/12; w = (1/12)·0.6923077 = 0.0576923
  //   → 14.71 → 14.
  EXPECT_EQ(bake1(Vec3{1, 0, 0}, {point(Vec3{0, 0, 2}, white, 1.0f, 5.0f)}),
            (Rgba8{14, 14, 14, 255}));
  // N·D = −dist/2 exactly (Nz = −0.5, D = (0, 0, 2)): s = (−1 + 1)/1.5 = 0, and s > 0 is strict.
  EXPECT_EQ(bake1(Vec3{0, 0.8660254f, -0.5f}, {point(Vec3{0, 0, 2}, white, 100.0f, 5.0f)}),
            (Rgba8{0, 0, 0, 255}));
  // Nz = −0.49: N·D = −0.98, s = 0.02/1.5 = 0.0133333; a = 0.0016667;
  //   w = 0.0016667·0.6923077·100 = 0.1153846 → 29.4 → 29.
  EXPECT_EQ(bake1(Vec3{0, 0.8660254f, -0.49f}, {point(Vec3{0, 0, 2}, white, 100.0f, 5.0f)}),
            (Rgba8{29, 29, 29, 255}));
  // Facing away: N·D = −2, s < 0.
  EXPECT_EQ(bake1(Vec3{0, 0, -1}, {point(Vec3{0, 0, 2}, white, 100.0f, 5.0f)}),
            (Rgba8{0, 0, 0, 255}));
}

TEST(Bake, SpotLightsAreIgnored) {
  StaticLight spot = point(Vec3{0, 0, 2}, Vec3{1, 1, 1}, 1000.0f, 5.0f);
  spot.type = LightType::kSpot;
  spot.direction = Vec3{0, 0, -1};
  spot.cone_angle = 3.0f;
  EXPECT_EQ(bake1(kUp, {spot}), (Rgba8{0, 0, 0, 255}));
  // And they change nothing beside another light.
  EXPECT_EQ(bake1(kUp, {spot, point(Vec3{0, 0, 2}, Vec3{1.0f, 0.6f, 0.3f}, 1.0f, 5.0f), spot}),
            (Rgba8{44, 26, 13, 255}));
}

TEST(Bake, PerLightClampIsTheLightsColour) {
  // Intensity 1000 at distance 2: w = 173.08, so each channel adds min(w·c, c) = c exactly:
  //   (1, f(0.6), f(0.3)) → 255, trunc(153.0000061) = 153, trunc(76.5000030) = 76.
  const StaticLight hot = point(Vec3{0, 0, 2}, Vec3{1.0f, 0.6f, 0.3f}, 1000.0f, 5.0f);
  EXPECT_EQ(bake1(kUp, {hot}), (Rgba8{255, 153, 76, 255}));
  // Two of them: (2, 1.2, 0.6) before the final clamp → (255, 255, 153).
  EXPECT_EQ(bake1(kUp, {hot, hot}), (Rgba8{255, 255, 153, 255}));
}

TEST(Bake, DirectionalAddsWithoutPerLightClamp) {
  // k = dir·N = 1, intensity 2: colour·2 = (2, 1, 0.5) → (255, 255, 127) (0.5·255 = 127.5).
  // A per-light clamp would have given min(0.5, 0.25) = 0.25 → 63 in blue.
  const Vec3 c{1.0f, 0.5f, 0.25f};
  EXPECT_EQ(bake1(kUp, {directional(kUp, c, 2.0f)}), (Rgba8{255, 255, 127, 255}));
  // N = (0, 0.6, 0.8): k = f(0.8) = 0.800000012, k·0.5 = 0.4000000060 = f(0.4):
  //   r = 0.4·255 = 102.0000015 → 102; g = 0.2 → 51.00000076 → 51; b = 0.1 → 25.5 → 25.
  EXPECT_EQ(bake1(Vec3{0, 0.6f, 0.8f}, {directional(kUp, c, 0.5f)}), (Rgba8{102, 51, 25, 255}));
  // k ≤ 0 adds nothing.
  EXPECT_EQ(bake1(Vec3{0, 0, -1}, {directional(kUp, c, 2.0f)}), (Rgba8{0, 0, 0, 255}));
  EXPECT_EQ(bake1(Vec3{1, 0, 0}, {directional(kUp, c, 2.0f)}), (Rgba8{0, 0, 0, 255}));
}

TEST(Bake, ManyLightsAccumulateWithoutAnyCap) {
  // 50 copies of the first test's light at intensity 0.1: each adds w = 0.01730769, so the sum
  // is 0.8653846 (float rounding over 50 additions moves it by < 1e-5):
  //   r = 0.8653846·255 = 220.67 → 220; g = 0.5192308·255 = 132.40 → 132;
  //   b = 0.2596154·255 = 66.20 → 66. (No 8-light or 40-light cap inside the bake.)
  std::vector<StaticLight> many(50, point(Vec3{0, 0, 2}, Vec3{1.0f, 0.6f, 0.3f}, 0.1f, 5.0f));
  EXPECT_EQ(bake1(kUp, many), (Rgba8{220, 132, 66, 255}));
}

TEST(Bake, NoLightsIsBlackOpaque) {
  EXPECT_EQ(bake1(kUp, {}), (Rgba8{0, 0, 0, 255}));
}

TEST(Bake, RangeFactorSwitch) {
  // falloff 3: f(3·1.3) = 3.9000001 with the double factor, f(3·f(1.3)) = 3.8999999 with the
  // float one. A vertex at distance f(3.8999999) is inside the first range and on the edge of
  // the second, so it gets a (tiny) contribution only with the double factor.
  const float edge = 3.8999998569488525f;
  const std::vector<StaticLight> l{point(Vec3{0, 0, edge}, Vec3{1, 1, 1}, 1.0f, 3.0f)};
  EXPECT_GT(bake_static_light_vertex_float(Vec3{}, kUp, l).r, 0.0f);
  BakeOptions f;
  f.static_light_factor = static_cast<double>(1.3f);
  EXPECT_EQ(bake_static_light_vertex_float(Vec3{}, kUp, l, f).r, 0.0f);
}

TEST(Bake, BytesTruncateNotRound) {
  // A colour whose contribution is 0.998·255 = 254.49: truncation gives 254 (rounding would
  // too), and 0.9999·255 = 254.97 → 254 where rounding would give 255.
  EXPECT_EQ(bake1(kUp, {directional(kUp, Vec3{0.9999f, 0.5f, 0.0f}, 1.0f)}),
            (Rgba8{254, 127, 0, 255}));
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
