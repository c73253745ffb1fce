// Region record 0x13000000 decode/encode (CRegionDesc::UnPack with GameTime::UnPack and
// SkyDesc::UnPack; docs/dat.md "Records"). Everything up to and including TerrainDesc is decoded
// into fields (the parts after SkyDesc: records/region_parts_codec.cpp); the rest of the record
// (RegionMisc) is kept as an opaque tail so that encode_region(decode_region(x)) == x for every
// record whose alignment padding is zero.
#include <cstdio>

#include "aclight/region.hpp"
#include "common/bytes.hpp"
#include "records/region_parts.hpp"

namespace aclight {

namespace {

using detail::ByteReader;
using detail::ByteWriter;

// Smallest encoded size of each list element, for checking counts before allocating.
constexpr std::size_t kMinTimeOfDay = 4 + 4 + 4;     // start, is_night, empty PString (2 + pad)
constexpr std::size_t kMinString = 4;                // empty PString plus alignment
constexpr std::size_t kMinSeason = 4 + 4;            // start_date, empty PString
constexpr std::size_t kMinDayGroup = 4 + 4 + 4 + 4;  // chance, name, two counts
constexpr std::size_t kSkyObjectSize = 36;
constexpr std::size_t kMinSkyTime = 44 + 4;  // fixed part + replace count
constexpr std::size_t kReplaceSize = 24;

void decode_game_time(ByteReader& r, GameTime& g) {
  g.zero_time_of_year = r.f64("game_time.zero_time_of_year");
  g.zero_year = r.i32("game_time.zero_year");
  g.day_length = r.f32("game_time.day_length");
  g.days_per_year = r.i32("game_time.days_per_year");
  g.year_spec = r.pstring("game_time.year_spec");
  std::uint32_t n = r.count("game_time.times_of_day", kMinTimeOfDay);
  g.times_of_day.resize(n);
  for (auto& t : g.times_of_day) {
    t.start = r.f32("time_of_day.start");
    t.is_night = r.u32("time_of_day.is_night");
    t.name = r.pstring("time_of_day.name");
    if (r.failed()) return;
  }
  n = r.count("game_time.days_of_the_week", kMinString);
  g.days_of_the_week.resize(n);
  for (auto& d : g.days_of_the_week) {
    d = r.pstring("game_time.days_of_the_week");
    if (r.failed()) return;
  }
  n = r.count("game_time.seasons", kMinSeason);
  g.seasons.resize(n);
  for (auto& s : g.seasons) {
    s.start_date = r.i32("season.start_date");
    s.name = r.pstring("season.name");
    if (r.failed()) return;
  }
}

void decode_sky_time(ByteReader& r, SkyTimeOfDay& k) {
  k.begin = r.f32("sky_time.begin");
  k.dir_bright = r.f32("sky_time.dir_bright");
  k.dir_heading = r.f32("sky_time.dir_heading");
  k.dir_pitch = r.f32("sky_time.dir_pitch");
  k.dir_color = r.u32("sky_time.dir_color");
  k.amb_bright = r.f32("sky_time.amb_bright");
  k.amb_color = r.u32("sky_time.amb_color");
  k.min_world_fog = r.f32("sky_time.min_world_fog");
  k.max_world_fog = r.f32("sky_time.max_world_fog");
  k.world_fog_color = r.u32("sky_time.world_fog_color");
  k.world_fog = r.i32("sky_time.world_fog");
  r.align4("sky_time");
  std::uint32_t n = r.count("sky_time.sky_obj_replace", kReplaceSize);
  k.sky_obj_replace.resize(n);
  for (auto& o : k.sky_obj_replace) {
    o.object_index = r.u32("sky_obj_replace.object_index");
    o.gfx_obj_id = r.u32("sky_obj_replace.gfx_obj_id");
    o.rotate = r.f32("sky_obj_replace.rotate");
    o.transparent = r.f32("sky_obj_replace.transparent");
    o.luminosity = r.f32("sky_obj_replace.luminosity");
    o.max_bright = r.f32("sky_obj_replace.max_bright");
    r.align4("sky_obj_replace");
    if (r.failed()) return;
  }
}

void decode_day_group(ByteReader& r, DayGroup& g) {
  g.chance_of_occur = r.f32("day_group.chance_of_occur");
  g.name = r.pstring("day_group.name");
  std::uint32_t n = r.count("day_group.sky_objects", kSkyObjectSize);
  g.sky_objects.resize(n);
  for (auto& o : g.sky_objects) {
    o.begin_time = r.f32("sky_object.begin_time");
    o.end_time = r.f32("sky_object.end_time");
    o.begin_angle = r.f32("sky_object.begin_angle");
    o.end_angle = r.f32("sky_object.end_angle");
    o.tex_velocity_x = r.f32("sky_object.tex_velocity_x");
    o.tex_velocity_y = r.f32("sky_object.tex_velocity_y");
    o.default_gfx_object_id = r.u32("sky_object.default_gfx_object_id");
    o.default_pes_object_id = r.u32("sky_object.default_pes_object_id");
    o.properties = r.u32("sky_object.properties");
    r.align4("sky_object");
    if (r.failed()) return;
  }
  n = r.count("day_group.sky_times", kMinSkyTime);
  g.sky_times.resize(n);
  for (auto& k : g.sky_times) {
    std::size_t at = r.offset();
    decode_sky_time(r, k);
    if (r.failed()) return;
    // Retail resolves object_index to sky_objects[object_index] with no bounds check
    // (SkyDesc::UnPack, docs/dat.md "Records"); an index out of range would be a wild pointer
    // there, so it is an error here.
    for (std::size_t i = 0; i < k.sky_obj_replace.size(); ++i) {
      std::uint32_t idx = k.sky_obj_replace[i].object_index;
      if (idx >= g.sky_objects.size()) {
        r.fail(ErrorCode::kBadIndex, "sky_obj_replace " + std::to_string(i) +
                                         " of the keyframe at byte offset " + std::to_string(at) +
                                         " has object_index " + std::to_string(idx) +
                                         " but its day group has " +
                                         std::to_string(g.sky_objects.size()) + " sky objects");
        return;
      }
    }
  }
}

void decode_sky(ByteReader& r, SkyDesc& s) {
  s.tick_size = r.f64("sky.tick_size");
  s.light_tick_size = r.f64("sky.light_tick_size");
  r.align4("sky");  // a no-op at this point, as in retail (SkyDesc::UnPack, docs/dat.md "Records")
  std::uint32_t n = r.count("sky.day_groups", kMinDayGroup);
  s.day_groups.resize(n);
  for (auto& g : s.day_groups) {
    decode_day_group(r, g);
    if (r.failed()) return;
  }
}

}  // namespace

Result<Region> decode_region(std::span<const std::uint8_t> bytes) {
  Region region;
  ByteReader r(bytes, "region");
  region.id = r.u32("id");
  region.number = r.u32("number");
  std::size_t version_at = r.offset();
  region.version = r.u32("version");
  if (r.failed()) return r.error();
  // SkyDesc::UnPack, CRegionDesc::UnPack (docs/dat.md "Records"): the retail client accepts exactly
  // version 3.
  if (region.version != 3) {
    return Error{ErrorCode::kBadVersion, r.what() + ": version " + std::to_string(region.version) +
                                             " at byte offset " + std::to_string(version_at) +
                                             " (the retail client requires exactly 3)"};
  }
  region.name = r.pstring("name");
  LandDefs& l = region.land_defs;
  l.num_block_length = r.i32("land_defs.num_block_length");
  l.num_block_width = r.i32("land_defs.num_block_width");
  l.square_length = r.f32("land_defs.square_length");
  l.lblock_length = r.i32("land_defs.lblock_length");
  l.vertex_per_cell = r.i32("land_defs.vertex_per_cell");
  l.max_obj_height = r.f32("land_defs.max_obj_height");
  l.sky_height = r.f32("land_defs.sky_height");
  l.road_width = r.f32("land_defs.road_width");
  for (float& h : l.land_height_table) h = r.f32("land_defs.land_height_table");
  if (r.failed()) return r.error();
  decode_game_time(r, region.game_time);
  region.parts_mask = r.u32("parts_mask");
  if (r.failed()) return r.error();
  if (region.parts_mask & kRegionPartSky) {
    region.sky.emplace();
    decode_sky(r, *region.sky);
    if (r.failed()) return r.error();
  }
  if (region.parts_mask & kRegionPartSound) {
    records_detail::decode_sound_desc(r, region.sound.emplace());
    if (r.failed()) return r.error();
  }
  if (region.parts_mask & kRegionPartScene) {
    records_detail::decode_scene_desc(r, region.scene.emplace());
    if (r.failed()) return r.error();
  }
  // CRegionDesc::UnPack reads TerrainDesc unconditionally; a record that ends before it (an
  // aclight record that stops after SkyDesc) has none.
  if (r.remaining() > 0) {
    records_detail::decode_terrain_desc(r, region.terrain.emplace());
    if (r.failed()) return r.error();
  }
  auto rest = r.rest();
  region.tail.assign(rest.begin(), rest.end());
  return region;
}

std::vector<std::uint8_t> encode_region(const Region& region) {
  ByteWriter w;
  w.u32(region.id);
  w.u32(region.number);
  w.u32(region.version);
  w.pstring(region.name);
  const LandDefs& l = region.land_defs;
  w.i32(l.num_block_length);
  w.i32(l.num_block_width);
  w.f32(l.square_length);
  w.i32(l.lblock_length);
  w.i32(l.vertex_per_cell);
  w.f32(l.max_obj_height);
  w.f32(l.sky_height);
  w.f32(l.road_width);
  for (float h : l.land_height_table) w.f32(h);
  const GameTime& g = region.game_time;
  w.f64(g.zero_time_of_year);
  w.i32(g.zero_year);
  w.f32(g.day_length);
  w.i32(g.days_per_year);
  w.pstring(g.year_spec);
  w.u32(static_cast<std::uint32_t>(g.times_of_day.size()));
  for (const auto& t : g.times_of_day) {
    w.f32(t.start);
    w.u32(t.is_night);
    w.pstring(t.name);
  }
  w.u32(static_cast<std::uint32_t>(g.days_of_the_week.size()));
  for (const auto& d : g.days_of_the_week) w.pstring(d);
  w.u32(static_cast<std::uint32_t>(g.seasons.size()));
  for (const auto& s : g.seasons) {
    w.i32(s.start_date);
    w.pstring(s.name);
  }
  w.u32(region.parts_mask);
  if (region.parts_mask & kRegionPartSky) {
    // A mask announcing SkyDesc with no sky in the struct writes an empty, default SkyDesc so
    // the record stays decodable.
    SkyDesc empty;
    const SkyDesc& s = region.sky ? *region.sky : empty;
    w.f64(s.tick_size);
    w.f64(s.light_tick_size);
    w.align4();
    w.u32(static_cast<std::uint32_t>(s.day_groups.size()));
    for (const auto& dg : s.day_groups) {
      w.f32(dg.chance_of_occur);
      w.pstring(dg.name);
      w.u32(static_cast<std::uint32_t>(dg.sky_objects.size()));
      for (const auto& o : dg.sky_objects) {
        w.f32(o.begin_time);
        w.f32(o.end_time);
        w.f32(o.begin_angle);
        w.f32(o.end_angle);
        w.f32(o.tex_velocity_x);
        w.f32(o.tex_velocity_y);
        w.u32(o.default_gfx_object_id);
        w.u32(o.default_pes_object_id);
        w.u32(o.properties);
      }
      w.u32(static_cast<std::uint32_t>(dg.sky_times.size()));
      for (const auto& k : dg.sky_times) {
        w.f32(k.begin);
        w.f32(k.dir_bright);
        w.f32(k.dir_heading);
        w.f32(k.dir_pitch);
        w.u32(k.dir_color);
        w.f32(k.amb_bright);
        w.u32(k.amb_color);
        w.f32(k.min_world_fog);
        w.f32(k.max_world_fog);
        w.u32(k.world_fog_color);
        w.i32(k.world_fog);
        w.u32(static_cast<std::uint32_t>(k.sky_obj_replace.size()));
        for (const auto& o : k.sky_obj_replace) {
          w.u32(o.object_index);
          w.u32(o.gfx_obj_id);
          w.f32(o.rotate);
          w.f32(o.transparent);
          w.f32(o.luminosity);
          w.f32(o.max_bright);
        }
      }
    }
  }
  // With a TerrainDesc present, a sound or scene the mask announces but the struct lacks is
  // written empty so the record stays decodable; without one, the tail may hold them undecoded.
  const bool terrain = region.terrain.has_value();
  if (region.parts_mask & kRegionPartSound) {
    if (region.sound) {
      records_detail::encode_sound_desc(w, *region.sound);
    } else if (terrain) {
      records_detail::encode_sound_desc(w, SoundDesc{});
    }
  }
  if (region.parts_mask & kRegionPartScene) {
    if (region.scene) {
      records_detail::encode_scene_desc(w, *region.scene);
    } else if (terrain) {
      records_detail::encode_scene_desc(w, SceneDesc{});
    }
  }
  if (terrain) records_detail::encode_terrain_desc(w, *region.terrain);
  w.raw(region.tail);
  return std::move(w.bytes());
}

}  // namespace aclight
