// Regions built in code for the sky tests: the Dereth calendar (GameTime::UnPack, docs/dat.md
// "Records") and the "Sunny" day group of docs/sky.md "The builtin region" (its headings and
// pitches, night pitch 0.9, world_fog 1, alpha 0xFF), typed in from the documented tables,
// independently of data/builtin_region.json.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include "aclight/region.hpp"

namespace aclight::test {

inline std::uint32_t rgb(int r, int g, int b) {
  return 0xFF000000u | (static_cast<std::uint32_t>(r) << 16) |
         (static_cast<std::uint32_t>(g) << 8) | static_cast<std::uint32_t>(b);
}

inline GameTime dereth_game_time() {
  GameTime gt;
  gt.zero_time_of_year = 3600.0;
  gt.zero_year = 10;
  gt.day_length = 7620.0f;
  gt.days_per_year = 360;
  gt.year_spec = "P.Y.";
  const char* hours[] = {"Darktide", "Darktide-and-Half", "Foredawn", "Foredawn-and-Half",
                         "Dawnsong", "Dawnsong-and-Half", "Morntide", "Morntide-and-Half",
                         "Midsong",  "Midsong-and-Half",  "Warmtide", "Warmtide-and-Half",
                         "Evensong", "Evensong-and-Half", "Gloaming", "Gloaming-and-Half"};
  for (int k = 0; k < 16; ++k) {
    gt.times_of_day.push_back(
        TimeOfDay{static_cast<float>(k) / 16.0f, (k <= 3 || k >= 14) ? 1u : 0u, hours[k]});
  }
  gt.days_of_the_week = {"FirstDay", "StarDay", "EarthDay", "MoonsDay", "ElderDay", "Freeday"};
  const char* seasons[] = {"Morningthaw", "Solclaim",    "Seedsow",     "Leafdawning",
                           "Verdantine",  "Thistledown", "HarvestGain", "Leafcull",
                           "Frostfell",   "Snowreap",    "Coldeve",     "Wintersebb"};
  for (int i = 0; i < 12; ++i) gt.seasons.push_back(Season{30 * i, seasons[i]});
  return gt;
}

inline SkyTimeOfDay key(float begin, float dir_bright, std::uint32_t dir_color, float amb_bright,
                        std::uint32_t amb_color, std::uint32_t fog_color, float fog_min,
                        float fog_max, float heading, float pitch) {
  SkyTimeOfDay k;
  k.begin = begin;
  k.dir_bright = dir_bright;
  k.dir_heading = heading;
  k.dir_pitch = pitch;
  k.dir_color = dir_color;
  k.amb_bright = amb_bright;
  k.amb_color = amb_color;
  k.min_world_fog = fog_min;
  k.max_world_fog = fog_max;
  k.world_fog_color = fog_color;
  k.world_fog = 1;
  return k;
}

inline SkyObject sky_object(std::uint32_t gfx, float begin, float end, float a0, float a1) {
  SkyObject o;
  o.begin_time = begin;
  o.end_time = end;
  o.begin_angle = a0;
  o.end_angle = a1;
  o.default_gfx_object_id = gfx;
  return o;
}

// docs/sky.md "The builtin region", row by row.
inline DayGroup sunny_group() {
  DayGroup g;
  g.chance_of_occur = 5.0f;
  g.name = "Sunny";
  const float np = 0.9f;
  g.sky_times = {
      key(0.0f, 0.25f, rgb(220, 220, 220), 0.40f, rgb(200, 100, 255), rgb(23, 23, 40), 0, 400, 90,
          np),
      key(0.02f, 0.25f, rgb(220, 220, 220), 0.45f, rgb(200, 100, 255), rgb(23, 23, 35), 0, 400, 90,
          np),
      key(0.16f, 0.40f, rgb(220, 220, 220), 0.45f, rgb(200, 180, 255), rgb(23, 23, 40), 0, 400, 90,
          np),
      key(0.21f, 0.50f, rgb(250, 215, 151), 0.40f, rgb(190, 190, 255), rgb(60, 60, 80), 90, 800, 90,
          10),
      key(0.27f, 0.70f, rgb(250, 215, 151), 0.35f, rgb(230, 230, 255), rgb(195, 200, 220), 150,
          2400, 90, 20),
      key(0.61f, 0.80f, rgb(250, 215, 151), 0.35f, rgb(230, 230, 255), rgb(195, 200, 220), 150,
          2400, 90, 90),
      key(0.611f, 0.80f, rgb(250, 215, 151), 0.35f, rgb(230, 230, 255), rgb(195, 200, 220), 150,
          2400, 270, 90),
      key(0.84f, 0.75f, rgb(250, 215, 151), 0.35f, rgb(200, 200, 255), rgb(200, 200, 200), 150,
          2400, 270, 20),
      key(0.9f, 0.50f, rgb(255, 255, 150), 0.40f, rgb(200, 180, 255), rgb(90, 60, 60), 90, 800, 270,
          10),
      key(0.96f, 0.35f, rgb(220, 220, 220), 0.40f, rgb(200, 100, 255), rgb(23, 23, 35), 0, 400, 270,
          np),
      key(0.999f, 0.25f, rgb(220, 220, 220), 0.40f, rgb(200, 100, 255), rgb(23, 23, 35), 0, 400,
          270, np),
  };
  // docs/sky.md "The builtin region", in the order data/builtin_region.json uses.
  g.sky_objects = {
      sky_object(0x01001348, 0.16f, 0.94f, -23, 203),
      sky_object(0x01001F67, 0.04f, 0.21f, -20, 190),
      sky_object(0x01001F6A, 0.0f, 0.23f, -20, 190),
      sky_object(0x010015EE, 0, 0, 0, 0),
      sky_object(0x010015EF, 0, 0, 0, 0),
      sky_object(0x01004C36, 0, 0, 0, 0),
      sky_object(0x02000714, 0, 0, 0, 0),
  };
  g.sky_objects[5].tex_velocity_x = -0.013f;
  g.sky_objects[5].tex_velocity_y = 0.013f;
  return g;
}

inline Region region_with(std::vector<DayGroup> groups, double tick = 3.0,
                          double light_tick = 20.0) {
  Region r;
  r.name = "test";
  r.game_time = dereth_game_time();
  SkyDesc sky;
  sky.tick_size = tick;
  sky.light_tick_size = light_tick;
  sky.day_groups = std::move(groups);
  r.sky = std::move(sky);
  return r;
}

// A region of copies of the Sunny group, one per name (for the day-group choice tests).
inline Region sunny_groups_named(std::initializer_list<const char*> names) {
  std::vector<DayGroup> groups;
  for (const char* name : names) {
    DayGroup g = sunny_group();
    g.name = name;
    groups.push_back(g);
  }
  return region_with(groups);
}

// Bit pattern of a float, for exact comparisons against python-computed values.
inline std::uint32_t bits(float f) {
  std::uint32_t u;
  static_assert(sizeof u == sizeof f);
  __builtin_memcpy(&u, &f, sizeof u);
  return u;
}

}  // namespace aclight::test
