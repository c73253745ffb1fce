// The Region record (portal dat 0x13000000): the header, LandDefs, GameTime, SkyDesc, SoundDesc,
// SceneDesc and TerrainDesc as fields (docs/dat.md, docs/terrain-texture.md "Region parts"). The
// bytes after TerrainDesc (RegionMisc) are kept as an opaque tail so encode(decode(x)) == x byte
// for byte.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "aclight/export.hpp"
#include "aclight/region_sound_scene.hpp"
#include "aclight/result.hpp"
#include "aclight/terrain_desc.hpp"
#include "aclight/types.hpp"

namespace aclight {

inline constexpr std::uint32_t kRegionRecordId = 0x13000000u;
inline constexpr std::uint32_t kRegionPartSky = 0x10u;  // parts_mask bit gating SkyDesc

// LandDefs (docs/dat.md "Records"). The retail client ignores the 8 scalars and uses these
// constants.
struct LandDefs {
  std::int32_t num_block_length = 255;
  std::int32_t num_block_width = 255;
  float square_length = 24.0f;
  std::int32_t lblock_length = 8;
  std::int32_t vertex_per_cell = 1;
  float max_obj_height = 200.0f;
  float sky_height = 1000.0f;
  float road_width = 5.0f;
  std::array<float, 256> land_height_table{};
  friend bool operator==(const LandDefs&, const LandDefs&) = default;
};

// Strings are PStrings in the file: raw code-page-1252 bytes, kept as they are.
struct TimeOfDay {
  float start = 0.0f;          // fraction of the day
  std::uint32_t is_night = 0;  // bool as u32 in the file; kept whole for exact round trips
  std::string name;
  friend bool operator==(const TimeOfDay&, const TimeOfDay&) = default;
};

struct Season {
  std::int32_t start_date = 0;  // day of year
  std::string name;
  friend bool operator==(const Season&, const Season&) = default;
};

// GameTime::UnPack (docs/dat.md "Records"; docs/sky.md "Calendar: stateless and stateful").
struct GameTime {
  double zero_time_of_year = 0.0;
  std::int32_t zero_year = 0;
  float day_length = 0.0f;  // seconds
  std::int32_t days_per_year = 0;
  std::string year_spec;
  std::vector<TimeOfDay> times_of_day;
  std::vector<std::string> days_of_the_week;
  std::vector<Season> seasons;
  friend bool operator==(const GameTime&, const GameTime&) = default;
};

// SkyObject::UnPack (docs/dat.md "Records"), 36 bytes.
struct SkyObject {
  float begin_time = 0.0f, end_time = 0.0f;
  float begin_angle = 0.0f, end_angle = 0.0f;
  float tex_velocity_x = 0.0f, tex_velocity_y = 0.0f;
  std::uint32_t default_gfx_object_id = 0;
  std::uint32_t default_pes_object_id = 0;
  std::uint32_t properties = 0;
  friend bool operator==(const SkyObject&, const SkyObject&) = default;
};

// SkyObjectReplace (docs/dat.md "Records"), 24 bytes. Pre-unpack default: everything 0 except
// transparent = -1.
struct SkyObjectReplace {
  std::uint32_t object_index = 0;
  std::uint32_t gfx_obj_id = 0;
  float rotate = 0.0f;        // degrees (heading)
  float transparent = -1.0f;  // percent, >= 0 active
  float luminosity = 0.0f;    // percent, > 0 active
  float max_bright = 0.0f;    // percent, > 0 active
  friend bool operator==(const SkyObjectReplace&, const SkyObjectReplace&) = default;
};

// SkyTimeOfDay::UnPack (docs/dat.md "Records"), in on-disk order. Colours are 0xAARRGGBB words.
struct SkyTimeOfDay {
  float begin = 0.0f;
  float dir_bright = 0.0f;
  float dir_heading = 0.0f;  // degrees, compass
  float dir_pitch = 0.0f;    // degrees above the horizon
  std::uint32_t dir_color = 0xFFFFFFFFu;
  float amb_bright = 0.0f;
  std::uint32_t amb_color = 0xFFFFFFFFu;
  float min_world_fog = 0.0f;
  float max_world_fog = 0.0f;
  std::uint32_t world_fog_color = 0xFFFFFFFFu;
  std::int32_t world_fog = 0;  // non-zero enables fog for this keyframe
  std::vector<SkyObjectReplace> sky_obj_replace;
  friend bool operator==(const SkyTimeOfDay&, const SkyTimeOfDay&) = default;
};

struct DayGroup {
  // never read by retail (SkyDesc::CalcPresentDayGroup, docs/sky.md "Day groups, brackets, lerps")
  float chance_of_occur = 0.0f;
  std::string name;
  std::vector<SkyObject> sky_objects;
  std::vector<SkyTimeOfDay> sky_times;  // sorted by begin; retail does not sort
  friend bool operator==(const DayGroup&, const DayGroup&) = default;
};

struct SkyDesc {
  double tick_size = 3.0;         // seconds between sky/fog ticks (constructor default)
  double light_tick_size = 20.0;  // seconds between relights (constructor default)
  std::vector<DayGroup> day_groups;
  friend bool operator==(const SkyDesc&, const SkyDesc&) = default;
};

struct Region {
  std::uint32_t id = kRegionRecordId;
  std::uint32_t number = 1;
  std::uint32_t version = 3;
  std::string name;
  LandDefs land_defs;
  GameTime game_time;
  std::uint32_t parts_mask = kRegionPartSky;
  std::optional<SkyDesc> sky;      // present when parts_mask & 0x10
  std::optional<SoundDesc> sound;  // present when parts_mask & 0x01
  std::optional<SceneDesc> scene;  // present when parts_mask & 0x02
  // Always in a retail record; absent only when the record ends right after the parts before it
  // (hand-made and older aclight records that stop after SkyDesc).
  std::optional<TerrainDesc> terrain;
  // The record bytes after the decoded parts (RegionMisc when parts_mask & 0x200), opaque. A
  // Region whose sound/scene/terrain are absent while the mask or the bytes say they exist holds
  // them undecoded here (the older "bytes after SkyDesc" form); decode(encode(r)) decodes them.
  std::vector<std::uint8_t> tail;
  friend bool operator==(const Region&, const Region&) = default;
};

// Decodes a Region record (the inflated record bytes). After SkyDesc it reads SoundDesc and
// SceneDesc when their bits are set, then TerrainDesc when any bytes remain (CRegionDesc::UnPack).
// Errors name the field and the byte offset.
ACLIGHT_API Result<Region> decode_region(std::span<const std::uint8_t> bytes);
// Encodes a Region record; encode_region(decode_region(x)) == x byte for byte.
ACLIGHT_API std::vector<std::uint8_t> encode_region(const Region& region);

// docs/architecture.md "Public headers": a SkyTimeOfDay with both forms of each colour, raw bytes
// and brightness scalars, and the pre-multiplied compatibility values.
struct SkyKeyframe {
  float begin = 0.0f;
  float dir_bright = 0.0f;
  float dir_heading = 0.0f;
  float dir_pitch = 0.0f;
  Color8 dir_color_raw;  // not pre-multiplied
  float amb_bright = 0.0f;
  Color8 amb_color_raw;  // not pre-multiplied
  Vec3 sun_color;        // dir_color_raw / 255 * dir_bright
  Vec3 ambient_color;    // amb_color_raw / 255 * amb_bright
  float min_world_fog = 0.0f, max_world_fog = 0.0f;
  Color8 world_fog_color;
  bool world_fog = false;
};
ACLIGHT_API SkyKeyframe convert_time_of_day(const SkyTimeOfDay& tod);

}  // namespace aclight
