// Fog: SkyDesc::GetWorldFog (docs/gpu.md "Fog"). Values from python3 with the SkyDesc::GetLighting
// (docs/sky.md "Day groups, brackets, lerps") lerp formulas on the Sunny keys of docs/sky.md "The
// builtin region".
#include <gtest/gtest.h>

#include "aclight/sky.hpp"
#include "sky/fixtures.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

using test::bits;
using test::sunny_group;

TEST(Fog, SunnyDawnLerpsRangeAndColour) {
  // t = 0.25: keys 0.21 → 0.27, r = 0x3F2AAAA9: min 90 + 60r = 130 (0x43020000),
  // max 800 + 1600r = 1866.6665 (0x44E95554), colour (60,60,80) → (195,200,220) = (149,153,173).
  const auto f = interpolate_fog(sunny_group(), 0.25f);
  ASSERT_TRUE(f);
  EXPECT_TRUE(f->enabled);
  EXPECT_EQ(bits(f->min), 0x43020000u);
  EXPECT_EQ(bits(f->max), 0x44E95554u);
  EXPECT_EQ(f->color, (Color8{149, 153, 173, 255}));
}

TEST(Fog, LastKeyWrapsTowardKeyZero) {
  // t = 0.9995: (23,23,35) → (23,23,40) at r ≈ 0.49997: blue 37.49 → 37; range 0..400.
  const auto f = interpolate_fog(sunny_group(), 0.9995f);
  ASSERT_TRUE(f);
  EXPECT_EQ(bits(f->min), 0u);
  EXPECT_EQ(bits(f->max), 0x43C80000u);
  EXPECT_EQ(f->color, (Color8{23, 23, 37, 255}));
}

TEST(Fog, BothKeyframesMustEnableFog) {
  DayGroup g = sunny_group();
  g.sky_times[4].world_fog = 0;             // the 0.27 key
  EXPECT_FALSE(interpolate_fog(g, 0.25f));  // before = 0.21, after = 0.27
  EXPECT_FALSE(interpolate_fog(g, 0.5f));   // before = 0.27
  EXPECT_TRUE(interpolate_fog(g, 0.2f));    // 0.16 → 0.21, both on
  g.sky_times[0].world_fog = 0;             // key 0 is the wrap target of the last key
  EXPECT_FALSE(interpolate_fog(g, 0.9995f));
  EXPECT_FALSE(interpolate_fog(DayGroup{}, 0.5f));
}

TEST(Fog, AnyNonZeroFlagEnables) {
  DayGroup g = sunny_group();
  for (auto& k : g.sky_times) k.world_fog = -7;
  EXPECT_TRUE(interpolate_fog(g, 0.5f));
}

// held_fog: the device keeps the last range and colour (LScape::UseTime when GetWorldFog fails).
// The expected values are the end keyframe of the last earlier bracket with both flags, read off
// the Sunny table.
TEST(HeldFog, KeepsTheLastDefinedBracketsEnd) {
  DayGroup g = sunny_group();
  g.sky_times[5].world_fog = 0;  // brackets 0.27 → 0.61 and 0.61 → 0.611 define no fog
  for (float t : {0.5f, 0.6105f}) {
    const FogState f = held_fog(g, t);
    EXPECT_FALSE(f.enabled) << t;
    EXPECT_EQ(f.min, 150.0f) << t;  // key 4 (0.27), the end of bracket 0.21 → 0.27
    EXPECT_EQ(f.max, 2400.0f) << t;
    EXPECT_EQ(f.color, (Color8{195, 200, 220, 255})) << t;
  }
  // Where the keyframes define fog it is interpolate_fog's value.
  EXPECT_EQ(held_fog(g, 0.25f), *interpolate_fog(g, 0.25f));
}

TEST(HeldFog, WalksBackOverMidnight) {
  DayGroup g = sunny_group();
  g.sky_times[1].world_fog = 0;  // brackets 0 → 0.02 and 0.02 → 0.16 define no fog
  const FogState f = held_fog(g, 0.01f);
  EXPECT_FALSE(f.enabled);
  // The bracket 0.999 → key 0 of the day before ends on key 0: 0..400, (23, 23, 40).
  EXPECT_EQ(f.min, 0.0f);
  EXPECT_EQ(f.max, 400.0f);
  EXPECT_EQ(f.color, (Color8{23, 23, 40, 255}));
}

TEST(HeldFog, DeviceDefaultsWhenNoBracketDefinesFog) {
  DayGroup g = sunny_group();
  for (std::size_t i = 1; i < g.sky_times.size(); ++i) g.sky_times[i].world_fog = 0;
  const FogState f = held_fog(g, 0.5f);
  EXPECT_EQ(f, (FogState{false, 0.0f, 1000.0f, Color8{255, 255, 255, 255}}));
  EXPECT_EQ(held_fog(DayGroup{}, 0.5f), f);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
