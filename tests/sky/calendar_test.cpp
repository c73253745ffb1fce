// Calendar (GameTime::UseTime, GameTime::CalcDayBegin, GameTime::CalcTimeOfDay, current_week_day,
// GameTime::GetDateTimeString, GameTime::UnPack, docs/sky.md "Calendar: stateless and stateful";
// docs/dat.md "Records"). Expected values were computed by hand or with python3 (doubles, float
// rounding via struct.pack('<f')) from the documented formulas, with the Dereth calendar:
// year_length = 7620·360 = 2743200, zero_time 3600, zero_year 10.
#include "aclight/calendar.hpp"

#include <gtest/gtest.h>

#include "sky/fixtures.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

using test::bits;
using test::dereth_game_time;

TEST(Calendar, RejectsUnusableCalendars) {
  GameTime gt = dereth_game_time();
  gt.day_length = 0.0f;
  EXPECT_FALSE(Calendar::make(gt).ok());
  gt = dereth_game_time();
  gt.days_per_year = 0;
  EXPECT_FALSE(Calendar::make(gt).ok());
  EXPECT_TRUE(Calendar::make(dereth_game_time()).ok());
}

TEST(Calendar, TimeZeroIsMorntideAndHalfOfDayZeroYear10) {
  // total = 3600; Y = 0; offset = 3600; day = floor(3600/7620) = 0; begin = 0 − 3600 = −3600;
  // f = 3600/7620 = 0.47244094488188976 → float 0x3EF1E3C8; hour = 7 (7/16 ≤ f < 8/16).
  const Calendar cal(dereth_game_time());
  const CalendarTime c = cal.at(0.0);
  EXPECT_EQ(c.year, 10);
  EXPECT_EQ(c.day, 0);
  EXPECT_EQ(c.season, 0);
  // current_week_day (docs/sky.md "Calendar: stateless and stateful"): never computed
  EXPECT_EQ(c.week_day, 0);
  EXPECT_EQ(c.hour, 7);
  EXPECT_EQ(cal.hour_name(c.hour), "Morntide-and-Half");
  EXPECT_EQ(bits(c.t), 0x3EF1E3C8u);
  EXPECT_DOUBLE_EQ(c.time_of_day_begin, -3600.0);
  // present_time_in_day_unit = float((f − 7/16)/(1/16)) = 0x3F0F1E3C; next event 0.5·7620 − 3600.
  EXPECT_EQ(bits(c.time_in_hour), 0x3F0F1E3Cu);
  EXPECT_DOUBLE_EQ(c.next_event, 210.0);
}

TEST(Calendar, LastHourUsesRetailsMixedUnitDenominator) {
  // t = 7410/7620 = 0.97244..., hour 15; unit = float((t − 0.9375)/(7620 − 0.9375)) = 0x3699E15B.
  const CalendarTime c = Calendar(dereth_game_time()).at(3810.0);
  EXPECT_EQ(c.hour, 15);
  EXPECT_EQ(bits(c.t), 0x3F78F1E4u);
  EXPECT_EQ(bits(c.time_in_hour), 0x3699E15Bu);
  EXPECT_DOUBLE_EQ(c.next_event, 7620.0 - 3600.0);  // day_length + time_of_day_begin
}

TEST(Calendar, NegativeTimeFallsInThePreviousYear) {
  // total = −400; Y = floor(−400/2743200) = −1 → year 9; offset = 2742800; day 359 (Wintersebb);
  // begin = −4000 − (2742800 − 359·7620) = −11220; f = 7220/7620 → 0x3F728FCA.
  const CalendarTime c = Calendar(dereth_game_time()).at(-4000.0);
  EXPECT_EQ(c.year, 9);
  EXPECT_EQ(c.day, 359);
  EXPECT_EQ(c.season, 11);
  EXPECT_EQ(c.hour, 15);
  EXPECT_EQ(bits(c.t), 0x3F728FCAu);
  EXPECT_DOUBLE_EQ(c.time_of_day_begin, -11220.0);
  // The stateful clock starts with time_of_next_event = 0, so a negative first time does not run
  // CalcTimeOfDay: the hour stays at the constructor's 0 (GameTime::GameTime, GameTime::UseTime,
  // docs/sky.md "Calendar: stateless and stateful").
  CalendarClock clock{Calendar(dereth_game_time())};
  EXPECT_EQ(clock.use_time(-4000.0).hour, 0);
  EXPECT_EQ(clock.state().day, 359);
}

TEST(Calendar, LargeTimes) {
  // 123456789 s: total/2743200 = 45.0052... → year 55, day 2, hour 2, t 0x3E1A6803.
  const Calendar cal(dereth_game_time());
  CalendarTime c = cal.at(123456789.0);
  EXPECT_EQ(c.year, 55);
  EXPECT_EQ(c.day, 2);
  EXPECT_EQ(c.hour, 2);
  EXPECT_EQ(bits(c.t), 0x3E1A6803u);
  // 1e9 s: year 374, day 194 (season 6 HarvestGain), hour 1, t 0x3D8BC22F.
  c = cal.at(1e9);
  EXPECT_EQ(c.year, 374);
  EXPECT_EQ(c.day, 194);
  EXPECT_EQ(c.season, 6);
  EXPECT_EQ(c.hour, 1);
  EXPECT_EQ(bits(c.t), 0x3D8BC22Fu);
}

TEST(Calendar, NoonOfDay100OfYear15) {
  // time = 5·2743200 + 100·7620 + 0.5·7620 − 3600 = 14478210 → year 15, day 100, season 3
  // (Leafdawning starts at 90), t = 0.5 exactly, hour 8 (the half-open interval starts at 0.5).
  const Calendar cal(dereth_game_time());
  const CalendarTime c = cal.at(14478210.0);
  EXPECT_EQ(c.year, 15);
  EXPECT_EQ(c.day, 100);
  EXPECT_EQ(c.season, 3);
  EXPECT_EQ(c.t, 0.5f);
  EXPECT_EQ(c.hour, 8);
  EXPECT_EQ(cal.hour_name(8), "Midsong");
  EXPECT_EQ(cal.date_string(c), "Leafdawning 11, 15 P.Y.");  // 100 − 90 + 1
}

TEST(Calendar, SeasonBoundaryIsTheStartDate) {
  // Day 30 starts at 30·7620 − 3600 = 225000 s.
  const Calendar cal(dereth_game_time());
  CalendarTime c = cal.at(225000.0);
  EXPECT_EQ(c.day, 30);
  EXPECT_EQ(c.season, 1);
  EXPECT_EQ(c.t, 0.0f);
  EXPECT_EQ(c.hour, 0);
  EXPECT_EQ(cal.date_string(c), "Solclaim 1, 10 P.Y.");
  c = cal.at(224999.0);
  EXPECT_EQ(c.day, 29);
  EXPECT_EQ(c.season, 0);
  EXPECT_EQ(cal.date_string(c), "Morningthaw 30, 10 P.Y.");
}

TEST(Calendar, PresentTimeOfDayCanBeExactlyOne) {
  // GameTime::UseTime (docs/sky.md "Calendar: stateless and stateful"): time = 225000 − 1e-5: day
  // 29 (begin 217380), unrounded f = 0.9999999986876655 < 1 (no rollover), float(f) = 1.0f exactly.
  const CalendarTime c = Calendar(dereth_game_time()).at(224999.99999);
  EXPECT_EQ(c.day, 29);
  EXPECT_LT(c.day_fraction, 1.0);
  EXPECT_EQ(bits(c.t), 0x3F800000u);
  EXPECT_EQ(c.hour, 15);
  // 1 ms earlier: f = 0.9999998687664056 → 0x3F7FFFFE.
  EXPECT_EQ(bits(Calendar(dereth_game_time()).at(224999.999).t), 0x3F7FFFFEu);
}

TEST(Calendar, StatefulClockRollsOverAtTheNextEvent) {
  CalendarClock clock{Calendar(dereth_game_time())};
  CalendarTime c = clock.use_time(224999.99999);
  EXPECT_EQ(c.day, 29);
  EXPECT_EQ(c.t, 1.0f);
  // At 225000: cached begin 217380, f = 1.0, next_event = 7620 + 217380 = 225000 is due:
  // CalcDayBegin → day 30, t = 0.
  c = clock.use_time(225000.0);
  EXPECT_EQ(c.day, 30);
  EXPECT_EQ(c.season, 1);
  EXPECT_EQ(c.t, 0.0f);
  EXPECT_DOUBLE_EQ(c.time_of_day_begin, 225000.0);
}

TEST(Calendar, StatefulClockGoingBackwardsKeepsTheDayAndGoesNegative) {
  // GameTime::UseTime (docs/sky.md "Calendar: stateless and stateful"): nothing recomputes the day
  // begin until f >= 1, so going back 200 s from day 30 gives f = −100/7620 → float 0xBC57035C,
  // still day 30 (next event 225476.25 not due).
  CalendarClock clock{Calendar(dereth_game_time())};
  (void)clock.use_time(225100.0);
  const CalendarTime c = clock.use_time(224900.0);
  EXPECT_EQ(c.day, 30);
  EXPECT_EQ(bits(c.t), 0xBC57035Cu);
  // The stateless evaluation at that time is day 29, t = 0x3F7CA3F3.
  const CalendarTime s = Calendar(dereth_game_time()).at(224900.0);
  EXPECT_EQ(s.day, 29);
  EXPECT_EQ(bits(s.t), 0x3F7CA3F3u);
}

TEST(Calendar, StatefulClockHourOnlyChangesAtEvents) {
  CalendarClock clock{Calendar(dereth_game_time())};
  EXPECT_EQ(clock.use_time(0.0).hour, 7);
  EXPECT_EQ(clock.use_time(209.0).hour, 7);
  EXPECT_EQ(clock.use_time(210.0).hour, 8);  // next_event = 210 (t = 0.5)
  // Back to t = 3700/7620 (hour 7 when evaluated fresh): the next event (9/16·7620 − 3600 =
  // 686.25) is not due, so the stateful hour stays 8.
  EXPECT_EQ(clock.use_time(100.0).hour, 8);
  EXPECT_EQ(Calendar(dereth_game_time()).at(100.0).hour, 7);
}

TEST(Calendar, DateStringGuards) {
  GameTime gt = dereth_game_time();
  // strlen(season)+strlen(day)+strlen(year)+strlen(spec)+9 >= 60 → " ".
  gt.seasons[0].name = std::string(45, 'x');  // 45 + 1 + 2 + 4 + 9 = 61
  Calendar cal(gt);
  EXPECT_EQ(cal.date_string(cal.at(0.0)), " ");
  gt.seasons[0].name = std::string(43, 'x');  // 43 + 1 + 2 + 4 + 9 = 59
  Calendar cal2(gt);
  EXPECT_EQ(cal2.date_string(cal2.at(0.0)), std::string(43, 'x') + " 1, 10 P.Y.");
  // Hour names of 30 characters or more print as " ".
  gt.times_of_day[7].name = std::string(30, 'h');
  Calendar cal3(gt);
  EXPECT_EQ(cal3.time_string(cal3.at(0.0)), " ");
  EXPECT_EQ(Calendar(dereth_game_time()).time_string(cal3.at(0.0)), "Morntide-and-Half");
}

TEST(Calendar, FreeFunctionMatchesTheClass) {
  const GameTime gt = dereth_game_time();
  EXPECT_EQ(calendar_at(gt, 123456789.0), Calendar(gt).at(123456789.0));
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
