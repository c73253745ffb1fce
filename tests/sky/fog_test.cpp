// Fog: SkyDesc::GetWorldFog (spec retail-behaviour §2.6). Values from python3 with the §2.5
// lerp formulas on the Sunny keys of ac-formats §8.2.
#include <gtest/gtest.h>

#include "aclight/sky.hpp"
#include "sky/fixtures.hpp"

namespace aclight {
namespace {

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

}  // namespace
}  // namespace aclight
