// The retail calendar (docs/sky.md "Calendar: stateless and stateful"): server seconds → year, day
// of year, season, hour of the day and the day fraction t, evaluated in double and rounded to float
// exactly where retail stores a float (docs/lighting.md "Float versus x87 double").
//
// Two entry points:
//  - Calendar::at(seconds): what the client computes on its first GameTime::UseTime at that time
//    (CalcDayBegin runs, then CalcTimeOfDay). Stateless; this is what `aclight time` prints. One
//    difference: the hour is always computed, where retail's initial time_of_next_event = 0
//    skips CalcTimeOfDay (hour 0) when the first time is negative.
//  - CalendarClock::use_time(seconds): the stateful per-frame GameTime::UseTime, which
//    caches time_of_day_begin and only recomputes the day at the rollover (unrounded f >= 1.0) or
//    when the cached begin is negative. SkyClock drives one of these.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "aclight/export.hpp"
#include "aclight/region.hpp"
#include "aclight/result.hpp"

namespace aclight {

struct CalendarTime {
  double time = 0.0;          // the game time evaluated (server seconds + TimeZeroDelta)
  std::int32_t year = 0;      // current_year: zero_year + floor(total / year_length)
  std::int32_t day = 0;       // current_day, 0-based day of the year
  std::int32_t season = 0;    // index into GameTime::seasons
  // current_week_day: never computed by retail, always 0 (docs/sky.md "Calendar: stateless and
  // stateful")
  std::int32_t week_day = 0;
  std::int32_t hour = 0;      // current_time_of_day: index into GameTime::times_of_day
  // present_time_of_day, float(f); can be exactly 1.0f (GameTime::UseTime, docs/sky.md "Calendar:
  // stateless and stateful")
  float t = 0.0f;
  double day_fraction = 0.0;        // the unrounded f = (time − time_of_day_begin) / day_length
  double time_of_day_begin = -1.0;  // server seconds at which the current day began
  float time_in_hour = 0.0f;  // present_time_in_day_unit, with retail's unit bug in the last hour
  double next_event = 0.0;    // time_of_next_event: when the hour index is next recomputed
  friend bool operator==(const CalendarTime&, const CalendarTime&) = default;
};

class ACLIGHT_API Calendar {
 public:
  // Checks that the calendar can be evaluated: day_length > 0 and finite, days_per_year > 0,
  // zero_time_of_year finite. (Retail divides by zero otherwise.)
  static Result<Calendar> make(const GameTime& game_time);
  // Precondition: make(game_time) would succeed (asserted).
  explicit Calendar(const GameTime& game_time);

  // The calendar at game time `time` (seconds), as a fresh GameTime's first UseTime computes it.
  CalendarTime at(double time) const;

  // The retail date string (GameTime::GetDateTimeString, docs/sky.md "Calendar: stateless and
  // stateful"): "<season> <day>, <year> <year_spec>", the day 1-based within the season; " " when
  // retail's 60-character guard trips.
  std::string date_string(const CalendarTime& when) const;
  // The hour's name, " " when it is 30 characters or longer (GameTime::GetDateTimeString,
  // docs/sky.md "Calendar: stateless and stateful").
  std::string time_string(const CalendarTime& when) const;

  // Names by index; empty when the index is out of range (an empty table).
  std::string_view hour_name(std::int32_t hour) const;
  std::string_view season_name(std::int32_t season) const;
  std::string_view week_day_name(std::int32_t week_day) const;
  bool is_night(std::int32_t hour) const;

  double year_length() const { return year_length_; }
  const GameTime& game_time() const { return gt_; }

  // The building blocks of GameTime::CalcDayBegin, GameTime::CalcTimeOfDay (docs/sky.md "Calendar:
  // stateless and stateful"), exposed for CalendarClock and for tests. CalcDayBegin: sets year,
  // day, season and time_of_day_begin of `state`.
  void calc_day_begin(double time, CalendarTime& state) const;
  // CalcTimeOfDay: sets hour, time_in_hour and next_event of `state`.
  void calc_time_of_day(double time, CalendarTime& state) const;

 private:
  GameTime gt_;
  // (double)day_length · (double)days_per_year (GameTime::UnPack, docs/sky.md "Calendar: stateless
  // and stateful")
  double year_length_ = 0.0;
};

// The same as Calendar(game_time).at(time) without copying the tables (no allocation).
// Precondition: calendar_usable(game_time).
ACLIGHT_API bool calendar_usable(const GameTime& game_time);
ACLIGHT_API CalendarTime calendar_at(const GameTime& game_time, double time);

// The stateful GameTime::UseTime driver (GameTime::GameTime, docs/sky.md "Calendar: stateless and
// stateful"). Starts from the retail constructor state: time_of_day_begin = −1 and
// time_of_next_event = 0.
class ACLIGHT_API CalendarClock {
 public:
  explicit CalendarClock(Calendar calendar) : cal_(std::move(calendar)) {}

  // One GameTime::UseTime at game time `time`; returns the state after it.
  const CalendarTime& use_time(double time);
  const CalendarTime& state() const { return st_; }
  const Calendar& calendar() const { return cal_; }
  // GameSky::OnTimeAdjustment: time_of_next_event = 0 so the next use_time recomputes the hour.
  void force_next_event() { st_.next_event = 0.0; }

 private:
  Calendar cal_;
  CalendarTime st_{};
};

}  // namespace aclight
