// snapshot_at: what one light tick at a given moment produces (LScape::UseTime, docs/sky.md
// "SkyClock": GetLighting, then the 0.2 minimum; no environs override), with the fog and sky
// objects of that moment. The shared entry point of the CLI, the renderer and the C API.
#include <cmath>
#include <cstdio>
#include <string>

#include "aclight/sky.hpp"
#include "common/colour.hpp"

namespace aclight {

namespace {}  // namespace

void set_snapshot_lighting(AtmosphereSnapshot& s, float ambient_level_raw,
                           const LightingState& lighting) {
  s.ambient_level_raw = ambient_level_raw;
  s.amb_bright = lighting.ambient_level;
  s.amb_color_raw = lighting.ambient_color;
  s.ambient_color = detail::scale_color(lighting.ambient_color, lighting.ambient_level);
  s.sun = lighting.sun;
  // |S| as retail recovers it (LScape::set_landscape_lighting, docs/sky.md "SkyClock"): sqrt(z² +
  // y² + x²) in double, stored as float.
  const double x = lighting.sun.x, y = lighting.sun.y, z = lighting.sun.z;
  s.dir_bright = static_cast<float>(std::sqrt(z * z + y * y + x * x));
  s.dir_color_raw = lighting.sun_color;
  s.sun_color = detail::scale_color(lighting.sun_color, s.dir_bright);
  s.object_ambient_intensity = object_ambient_intensity(lighting.ambient_level, lighting.sun);
  s.object_ambient_color = lighting.ambient_color;
}

Result<AtmosphereSnapshot> snapshot_at(const Region& region, const Moment& moment,
                                       const SkyOptions& options) {
  if (!region.sky) {
    return Error{
        ErrorCode::kBadValue, "region '" + region.name + "' has no SkyDesc (parts_mask 0x" + [&] {
          char buf[16];
          std::snprintf(buf, sizeof buf, "%X", region.parts_mask);
          return std::string(buf);
        }() + " lacks 0x10)"};
  }
  const SkyDesc& sky = *region.sky;
  if (sky.day_groups.empty()) {
    return Error{ErrorCode::kBadValue, "region '" + region.name + "' has no day groups"};
  }
  if (!moment.server_seconds && !moment.t) {
    return Error{ErrorCode::kBadValue, "a moment needs server seconds or a day fraction t"};
  }
  AtmosphereSnapshot s;
  float t = 0.0f;
  if (moment.server_seconds) {
    if (!std::isfinite(*moment.server_seconds)) {
      return Error{ErrorCode::kBadValue, "server time must be finite"};
    }
    if (!calendar_usable(region.game_time)) {
      return Error{
          ErrorCode::kBadValue,
          "region '" + region.name + "': game_time needs day_length > 0 and days_per_year > 0"};
    }
    const CalendarTime when = calendar_at(region.game_time, *moment.server_seconds);
    s.time = *moment.server_seconds;
    s.year = when.year;
    s.day = when.day;
    t = when.t;
  } else {
    s.year = region.game_time.zero_year;  // day 0 of the zero year
    s.day = 0;
  }
  if (moment.t) {
    if (!std::isfinite(*moment.t)) return Error{ErrorCode::kBadValue, "t must be finite"};
    t = *moment.t;
  }
  if (moment.group) {
    if (*moment.group < 0 || static_cast<std::size_t>(*moment.group) >= sky.day_groups.size()) {
      return Error{ErrorCode::kBadIndex, "day group " + std::to_string(*moment.group) +
                                             " out of range (region has " +
                                             std::to_string(sky.day_groups.size()) + ")"};
    }
    s.day_group = *moment.group;
  } else {
    s.day_group =
        present_day_group(s.day, region.game_time.days_per_year, s.year, sky.day_groups.size());
  }
  const DayGroup& group = sky.day_groups[static_cast<std::size_t>(s.day_group)];
  s.day_group_name = group.name;
  s.t = t;

  LightingState lighting = interpolate_lighting(group, t, options);
  const float raw = lighting.ambient_level;
  if (lighting.ambient_level < kMinAmbientLevel) lighting.ambient_level = kMinAmbientLevel;
  set_snapshot_lighting(s, raw, lighting);

  // LScape::UseTime calls SetFFFogEnable(true) on every tick with the player's fog option on, and
  // keeps the last range and colour where the keyframes define none (docs/sky.md "snapshot_at").
  s.fog = held_fog(group, t, options);
  s.fog_on = true;
  s.sky_objects = sky_objects(group, t, options);
  return s;
}

}  // namespace aclight
