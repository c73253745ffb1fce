// Sky evaluation exactly as retail (SkyDesc, LScape, GameSky, docs/sky.md "Day groups, brackets,
// lerps", "SkyClock"; docs/gpu.md "Sky pass"): day-group choice, keyframe bracketing and
// interpolation with the retail quirks, fog, sky objects, and SkyClock, the stateful relight driver
// whose output is one AtmosphereSnapshot per relight.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "aclight/calendar.hpp"
#include "aclight/export.hpp"
#include "aclight/lighting.hpp"
#include "aclight/region.hpp"
#include "aclight/result.hpp"
#include "aclight/types.hpp"

namespace aclight {

struct FogState {
  bool enabled = false;  // whether both bracketing keyframes enable fog at this moment
  float min = 0.0f;      // FOGSTART, world units
  float max = 0.0f;      // FOGEND
  Color8 color{255, 255, 255, 255};
  friend bool operator==(const FogState&, const FogState&) = default;
};

// CelestialPosition (SkyDesc::GetSky, docs/gpu.md "Sky pass"): one per sky object of the day group.
struct SkyObjectState {
  std::uint32_t gfx_id = 0;  // 0: not visible
  std::uint32_t pes_id = 0;
  float heading = 0.0f;   // degrees, from the prev keyframe's replace
  float rotation = 0.0f;  // degrees, the arc angle
  Vec3 tex_velocity{};
  float transparent = -1.0f;  // percent, -1 = not specified
  float luminosity = -1.0f;
  float max_bright = -1.0f;
  std::uint32_t properties = 0;
  friend bool operator==(const SkyObjectState&, const SkyObjectState&) = default;
};

// What a frame uses, produced by each relight (docs/architecture.md "Public headers"). amb_bright
// is exposed unmultiplied; colours are given raw (bytes) and pre-multiplied.
struct AtmosphereSnapshot {
  double time = 0.0;  // server seconds of the relight (0 when evaluated from a day fraction)
  float t = 0.0f;     // day fraction used for lighting (0.5 under always-daylight)
  int year = 0;
  int day = 0;  // 0-based day of the year
  int day_group = 0;
  std::string day_group_name;

  float ambient_level_raw = 0.0f;  // interpolated amb_bright, before the 0.2 minimum
  float amb_bright = 0.0f;  // the ambient level the relight uses (min applied, override blended)
  Color8 amb_color_raw;     // ambient colour bytes, not pre-multiplied
  Vec3 ambient_color;       // amb_color_raw / 255 * amb_bright

  float dir_bright = 0.0f;  // |sun|
  Vec3 sun;                 // toward the light, length dir_bright
  Color8 dir_color_raw;     // sun colour bytes
  Vec3 sun_color;           // dir_color_raw / 255 * dir_bright

  float object_ambient_intensity = 0.0f;  // L + 0.2·|S| outdoors, 0.2 in enclosed cells
  Color8 object_ambient_color{255, 255, 255, 255};

  FogState fog;
  // FOGENABLE as the device would have it (LScape::UseTime, docs/sky.md "SkyClock"; docs/gpu.md
  // "Fog"): on once a tick ran with the user's fog option on, even when `fog.enabled` is false
  // (retail keeps the last range).
  bool fog_on = false;
  std::vector<SkyObjectState> sky_objects;

  // The input of make_frame_lighting.
  LightingState lighting() const {
    return LightingState{amb_bright, amb_color_raw, sun, dir_color_raw};
  }
};

// ---------------------------------------------------------------------------------------------
// Options. Every field defaults to retail behaviour; each `true` is a NON-RETAIL choice a user
// makes knowingly (docs/sky.md).
struct SkyOptions {
  bool clamped_ratio = false;  // NON-RETAIL: clamp the bracket ratio to [0, 1] (no extrapolation)
  bool shortest_arc_heading = false;  // NON-RETAIL: lerp dir_heading along the shorter arc
  bool float_color_lerp = false;      // NON-RETAIL: colour lerp rounded to nearest and clamped to
                                      // [0, 255] instead of truncated and wrapped mod 256
};

// ---------------------------------------------------------------------------------------------
// Day group (SkyDesc::CalcPresentDayGroup, docs/sky.md "Day groups, brackets, lerps").

// x = (uint32)(1782775218·(d + P·Y) − 1967253934), 32-bit wrapping.
ACLIGHT_API std::uint32_t day_group_hash(std::int32_t day, std::int32_t days_per_year,
                                         std::int32_t year);
// g = (x·num_groups) >> 32 (exact form of floor(x·2⁻³²·n)); 0 when g >= num_groups or n == 0.
ACLIGHT_API int present_day_group(std::int32_t day, std::int32_t days_per_year, std::int32_t year,
                                  std::size_t num_groups);
ACLIGHT_API int present_day_group(const SkyDesc& sky, const CalendarTime& when,
                                  std::int32_t days_per_year);

// ---------------------------------------------------------------------------------------------
// Keyframe bracketing (DayGroup::GetTimeOfDay, docs/sky.md "Day groups, brackets, lerps").
struct Bracket {
  std::size_t before = 0;  // index into DayGroup::sky_times
  std::size_t after = 0;   // keys[0] from the last (or only) key
  float ratio = 0.0f;      // not clamped (negative before key 0; inf/NaN if last.begin == 1)
};
// nullopt when the group has no keyframes (retail returns 0).
ACLIGHT_API std::optional<Bracket> bracket(const DayGroup& group, float t,
                                           const SkyOptions& options = {});

// Per-byte colour lerp of SkyDesc::GetLighting (docs/sky.md "Day groups, brackets, lerps"):
// low8(trunc((A − B)·r + B)) for R, G, B; alpha 0xFF.
ACLIGHT_API Color8 lerp_color(Color8 before, Color8 after, float ratio,
                              const SkyOptions& options = {});

// ---------------------------------------------------------------------------------------------
// Lighting (SkyDesc::GetLighting, docs/sky.md "Day groups, brackets, lerps"): ambient level and
// colour, sun vector (length dir_bright) and colour. No keyframes: ambient 0.3f, colours
// 0xFFFFFFFF, sun (0.5f, 0, 0.8f).
ACLIGHT_API LightingState interpolate_lighting(const DayGroup& group, float t,
                                               const SkyOptions& options = {});

// The lerped sun angles in degrees (SkyDesc::GetLighting, docs/sky.md "Day groups, brackets,
// lerps", before the radian conversion): what GetLighting feeds to sin/cos. Defaults (no keyframes)
// are those of the fallback vector (0.5, 0, 0.8): heading 90, pitch atan2(0.8, 0.5).
struct SunAngles {
  double heading = 0.0;  // compass degrees, not wrapped
  double pitch = 0.0;    // degrees above the horizon
};
ACLIGHT_API SunAngles sun_angles(const DayGroup& group, float t, const SkyOptions& options = {});

// Fog (SkyDesc::GetWorldFog, docs/gpu.md "Fog"): nullopt unless both bracketing keyframes have
// world_fog != 0.
ACLIGHT_API std::optional<FogState> interpolate_fog(const DayGroup& group, float t,
                                                    const SkyOptions& options = {});
// The fog the device holds at t when the player has been outdoors since before t (LScape::UseTime
// leaves it when GetWorldFog fails; docs/sky.md "snapshot_at"): interpolate_fog where the keyframes
// define it; otherwise (`enabled` false) the range and colour of the end keyframe of the last
// earlier bracket that defines fog, walking back over midnight within the same group (the last tick
// in that bracket, less its final step); the device's cached defaults (white, 0..1000) when no
// bracket of the group defines fog.
ACLIGHT_API FogState held_fog(const DayGroup& group, float t, const SkyOptions& options = {});

// Sky objects (SkyDesc::GetSky, docs/gpu.md "Sky pass"): one CelestialPosition per sky object of
// the group, with the window, the arc rotation and the replaces of the previous keyframe (lerps
// need the next keyframe too).
ACLIGHT_API std::vector<SkyObjectState> sky_objects(const DayGroup& group, float t,
                                                    const SkyOptions& options = {});

// The object ambient intensity of LScape::set_landscape_lighting, CellManager::ChangePosition
// (docs/sky.md "SkyClock"): float(sqrt(z² + y² + x²)·0.2 + level).
ACLIGHT_API float object_ambient_intensity(float ambient_level, Vec3 sun);

// Retail LScape minimum ambient level LSCAPE_LIGHT_MINIMUM (LScape::LScape, docs/sky.md
// "SkyClock").
inline constexpr float kMinAmbientLevel = 0.2f;

// ---------------------------------------------------------------------------------------------
// The shared evaluation entry point (CLI `sky`/`light`, render, C API).
struct Moment {
  std::optional<double> server_seconds;
  std::optional<float> t;
  std::optional<int> group;
};

// What a light tick at that moment produces: min ambient applied, no override. With t and no
// group, the day group comes from day 0 of the region's zero year; with server_seconds, from the
// calendar. With both, the calendar comes from server_seconds and the day fraction from t.
// Errors: no SkyDesc, no day groups, group out of range, an unusable calendar, neither time given.
ACLIGHT_API Result<AtmosphereSnapshot> snapshot_at(const Region& region, const Moment& moment,
                                                   const SkyOptions& options = {});

// The player's and the server's states a stateless snapshot can be taken under (docs/sky.md
// "snapshot_at"), each as SkyClock reaches it once settled:
//  - environs: CPlayerSystem::Handle_Admin__Environs option (0: none), fully blended (T >= 1,
//    25 steps after the server sent it, LScape::UseTime): ambient level and colour verbatim, the
//    fog the override's where the keyframes define fog, and also where they do not when an earlier
//    bracket of the group defines it (the last fog set was the override's).
//  - always_daylight: LScape::SetDay, lighting from GetLighting(0.5) of the group with the 0.2
//    minimum (replacing the override's ambient), t = 0.5; fog and sky objects keep the real t.
//  - enclosed_cell: CellManager::ChangePosition into an enclosed cell: object ambient 0.2f white.
struct SnapshotSettings {
  int environs = 0;
  bool always_daylight = false;
  bool enclosed_cell = false;
};
// snapshot_at, then the settings. Errors: those of snapshot_at; an environs option that changes no
// lighting (101–124 are sound-only) or is unknown (kBadValue, naming the option).
ACLIGHT_API Result<AtmosphereSnapshot> snapshot_at(const Region& region, const Moment& moment,
                                                   const SnapshotSettings& settings,
                                                   const SkyOptions& options = {});

// Fills the snapshot's lighting fields from a LightingState (pre-multiplied colours, |S|, object
// ambient outdoors).
ACLIGHT_API void set_snapshot_lighting(AtmosphereSnapshot& snapshot, float ambient_level_raw,
                                       const LightingState& lighting);

// ---------------------------------------------------------------------------------------------
// SkyClock: the stateful per-frame driver (GameTime::UseTime, SmartBox::UseTime, LScape::UseTime,
// GameSky::UseTime, docs/sky.md "Calendar: stateless and stateful", "SkyClock"; docs/gpu.md "Sky
// pass").

// Server "environs" option values (CPlayerSystem::Handle_Admin__Environs, docs/sky.md "SkyClock").
struct EnvironsOverride {
  float ambient_level = 0.0f;
  std::uint32_t ambient_color = 0;  // 0xAARRGGBB
  std::uint32_t fog_color = 0;
  float fog_min = 0.0f;
  float fog_max = 0.0f;
  bool radar_blanked = false;
};
// nullopt for option 0 (override off), for 101–124 (sounds only) and unknown options.
ACLIGHT_API std::optional<EnvironsOverride> environs_option(int option);

struct SkyClockOptions {
  SkyOptions sky;
  bool continuous_relighting = false;  // NON-RETAIL: a tick and a light tick on every advance()
};

class ACLIGHT_API SkyClock {
 public:
  explicit SkyClock(SkyClockOptions options = {});

  // Loads a region (GameTime::UnPack + SkyDesc). Errors when its calendar is unusable; the clock
  // then stays without a region. Ticks restart immediately (next_tick = next_light_tick = 0).
  Status set_region(const Region& region);
  void clear_region();
  bool has_region() const { return region_.has_value(); }

  struct Update {
    bool relit = false;   // a light tick ran (set_landscape_lighting was called)
    bool ticked = false;  // a tick ran (fog evaluated)
    const AtmosphereSnapshot& snapshot;
  };
  // One frame at Timer::cur_time = now (seconds): GameTime::UseTime, then LScape::UseTime.
  Update advance(double now);
  const AtmosphereSnapshot& snapshot() const { return snap_; }

  // LScape::SetDay (docs/sky.md "SkyClock"): pins lighting to t = 0.5 and forces a relight on the
  // next frame.
  void set_always_daylight(bool on);
  bool always_daylight() const { return always_daylight_; }

  // CPlayerSystem::Handle_Admin__Environs (docs/sky.md "SkyClock"). Option 0 turns the override
  // off; 101–124 and unknown options change nothing (returns false).
  bool set_environs(int option);
  void set_override(const EnvironsOverride& values);  // custom values, transition restarts
  void clear_override();
  bool override_enabled() const { return override_enabled_; }
  float override_transition() const { return transition_; }

  // CellManager::ChangePosition (docs/sky.md "SkyClock"): outdoor (or seen_outside) cells take the
  // landscape object light, enclosed cells a fixed 0.2 white.
  void change_cell(bool outdoor_or_seen_outside);
  // LScape::release_all / reload: while false, LScape::UseTime does nothing (dungeons).
  void set_landscape_loaded(bool loaded) { landscape_loaded_ = loaded; }
  // The player's "disable distance fog" option (m_fFogEnabled, LScape::UseTime, docs/sky.md
  // "SkyClock").
  void set_fog_enabled(bool on) { fog_enabled_ = on; }
  // GameTime.TimeZeroDelta (GameSky::OnTimeAdjustment, docs/sky.md "Calendar: stateless and
  // stateful"); forces the hour to be recomputed.
  void set_time_zero_delta(double seconds);

  // The GameTime state after the last advance (the constructor state before any).
  CalendarTime calendar_time() const { return clock_ ? clock_->state() : CalendarTime{}; }
  double next_tick() const { return next_tick_; }
  double next_light_tick() const { return next_light_tick_; }
  const SkyClockOptions& options() const { return options_; }

 private:
  void light_tick(float t);
  void fog_tick(float t);
  void set_landscape_lighting(float level, Color8 acol, Vec3 sun, Color8 scol, float raw, float t);

  SkyClockOptions options_;
  std::optional<Region> region_;
  std::optional<CalendarClock> clock_;
  double time_zero_delta_ = 0.0;
  double next_tick_ = 0.0;
  double next_light_tick_ = 0.0;
  bool always_daylight_ = false;
  bool landscape_loaded_ = true;
  bool fog_enabled_ = true;
  bool override_enabled_ = false;
  float transition_ = 0.0f;
  EnvironsOverride override_{};
  AtmosphereSnapshot snap_;
};

}  // namespace aclight
