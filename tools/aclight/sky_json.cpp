// JSON helpers for the sky subcommands (see sky_json.hpp).
#include "sky_json.hpp"

#include <cmath>
#include <cstdlib>

#include "aclight/json.hpp"
#include "aclight/load_region.hpp"
#include "sky_settings.hpp"

namespace aclight::cli {

nlohmann::ordered_json json_float(float value) {
  if (!std::isfinite(value)) return nullptr;
  // The shortest float decimal, parsed as a double, prints back (nlohmann's shortest double
  // form) as the same digits, and those digits read as a float give `value` again.
  return std::strtod(format_float_shortest(value).c_str(), nullptr);
}

nlohmann::ordered_json json_rgb(Color8 c) {
  return nlohmann::ordered_json::array({c.r, c.g, c.b});
}

nlohmann::ordered_json json_vec3(Vec3 v) {
  return nlohmann::ordered_json::array({json_float(v.x), json_float(v.y), json_float(v.z)});
}

nlohmann::ordered_json snapshot_json(const AtmosphereSnapshot& s, bool server_time, float sky_t,
                                     const SnapshotSettings& settings) {
  nlohmann::ordered_json j;
  j["t"] = json_float(s.t);
  if (server_time) j["time"] = s.time;
  j["year"] = s.year;
  j["day"] = s.day;
  j["day_group"] = s.day_group;
  j["day_group_name"] = s.day_group_name;
  j["ambient_level"] = json_float(s.amb_bright);
  j["ambient_level_raw"] = json_float(s.ambient_level_raw);
  j["ambient_color"] = json_rgb(s.amb_color_raw);
  j["ambient_color_premultiplied"] = json_vec3(s.ambient_color);
  j["sun"] = json_vec3(s.sun);
  j["dir_bright"] = json_float(s.dir_bright);
  j["sun_color"] = json_rgb(s.dir_color_raw);
  j["sun_color_premultiplied"] = json_vec3(s.sun_color);
  j["object_ambient_intensity"] = json_float(s.object_ambient_intensity);
  j["object_ambient_color"] = json_rgb(s.object_ambient_color);
  j["fog"] = {{"enabled", s.fog.enabled},
              {"min", json_float(s.fog.min)},
              {"max", json_float(s.fog.max)},
              {"color", json_rgb(s.fog.color)}};
  nlohmann::ordered_json objects = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < s.sky_objects.size(); ++i) {
    const SkyObjectState& o = s.sky_objects[i];
    objects.push_back(
        {{"index", i},
         {"gfx_id", o.gfx_id},
         {"visible", o.gfx_id != 0},
         {"pes_id", o.pes_id},
         {"heading", json_float(o.heading)},
         {"rotation", json_float(o.rotation)},
         {"tex_velocity", {json_float(o.tex_velocity.x), json_float(o.tex_velocity.y)}},
         {"transparent", json_float(o.transparent)},
         {"luminosity", json_float(o.luminosity)},
         {"max_bright", json_float(o.max_bright)},
         {"properties", o.properties}});
  }
  j["sky_objects"] = std::move(objects);
  j["sky_t"] = json_float(sky_t);
  j["settings"] = settings_json(settings);
  return j;
}

Result<Region> load_region_arg(const std::string& path_or_builtin, bool lenient) {
  if (path_or_builtin == "builtin") return builtin_region();
  return load_region(path_or_builtin, RegionJsonOptions{lenient});
}

}  // namespace aclight::cli
