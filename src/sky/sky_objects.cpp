// SkyDesc::GetSky (docs/gpu.md "Sky pass"; the keyframe bracket of docs/sky.md "Day groups,
// brackets, lerps").
#include "aclight/sky.hpp"

namespace aclight {

namespace {

const SkyObjectReplace* find_replace(const SkyTimeOfDay& key, std::uint32_t object_index) {
  for (const SkyObjectReplace& r : key.sky_obj_replace) {
    if (r.object_index == object_index) return &r;  // same object pointer
  }
  return nullptr;
}

float lerp_percent(float from, float to, double r) {
  return static_cast<float>((static_cast<double>(to) - static_cast<double>(from)) * r +
                            static_cast<double>(from));
}

}  // namespace

std::vector<SkyObjectState> sky_objects(const DayGroup& group, float t, const SkyOptions& options) {
  // Item 1: exactly one entry per sky object; item 2 writes every field of each.
  std::vector<SkyObjectState> out(group.sky_objects.size());
  const double t_d = t;
  for (std::size_t i = 0; i < group.sky_objects.size(); ++i) {
    const SkyObject& o = group.sky_objects[i];
    SkyObjectState& p = out[i];
    const bool fixed = o.begin_time == o.end_time;
    // Item 2.1: strict window, no midnight wrap.
    const bool visible =
        fixed || (t_d > static_cast<double>(o.begin_time) && t_d < static_cast<double>(o.end_time));
    p.gfx_id = visible ? o.default_gfx_object_id : 0;
    p.pes_id = o.default_pes_object_id;
    p.properties = o.properties;
    p.heading = 0.0f;
    // Item 2.5: multiply, divide, add, in double; extrapolates outside the window.
    if (fixed) {
      p.rotation = o.begin_angle;
    } else {
      p.rotation = static_cast<float>(
          ((static_cast<double>(o.end_angle) - static_cast<double>(o.begin_angle)) *
           (t_d - static_cast<double>(o.begin_time))) /
              (static_cast<double>(o.end_time) - static_cast<double>(o.begin_time)) +
          static_cast<double>(o.begin_angle));
    }
    p.tex_velocity = Vec3{o.tex_velocity_x, o.tex_velocity_y, 0.0f};
    p.luminosity = p.max_bright = p.transparent = -1.0f;
  }

  // Item 3: the replaces of the previous keyframe, lerps only with a matching next entry.
  const std::optional<Bracket> br = bracket(group, t, options);
  if (!br) return out;
  const SkyTimeOfDay& prev = group.sky_times[br->before];
  const SkyTimeOfDay& next = group.sky_times[br->after];
  const double r = br->ratio;
  for (const SkyObjectReplace& rep : prev.sky_obj_replace) {
    // Retail resolves object_index without a bounds check; an index past the list is skipped.
    if (rep.object_index >= out.size()) continue;
    SkyObjectState& p = out[rep.object_index];
    if (rep.gfx_obj_id != 0) p.gfx_id = rep.gfx_obj_id;  // overrides the visibility window
    if (rep.rotate != 0.0f) p.heading = rep.rotate;      // from prev only, not interpolated
    if (rep.luminosity > 0.0f || rep.max_bright > 0.0f || rep.transparent >= 0.0f) {
      const SkyObjectReplace* n = find_replace(next, rep.object_index);
      if (n == nullptr) continue;  // nothing written: the values stay −1
      if (rep.luminosity > 0.0f && n->luminosity > 0.0f) {
        p.luminosity = lerp_percent(rep.luminosity, n->luminosity, r);
      }
      if (rep.max_bright > 0.0f && n->max_bright > 0.0f) {
        p.max_bright = lerp_percent(rep.max_bright, n->max_bright, r);
      }
      if (rep.transparent >= 0.0f && n->transparent >= 0.0f) {
        p.transparent = lerp_percent(rep.transparent, n->transparent, r);
      }
    }
  }
  return out;
}

}  // namespace aclight
