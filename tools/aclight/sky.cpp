// `aclight sky REGION (--time S | --t F) [--group N] [--environs N] [--always-daylight]
// [--enclosed-cell] [--json]`: the atmosphere snapshot one light tick produces at that moment
// (minimum ambient applied; SkyDesc, docs/sky.md "Day groups, brackets, lerps", LScape::UseTime,
// docs/sky.md "SkyClock", "snapshot_at"): lighting, fog and sky objects, under the settings.
#include "aclight/sky.hpp"

#include <cstdio>
#include <iostream>
#include <memory>

#include "aclight/load_region.hpp"
#include "aclight/record_id.hpp"
#include "command.hpp"
#include "moment.hpp"
#include "sky_json.hpp"
#include "sky_settings.hpp"

namespace aclight::cli {
inline namespace ACLIGHT_FILE_LOCAL {

struct SkyArgs {
  std::string region;
  MomentArgs moment;
  SettingsArgs settings;
  bool json = false;
  bool lenient = false;
};

std::string rgb_text(Color8 c) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%u, %u, %u)", c.r, c.g, c.b);
  return buf;
}

std::string f(float v) {
  return json_float(v).dump();
}

int run_sky(const SkyArgs& args) {
  Result<Moment> moment = to_moment(args.moment);
  if (!moment) return fail_usage(moment.error());
  Result<SnapshotSettings> settings = to_settings(args.settings);
  if (!settings) return fail_usage(settings.error());
  Result<Region> region = load_region_arg(args.region, args.lenient);
  if (!region) return fail(region.error());
  Result<AtmosphereSnapshot> snap = snapshot_at(*region, *moment, *settings);
  if (!snap) return fail(snap.error());
  const AtmosphereSnapshot& s = *snap;
  const bool server_time = moment->server_seconds.has_value();
  // The day fraction of the fog and the sky objects: the moment's, also under always-daylight
  // (whose lighting is noon's).
  float sky_t = s.t;
  if (settings->always_daylight) {
    Result<AtmosphereSnapshot> real = snapshot_at(*region, *moment);
    if (!real) return fail(real.error());
    sky_t = real->t;
  }
  if (args.json) {
    std::cout << snapshot_json(s, server_time, sky_t, *settings).dump(2) << "\n";
    return 0;
  }
  std::cout << "t " << f(s.t);
  if (server_time) std::cout << ", time " << nlohmann::json(s.time).dump();
  std::cout << ", year " << s.year << ", day " << s.day << ", day group " << s.day_group << " \""
            << s.day_group_name << "\"\n";
  if (settings->environs != 0) std::cout << "  environs " << settings->environs << " (settled)\n";
  if (settings->always_daylight) {
    std::cout << "  always daylight: lighting from t 0.5; fog and sky objects at t " << f(sky_t)
              << "\n";
  }
  std::cout << "  ambient level " << f(s.amb_bright) << " (raw " << f(s.ambient_level_raw)
            << "), colour " << rgb_text(s.amb_color_raw) << "\n";
  std::cout << "  sun (" << f(s.sun.x) << ", " << f(s.sun.y) << ", " << f(s.sun.z) << "), |sun| "
            << f(s.dir_bright) << ", colour " << rgb_text(s.dir_color_raw) << "\n";
  std::cout << "  object ambient " << f(s.object_ambient_intensity) << ", colour "
            << rgb_text(s.object_ambient_color)
            << (settings->enclosed_cell ? " (enclosed cell)" : "") << "\n";
  if (s.fog.enabled) {
    std::cout << "  fog " << f(s.fog.min) << " .. " << f(s.fog.max) << ", colour "
              << rgb_text(s.fog.color) << "\n";
  } else {
    std::cout << "  fog: not defined by the keyframes at this moment\n";
  }
  std::cout << "  sky objects:\n";
  for (std::size_t i = 0; i < s.sky_objects.size(); ++i) {
    const SkyObjectState& o = s.sky_objects[i];
    char buf[160];
    std::snprintf(buf, sizeof buf, "    [%zu] gfx %s %-7s rotation %s heading %s\n", i,
                  format_record_id(o.gfx_id).c_str(), o.gfx_id ? "visible" : "hidden",
                  f(o.rotation).c_str(), f(o.heading).c_str());
    std::cout << buf;
  }
  return 0;
}

CommandRegistrar reg{"sky", "the atmosphere snapshot at a moment (lighting, fog, sky objects)",
                     [](CLI::App& app) -> Runner {
                       auto args = std::make_shared<SkyArgs>();
                       app.add_option("REGION", args->region,
                                      "client_portal.dat, region JSON, or 'builtin'")
                           ->required();
                       add_moment_options(app, args->moment);
                       add_settings_options(app, args->settings);
                       app.add_flag("--json", args->json, "print one JSON object");
                       add_lenient_flag(app, args->lenient);
                       return [args] { return run_sky(*args); };
                     }};

}  // namespace ACLIGHT_FILE_LOCAL
}  // namespace aclight::cli
