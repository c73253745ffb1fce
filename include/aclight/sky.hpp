// Sky evaluation exactly as retail (spec retail-behaviour §2, §3, §6): day-group choice, keyframe
// bracketing and interpolation with the retail quirks, fog, sky objects, and SkyClock, the
// stateful relight driver whose output is one AtmosphereSnapshot per relight.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "aclight/lighting.hpp"
#include "aclight/region.hpp"
#include "aclight/types.hpp"

namespace aclight {

struct FogState {
  bool enabled = false;  // whether both bracketing keyframes enable fog at this moment
  float min = 0.0f;      // FOGSTART, world units
  float max = 0.0f;      // FOGEND
  Color8 color{255, 255, 255, 255};
  friend bool operator==(const FogState&, const FogState&) = default;
};

// CelestialPosition (spec §2.7 item 4): one per sky object of the day group.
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

// What a frame uses, produced by each relight (DESIGN.md "Names"). amb_bright is exposed
// unmultiplied; colours are given raw (bytes) and pre-multiplied.
struct AtmosphereSnapshot {
  double time = 0.0;  // server seconds of the relight (0 when evaluated from a day fraction)
  float t = 0.0f;     // day fraction used for lighting (0.5 under always-daylight)
  int year = 0;
  int day = 0;  // 0-based day of the year
  int day_group = 0;
  std::string day_group_name;

  float ambient_level_raw = 0.0f;  // interpolated amb_bright, before the 0.2 minimum
  float amb_bright = 0.0f;         // the ambient level the relight uses (min applied, override blended)
  Color8 amb_color_raw;            // ambient colour bytes, not pre-multiplied
  Vec3 ambient_color;              // amb_color_raw / 255 * amb_bright

  float dir_bright = 0.0f;  // |sun|
  Vec3 sun;                 // toward the light, length dir_bright
  Color8 dir_color_raw;     // sun colour bytes
  Vec3 sun_color;           // dir_color_raw / 255 * dir_bright

  float object_ambient_intensity = 0.0f;  // L + 0.2·|S| outdoors, 0.2 in enclosed cells
  Color8 object_ambient_color{255, 255, 255, 255};

  FogState fog;
  std::vector<SkyObjectState> sky_objects;

  // The input of make_frame_lighting.
  LightingState lighting() const {
    return LightingState{amb_bright, amb_color_raw, sun, dir_color_raw};
  }
};

}  // namespace aclight
