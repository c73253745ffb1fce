// BuiltinRegion: the embedded data/builtin_region.json against the documented tables typed into
// fixtures.hpp (GameTime::UnPack, docs/dat.md "Records" calendar, docs/sky.md "The builtin region"
// Sunny keyframes, sky objects).
#include <gtest/gtest.h>

#include "aclight/load_region.hpp"
#include "aclight/sky.hpp"
#include "sky/fixtures.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

TEST(BuiltinRegion, CalendarIsDereth) {
  const Region& r = builtin_region();
  EXPECT_EQ(r.game_time, test::dereth_game_time());
  EXPECT_EQ(r.id, 0x13000000u);
  EXPECT_EQ(r.parts_mask & 0x10u, 0x10u);
}

TEST(BuiltinRegion, GroupZeroIsSunny) {
  const Region& r = builtin_region();
  ASSERT_TRUE(r.sky);
  ASSERT_FALSE(r.sky->day_groups.empty());
  EXPECT_EQ(r.sky->day_groups[0], test::sunny_group());
}

TEST(BuiltinRegion, DerethsTwentyDayGroups) {
  // Issue 11 / docs/sky.md "The builtin region": Dereth's order and names, chance 5.0 each,
  // Dereth's keyframe counts; the end-of-retail tick sizes.
  const Region& r = builtin_region();
  ASSERT_TRUE(r.sky);
  EXPECT_EQ(r.sky->tick_size, 0.8);
  EXPECT_EQ(r.sky->light_tick_size, 15.0);
  const char* names[20] = {"Sunny",  "Sunny", "Sunny", "Rainy", "Sunny", "Sunny",  "Sunny",
                           "Rainy",  "Clear", "Rainy", "Clear", "Clear", "Cloudy", "Cloudy",
                           "Cloudy", "Rainy", "Rainy", "Rainy", "Rainy", "Rainy"};
  const std::size_t keys[20] = {11, 11, 11, 13, 11, 11, 11, 13, 11, 13,
                                11, 11, 11, 11, 11, 13, 13, 13, 11, 11};
  ASSERT_EQ(r.sky->day_groups.size(), 20u);
  for (std::size_t i = 0; i < 20; ++i) {
    const DayGroup& g = r.sky->day_groups[i];
    EXPECT_EQ(g.name, names[i]) << i;
    EXPECT_EQ(g.chance_of_occur, 5.0f) << i;
    EXPECT_EQ(g.sky_times.size(), keys[i]) << i;
  }
  // Group 8 "Clear", keyframe 4: begins at 0.27, world fog 150..2400, colour 0xFFC3C8DC.
  const SkyTimeOfDay& k = r.sky->day_groups[8].sky_times[4];
  EXPECT_EQ(k.begin, 0.27f);
  EXPECT_EQ(k.min_world_fog, 150.0f);
  EXPECT_EQ(k.max_world_fog, 2400.0f);
  EXPECT_EQ(k.world_fog_color, 0xFFC3C8DCu);
  EXPECT_EQ(r.sky->day_groups[8].sky_times[0].begin, 0.0f);
}

TEST(BuiltinRegion, DayGroupOfAnyDayIsDereths) {
  // `aclight time builtin` gives the real group: day 0 of year 10 is x = 0xD8CDAD72
  // (SkyDesc::CalcPresentDayGroup, docs/sky.md "Day groups, brackets, lerps" test vector), (x·20)
  // >> 32 = 16, "Rainy".
  Moment m;
  m.t = 0.5f;
  const auto s = snapshot_at(builtin_region(), m);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->day_group, 16);
  EXPECT_EQ(s->day_group_name, "Rainy");
}

TEST(BuiltinRegion, SampleHeightTable) {
  const Region& r = builtin_region();
  for (int i = 0; i < 256; ++i)
    EXPECT_EQ(r.land_defs.land_height_table[static_cast<std::size_t>(i)],
              2.0f * static_cast<float>(i));
}

TEST(BuiltinRegion, SunnyNoonSnapshot) {
  Moment m;
  m.t = 0.5f;
  m.group = 0;
  const auto s = snapshot_at(builtin_region(), m);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->day_group_name, "Sunny");
  EXPECT_EQ(test::bits(s->sun.x), 0x3E9756F1u);  // LightingLerp.SunnyNoon
  EXPECT_EQ(test::bits(s->sun.z), 0x3F355D71u);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
