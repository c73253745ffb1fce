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

// Parses a finite number, the whole string; nullopt otherwise.
std::optional<double> parse_double(const std::string& text);
std::optional<float> parse_float(const std::string& text);

}  // namespace aclight::cli
