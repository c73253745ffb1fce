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

// snapshot_at with SnapshotSettings (docs/sky.md "snapshot_at"): the settled states of SkyClock.
TEST(SkyStateProvider, AlwaysDaylightIsTheNoonLightingWithTheRealFog) {
  // LScape::set_landscape_lighting under m_fAlwaysDaylight: GetLighting(0.5) of Sunny, which is
  // the noon of SunnyNoonByDayFraction; fog and sky objects keep t = 0.1.
  Moment m;
  m.t = 0.1f;
  m.group = 0;
  SnapshotSettings settings;
  settings.always_daylight = true;
  const auto r = snapshot_at(region_with({sunny_group()}), m, settings);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->t, 0.5f);
  EXPECT_EQ(bits(r->amb_bright), 0x3EB33333u);
  EXPECT_EQ(r->amb_color_raw, (Color8{230, 230, 255, 255}));
  EXPECT_EQ(bits(r->sun.x), 0x3E9756F1u);
  EXPECT_EQ(bits(r->sun.y), 0x23A6EFEFu);
  EXPECT_EQ(bits(r->sun.z), 0x3F355D71u);
  EXPECT_EQ(r->dir_color_raw, (Color8{250, 215, 151, 255}));
  EXPECT_EQ(bits(r->object_ambient_intensity), 0x3F00E74Eu);
  // Fog at t = 0.1, between the keys at 0.02 and 0.16: ratio 0.08/0.14, blue trunc(5·r + 35) = 37.
  EXPECT_TRUE(r->fog.enabled);
  EXPECT_EQ(r->fog.min, 0.0f);
  EXPECT_EQ(r->fog.max, 400.0f);
  EXPECT_EQ(r->fog.color, (Color8{23, 23, 37, 255}));
  // At 0.1 the sun (window 0.16-0.94) is hidden and the amber moon (0.04-0.21) shown.
  ASSERT_EQ(r->sky_objects.size(), 7u);
  EXPECT_EQ(r->sky_objects[0].gfx_id, 0u);
  EXPECT_EQ(r->sky_objects[1].gfx_id, 0x01001F67u);
}

TEST(SkyStateProvider, EnvironsSettledIsTheOverrideVerbatim) {
  // Option 1 (CPlayerSystem::Handle_Admin__Environs): level 0.4, ambient 0x64960000, fog
  // 0x64960000 over 0..50; at T >= 1 used verbatim, alpha byte 0x64 kept; the sun stays.
  Moment m;
  m.t = 0.5f;
  m.group = 0;
  SnapshotSettings settings;
  settings.environs = 1;
  const auto r = snapshot_at(region_with({sunny_group()}), m, settings);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(bits(r->amb_bright), 0x3ECCCCCDu);         // 0.4f
  EXPECT_EQ(bits(r->ambient_level_raw), 0x3EB33333u);  // the keyframes' 0.35
  EXPECT_EQ(r->amb_color_raw, (Color8{150, 0, 0, 100}));
  EXPECT_EQ(bits(r->sun.z), 0x3F355D71u);
  EXPECT_EQ(r->dir_color_raw, (Color8{250, 215, 151, 255}));
  // float(sqrt(z² + y² + x²)·0.2 + 0.4f), python3 from the sun bits above.
  EXPECT_EQ(bits(r->object_ambient_intensity), 0x3F0DB41Bu);
  EXPECT_EQ(r->fog, (FogState{true, 0.0f, 50.0f, Color8{150, 0, 0, 100}}));

  // With always-daylight too the lighting is the noon's again; the fog stays the override's.
  settings.always_daylight = true;
  const auto both = snapshot_at(region_with({sunny_group()}), m, settings);
  ASSERT_TRUE(both.ok());
  EXPECT_EQ(bits(both->amb_bright), 0x3EB33333u);
  EXPECT_EQ(both->amb_color_raw, (Color8{230, 230, 255, 255}));
  EXPECT_EQ(both->fog, (FogState{true, 0.0f, 50.0f, Color8{150, 0, 0, 100}}));
}

TEST(SkyStateProvider, EnvironsWithoutKeyframeFogKeepsTheDefaults) {
  // No bracket defines fog: GetWorldFog never succeeds, the override never reaches the device's
  // fog, which keeps its cached defaults; the level (0.4 of option 3) is the override's.
  DayGroup g;
  g.sky_times = {
      test::key(0.0f, 0.5f, test::rgb(1, 2, 3), 0.05f, test::rgb(4, 5, 6), 0, 0, 0, 0, 0)};
  g.sky_times[0].world_fog = 0;
  Moment m;
  m.t = 0.3f;
  SnapshotSettings settings;
  settings.environs = 3;
  const auto r = snapshot_at(region_with({g}), m, settings);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->amb_bright, 0.4f);
  EXPECT_EQ(r->amb_color_raw, (Color8{100, 100, 100, 100}));
  EXPECT_EQ(r->fog, (FogState{false, 0.0f, 1000.0f, Color8{255, 255, 255, 255}}));
}

TEST(SkyStateProvider, EnclosedCellAmbientAndEnvironsErrors) {
  // CellManager::ChangePosition into an enclosed cell: SetWorldAmbientLight(0.2f, 0xFFFFFFFF).
  Moment m;
  m.t = 0.5f;
  m.group = 0;
  SnapshotSettings settings;
  settings.enclosed_cell = true;
  const auto r = snapshot_at(region_with({sunny_group()}), m, settings);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(bits(r->object_ambient_intensity), 0x3E4CCCCDu);  // 0.2f
  EXPECT_EQ(r->object_ambient_color, (Color8{255, 255, 255, 255}));
  EXPECT_EQ(bits(r->amb_bright), 0x3EB33333u);  // the landscape's lighting is unchanged

  settings = SnapshotSettings{};
  settings.environs = 101;  // a sound
  const auto sound = snapshot_at(region_with({sunny_group()}), m, settings);
  ASSERT_FALSE(sound.ok());
  EXPECT_EQ(sound.error().code, ErrorCode::kBadValue);
  EXPECT_NE(sound.error().message.find("environs option 101 changes sounds only"),
            std::string::npos)
      << sound.error().message;
  settings.environs = 7;
  const auto unknown = snapshot_at(region_with({sunny_group()}), m, settings);
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("environs option 7 is not an option"), std::string::npos);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
