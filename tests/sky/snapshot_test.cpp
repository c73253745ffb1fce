// SkyStateProvider-style: snapshot_at, the state one light tick produces at a moment. Values from
// python3 (see lighting_lerp_test.cpp for the lerp formulas); pre-multiplied colours are
// float(float(c·float(1/255))·bright).
#include <gtest/gtest.h>

#include "aclight/sky.hpp"
#include "sky/fixtures.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

using test::bits;
using test::region_with;
using test::sunny_group;

Region four_groups() {
  return test::sunny_groups_named({"A", "B", "C", "D"});
}

TEST(SkyStateProvider, SunnyNoonByDayFraction) {
  Moment m;
  m.t = 0.5f;
  m.group = 0;
  const Result<AtmosphereSnapshot> r = snapshot_at(region_with({sunny_group()}), m);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const AtmosphereSnapshot& s = *r;
  EXPECT_EQ(s.t, 0.5f);
  EXPECT_EQ(s.year, 10);  // day 0 of the zero year
  EXPECT_EQ(s.day, 0);
  EXPECT_EQ(s.day_group, 0);
  EXPECT_EQ(s.day_group_name, "Sunny");
  EXPECT_EQ(bits(s.amb_bright), 0x3EB33333u);
  EXPECT_EQ(bits(s.ambient_level_raw), 0x3EB33333u);
  EXPECT_EQ(s.amb_color_raw, (Color8{230, 230, 255, 255}));
  EXPECT_EQ(bits(s.ambient_color.x), 0x3EA1A1A2u);  // 230/255·0.35
  EXPECT_EQ(bits(s.ambient_color.z), 0x3EB33333u);  // 255/255·0.35
  EXPECT_EQ(bits(s.sun.x), 0x3E9756F1u);
  EXPECT_EQ(bits(s.sun.y), 0x23A6EFEFu);
  EXPECT_EQ(bits(s.sun.z), 0x3F355D71u);
  EXPECT_EQ(bits(s.dir_bright), 0x3F448484u);
  EXPECT_EQ(s.dir_color_raw, (Color8{250, 215, 151, 255}));
  EXPECT_EQ(bits(s.sun_color.x), 0x3F40AA14u);
  EXPECT_EQ(bits(s.sun_color.y), 0x3F25B0FDu);
  EXPECT_EQ(bits(s.sun_color.z), 0x3EE8BD11u);
  EXPECT_EQ(bits(s.object_ambient_intensity), 0x3F00E74Eu);
  EXPECT_TRUE(s.fog.enabled);
  EXPECT_EQ(s.fog.min, 150.0f);
  EXPECT_EQ(s.fog.max, 2400.0f);
  EXPECT_EQ(s.fog.color, (Color8{195, 200, 220, 255}));
  ASSERT_EQ(s.sky_objects.size(), 7u);
  EXPECT_EQ(bits(s.sky_objects[0].rotation), 0x42970691u);
  const LightingState l = s.lighting();
  EXPECT_EQ(l.ambient_level, s.amb_bright);
  EXPECT_EQ(l.sun, s.sun);
}

TEST(SkyStateProvider, DayGroupFromTheCalendar) {
  // 14478210 s: year 15, day 100, t 0.5; group (x·4) >> 32 with x = hash(100, 360, 15) → 2.
  Moment m;
  m.server_seconds = 14478210.0;
  Result<AtmosphereSnapshot> r = snapshot_at(four_groups(), m);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->year, 15);
  EXPECT_EQ(r->day, 100);
  EXPECT_EQ(r->t, 0.5f);
  EXPECT_EQ(r->day_group, 2);
  EXPECT_EQ(r->day_group_name, "C");
  EXPECT_EQ(r->time, 14478210.0);
  // --t alone: day 0 of year 10, hash → 0xD8CDAD72, group 3.
  m = Moment{};
  m.t = 0.25f;
  r = snapshot_at(four_groups(), m);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->day_group, 3);
  // Both: the calendar from the seconds, the fraction from t.
  m.server_seconds = 14478210.0;
  r = snapshot_at(four_groups(), m);
  EXPECT_EQ(r->day_group, 2);
  EXPECT_EQ(r->t, 0.25f);
}

TEST(SkyStateProvider, MinimumAppliedNoOverride) {
  DayGroup g;
  g.sky_times = {
      test::key(0.0f, 0.5f, test::rgb(1, 2, 3), 0.05f, test::rgb(4, 5, 6), 0, 0, 0, 0, 0)};
  g.sky_times[0].world_fog = 0;
  Moment m;
  m.t = 0.3f;
  const auto r = snapshot_at(region_with({g}), m);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->amb_bright, 0.2f);
  EXPECT_EQ(r->ambient_level_raw, 0.05f);
  // The keyframes define no fog, yet the tick turned FOGENABLE on (LScape::UseTime): the device
  // keeps its cached defaults, white 0..1000.
  EXPECT_FALSE(r->fog.enabled);
  EXPECT_TRUE(r->fog_on);
  EXPECT_EQ(r->fog, (FogState{false, 0.0f, 1000.0f, Color8{255, 255, 255, 255}}));
}

TEST(SkyStateProvider, Errors) {
  Moment m;
  EXPECT_FALSE(snapshot_at(region_with({sunny_group()}), m).ok());  // no time
  m.t = 0.5f;
  m.group = 1;
  const auto bad_group = snapshot_at(region_with({sunny_group()}), m);
  ASSERT_FALSE(bad_group.ok());
  EXPECT_EQ(bad_group.error().code, ErrorCode::kBadIndex);
  Region no_sky = region_with({sunny_group()});
  no_sky.sky.reset();
  no_sky.parts_mask = 0;
  m.group.reset();
  EXPECT_FALSE(snapshot_at(no_sky, m).ok());
  EXPECT_FALSE(snapshot_at(region_with({}), m).ok());
  Region bad_cal = region_with({sunny_group()});
  bad_cal.game_time.day_length = 0.0f;
  m = Moment{};
  m.server_seconds = 10.0;
  EXPECT_FALSE(snapshot_at(bad_cal, m).ok());
}

}  // namespace
}  // namespace aclight
