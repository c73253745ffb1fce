// Shared --time / --t / --group handling (see moment.hpp).
#include "moment.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "command.hpp"

namespace aclight::cli {

int fail_usage(const Error& error) {
  (void)fail(error);
  return 2;
}

int fail_usage(const std::string& message) {
  (void)fail(message);
  return 2;
}

void add_moment_options(CLI::App& app, MomentArgs& args) {
  CLI::Option_group* when = app.add_option_group("moment", "when to evaluate (exactly one)");
  when->add_option("--time", args.time,
                   "server time in seconds, within +-1e12 (through the calendar)");
  when->add_option("--t", args.t, "day fraction t in [0, 1]");
  when->require_option(1);
  app.add_option("--group", args.group, "force day group N (default: the calendar's)");
}

std::optional<double> parse_double(const std::string& text) {
  if (text.empty()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<float> parse_float(const std::string& text) {
  if (text.empty()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const float v = std::strtof(text.c_str(), &end);  // decimal → float in one rounding
  if (end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

Result<float> parse_day_fraction(const std::string& text, const std::string& option) {
  const std::optional<float> v = parse_float(text);
  if (!v) return Error{ErrorCode::kParse, option + ": '" + text + "' is not a finite number"};
  // SkyDesc::GetLighting brackets t among keyframes in [0, 1] (docs/sky.md "Day groups,
  // brackets, lerps"); outside it the lerp extrapolates and colour bytes wrap.
  if (!(*v >= 0.0f && *v <= 1.0f)) {
    return Error{ErrorCode::kBadValue,
                 option + ": " + text + " is outside the day fraction range [0, 1]"};
  }
  return *v;
}

Result<double> parse_server_time(const std::string& text, const std::string& option) {
  const std::optional<double> v = parse_double(text);
  if (!v) return Error{ErrorCode::kParse, option + ": '" + text + "' is not a finite number"};
  if (!(std::fabs(*v) <= kMaxServerSeconds)) {
    return Error{ErrorCode::kBadValue,
                 option + ": " + text + " is outside the server time range [-1e12, 1e12] seconds"};
  }
  return *v;
}

void add_lenient_flag(CLI::App& app, bool& lenient) {
  app.add_flag("--lenient", lenient,
               "region JSON: missing keys take their defaults, unknown keys are ignored");
}

Result<Moment> to_moment(const MomentArgs& args) {
  Moment m;
  if (!args.time.empty()) {
    ACLIGHT_TRY_ASSIGN(m.server_seconds, parse_server_time(args.time));
  }
  if (!args.t.empty()) {
    ACLIGHT_TRY_ASSIGN(m.t, parse_day_fraction(args.t));
  }
  if (!m.server_seconds && !m.t) return Error{ErrorCode::kParse, "give --time S or --t F"};
  if (!args.group.empty()) {
    char* end = nullptr;
    errno = 0;
    const long g = std::strtol(args.group.c_str(), &end, 10);
    if (end != args.group.c_str() + args.group.size() || errno != 0 || g < 0 || g > 0x7FFFFFFF) {
      return Error{ErrorCode::kParse, "--group: '" + args.group + "' is not a day group index"};
    }
    m.group = static_cast<int>(g);
  }
  return m;
}

}  // namespace aclight::cli
