// SkyObjects: SkyDesc::GetSky (docs/gpu.md "Sky pass"). Rotations from python3:
// float(((end − begin_angle)·(t − begin_time))/(end_time − begin_time) + begin_angle), in double.
#include <gtest/gtest.h>

#include "aclight/sky.hpp"
#include "sky/fixtures.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

using test::bits;
using test::sunny_group;

TEST(SkyObjects, SunnyAtNoon) {
  const std::vector<SkyObjectState> p = sky_objects(sunny_group(), 0.5f);
  ASSERT_EQ(p.size(), 7u);
  // Sun 0.16..0.94: visible, rotation −23 + 226·(0.5 − 0.16)/0.78 = 75.51282501 (0x42970691).
  EXPECT_EQ(p[0].gfx_id, 0x01001348u);
  EXPECT_EQ(bits(p[0].rotation), 0x42970691u);
  EXPECT_EQ(p[0].heading, 0.0f);
  EXPECT_EQ(p[0].luminosity, -1.0f);
  EXPECT_EQ(p[0].max_bright, -1.0f);
  EXPECT_EQ(p[0].transparent, -1.0f);
  // Moons outside their windows: hidden, rotation still extrapolated (548.235, 436.522).
  EXPECT_EQ(p[1].gfx_id, 0u);
  EXPECT_EQ(bits(p[1].rotation), 0x44090F0Fu);
  EXPECT_EQ(p[2].gfx_id, 0u);
  EXPECT_EQ(bits(p[2].rotation), 0x43DA42C8u);
  // begin == end: always visible at begin_angle.
  for (int i = 3; i < 7; ++i) {
    EXPECT_NE(p[static_cast<std::size_t>(i)].gfx_id, 0u);
    EXPECT_EQ(p[static_cast<std::size_t>(i)].rotation, 0.0f);
  }
  EXPECT_EQ(p[5].tex_velocity, (Vec3{-0.013f, 0.013f, 0.0f}));
}

TEST(SkyObjects, WindowIsStrictWithoutMidnightWrap) {
  const DayGroup sunny = sunny_group();
  EXPECT_EQ(sky_objects(sunny, 0.16f)[0].gfx_id, 0u);  // t == begin_time: not visible
  EXPECT_EQ(bits(sky_objects(sunny, 0.16f)[0].rotation), 0xC1B80000u);  // −23
  EXPECT_EQ(sky_objects(sunny, 0.94f)[0].gfx_id, 0u);                   // t == end_time
  EXPECT_NE(sky_objects(sunny, 0.1f)[1].gfx_id, 0u);                    // amber moon 0.04..0.21
  EXPECT_EQ(bits(sky_objects(sunny, 0.1f)[1].rotation), 0x4258787Au);   // 54.117653
  DayGroup g;
  g.sky_objects = {test::sky_object(0x01000001, 0.9f, 0.1f, 0, 90)};  // begin > end
  for (float t : {0.0f, 0.05f, 0.5f, 0.95f, 1.0f}) EXPECT_EQ(sky_objects(g, t)[0].gfx_id, 0u);
}

DayGroup replace_group() {
  DayGroup g;
  g.sky_objects = {test::sky_object(0x01000001, 0.6f, 0.9f, 0, 180),
                   test::sky_object(0x01000002, 0, 0, 10, 0),
                   test::sky_object(0x01000003, 0, 0, 0, 0)};
  SkyTimeOfDay k0 = test::key(0.0f, 1, 0, 1, 0, 0, 0, 0, 0, 0);
  SkyTimeOfDay k1 = test::key(0.5f, 1, 0, 1, 0, 0, 0, 0, 0, 0);
  SkyObjectReplace r;
  r.object_index = 0;
  r.gfx_obj_id = 0x0100AAAA;
  r.rotate = 45.0f;
  r.luminosity = 50.0f;
  r.max_bright = 20.0f;
  r.transparent = 0.0f;  // >= 0 is active
  k0.sky_obj_replace.push_back(r);
  SkyObjectReplace lonely;  // object 1: no matching entry in the next key
  lonely.object_index = 1;
  lonely.luminosity = 30.0f;
  k0.sky_obj_replace.push_back(lonely);
  SkyObjectReplace n;
  n.object_index = 0;
  n.luminosity = 150.0f;
  n.max_bright = 0.0f;  // not > 0: max_bright is not lerped
  n.transparent = 100.0f;
  k1.sky_obj_replace.push_back(n);
  SkyObjectReplace bad;  // object_index past the list: retail writes out of bounds; skipped
  bad.object_index = 9;
  bad.gfx_obj_id = 1;
  k1.sky_obj_replace.push_back(bad);
  g.sky_times = {k0, k1};
  return g;
}

TEST(SkyObjects, ReplacesOfThePreviousKeyframe) {
  // t = 0.25: prev = key 0, next = key 1, r = 0.5.
  const std::vector<SkyObjectState> p = sky_objects(replace_group(), 0.25f);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].gfx_id, 0x0100AAAAu);  // overrides the window (0.6..0.9)
  EXPECT_EQ(p[0].heading, 45.0f);       // heading from prev's rotate
  EXPECT_EQ(p[0].luminosity, 100.0f);   // 50 + (150 − 50)·0.5
  EXPECT_EQ(p[0].max_bright, -1.0f);    // next's max_bright is 0
  EXPECT_EQ(p[0].transparent, 50.0f);   // 0 + 100·0.5
  EXPECT_EQ(p[1].luminosity, -1.0f);    // no entry in next: nothing written
  EXPECT_EQ(p[1].rotation, 10.0f);      // begin == end: begin_angle
  EXPECT_EQ(p[2].gfx_id, 0x01000003u);
}

TEST(SkyObjects, ReplacesComeOnlyFromThePreviousKey) {
  // t = 0.75: prev = key 1 (wraps to key 0). Key 1's entry for object 0 has gfx 0 and rotate 0:
  // the window applies (0.6 < 0.75 < 0.9) and the heading stays 0. Its lum 150 with key 0's 50
  // lerps at r = (0.75 − 0.5)/0.5 = 0.5 → 100; transparent 100 → 0 gives 50.
  const std::vector<SkyObjectState> p = sky_objects(replace_group(), 0.75f);
  EXPECT_EQ(p[0].gfx_id, 0x01000001u);
  EXPECT_EQ(p[0].heading, 0.0f);
  EXPECT_EQ(p[0].luminosity, 100.0f);
  EXPECT_EQ(p[0].transparent, 50.0f);
  EXPECT_EQ(p[0].max_bright, -1.0f);            // prev (key 1) max_bright 0 is not active
  EXPECT_EQ(bits(p[0].rotation), 0x42B40000u);  // python3: 180·(0.75f − 0.6f)/(0.9f − 0.6f) = 90
}

TEST(SkyObjects, NoKeyframesStillPlacesObjects) {
  DayGroup g;
  g.sky_objects = {test::sky_object(0x01000001, 0.2f, 0.8f, 0, 100)};
  const auto p = sky_objects(g, 0.5f);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].gfx_id, 0x01000001u);
  EXPECT_TRUE(sky_objects(DayGroup{}, 0.5f).empty());
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
