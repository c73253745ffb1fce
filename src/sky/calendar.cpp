// The retail calendar: GameTime (UnPack, CalcDayBegin, CalcTimeOfDay, UseTime, GetDateTimeString;
// docs/sky.md "Calendar: stateless and stateful"). Every expression is evaluated in double (x87 at
// 53 bits, docs/lighting.md "Float versus x87 double") and rounded to float only where retail
// stores a float: present_time_of_day and present_time_in_day_unit.
#include "aclight/calendar.hpp"

#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>

#include "sky/retail_math.hpp"

namespace aclight {

namespace {

bool usable(const GameTime& gt) {
  return std::isfinite(gt.day_length) && gt.day_length > 0.0f && gt.days_per_year > 0 &&
         std::isfinite(gt.zero_time_of_year);
}

double year_length_of(const GameTime& gt) {
  // GameTime::UnPack (docs/sky.md "Calendar: stateless and stateful"): computed while unpacking, in
  // double.
  return static_cast<double>(gt.day_length) * static_cast<double>(gt.days_per_year);
}

// GameTime::CalcDayBegin (docs/sky.md "Calendar: stateless and stateful").
void calc_day_begin_impl(const GameTime& gt, double year_length, double time, CalendarTime& st) {
  const double total = time + gt.zero_time_of_year;  // item 1
  const double y = std::floor(total / year_length);  // item 2 (CRT _floor)
  // Item 3: Y truncated to 64 bits, its low 32 bits added (wrapping) to zero_year.
  st.year = static_cast<std::int32_t>(static_cast<std::uint32_t>(gt.zero_year) +
                                      static_cast<std::uint32_t>(detail::ftol32(y)));
  const double offset_in_year = total - y * year_length;  // item 4
  const double day_length = static_cast<double>(gt.day_length);
  st.day = detail::ftol32(std::floor(offset_in_year / day_length));  // item 5
  // Item 6: key 0 is never compared; signed compare against the next season's start.
  std::int32_t s = 0;
  const auto n = static_cast<std::int32_t>(gt.seasons.size());
  while (s < n - 1 && st.day >= gt.seasons[static_cast<std::size_t>(s) + 1].start_date) ++s;
  st.season = s;
  // Item 7: uses `time`, not `total`.
  st.time_of_day_begin = time - (offset_in_year - static_cast<double>(st.day) * day_length);
  // current_week_day (docs/sky.md "Calendar: stateless and stateful"): never computed
  st.week_day = 0;
}

// GameTime::CalcTimeOfDay (docs/sky.md "Calendar: stateless and stateful").
void calc_time_of_day_impl(const GameTime& gt, double time, CalendarTime& st) {
  const double day_length = static_cast<double>(gt.day_length);
  const double t = (time - st.time_of_day_begin) / day_length;  // item 1, not rounded
  const auto n = static_cast<std::int32_t>(gt.times_of_day.size());
  if (n == 0) {  // retail reads out of bounds; an empty table has hour 0 and one event per day
    st.hour = 0;
    st.next_event = day_length + st.time_of_day_begin;
    st.time_in_hour = 0.0f;
    return;
  }
  std::int32_t i = 0;  // item 2: half-open [begin_i, begin_{i+1})
  while (i < n - 1 &&
         t >= static_cast<double>(gt.times_of_day[static_cast<std::size_t>(i) + 1].start)) {
    ++i;
  }
  st.hour = i;
  const double begin_i = gt.times_of_day[static_cast<std::size_t>(i)].start;
  if (i == n - 1) {
    // Item 3: the denominator mixes seconds and fractions (a retail bug with no visual consumer).
    st.next_event = day_length + st.time_of_day_begin;
    st.time_in_hour = static_cast<float>((t - begin_i) / (day_length - begin_i));
  } else {
    const double begin_next = gt.times_of_day[static_cast<std::size_t>(i) + 1].start;
    st.next_event = begin_next * day_length + st.time_of_day_begin;
    st.time_in_hour = static_cast<float>((t - begin_i) / (begin_next - begin_i));
  }
}

// GameTime::UseTime (docs/sky.md "Calendar: stateless and stateful").
void use_time_step(const GameTime& gt, double year_length, CalendarTime& st, double time) {
  const double day_length = static_cast<double>(gt.day_length);
  st.time = time;
  // Item 2: a negative cached begin (the constructor's −1, or a day that began before time 0)
  // forces CalcDayBegin on every call.
  if (st.time_of_day_begin < 0.0) calc_day_begin_impl(gt, year_length, time, st);
  // Item 3: f in double, stored as float.
  double f = (time - st.time_of_day_begin) / day_length;
  st.day_fraction = f;
  st.t = static_cast<float>(f);
  // Item 4: the rollover test uses the unrounded f, and only when the next event is due.
  if (time >= st.next_event) {
    if (f >= 1.0) {
      calc_day_begin_impl(gt, year_length, time, st);
      f = (time - st.time_of_day_begin) / day_length;
      st.day_fraction = f;
      st.t = static_cast<float>(f);
    }
    calc_time_of_day_impl(gt, time, st);
  }
}

}  // namespace

Result<Calendar> Calendar::make(const GameTime& game_time) {
  if (!usable(game_time)) {
    return Error{ErrorCode::kBadValue,
                 "game_time: day_length must be > 0 and days_per_year > 0 (got day_length " +
                     std::to_string(game_time.day_length) + ", days_per_year " +
                     std::to_string(game_time.days_per_year) + ")"};
  }
  return Calendar(game_time);
}

Calendar::Calendar(const GameTime& game_time) : gt_(game_time) {
  assert(usable(game_time));
  year_length_ = year_length_of(gt_);
}

void Calendar::calc_day_begin(double time, CalendarTime& st) const {
  calc_day_begin_impl(gt_, year_length_, time, st);
}

void Calendar::calc_time_of_day(double time, CalendarTime& st) const {
  calc_time_of_day_impl(gt_, time, st);
}

bool calendar_usable(const GameTime& game_time) {
  return usable(game_time);
}

// The constructor state of GameTime::GameTime (docs/sky.md "Calendar: stateless and stateful"),
// except that the first event is always due: retail's time_of_next_event = 0 would skip
// CalcTimeOfDay for a negative first time (CalendarClock keeps that quirk; a stateless query wants
// the hour of its own time).
CalendarTime fresh_state() {
  CalendarTime st{};
  st.next_event = -std::numeric_limits<double>::infinity();
  return st;
}

CalendarTime calendar_at(const GameTime& game_time, double time) {
  assert(usable(game_time));
  CalendarTime st = fresh_state();
  use_time_step(game_time, year_length_of(game_time), st, time);
  return st;
}

CalendarTime Calendar::at(double time) const {
  CalendarTime st = fresh_state();
  use_time_step(gt_, year_length_, st, time);
  return st;
}

const CalendarTime& CalendarClock::use_time(double time) {
  use_time_step(cal_.game_time(), cal_.year_length(), st_, time);
  return st_;
}

std::string_view Calendar::hour_name(std::int32_t hour) const {
  if (hour < 0 || static_cast<std::size_t>(hour) >= gt_.times_of_day.size()) return {};
  return gt_.times_of_day[static_cast<std::size_t>(hour)].name;
}

std::string_view Calendar::season_name(std::int32_t season) const {
  if (season < 0 || static_cast<std::size_t>(season) >= gt_.seasons.size()) return {};
  return gt_.seasons[static_cast<std::size_t>(season)].name;
}

std::string_view Calendar::week_day_name(std::int32_t week_day) const {
  if (week_day < 0 || static_cast<std::size_t>(week_day) >= gt_.days_of_the_week.size()) return {};
  return gt_.days_of_the_week[static_cast<std::size_t>(week_day)];
}

bool Calendar::is_night(std::int32_t hour) const {
  if (hour < 0 || static_cast<std::size_t>(hour) >= gt_.times_of_day.size()) return false;
  return gt_.times_of_day[static_cast<std::size_t>(hour)].is_night != 0;
}

// GameTime::GetDateTimeString (docs/sky.md "Calendar: stateless and stateful"): strlen semantics: a
// name stops at its first NUL byte.
std::string Calendar::time_string(const CalendarTime& when) const {
  const std::string_view name = hour_name(when.hour);
  const std::size_t len = std::strlen(std::string(name).c_str());
  if (len >= 30) return " ";
  return std::string(name.substr(0, len));
}

// GameTime::GetDateTimeString: the date string and its 60-character guard.
std::string Calendar::date_string(const CalendarTime& when) const {
  const auto cstr_len = [](std::string_view s) { return std::strlen(std::string(s).c_str()); };
  const std::string_view season = season_name(when.season);
  const std::int32_t season_begin =
      gt_.seasons.empty() ? 0 : gt_.seasons[static_cast<std::size_t>(when.season)].start_date;
  const std::string day_str = std::to_string(static_cast<std::int32_t>(
      static_cast<std::uint32_t>(when.day) - static_cast<std::uint32_t>(season_begin) + 1u));
  const std::string year_str = std::to_string(when.year);
  const std::size_t season_len = cstr_len(season);
  const std::size_t spec_len = cstr_len(gt_.year_spec);
  if (season_len + day_str.size() + year_str.size() + spec_len + 9 >= 60) return " ";
  std::string out(season.substr(0, season_len));
  out += ' ';
  out += day_str;
  out += ", ";
  out += year_str;
  out += ' ';
  out += std::string_view(gt_.year_spec).substr(0, spec_len);
  return out;
}

}  // namespace aclight
