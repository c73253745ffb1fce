// LightingLerp: SkyDesc::GetLighting (docs/sky.md "Day groups, brackets, lerps"). Expected values
// computed with python3 from the documented formulas: r from the bracket (float); ambient =
// float((A − B)·r + B); bytes low8(trunc((A − B)·r + B)); bright = B + (A − B)·r (double); pitch =
// float(lerp·π/180) with π/180 = 0x3F91DF46A2529D39; heading = lerp·π/180 (double); S = (float(sin
// h·bright·cos p), float(cos h·bright·cos p), float(bright·sin p)).
#include <gtest/gtest.h>

#include "aclight/sky.hpp"
#include "sky/fixtures.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

using test::bits;
using test::rgb;
using test::sunny_group;

TEST(LightingLerp, SunnyNoon) {
  // t = 0.5: keys 0.27 → 0.61, r = 0x3F2D2D2D (0.6764705777168274); bright = 0.7 + 0.1·r.
  const LightingState s = interpolate_lighting(sunny_group(), 0.5f);
  EXPECT_EQ(bits(s.ambient_level), 0x3EB33333u);  // 0.35f both ends
  EXPECT_EQ(s.ambient_color, (Color8{230, 230, 255, 255}));
  EXPECT_EQ(s.sun_color, (Color8{250, 215, 151, 255}));
  EXPECT_EQ(bits(s.sun.x), 0x3E9756F1u);  // 0.29558518528938293 (east: heading 90)
  EXPECT_EQ(bits(s.sun.y), 0x23A6EFEFu);  // 1.8e-17: cos(π/2) in double
  EXPECT_EQ(bits(s.sun.z), 0x3F355D71u);  // 0.7084570527076721
}

TEST(LightingLerp, SunnyDawn) {
  // t = 0.25: keys 0.21 → 0.27, r = 0x3F2AAAA9; ambient 0x3EBBBBBC; ambient colour
  // (190 + 40r, 190 + 40r, 255) = 216.66 → 216 (truncated, not rounded).
  const LightingState s = interpolate_lighting(sunny_group(), 0.25f);
  EXPECT_EQ(bits(s.ambient_level), 0x3EBBBBBCu);
  EXPECT_EQ(s.ambient_color, (Color8{216, 216, 255, 255}));
  EXPECT_EQ(bits(s.sun.x), 0x3F1B5270u);
  EXPECT_EQ(bits(s.sun.y), 0x242B5482u);
  EXPECT_EQ(bits(s.sun.z), 0x3E3A005Eu);
}

TEST(LightingLerp, SunnyLastKeyWrapsTowardKeyZero) {
  // t = 0.9995: key 0.999 → key 0, r = float(0.0005/0.001) = 0x3EFFFC18. Heading 270 → 90 sweeps
  // through 180 without wrap: 270 − 180·r ≈ 180.005, so the sun points south (y < 0).
  const LightingState s = interpolate_lighting(sunny_group(), 0.9995f);
  EXPECT_EQ(bits(s.ambient_level), 0x3ECCCCCDu);
  EXPECT_EQ(s.ambient_color, (Color8{200, 100, 255, 255}));
  EXPECT_EQ(bits(s.sun.x), 0xB7C45348u);
  EXPECT_EQ(bits(s.sun.y), 0xBE7FF7EAu);
  EXPECT_EQ(bits(s.sun.z), 0x3B80ACA1u);
}

TEST(LightingLerp, SunnyNightMidBracket) {
  // t = 0.1: keys 0.02 → 0.16, r = 0x3F124925; ambient 0.45f; green 100 + 80r = 145.7 → 145.
  const LightingState s = interpolate_lighting(sunny_group(), 0.1f);
  EXPECT_EQ(bits(s.ambient_level), 0x3EE66666u);
  EXPECT_EQ(s.ambient_color, (Color8{200, 145, 255, 255}));
  EXPECT_EQ(bits(s.sun.x), 0x3EABDD51u);
  EXPECT_EQ(bits(s.sun.y), 0x23BD93D8u);
  EXPECT_EQ(bits(s.sun.z), 0x3BACCA90u);
}

DayGroup two_keys(SkyTimeOfDay a, SkyTimeOfDay b) {
  DayGroup g;
  g.sky_times = {std::move(a), std::move(b)};
  return g;
}

TEST(LightingLerp, NegativeRatioWrapsBytesMod256) {
  // Keys at 0.2 (B) and 0.6 (A), t = 0.1: r = 0xBE7FFFFF (−0.2499999850988388).
  // R: 190r + 10 = −37.49 → −37 → 219; G: 80r + 20 = 1.2e-6 → 0; B: −30r + 30 = 37.49 → 37.
  SkyTimeOfDay b = test::key(0.2f, 1, rgb(10, 20, 30), 0.5f, rgb(10, 20, 30), 0, 0, 0, 0, 0);
  SkyTimeOfDay a = test::key(0.6f, 1, rgb(200, 100, 0), 0.5f, rgb(200, 100, 0), 0, 0, 0, 0, 0);
  const LightingState s = interpolate_lighting(two_keys(b, a), 0.1f);
  EXPECT_EQ(s.ambient_color, (Color8{219, 0, 37, 255}));
  EXPECT_EQ(s.sun_color, (Color8{219, 0, 37, 255}));
  // Non-retail float lerp: rounds and clamps instead: −37.5 → 0, 1.2e-6 → 0, 37.49 → 37.
  SkyOptions o;
  o.float_color_lerp = true;
  EXPECT_EQ(interpolate_lighting(two_keys(b, a), 0.1f, o).ambient_color, (Color8{0, 0, 37, 255}));
}

TEST(LightingLerp, ColourLerpTruncatesHalfway) {
  // 0 → 255 at r = 0.5: 127.5 → 127 (retail), 128 (non-retail float lerp).
  const Color8 lo{0, 0, 0, 0}, hi{255, 255, 255, 0};
  EXPECT_EQ(lerp_color(lo, hi, 0.5f), (Color8{127, 127, 127, 255}));
  SkyOptions o;
  o.float_color_lerp = true;
  EXPECT_EQ(lerp_color(lo, hi, 0.5f, o), (Color8{128, 128, 128, 255}));
  // x to x gives x for every byte and any finite ratio (one-keyframe groups).
  for (int c = 0; c < 256; ++c) {
    const auto v = static_cast<std::uint8_t>(c);
    EXPECT_EQ(lerp_color(Color8{v, v, v, 7}, Color8{v, v, v, 9}, -3.75f).r, v);
  }
}

TEST(LightingLerp, HeadingLerpsInPlainDegrees) {
  // 350 → 10 at r = 0.5 is 180 (south, y = −1), not 0; pitch 0, bright 1.
  SkyTimeOfDay b = test::key(0.0f, 1, rgb(1, 1, 1), 0.5f, rgb(1, 1, 1), 0, 0, 0, 350, 0);
  SkyTimeOfDay a = test::key(0.5f, 1, rgb(1, 1, 1), 0.5f, rgb(1, 1, 1), 0, 0, 0, 10, 0);
  const DayGroup g = two_keys(b, a);
  LightingState s = interpolate_lighting(g, 0.25f);
  EXPECT_EQ(bits(s.sun.x), 0x250D3132u);  // sin(180°) in double, 1.2e-16
  EXPECT_EQ(bits(s.sun.y), 0xBF800000u);  // −1
  EXPECT_EQ(bits(s.sun.z), 0x00000000u);
  // Non-retail shortest arc: 350 + 20·0.5 = 360 → north.
  SkyOptions o;
  o.shortest_arc_heading = true;
  s = interpolate_lighting(g, 0.25f, o);
  EXPECT_EQ(bits(s.sun.x), 0xA58D3132u);
  EXPECT_EQ(bits(s.sun.y), 0x3F800000u);
}

TEST(LightingLerp, SunVectorLengthIsDirBright) {
  // heading 0 → 90, pitch 0 → 60, bright 0.5 → 1.5 at r = 0.5: h 45°, p float(30°), bright 1.
  SkyTimeOfDay b = test::key(0.0f, 0.5f, rgb(1, 1, 1), 0.5f, rgb(1, 1, 1), 0, 0, 0, 0, 0);
  SkyTimeOfDay a = test::key(0.5f, 1.5f, rgb(1, 1, 1), 0.5f, rgb(1, 1, 1), 0, 0, 0, 90, 60);
  const LightingState s = interpolate_lighting(two_keys(b, a), 0.25f);
  EXPECT_EQ(bits(s.sun.x), 0x3F1CC471u);
  EXPECT_EQ(bits(s.sun.y), 0x3F1CC471u);
  EXPECT_EQ(bits(s.sun.z), 0x3F000000u);  // sin(30°) = 0.5
}

TEST(LightingLerp, NoKeyframeDefaults) {
  const LightingState s = interpolate_lighting(DayGroup{}, 0.5f);
  EXPECT_EQ(bits(s.ambient_level), 0x3E99999Au);
  EXPECT_EQ(s.ambient_color.argb(), 0xFFFFFFFFu);
  EXPECT_EQ(s.sun_color.argb(), 0xFFFFFFFFu);
  EXPECT_EQ(bits(s.sun.x), 0x3F000000u);
  EXPECT_EQ(bits(s.sun.y), 0u);
  EXPECT_EQ(bits(s.sun.z), 0x3F4CCCCDu);
}

TEST(LightingLerp, OneKeyframeGivesItsValues) {
  DayGroup g;
  g.sky_times = {test::key(0.3f, 0.6f, rgb(12, 34, 56), 0.45f, rgb(78, 90, 12), 0, 0, 0, 0, 0)};
  const LightingState s = interpolate_lighting(g, 0.1f);  // r is negative; x lerps to x
  EXPECT_EQ(s.ambient_level, 0.45f);
  EXPECT_EQ(s.ambient_color, (Color8{78, 90, 12, 255}));
  EXPECT_EQ(s.sun_color, (Color8{12, 34, 56, 255}));
  EXPECT_EQ(s.sun.x, 0.0f);  // heading 0: sin 0
  EXPECT_EQ(s.sun.y, 0.6f);  // cos 0 · 0.6 · cos 0, exact
}

TEST(LightingLerp, ObjectAmbientIntensity) {
  // float(sqrt(0.5² + 0 + 1.2²)·0.2 + 0.4) with float inputs: python3 → 0x3F28F5C3 (0.66).
  EXPECT_EQ(bits(object_ambient_intensity(0.4f, Vec3{1.2f, 0.0f, 0.5f})), 0x3F28F5C3u);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
