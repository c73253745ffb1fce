// JSON output of sky values for the CLI (docs/sky.md "Command line"): floats in shortest
// round-trip form (they read back to the same float), colours as [r, g, b] bytes.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "aclight/calendar.hpp"
#include "aclight/region.hpp"
#include "aclight/sky.hpp"
#include "aclight/types.hpp"

namespace aclight::cli {

// A float as the JSON number whose shortest decimal reads back to the same float (non-finite
// values, which JSON cannot hold, become null).
nlohmann::ordered_json json_float(float value);
nlohmann::ordered_json json_rgb(Color8 c);
nlohmann::ordered_json json_vec3(Vec3 v);

// The `sky --json` object: t, time (the server seconds used, only when `server_time`: absent for a
// day fraction alone), year, day, day_group, day_group_name, ambient_level, ambient_level_raw,
// ambient_color, sun, sun_color, fog, sky_objects, and extras; then sky_t (the day fraction of the
// fog and sky objects) and the settings it was taken under.
nlohmann::ordered_json snapshot_json(const AtmosphereSnapshot& s, bool server_time, float sky_t,
                                     const SnapshotSettings& settings);

// REGION argument (docs/dat.md "Records"): "builtin", a region JSON path, or a
// client_portal.dat path.
Result<Region> load_region_arg(const std::string& path_or_builtin, bool lenient = false);

}  // namespace aclight::cli
