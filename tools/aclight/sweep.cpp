// `aclight sweep REGION (--group N | --day D [--year Y]) [--from T0 --to T1 --step S]
// (--json | --csv)`: one day's lighting, fog and sun angles as a table, one row per day fraction t
// (docs/sky.md "sweep"). Each row is the `sky --json` object of snapshot_at(region, {t, group})
// (LScape::UseTime: SkyDesc::GetLighting, the 0.2 minimum, SkyDesc::GetWorldFog as the device
// holds it) without its sky objects, plus the sun's heading and pitch (SkyDesc::GetLighting's
// lerped angles, sun_angles): the same names and the same numbers, for a client's regression tests.
#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "aclight/load_region.hpp"
#include "aclight/sky.hpp"
#include "command.hpp"
#include "moment.hpp"
#include "sky_json.hpp"

namespace aclight::cli {
inline namespace ACLIGHT_FILE_LOCAL {

// The most rows one sweep prints: a step of 1e-4 over the whole day (under a second of a 7620 s
// day). The table is built in memory and printed whole, so an error prints nothing on stdout.
constexpr std::int64_t kMaxSweepRows = 10001;
// T1 is the last row when it lies within this many steps of the grid (decimal steps such as 0.01
// are not exact in binary).
constexpr double kGridSlack = 1e-9;

struct SweepArgs {
  std::string region;
  std::string group, day, year;
  std::string from = "0", to = "1", step = "0.01";
  bool json = false, csv = false;
  bool lenient = false;
};

struct Grid {
  double from = 0.0, to = 0.0, step = 0.0;
  std::int64_t rows = 0;
  // Row i's day fraction: T0 + i·S in double, rounded to float once (the float sky --t reads).
  float t(std::int64_t i) const { return static_cast<float>(from + static_cast<double>(i) * step); }
};

Result<Grid> parse_grid(const SweepArgs& args) {
  const std::optional<double> from = parse_double(args.from);
  const std::optional<double> to = parse_double(args.to);
  const std::optional<double> step = parse_double(args.step);
  if (!from || *from < 0.0 || *from > 1.0) {
    return Error{ErrorCode::kParse, "--from: '" + args.from + "' is not a day fraction in [0, 1]"};
  }
  if (!to || *to < 0.0 || *to > 1.0) {
    return Error{ErrorCode::kParse, "--to: '" + args.to + "' is not a day fraction in [0, 1]"};
  }
  if (*to < *from) {
    return Error{ErrorCode::kParse, "--to " + args.to + " is before --from " + args.from};
  }
  if (!step || *step <= 0.0) {
    return Error{ErrorCode::kParse, "--step: '" + args.step + "' is not a number above 0"};
  }
  const double intervals = std::floor((*to - *from) / *step + kGridSlack);
  if (intervals + 1.0 > static_cast<double>(kMaxSweepRows)) {
    return Error{ErrorCode::kParse, "--step " + args.step + " from " + args.from + " to " +
                                        args.to + " gives more than " +
                                        std::to_string(kMaxSweepRows) + " rows"};
  }
  return Grid{*from, *to, *step, static_cast<std::int64_t>(intervals) + 1};
}

// A non-negative int32 argument; nullopt otherwise.
std::optional<std::int32_t> parse_index(const std::string& text, bool allow_negative = false) {
  const std::optional<double> v = parse_double(text);
  if (!v || *v != std::floor(*v) || *v > 2147483647.0 || *v < (allow_negative ? -2147483648.0 : 0))
    return std::nullopt;
  return static_cast<std::int32_t>(*v);
}

// One row: sky --json's object (snapshot_json) without "sky_objects", with "sun_heading" and
// "sun_pitch" in degrees.
nlohmann::ordered_json sweep_row(const AtmosphereSnapshot& s, SunAngles angles) {
  nlohmann::ordered_json row = snapshot_json(s, false, s.t, {});
  row.erase("sky_objects");
  row["sun_heading"] = angles.heading;
  row["sun_pitch"] = angles.pitch;
  return row;
}

// CSV columns from a row's JSON names: nested objects joined with '_' (fog_min), three-element
// arrays suffixed _r/_g/_b for colours and _x/_y/_z otherwise; strings quoted, null empty.
void flatten(const std::string& name, const nlohmann::ordered_json& v,
             std::vector<std::pair<std::string, std::string>>& out) {
  if (v.is_object()) {
    for (const auto& [k, e] : v.items()) flatten(name + "_" + k, e, out);
  } else if (v.is_array()) {
    const bool colour = name.find("color") != std::string::npos;
    static constexpr const char* kRgb[] = {"r", "g", "b"};
    static constexpr const char* kXyz[] = {"x", "y", "z"};
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string suffix = v.size() == 3 ? (colour ? kRgb : kXyz)[i] : std::to_string(i);
      flatten(name + "_" + suffix, v[i], out);
    }
  } else if (v.is_string()) {
    std::string q = "\"";
    for (char c : v.get<std::string>()) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    out.emplace_back(name, q + "\"");
  } else {
    out.emplace_back(name, v.is_null() ? std::string() : v.dump());
  }
}

std::vector<std::pair<std::string, std::string>> csv_cells(const nlohmann::ordered_json& row) {
  std::vector<std::pair<std::string, std::string>> cells;
  for (const auto& [k, v] : row.items()) flatten(k, v, cells);
  return cells;
}

int run_sweep(const SweepArgs& args) {
  Result<Grid> grid = parse_grid(args);
  if (!grid) return fail_usage(grid.error());
  std::optional<std::int32_t> group, day, year;
  if (!args.group.empty() && !(group = parse_index(args.group))) {
    return fail_usage("--group: '" + args.group + "' is not a day group index");
  }
  if (!args.day.empty() && !(day = parse_index(args.day))) {
    return fail_usage("--day: '" + args.day + "' is not a day of the year (0-based)");
  }
  if (!args.year.empty() && !(year = parse_index(args.year, true))) {
    return fail_usage("--year: '" + args.year + "' is not a year");
  }
  Result<Region> region = load_region_arg(args.region, args.lenient);
  if (!region) return fail(region.error());
  if (!region->sky || region->sky->day_groups.empty()) {
    return fail("region '" + region->name + "' has no day groups to sweep");
  }
  const SkyDesc& sky = *region->sky;
  if (day) {
    // The day group of that calendar day (SkyDesc::CalcPresentDayGroup, docs/sky.md "Day groups,
    // brackets, lerps"), as snapshot_at takes it from the calendar.
    const std::int32_t days = region->game_time.days_per_year;
    if (*day >= days) {
      return fail("--day " + args.day + ": region '" + region->name + "' has " +
                  std::to_string(days) + " days a year (0.." + std::to_string(days - 1) + ")");
    }
    if (!year) year = region->game_time.zero_year;
    group = present_day_group(*day, days, *year, sky.day_groups.size());
  }
  if (!group) return fail_usage("give --group N or --day D");  // CLI11 requires one already
  if (static_cast<std::size_t>(*group) >= sky.day_groups.size()) {
    return fail("day group " + args.group + " out of range (region has " +
                std::to_string(sky.day_groups.size()) + ")");
  }
  const DayGroup& dg = sky.day_groups[static_cast<std::size_t>(*group)];
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (std::int64_t i = 0; i < grid->rows; ++i) {
    Moment m;
    m.t = grid->t(i);
    m.group = *group;
    Result<AtmosphereSnapshot> snap = snapshot_at(*region, m);
    if (!snap) return fail(snap.error());
    if (day) {  // the calendar day the group came from, where sky --t shows day 0 of zero_year
      snap->year = *year;
      snap->day = *day;
    }
    rows.push_back(sweep_row(*snap, sun_angles(dg, *m.t)));
  }
  if (args.json) {
    nlohmann::ordered_json j;
    j["region"] = region->name;
    j["day_group"] = *group;
    j["day_group_name"] = dg.name;
    j["from"] = grid->from;
    j["to"] = grid->to;
    j["step"] = grid->step;
    j["rows"] = std::move(rows);
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::string text;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto cells = csv_cells(rows[r]);
    if (r == 0) {
      for (std::size_t c = 0; c < cells.size(); ++c) text += (c ? "," : "") + cells[c].first;
      text += "\n";
    }
    for (std::size_t c = 0; c < cells.size(); ++c) text += (c ? "," : "") + cells[c].second;
    text += "\n";
  }
  std::cout << text;
  return 0;
}

CommandRegistrar reg{
    "sweep", "one day's lighting, fog and sun angles as a table (JSON or CSV), one row per t",
    [](CLI::App& app) -> Runner {
      auto args = std::make_shared<SweepArgs>();
      app.add_option("REGION", args->region, "client_portal.dat, region JSON, or 'builtin'")
          ->required();
      CLI::Option_group* which = app.add_option_group("day", "which day (exactly one)");
      which->add_option("--group", args->group, "day group N");
      CLI::Option* day = which->add_option(
          "--day", args->day, "day of the year D (0-based, as `time` prints it): its day group");
      which->require_option(1);
      app.add_option("--year", args->year, "the year of --day (default: the zero year)")
          ->needs(day);
      app.add_option("--from", args->from, "first t, in [0, 1] (default 0)");
      app.add_option("--to", args->to, "last t, in [0, 1] (default 1)");
      app.add_option("--step", args->step, "t step, > 0 (default 0.01)");
      CLI::Option_group* format = app.add_option_group("format", "output (exactly one)");
      format->add_flag("--json", args->json, "one JSON object, its rows in \"rows\"");
      format->add_flag("--csv", args->csv, "CSV: a header line, then one line per t");
      format->require_option(1);
      add_lenient_flag(app, args->lenient);
      return [args] { return run_sweep(*args); };
    }};

}  // namespace ACLIGHT_FILE_LOCAL
}  // namespace aclight::cli
