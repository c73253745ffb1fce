// BuiltinRegion: the embedded data/builtin_region.json against the spec tables typed into
// fixtures.hpp (ac-formats §3.3 calendar, §8.2 Sunny keyframes, §8.4 sky objects).
#include <gtest/gtest.h>

#include "aclight/load_region.hpp"
#include "aclight/sky.hpp"
#include "sky/fixtures.hpp"

namespace aclight {
namespace {

TEST(BuiltinRegion, CalendarIsDereth) {
  const Region& r = builtin_region();
  EXPECT_EQ(r.game_time, test::dereth_game_time());
  EXPECT_EQ(r.id, 0x13000000u);
  EXPECT_EQ(r.parts_mask & 0x10u, 0x10u);
}

TEST(BuiltinRegion, GroupZeroIsSunny) {
  const Region& r = builtin_region();
  ASSERT_TRUE(r.sky);
  EXPECT_EQ(r.sky->tick_size, 3.0);
  EXPECT_EQ(r.sky->light_tick_size, 20.0);
  ASSERT_EQ(r.sky->day_groups.size(), 4u);
  EXPECT_EQ(r.sky->day_groups[0], test::sunny_group());
  for (std::size_t i = 1; i < 4; ++i) {
    EXPECT_NE(r.sky->day_groups[i].name.find("(aclight sample)"), std::string::npos);
    EXPECT_FALSE(r.sky->day_groups[i].sky_times.empty());
  }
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

}  // namespace
}  // namespace aclight
