// C API: the calendar (GameTime::CalcDayBegin, GameTime::CalcTimeOfDay,
// GameTime::GetDateTimeString, SkyDesc::CalcPresentDayGroup; docs/sky.md "Calendar: stateless and
// stateful", docs/c-api.md).
#include <cmath>
#include <string>

#include "aclight/calendar.hpp"
#include "capi_out.hpp"

using aclight::capi::fail;
using aclight::capi::guarded;
using aclight::capi::write_string;

namespace {

aclight_calendar to_c(const aclight::Region& region, const aclight::Calendar& cal,
                      const aclight::CalendarTime& c) {
  aclight_calendar out{};
  out.time = c.time;
  out.time_of_day_begin = c.time_of_day_begin;
  out.year = c.year;
  out.day = c.day;
  out.season = c.season;
  out.hour = c.hour;
  out.is_night = cal.is_night(c.hour) ? 1 : 0;
  out.day_group = -1;
  if (region.sky && !region.sky->day_groups.empty()) {
    out.day_group = aclight::present_day_group(*region.sky, c, region.game_time.days_per_year);
  }
  out.t = c.t;
  return out;
}

}  // namespace

// The layout docs/c-api.md gives (natural C alignment).
static_assert(offsetof(aclight_calendar, time) == 0);
static_assert(offsetof(aclight_calendar, time_of_day_begin) == 8);
static_assert(offsetof(aclight_calendar, year) == 16);
static_assert(offsetof(aclight_calendar, day) == 20);
static_assert(offsetof(aclight_calendar, season) == 24);
static_assert(offsetof(aclight_calendar, hour) == 28);
static_assert(offsetof(aclight_calendar, is_night) == 32);
static_assert(offsetof(aclight_calendar, day_group) == 36);
static_assert(offsetof(aclight_calendar, t) == 40);
static_assert(sizeof(aclight_calendar) == 48);

extern "C" {

aclight_status aclight_calendar_at(const aclight_region* region, double server_seconds,
                                   aclight_calendar* out) {
  constexpr const char* fn = "aclight_calendar_at";
  return guarded(fn, [&] {
    if (region == nullptr) return fail(fn, "region is NULL");
    if (out == nullptr) return fail(fn, "out is NULL");
    if (!std::isfinite(server_seconds)) return fail(fn, "server_seconds is not a finite number");
    auto cal = aclight::Calendar::make(region->region.game_time);
    if (!cal) return fail(fn, cal.error());
    *out = to_c(region->region, *cal, cal->at(server_seconds));
    return ACLIGHT_OK;
  });
}

aclight_status aclight_calendar_date_string(const aclight_region* region, double server_seconds,
                                            char* buf, size_t capacity, size_t* length_out) {
  constexpr const char* fn = "aclight_calendar_date_string";
  return guarded(fn, [&] {
    if (region == nullptr) return fail(fn, "region is NULL");
    if (!std::isfinite(server_seconds)) return fail(fn, "server_seconds is not a finite number");
    auto cal = aclight::Calendar::make(region->region.game_time);
    if (!cal) return fail(fn, cal.error());
    return write_string(fn, cal->date_string(cal->at(server_seconds)), buf, capacity, length_out);
  });
}

aclight_status aclight_calendar_hour_name(const aclight_region* region, int hour, char* buf,
                                          size_t capacity, size_t* length_out) {
  constexpr const char* fn = "aclight_calendar_hour_name";
  return guarded(fn, [&] {
    if (region == nullptr) return fail(fn, "region is NULL");
    const auto& hours = region->region.game_time.times_of_day;
    if (hour < 0 || static_cast<size_t>(hour) >= hours.size()) {
      return fail(fn, "hour " + std::to_string(hour) + " out of range (the region has " +
                          std::to_string(hours.size()) + ")");
    }
    return write_string(fn, hours[static_cast<size_t>(hour)].name, buf, capacity, length_out);
  });
}

aclight_status aclight_calendar_season_name(const aclight_region* region, int season, char* buf,
                                            size_t capacity, size_t* length_out) {
  constexpr const char* fn = "aclight_calendar_season_name";
  return guarded(fn, [&] {
    if (region == nullptr) return fail(fn, "region is NULL");
    const auto& seasons = region->region.game_time.seasons;
    if (season < 0 || static_cast<size_t>(season) >= seasons.size()) {
      return fail(fn, "season " + std::to_string(season) + " out of range (the region has " +
                          std::to_string(seasons.size()) + ")");
    }
    return write_string(fn, seasons[static_cast<size_t>(season)].name, buf, capacity, length_out);
  });
}

aclight_status aclight_clock_calendar(const aclight_clock* clock, aclight_calendar* out) {
  constexpr const char* fn = "aclight_clock_calendar";
  return guarded(fn, [&] {
    if (clock == nullptr) return fail(fn, "clock is NULL");
    if (out == nullptr) return fail(fn, "out is NULL");
    if (!clock->clock.has_region()) return fail(fn, "the clock has no region");
    const aclight::Calendar cal(clock->region.game_time);  // usable: set_region checked it
    *out = to_c(clock->region, cal, clock->clock.calendar_time());
    return ACLIGHT_OK;
  });
}

}  // extern "C"
