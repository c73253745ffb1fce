// The moment options shared by `sky`, `light`, `render` and friends (docs/sky.md "Command line"):
// --time SECONDS (server time, through the calendar) or --t FRACTION (day fraction), exactly one
// of them, and --group N to force a day group.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "aclight/result.hpp"
#include "aclight/sky.hpp"

namespace aclight::cli {

struct MomentArgs {
  std::string time;   // --time, as typed (parsed exactly by to_moment)
  std::string t;      // --t
  std::string group;  // --group
};

// Adds --time S, --t F (exactly one required; a CLI usage error otherwise) and --group N.
void add_moment_options(CLI::App& app, MomentArgs& args);

// Parses the arguments: --time as a double, --t as a float (correctly rounded from the decimal,
// not via double), --group as a non-negative int. Errors name the option.
Result<Moment> to_moment(const MomentArgs& args);

// Bad arguments are usage errors: "aclight: <message>" on stderr, exit code 2 (command.hpp).
int fail_usage(const Error& error);
int fail_usage(const std::string& message);

// The largest |server time| the CLI accepts, in seconds (docs/sky.md "Command line"): about 31,700
// Earth years, 364,000 Dereth years, so the calendar's year stays far inside its 32-bit integer
// and a double still resolves the time to 0.00013 s (GameTime::CalcDayBegin).
inline constexpr double kMaxServerSeconds = 1e12;

// --t: a finite number in [0, 1] (the day fraction the keyframes cover); --time: a finite number
// with |S| <= kMaxServerSeconds. Errors name the option and the range (usage errors).
Result<float> parse_day_fraction(const std::string& text, const std::string& option = "--t");
Result<double> parse_server_time(const std::string& text, const std::string& option = "--time");

// Adds --lenient (region JSON: missing keys take defaults, unknown keys are ignored; json.hpp
// RegionJsonOptions) to a subcommand that reads REGION.
void add_lenient_flag(CLI::App& app, bool& lenient);

// Parses a finite number, the whole string; nullopt otherwise.
std::optional<double> parse_double(const std::string& text);
std::optional<float> parse_float(const std::string& text);

}  // namespace aclight::cli
