// `aclight time REGION --time S [--json]`: the calendar at a server time (GameTime,
// SkyDesc::CalcPresentDayGroup; docs/sky.md "Calendar: stateless and stateful", "Day groups,
// brackets, lerps"): year, day, season, week day, hour and its name, t, day group, and the
// date string.
#include <cstdio>
#include <iostream>
#include <memory>

#include "aclight/calendar.hpp"
#include "aclight/load_region.hpp"
#include "aclight/sky.hpp"
#include "command.hpp"
#include "moment.hpp"
#include "sky_json.hpp"

namespace aclight::cli {
inline namespace ACLIGHT_FILE_LOCAL {

struct TimeArgs {
  std::string region;
  std::string time;
  bool json = false;
  bool lenient = false;
};

int run_time(const TimeArgs& args) {
  const Result<double> seconds = parse_server_time(args.time);
  if (!seconds) return fail_usage(seconds.error());
  Result<Region> region = load_region_arg(args.region, args.lenient);
  if (!region) return fail(region.error());
  Result<Calendar> cal = Calendar::make(region->game_time);
  if (!cal) return fail(cal.error());
  const CalendarTime c = cal->at(*seconds);
  std::optional<int> group;
  std::string group_name;
  if (region->sky && !region->sky->day_groups.empty()) {
    group = present_day_group(*region->sky, c, region->game_time.days_per_year);
    group_name = region->sky->day_groups[static_cast<std::size_t>(*group)].name;
  }
  if (args.json) {
    nlohmann::ordered_json j;
    j["time"] = *seconds;
    j["year"] = c.year;
    j["day"] = c.day;
    j["season"] = c.season;
    j["season_name"] = std::string(cal->season_name(c.season));
    j["week_day"] = c.week_day;
    j["week_day_name"] = std::string(cal->week_day_name(c.week_day));
    j["hour"] = c.hour;
    j["hour_name"] = std::string(cal->hour_name(c.hour));
    j["is_night"] = cal->is_night(c.hour);
    j["t"] = json_float(c.t);
    j["day_group"] = group ? nlohmann::ordered_json(*group) : nlohmann::ordered_json(nullptr);
    j["day_group_name"] =
        group ? nlohmann::ordered_json(group_name) : nlohmann::ordered_json(nullptr);
    j["date"] = cal->date_string(c);
    j["time_of_day_begin"] = c.time_of_day_begin;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << cal->date_string(c) << ", " << cal->time_string(c)
            << (cal->is_night(c.hour) ? " (night)" : "") << "\n";
  std::cout << "  year " << c.year << ", day " << c.day << " of " << region->game_time.days_per_year
            << " (0-based), season " << c.season << " " << cal->season_name(c.season)
            << ", week day " << c.week_day << " " << cal->week_day_name(c.week_day) << "\n";
  std::cout << "  hour " << c.hour << " " << cal->hour_name(c.hour) << ", t "
            << json_float(c.t).dump() << "\n";
  if (group) {
    std::cout << "  day group " << *group << " \"" << group_name << "\"\n";
  } else {
    std::cout << "  no day groups\n";
  }
  return 0;
}

CommandRegistrar reg{"time", "calendar at a server time: year, day, season, hour, t, day group",
                     [](CLI::App& app) -> Runner {
                       auto args = std::make_shared<TimeArgs>();
                       app.add_option("REGION", args->region,
                                      "client_portal.dat, region JSON, or 'builtin'")
                           ->required();
                       app.add_option("--time", args->time, "server time in seconds")->required();
                       app.add_flag("--json", args->json, "print one JSON object");
                       add_lenient_flag(app, args->lenient);
                       return [args] { return run_time(*args); };
                     }};

}  // namespace ACLIGHT_FILE_LOCAL
}  // namespace aclight::cli
