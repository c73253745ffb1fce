// SkyClock: the per-frame driver of SmartBox::UseTime (docs/sky.md "SkyClock"; GameTime::UseTime,
// then LScape::UseTime with GameSky::UseTime, the tick / light-tick cadence, the 0.2 minimum, the
// environs blend, always-daylight and the object ambient).
#include <cmath>

#include "aclight/sky.hpp"
#include "sky/retail_math.hpp"

namespace aclight {

namespace {

// LScape::UseTime (docs/sky.md "SkyClock"): out = low8(trunc((double)c − (double)(int)(c − o)·T)),
// all four bytes.
Color8 blend_override(Color8 c, Color8 o, float transition) {
  const double t = transition;
  const auto byte = [t](std::uint8_t cv, std::uint8_t ov) {
    const int diff = static_cast<int>(cv) - static_cast<int>(ov);
    return detail::ftol_low8(static_cast<double>(cv) - static_cast<double>(diff) * t);
  };
  return Color8{byte(c.r, o.r), byte(c.g, o.g), byte(c.b, o.b), byte(c.a, o.a)};
}

// float(v − (v − o)·T), in double.
float blend_level(float v, float o, float transition) {
  return static_cast<float>(static_cast<double>(v) -
                            (static_cast<double>(v) - static_cast<double>(o)) *
                                static_cast<double>(transition));
}

}  // namespace

SkyClock::SkyClock(SkyClockOptions options) : options_(options) {
  // LScape::LScape (docs/sky.md "SkyClock"): LScape statics before any region: ambient 0.4f, sun
  // (1.2f, 0, 0.5f), colours 0 (BSS). Fog: the device's cached defaults (off, white,
  // 0..1000; docs/gpu.md "Fog").
  set_snapshot_lighting(
      snap_, 0.4f,
      LightingState{0.4f, Color8{0, 0, 0, 0}, Vec3{1.2f, 0.0f, 0.5f}, Color8{0, 0, 0, 0}});
  snap_.fog = FogState{false, 0.0f, 1000.0f, Color8{255, 255, 255, 255}};
  snap_.fog_on = false;
}

Status SkyClock::set_region(const Region& region) {
  ACLIGHT_TRY_ASSIGN(Calendar calendar, Calendar::make(region.game_time));
  region_ = region;
  clock_.emplace(std::move(calendar));
  next_tick_ = next_light_tick_ = 0.0;
  return {};
}

void SkyClock::clear_region() {
  region_.reset();
  clock_.reset();
}

void SkyClock::set_always_daylight(bool on) {
  always_daylight_ = on;
  // LScape::SetDay (docs/sky.md "SkyClock"): the next frame re-lights
  next_tick_ = next_light_tick_ = 0.0;
}

bool SkyClock::set_environs(int option) {
  if (option == 0) {
    clear_override();
    return true;
  }
  const std::optional<EnvironsOverride> values = environs_option(option);
  if (!values) return false;
  set_override(*values);
  return true;
}

void SkyClock::set_override(const EnvironsOverride& values) {
  override_enabled_ = true;
  override_ = values;
  transition_ = 0.0f;
}

void SkyClock::clear_override() {
  override_enabled_ = false;
  override_ = EnvironsOverride{};
  transition_ = 0.0f;
}

void SkyClock::change_cell(bool outdoor_or_seen_outside) {
  if (outdoor_or_seen_outside) {
    snap_.object_ambient_intensity = object_ambient_intensity(snap_.amb_bright, snap_.sun);
    snap_.object_ambient_color = snap_.amb_color_raw;
  } else {
    // CellManager::ChangePosition (docs/sky.md "SkyClock"): fixed white ambient at 0.2f
    snap_.object_ambient_intensity = 0.2f;
    snap_.object_ambient_color = Color8{255, 255, 255, 255};
  }
}

void SkyClock::set_time_zero_delta(double seconds) {
  time_zero_delta_ = seconds;
  if (clock_) clock_->force_next_event();  // GameSky::OnTimeAdjustment: time_of_next_event = 0
}

SkyClock::Update SkyClock::advance(double now) {
  // SmartBox::UseTime (docs/sky.md "SkyClock"): both GameTime::UseTime and LScape::UseTime need a
  // GameTime.
  if (!region_) return Update{false, false, snap_};
  // Timer::cur_time (docs/sky.md "Calendar: stateless and stateful"): time = cur_time +
  // clock_offset (always 0) + time_zero_start_delta.
  const CalendarTime& when = clock_->use_time(now + 0.0 + time_zero_delta_);
  snap_.year = when.year;
  snap_.day = when.day;
  // LScape::UseTime (docs/sky.md "SkyClock"): loaded_cell_id ≠ 0
  if (!landscape_loaded_) return Update{false, false, snap_};

  const SkyDesc* sky = region_->sky ? &*region_->sky : nullptr;
  const bool has_group = sky != nullptr && !sky->day_groups.empty();
  const float t = when.t;  // present_time_of_day
  // GameSky::UseTime (docs/gpu.md "Sky pass"), every frame: CalcDayGroup, then GetSky.
  if (has_group) {
    snap_.day_group = present_day_group(*sky, when, region_->game_time.days_per_year);
    const DayGroup& group = sky->day_groups[static_cast<std::size_t>(snap_.day_group)];
    snap_.day_group_name = group.name;
    snap_.sky_objects = sky_objects(group, t, options_.sky);
  }

  // LScape::UseTime (docs/sky.md "SkyClock"): the tick. Inferred as now >= next_tick ([inferred]).
  Update up{false, false, snap_};
  if (!(now >= next_tick_) && !options_.continuous_relighting) return up;
  up.ticked = true;
  // Without a SkyDesc retail dereferences null here; we keep the constructor defaults.
  next_tick_ = (sky ? sky->tick_size : 3.0) + now;
  // Item 3.3: the light tick, strict compare.
  if (now > next_light_tick_ || options_.continuous_relighting) {
    if (has_group) {
      light_tick(t);
      snap_.time = now;
      up.relit = true;
    }
    next_light_tick_ = (sky ? sky->light_tick_size : 3.0) + now;
  }
  fog_tick(t);  // item 3.4: every tick
  return up;
}

void SkyClock::light_tick(float t) {
  const DayGroup& group = region_->sky->day_groups[static_cast<std::size_t>(snap_.day_group)];
  const LightingState lit = interpolate_lighting(group, t, options_.sky);
  float level = lit.ambient_level;
  // Item 3.3.1.1: float compare, clamp before the override (an override below 0.2 survives).
  if (level < kMinAmbientLevel) level = kMinAmbientLevel;
  Color8 acol = lit.ambient_color;
  if (override_enabled_) {
    if (transition_ >= 1.0f) {
      level = override_.ambient_level;  // verbatim, the override's alpha byte kept
      acol = Color8::from_argb(override_.ambient_color);
    } else {
      acol = blend_override(acol, Color8::from_argb(override_.ambient_color), transition_);
      level = blend_level(level, override_.ambient_level, transition_);
      transition_ = static_cast<float>(transition_ + 0.04f);
    }
  }
  set_landscape_lighting(level, acol, lit.sun, lit.sun_color, lit.ambient_level, t);
}

// LScape::set_landscape_lighting (docs/sky.md "SkyClock").
void SkyClock::set_landscape_lighting(float level, Color8 acol, Vec3 sun, Color8 scol, float raw,
                                      float t) {
  LightingState state{level, acol, sun, scol};
  snap_.t = t;
  if (always_daylight_) {
    // Item 2: GetLighting(0.5) overwrites level, colour, sun and sun colour with noon values of the
    // present group, discarding any environs blend; then the minimum again.
    const DayGroup& group = region_->sky->day_groups[static_cast<std::size_t>(snap_.day_group)];
    state = interpolate_lighting(group, 0.5f, options_.sky);
    raw = state.ambient_level;
    if (state.ambient_level < kMinAmbientLevel) state.ambient_level = kMinAmbientLevel;
    snap_.t = 0.5f;
  }
  // Items 1, 3, 4: the globals, the world sun, and SetWorldAmbientLight(L + 0.2·|S|, A).
  set_snapshot_lighting(snap_, raw, state);
}

void SkyClock::fog_tick(float t) {
  // Item 3.4.1: SetFFFogUserDisabled(!m_fFogEnabled) makes FOGENABLE false.
  if (!fog_enabled_) {
    snap_.fog_on = false;
    return;
  }
  snap_.fog_on = true;  // SetFFFogEnable(true)
  const bool has_group = region_->sky && !region_->sky->day_groups.empty();
  std::optional<FogState> fog;
  if (has_group) {
    fog = interpolate_fog(region_->sky->day_groups[static_cast<std::size_t>(snap_.day_group)], t,
                          options_.sky);
  }
  if (!fog) {
    snap_.fog.enabled = false;  // item 3.4.2.3: range and colour stay as last set
    return;
  }
  if (override_enabled_) {
    if (transition_ >= 1.0f) {
      fog->min = override_.fog_min;
      fog->max = override_.fog_max;
      fog->color = Color8::from_argb(override_.fog_color);
    } else {
      fog->color = blend_override(fog->color, Color8::from_argb(override_.fog_color), transition_);
      fog->min = blend_level(fog->min, override_.fog_min, transition_);
      fog->max = blend_level(fog->max, override_.fog_max, transition_);
      // T advances again (LScape::UseTime, docs/sky.md "SkyClock")
      transition_ = static_cast<float>(transition_ + 0.04f);
    }
  }
  snap_.fog = *fog;
}

}  // namespace aclight
