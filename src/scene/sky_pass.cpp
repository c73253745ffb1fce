// GameSky on the CPU (docs/gpu.md "Sky pass"): CalcFrame, UseTime with
// CreateDeletePhysicsObjects and MakeObject, UpdatePosition, and the pass selection of Draw.
#include <cmath>

#include "aclight/scene_sky.hpp"

namespace aclight {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Frame::set_rotate: renormalised in double, stored as float.
Quaternion renormalised(const Quaternion& q) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  if (n == 0.0) return Quaternion{};
  return Quaternion{static_cast<float>(w / n), static_cast<float>(x / n), static_cast<float>(y / n),
                    static_cast<float>(z / n)};
}

double wrap01(double v) {
  const double f = v - std::floor(v);
  return f < 1.0 ? f : 0.0;
}

}  // namespace

Quaternion sky_orientation(float heading, float rotation) {
  Quaternion q;  // the identity frame
  if (heading != 0.0f) {
    // Frame::set_heading: dir = (sin h, cos h, 0); Frame::set_vector_heading then yaws by
    // θ = −fmod(450 − atan2(dir.y, dir.x)·180/π, 360) degrees (= −h mod 360) through
    // euler_set_rotate with zero pitch: q = (cos θ/2, 0, 0, sin θ/2) of the float half angle.
    const double h = static_cast<double>(heading) * kPi / 180.0;
    const double dx = std::sin(h), dy = std::cos(h);
    if (std::sqrt(dx * dx + dy * dy) >= 0.0002) {
      const double deg = -std::fmod(450.0 - std::atan2(dy, dx) * 180.0 / kPi, 360.0);
      const float half = static_cast<float>(deg * kPi / 180.0 * 0.5);
      q = renormalised(Quaternion{std::cos(half), 0.0f, 0.0f, std::sin(half)});
    }
  }
  if (rotation != 0.0f) {
    // Frame::grotate((0, −rotation·π/180, 0)): about world +Y, pre-multiplied (r ⊗ q).
    const float phi = static_cast<float>(-static_cast<double>(rotation) * kPi / 180.0);
    if (std::fabs(phi) >= 0.0002f) {
      const float half = std::fabs(phi) * 0.5f;
      const Quaternion r{std::cos(half), 0.0f, std::sin(half) * (phi < 0.0f ? -1.0f : 1.0f), 0.0f};
      q = renormalised(quaternion_multiply(r, q));
    }
  }
  return q;
}

Uv SkyObjectInstance::uv_offset(double now) const {
  const double dt = now - created_at;
  return Uv{static_cast<float>(wrap01(static_cast<double>(tex_velocity.x) * dt)),
            static_cast<float>(wrap01(static_cast<double>(tex_velocity.y) * dt))};
}

void GameSkyObjects::use_time(std::span<const SkyObjectState> positions, bool weather_enabled,
                              double now) {
  // CreateDeletePhysicsObjects.
  const bool weather_changed = weather_enabled_.has_value() && *weather_enabled_ != weather_enabled;
  weather_enabled_ = weather_enabled;
  objects_.resize(positions.size());
  property_array_.resize(positions.size(), 0);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const SkyObjectState& p = positions[i];
    std::optional<SkyObjectInstance>& o = objects_[i];
    if (o && o->gfx_id == p.gfx_id && property_array_[i] == p.properties &&
        !(weather_changed && (p.properties & kSkyWeather) != 0)) {
      continue;
    }
    o.reset();
    property_array_[i] = p.properties;
    // MakeObject: nothing for id 0, nor for a weather object while weather is off.
    if (p.gfx_id == 0 || ((p.properties & kSkyWeather) != 0 && !weather_enabled)) continue;
    SkyObjectInstance made;
    made.index = i;
    made.gfx_id = p.gfx_id;
    made.properties = p.properties;
    if (p.tex_velocity.x != 0.0f || p.tex_velocity.y != 0.0f) made.tex_velocity = p.tex_velocity;
    made.created_at = now;
    o = made;
  }
  // The frame and the sticky values of each live object.
  for (std::size_t i = 0; i < positions.size(); ++i) {
    std::optional<SkyObjectInstance>& o = objects_[i];
    if (!o) continue;
    const SkyObjectState& p = positions[i];
    Frame f;
    // Weather objects copy sky_obj[0]'s origin (index 0, not i: a retail slip that
    // UpdatePosition masks by re-placing them).
    if ((p.properties & kSkyWeather) != 0 && objects_[0]) f.origin = objects_[0]->frame.origin;
    f.orientation = sky_orientation(p.heading, p.rotation);
    o->frame = f;
    if (p.luminosity > 0.0f) o->luminosity = static_cast<float>(p.luminosity * 0.01f);
    if (p.max_bright > 0.0f) o->diffuse = static_cast<float>(p.max_bright * 0.01f);
    if (p.transparent >= 0.0f) o->translucency = static_cast<float>(p.transparent * 0.01f);
  }
}

void GameSkyObjects::update_position(Vec3 viewer, std::uint32_t viewer_cell_id) {
  for (std::optional<SkyObjectInstance>& o : objects_) {
    if (!o) continue;
    if ((o->properties & kSkyWeather) != 0) {
      o->frame.origin = viewer;
      if ((o->properties & kSkyWeatherKeepZ) == 0) o->frame.origin.z = kSkyWeatherZ;
    }
    o->cell_id = viewer_cell_id;
  }
}

SkyPass GameSkyObjects::pass(bool after, const SkyPassContext& c) const {
  SkyPass out;
  // The weather pass runs only outdoors (and LScape::draw calls it only with weather on).
  if (after && (!c.outdoors || !c.weather_enabled)) return out;
  out.drawn = true;
  // Fog on the sky only under an environs override (SetFFFogEnable keeps its gates).
  out.state.fog_enable = c.override_enabled && !c.fog_user_disabled && !c.fog_system_disabled;
  for (const std::optional<SkyObjectInstance>& o : objects_) {
    if (!o) continue;
    const std::uint32_t p = o->properties;
    if (after) {
      if ((p & kSkyAfterPass) != 0) out.objects.push_back(&*o);  // after_sky_cell
      continue;
    }
    if ((p & kSkyAfterPass) != 0) continue;
    if (!c.weather_enabled && (p & kSkyWeather) != 0) continue;
    if (c.override_enabled && out.state.fog_enable && (p & kSkyOverrideHide) != 0) continue;
    out.objects.push_back(&*o);
  }
  return out;
}

}  // namespace aclight
