// SkyClock: the per-frame driver (LScape::LScape, SmartBox::UseTime, LScape::UseTime,
// LScape::set_landscape_lighting, LScape::SetDay, CPlayerSystem::Handle_Admin__Environs,
// CellManager::ChangePosition, docs/sky.md "SkyClock"). Suites ClockCadence, Overrides,
// AlwaysDaylight and ObjectAmbient. Expected values from python3 simulations of the documented
// steps (tick when now >= next_tick; light tick when now > next_light_tick, strict; fog on every
// tick; override T += 0.04f after each blend), with the Dereth calendar (t = (now + 3600)/7620 on
// day 0) and the Sunny keys of docs/sky.md "The builtin region".
#include <gtest/gtest.h>

#include <vector>

#include "aclight/sky.hpp"
#include "sky/fixtures.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

using test::bits;
using test::region_with;
using test::rgb;
using test::sunny_group;

TEST(ClockCadence, DefaultsBeforeARegionLoads) {
  // LScape::LScape (docs/sky.md "SkyClock"): ambient 0.4f, sun (1.2f, 0, 0.5f), colours 0; no
  // region → advance does nothing.
  SkyClock clock;
  const SkyClock::Update up = clock.advance(100.0);
  EXPECT_FALSE(up.relit);
  EXPECT_FALSE(up.ticked);
  EXPECT_EQ(bits(up.snapshot.amb_bright), 0x3ECCCCCDu);
  EXPECT_EQ(bits(up.snapshot.sun.x), 0x3F99999Au);
  EXPECT_EQ(up.snapshot.sun.y, 0.0f);
  EXPECT_EQ(bits(up.snapshot.sun.z), 0x3F000000u);
  EXPECT_EQ(up.snapshot.amb_color_raw.argb(), 0u);
  EXPECT_EQ(up.snapshot.dir_color_raw.argb(), 0u);
  EXPECT_FALSE(up.snapshot.fog_on);
}

TEST(ClockCadence, TicksEveryTickSizeRelightsOnTheFirstTickPastLightTickSize) {
  // tick 3, light tick 20, one frame per second from 0: ticks at 0, 3, 6, ...; the light tick
  // needs now > next_light_tick (strict): not at 0 (0 > 0 is false), then at 3 (next 23), at 24
  // (next 44), 45, 66 — every 21 s, quantised to the tick cadence.
  SkyClock clock;
  ASSERT_TRUE(clock.set_region(region_with({sunny_group()})).ok());
  std::vector<int> ticks, relights;
  for (int now = 0; now <= 70; ++now) {
    const SkyClock::Update up = clock.advance(now);
    if (up.ticked) ticks.push_back(now);
    if (up.relit) relights.push_back(now);
  }
  std::vector<int> expected_ticks;
  for (int k = 0; k <= 70; k += 3) expected_ticks.push_back(k);
  EXPECT_EQ(ticks, expected_ticks);
  EXPECT_EQ(relights, (std::vector<int>{3, 24, 45, 66}));
}

TEST(ClockCadence, LightingIsSampledAtTheLightTick) {
  SkyClock clock;
  ASSERT_TRUE(clock.set_region(region_with({sunny_group()})).ok());
  (void)clock.advance(0.0);
  (void)clock.advance(3.0);
  // t = float(3603/7620) = 0x3EF21762 → sun (0x3EB808EC, 0x23CB008E, 0x3F2B5332), ambient 0.35f.
  const AtmosphereSnapshot& s = clock.snapshot();
  EXPECT_EQ(bits(s.t), 0x3EF21762u);
  EXPECT_EQ(bits(s.sun.x), 0x3EB808ECu);
  EXPECT_EQ(bits(s.sun.y), 0x23CB008Eu);
  EXPECT_EQ(bits(s.sun.z), 0x3F2B5332u);
  EXPECT_EQ(bits(s.amb_bright), 0x3EB33333u);
  EXPECT_EQ(s.amb_color_raw, (Color8{230, 230, 255, 255}));
  // Until the next light tick (24) the lighting stays as sampled at 3.
  for (int now = 4; now < 24; ++now) {
    EXPECT_FALSE(clock.advance(now).relit);
    EXPECT_EQ(bits(clock.snapshot().sun.x), 0x3EB808ECu);
  }
  ASSERT_TRUE(clock.advance(24.0).relit);
  // t = float(3624/7620) = 0x3EF3809B → sun.x 0x3EB4D34E, z 0x3F2C695D.
  EXPECT_EQ(bits(clock.snapshot().t), 0x3EF3809Bu);
  EXPECT_EQ(bits(clock.snapshot().sun.x), 0x3EB4D34Eu);
  EXPECT_EQ(bits(clock.snapshot().sun.z), 0x3F2C695Du);
}

TEST(ClockCadence, MinimumAmbientLevel) {
  DayGroup g;
  g.sky_times = {test::key(0.0f, 0.5f, rgb(1, 2, 3), 0.1f, rgb(4, 5, 6), 0, 0, 100, 0, 45)};
  SkyClock clock;
  ASSERT_TRUE(clock.set_region(region_with({g})).ok());
  (void)clock.advance(0.0);
  ASSERT_TRUE(clock.advance(3.0).relit);
  EXPECT_EQ(bits(clock.snapshot().amb_bright), 0x3E4CCCCDu);        // 0.2f
  EXPECT_EQ(bits(clock.snapshot().ambient_level_raw), bits(0.1f));  // before the minimum
}

TEST(ClockCadence, ContinuousRelightingIsNonRetailOption) {
  SkyClockOptions o;
  o.continuous_relighting = true;
  SkyClock clock(o);
  ASSERT_TRUE(clock.set_region(region_with({sunny_group()})).ok());
  for (double now = 0.0; now < 5.0; now += 0.5) EXPECT_TRUE(clock.advance(now).relit);
}

TEST(ClockCadence, SkyObjectsFollowEveryFrame) {
  SkyClock clock;
  ASSERT_TRUE(clock.set_region(region_with({sunny_group()})).ok());
  (void)clock.advance(0.0);
  // Not a tick (next_tick = 3) but GameSky::UseTime runs every frame: the sun's rotation moves.
  const float r0 = clock.snapshot().sky_objects[0].rotation;
  EXPECT_FALSE(clock.advance(1.0).ticked);
  EXPECT_NE(clock.snapshot().sky_objects[0].rotation, r0);
}

TEST(ClockCadence, LandscapeUnloadedStopsUpdates) {
  SkyClock clock;
  ASSERT_TRUE(clock.set_region(region_with({sunny_group()})).ok());
  clock.set_landscape_loaded(false);
  EXPECT_FALSE(clock.advance(10.0).ticked);
  clock.set_landscape_loaded(true);
  EXPECT_TRUE(clock.advance(10.0).relit);
}

TEST(ClockCadence, TimeZeroDeltaBackwardsMakesTNegative) {
  // Timer::cur_time, GameTime::UseTime (docs/sky.md "Calendar: stateless and stateful"): day 30
  // began at 225000; moving game time back 200 s from 225100 re-runs CalcTimeOfDay
  // (time_of_next_event = 0) but not CalcDayBegin, so the day stays 30 and t = float(−100/7620) =
  // 0xBC57035C, which the next light tick uses (extrapolating before key 0).
  SkyClock clock;
  ASSERT_TRUE(clock.set_region(region_with({sunny_group()})).ok());
  (void)clock.advance(225100.0);
  EXPECT_EQ(clock.calendar_time().day, 30);
  clock.set_time_zero_delta(-200.0);
  ASSERT_TRUE(clock.advance(225104.0).ticked);  // next tick was 225103
  const CalendarTime c = clock.calendar_time();
  EXPECT_EQ(c.day, 30);
  EXPECT_EQ(c.hour, 0);
  // game time 224904: f = −96/7620 → python3 float 0xBC4E69A0.
  EXPECT_EQ(bits(c.t), 0xBC4E69A0u);
}

// A one-key group: the same lighting and fog at every t. Ambient 0.5f (200,100,50);
// fog 10..1000 (20,40,60).
Region constant_region() {
  DayGroup g;
  g.sky_times = {test::key(0.0f, 0.5f, rgb(9, 9, 9), 0.5f, rgb(200, 100, 50), rgb(20, 40, 60),
                           10.0f, 1000.0f, 0, 45)};
  return region_with({g});
}

TEST(Overrides, OptionTable) {
  auto o = environs_option(1);
  ASSERT_TRUE(o);
  EXPECT_EQ(o->ambient_level, 0.4f);
  EXPECT_EQ(o->ambient_color, 0x64960000u);
  EXPECT_EQ(o->fog_max, 50.0f);
  EXPECT_EQ(environs_option(5)->fog_color, 0x64000000u);
  EXPECT_TRUE(environs_option(6)->radar_blanked);
  EXPECT_EQ(environs_option(9999)->ambient_color, 0x32646464u);
  EXPECT_FALSE(environs_option(0));
  EXPECT_FALSE(environs_option(101));
  SkyClock clock;
  EXPECT_FALSE(clock.set_environs(101));  // sounds only
  EXPECT_FALSE(clock.override_enabled());
  EXPECT_TRUE(clock.set_environs(3));
  EXPECT_TRUE(clock.override_enabled());
  EXPECT_TRUE(clock.set_environs(0));
  EXPECT_FALSE(clock.override_enabled());
}

TEST(Overrides, BlendAdvancesPerLightTickAndPerFogTick) {
  // Option 1 (0.4f, 0x64960000, fog 0..50 0x64960000), frames every 3 s. python3 simulation:
  //  0: fog only (0 > 0 fails the light test), T 0 → 0.04
  //  3: light with T = 0.04: level float(0.5 − (0.5 − 0.4f)·0.04f) = 0x3EFDF3B6, colour bytes
  //     c − (c − o)·T = (198, 96, 48, a 248); fog with T = 0.08: min 0x41133333, max 0x44670000,
  //     colour (30, 36, 55, a 242); T → 0x3E23D70A... (0.12)
  // 24: light with T = 0.36: 0x3EED9169, (182, 64, 32, 199)
  // 63: fog with T = 0.96 (24 increments) → T = 1.0000001 (0x3F800001) after the 25th
  // 66: T >= 1: verbatim override, level 0x3ECCCCCD, colour 0x64960000, fog 0..50 0x64960000.
  SkyClock clock;
  ASSERT_TRUE(clock.set_region(constant_region()).ok());
  ASSERT_TRUE(clock.set_environs(1));
  (void)clock.advance(0.0);
  EXPECT_EQ(bits(clock.override_transition()), bits(0.04f));
  EXPECT_EQ(clock.snapshot().fog.color, (Color8{20, 40, 60, 255}));  // blended at T = 0
  ASSERT_TRUE(clock.advance(3.0).relit);
  const AtmosphereSnapshot& s = clock.snapshot();
  EXPECT_EQ(bits(s.amb_bright), 0x3EFDF3B6u);
  EXPECT_EQ(s.amb_color_raw, (Color8{198, 96, 48, 248}));
  EXPECT_EQ(bits(s.fog.min), 0x41133333u);
  EXPECT_EQ(bits(s.fog.max), 0x44670000u);
  EXPECT_EQ(s.fog.color, (Color8{30, 36, 55, 242}));
  EXPECT_EQ(bits(clock.override_transition()), 0x3DF5C28Fu);
  for (int now = 6; now <= 24; now += 3) (void)clock.advance(now);
  EXPECT_EQ(bits(clock.snapshot().amb_bright), 0x3EED9169u);
  EXPECT_EQ(clock.snapshot().amb_color_raw, (Color8{182, 64, 32, 199}));
  for (int now = 27; now <= 60; now += 3) (void)clock.advance(now);
  EXPECT_EQ(bits(clock.override_transition()), 0x3F75C292u);  // 0.96, 24 increments
  (void)clock.advance(63.0);
  EXPECT_EQ(bits(clock.override_transition()), 0x3F800001u);  // the 25th: 1.0000001
  EXPECT_NE(clock.snapshot().fog.color.argb(), 0x64960000u);  // blended with T = 0.96
  ASSERT_TRUE(clock.advance(66.0).relit);
  EXPECT_EQ(bits(clock.snapshot().amb_bright), 0x3ECCCCCDu);
  EXPECT_EQ(clock.snapshot().amb_color_raw.argb(), 0x64960000u);  // alpha 0x64 kept
  EXPECT_EQ(clock.snapshot().fog.min, 0.0f);
  EXPECT_EQ(clock.snapshot().fog.max, 50.0f);
  EXPECT_EQ(clock.snapshot().fog.color.argb(), 0x64960000u);
  EXPECT_EQ(bits(clock.override_transition()), 0x3F800001u);  // no increments once T >= 1
}

TEST(Overrides, LevelBelowMinimumSurvives) {
  // The 0.2 clamp comes before the override (LScape::UseTime, docs/sky.md "SkyClock").
  SkyClock clock;
  ASSERT_TRUE(clock.set_region(constant_region()).ok());
  EnvironsOverride o;
  o.ambient_level = 0.05f;
  o.ambient_color = 0xFF101010u;
  o.fog_max = 20.0f;
  clock.set_override(o);
  for (int now = 0; now <= 90; now += 3) (void)clock.advance(now);
  EXPECT_GE(clock.override_transition(), 1.0f);
  EXPECT_EQ(clock.snapshot().amb_bright, 0.05f);
}

TEST(Overrides, FogOffDoesNotAdvanceTheFogStep) {
  // With the user's fog off, only light ticks advance T (0.04 per light tick).
  SkyClock clock;
  ASSERT_TRUE(clock.set_region(constant_region()).ok());
  clock.set_fog_enabled(false);
  ASSERT_TRUE(clock.set_environs(1));
  for (int now = 0; now <= 24; now += 3) (void)clock.advance(now);  // light ticks at 3 and 24
  EXPECT_EQ(bits(clock.override_transition()), bits(0.04f + 0.04f));
  EXPECT_FALSE(clock.snapshot().fog_on);
}

TEST(AlwaysDaylight, PinsLightingToNoonButNotFogOrSkyObjects) {
  // Day 1 at t = 0.1: now = 7620 + 762 − 3600 = 4782 (day begins at 4020).
  SkyClock clock;
  ASSERT_TRUE(clock.set_region(region_with({sunny_group()})).ok());
  clock.set_always_daylight(true);
  ASSERT_TRUE(clock.advance(4782.0).relit);
  const AtmosphereSnapshot& s = clock.snapshot();
  EXPECT_EQ(s.t, 0.5f);
  // Noon of Sunny (see LightingLerp.SunnyNoon).
  EXPECT_EQ(bits(s.amb_bright), 0x3EB33333u);
  EXPECT_EQ(bits(s.sun.x), 0x3E9756F1u);
  EXPECT_EQ(bits(s.sun.z), 0x3F355D71u);
  EXPECT_EQ(s.amb_color_raw, (Color8{230, 230, 255, 255}));
  // Fog at the real t = 0.1: 0..400, blue 35 + 5·0.5714 = 37.86 → 37.
  EXPECT_EQ(s.fog.max, 400.0f);
  EXPECT_EQ(s.fog.color, (Color8{23, 23, 37, 255}));
  // Sky objects at the real t: the amber moon (0.04..0.21) is up, the sun (0.16..0.94) is not.
  EXPECT_EQ(s.sky_objects[0].gfx_id, 0u);
  EXPECT_EQ(s.sky_objects[1].gfx_id, 0x01001F67u);
}

TEST(AlwaysDaylight, DiscardsTheOverrideBlendAndForcesARelight) {
  SkyClock clock;
  ASSERT_TRUE(clock.set_region(region_with({sunny_group()})).ok());
  ASSERT_TRUE(clock.set_environs(1));
  (void)clock.advance(4782.0);
  EXPECT_FALSE(clock.advance(4783.0).relit);
  clock.set_always_daylight(true);  // next_tick = next_light_tick = 0
  ASSERT_TRUE(clock.advance(4784.0).relit);
  EXPECT_EQ(bits(clock.snapshot().amb_bright), 0x3EB33333u);
  EXPECT_EQ(clock.snapshot().amb_color_raw, (Color8{230, 230, 255, 255}));
}

TEST(ObjectAmbient, OutdoorAndEnclosedCells) {
  // Noon of Sunny: |S| = float(sqrt(z² + y² + x²)) = 0x3F448484 (0.76764703);
  // float(|S|·0.2 + 0.35f) = 0x3F00E74E (0.50352943).
  SkyClock clock;
  ASSERT_TRUE(clock.set_region(region_with({sunny_group()})).ok());
  clock.set_always_daylight(true);
  ASSERT_TRUE(clock.advance(4782.0).relit);
  EXPECT_EQ(bits(clock.snapshot().dir_bright), 0x3F448484u);
  EXPECT_EQ(bits(clock.snapshot().object_ambient_intensity), 0x3F00E74Eu);
  EXPECT_EQ(clock.snapshot().object_ambient_color, (Color8{230, 230, 255, 255}));
  // a dungeon or interior: 0.2f white (CellManager::ChangePosition, docs/sky.md "SkyClock")
  clock.change_cell(false);
  EXPECT_EQ(bits(clock.snapshot().object_ambient_intensity), 0x3E4CCCCDu);
  EXPECT_EQ(clock.snapshot().object_ambient_color.argb(), 0xFFFFFFFFu);
  clock.change_cell(true);
  EXPECT_EQ(bits(clock.snapshot().object_ambient_intensity), 0x3F00E74Eu);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
