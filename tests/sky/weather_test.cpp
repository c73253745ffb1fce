// WeatherSystem-style: over a simulated year the day group changes exactly at the day rollover and
// nowhere else (SkyDesc::CalcPresentDayGroup, GameTime::UseTime, docs/sky.md "Day groups, brackets,
// lerps", "Calendar: stateless and stateful"). Four groups; year 11 runs from 2743200 − 3600 =
// 2739600 s; frames every 20 s land exactly on each day boundary (7620 = 381·20).
#include <gtest/gtest.h>

#include <string>

#include "aclight/sky.hpp"
#include "sky/fixtures.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

using test::region_with;
using test::sunny_group;

Region four_groups() {
  return test::sunny_groups_named({"0", "1", "2", "3"});
}

TEST(WeatherSystem, GroupChangesOnlyAtDayRollover) {
  // python3: ''.join(str((((1782775218*(d + 360*11) - 1967253934) % 2**32)*4) >> 32)
  //                  for d in range(360))
  const std::string expected =
      "12023130201312023120231302013120231302013120231302013120231302013120231202313020131202"
      "31302013120231302013120231302013120231202313020131202313020131202313020131202313020131"
      "20231202313020131202313020131202313020131202313020131202312023130201312023130201312023"
      "13020131202313020131202312023130201312023130201312023130201312023130201312023120231302"
      "0131202313020131";
  SkyClock clock;
  ASSERT_TRUE(clock.set_region(four_groups()).ok());
  const double year_start = 2739600.0;
  std::string seen(360, '?');
  int last_day = -1, last_group = -1, day_changes = 0, group_changes = 0;
  for (long step = 0; step < 2743200 / 20; ++step) {
    const double now = year_start + 20.0 * static_cast<double>(step);
    const AtmosphereSnapshot& s = clock.advance(now).snapshot;
    ASSERT_EQ(s.year, 11);
    const bool boundary = step % 381 == 0;
    if (s.day != last_day) {
      ASSERT_TRUE(boundary) << "day changed off a boundary at " << now;
      ++day_changes;
    } else {
      ASSERT_FALSE(boundary && step != 0) << "missed a rollover at " << now;
    }
    if (s.day_group != last_group) {
      ASSERT_NE(s.day, last_day) << "group changed within day " << s.day;
      ++group_changes;
    }
    seen[static_cast<std::size_t>(s.day)] = static_cast<char>('0' + s.day_group);
    EXPECT_EQ(s.day_group_name, std::string(1, seen[static_cast<std::size_t>(s.day)]));
    last_day = s.day;
    last_group = s.day_group;
  }
  EXPECT_EQ(day_changes, 360);
  EXPECT_EQ(seen, expected);
  // Consecutive equal groups do not count as changes.
  int expected_changes = 1;
  for (std::size_t d = 1; d < 360; ++d) expected_changes += expected[d] != expected[d - 1];
  EXPECT_EQ(group_changes, expected_changes);
  // The year rolls over too: year 12 day 0 → group 2 (python3, same formula with 360·12).
  const AtmosphereSnapshot& s = clock.advance(year_start + 2743200.0).snapshot;
  EXPECT_EQ(s.year, 12);
  EXPECT_EQ(s.day, 0);
  EXPECT_EQ(s.day_group, 2);
}

TEST(WeatherSystem, RolloverIsAtTheBoundaryNotBefore) {
  SkyClock clock;
  ASSERT_TRUE(clock.set_region(four_groups()).ok());
  const double boundary = 2739600.0 + 7620.0;  // day 1 of year 11
  EXPECT_EQ(clock.advance(boundary - 0.001).snapshot.day, 0);
  EXPECT_EQ(clock.advance(boundary).snapshot.day, 1);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
