// JSON -> Region (docs/dat.md "Region JSON"; the conventions are listed in aclight/json.hpp).
// Every error names the JSON path of the offending value, e.g. sky.day_groups[2].sky_times[0].
// Each reader returns a Result and passes the first error on with ACLIGHT_TRY; the only
// exception handled here is nlohmann's parse error, caught where the parser is called.
#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

#include "aclight/json.hpp"
#include "common/hex.hpp"

namespace aclight {

namespace {

using nlohmann::json;

Error fail(ErrorCode code, const std::string& path, const std::string& why) {
  return Error{code, "region JSON: " + path + ": " + why};
}

const json* member(const json& obj, const char* key) {
  auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

std::string join(const std::string& path, const char* key) {
  return path.empty() ? std::string(key) : path + "." + key;
}
std::string index(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

Status expect_object(const json& v, const std::string& path) {
  if (!v.is_object()) return fail(ErrorCode::kParse, path, "expected an object");
  return {};
}
Status expect_array(const json& v, const std::string& path) {
  if (!v.is_array()) return fail(ErrorCode::kParse, path, "expected an array");
  return {};
}

// "0x..." (hex) or a decimal string into a u64 (common/hex.hpp).
Result<std::uint64_t> parse_uint_string(const std::string& s, const std::string& path) {
  const std::optional<std::uint64_t> v = detail::parse_uint(s);
  if (!v) return fail(ErrorCode::kParse, path, "\"" + s + "\" is not an integer");
  return *v;
}

Result<std::uint32_t> read_u32(const json& v, const std::string& path) {
  std::uint64_t x = 0;
  if (v.is_number_unsigned()) {
    x = v.get<std::uint64_t>();
  } else if (v.is_number_integer()) {
    return fail(ErrorCode::kBadValue, path,
                "negative value where an unsigned 32-bit integer is expected");
  } else if (v.is_string()) {
    ACLIGHT_TRY_ASSIGN(x, parse_uint_string(v.get<std::string>(), path));
  } else {
    return fail(ErrorCode::kParse, path, "expected an unsigned integer or a \"0x...\" string");
  }
  if (x > 0xFFFFFFFFull) return fail(ErrorCode::kBadValue, path, "value does not fit in 32 bits");
  return static_cast<std::uint32_t>(x);
}

Result<std::int32_t> read_i32(const json& v, const std::string& path) {
  if (!v.is_number_integer()) return fail(ErrorCode::kParse, path, "expected an integer");
  const Error out_of_range =
      fail(ErrorCode::kBadValue, path, "value does not fit in a signed 32-bit integer");
  if (v.is_number_unsigned()) {
    const auto x = v.get<std::uint64_t>();
    if (x > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max())) {
      return out_of_range;
    }
    return static_cast<std::int32_t>(x);
  }
  const auto x = v.get<std::int64_t>();
  if (x < std::numeric_limits<std::int32_t>::min() ||
      x > std::numeric_limits<std::int32_t>::max()) {
    return out_of_range;
  }
  return static_cast<std::int32_t>(x);
}

// A u32 bool: true/false or an integer (kept whole).
Result<std::uint32_t> read_bool32(const json& v, const std::string& path) {
  if (v.is_boolean()) return v.get<bool>() ? 1u : 0u;
  return read_u32(v, path);
}
Result<std::int32_t> read_flag_i32(const json& v, const std::string& path) {
  if (v.is_boolean()) return v.get<bool>() ? 1 : 0;
  return read_i32(v, path);
}

// Non-finite values arrive as strings (see json.hpp): "inf", "-inf", "nan" or "nan:0x<bits>".
struct Special {
  double value = 0.0;
  bool has_bits = false;
  std::uint64_t bits = 0;
};
Result<Special> read_special(const std::string& s, const std::string& path) {
  Special out;
  if (s == "inf" || s == "+inf" || s == "Infinity") {
    out.value = std::numeric_limits<double>::infinity();
  } else if (s == "-inf" || s == "-Infinity") {
    out.value = -std::numeric_limits<double>::infinity();
  } else if (s == "nan" || s == "NaN") {
    out.value = std::numeric_limits<double>::quiet_NaN();
  } else if (s.rfind("nan:", 0) == 0) {
    out.value = std::numeric_limits<double>::quiet_NaN();
    out.has_bits = true;
    ACLIGHT_TRY_ASSIGN(out.bits, parse_uint_string(s.substr(4), path));
  } else {
    return fail(ErrorCode::kParse, path, "\"" + s + "\" is not a number");
  }
  return out;
}

Result<float> read_f32(const json& v, const std::string& path) {
  if (v.is_string()) {
    ACLIGHT_TRY_ASSIGN(const Special sp, read_special(v.get<std::string>(), path));
    if (!sp.has_bits) return static_cast<float>(sp.value);
    float f;
    auto b32 = static_cast<std::uint32_t>(sp.bits);
    std::memcpy(&f, &b32, 4);
    if (sp.bits > 0xFFFFFFFFull || !std::isnan(f)) {
      return fail(ErrorCode::kBadValue, path, "not a float NaN bit pattern");
    }
    return f;
  }
  if (!v.is_number()) return fail(ErrorCode::kParse, path, "expected a number");
  // The file holds the float's shortest decimal form; the nearest double rounds back to it.
  const float f = static_cast<float>(v.get<double>());
  if (std::isinf(f)) return fail(ErrorCode::kBadValue, path, "value out of float range");
  return f;
}

Result<double> read_f64(const json& v, const std::string& path) {
  if (v.is_string()) {
    ACLIGHT_TRY_ASSIGN(const Special sp, read_special(v.get<std::string>(), path));
    if (!sp.has_bits) return sp.value;
    double d;
    std::memcpy(&d, &sp.bits, 8);
    if (!std::isnan(d)) return fail(ErrorCode::kBadValue, path, "not a double NaN bit pattern");
    return d;
  }
  if (!v.is_number()) return fail(ErrorCode::kParse, path, "expected a number");
  return v.get<double>();
}

Result<std::string> read_string(const json& v, const std::string& path) {
  if (!v.is_string()) return fail(ErrorCode::kParse, path, "expected a string");
  auto r = utf8_to_cp1252(v.get_ref<const std::string&>());
  if (!r) return fail(r.error().code, path, r.error().message);
  return std::move(r).value();
}

// Optional members: leave the default when the key is absent.
template <class T, class Reader>
Status opt(const json& obj, const std::string& path, const char* key, T& out, Reader reader) {
  if (const json* v = member(obj, key)) {
    ACLIGHT_TRY_ASSIGN(out, reader(*v, join(path, key)));
  }
  return {};
}

// Each element of the optional array `key` of `obj`: element(value, path of the element).
template <class Element>
Status each(const json& obj, const std::string& path, const char* key, Element element) {
  const json* a = member(obj, key);
  if (a == nullptr) return {};
  const std::string ap = join(path, key);
  ACLIGHT_TRY(expect_array(*a, ap));
  for (std::size_t i = 0; i < a->size(); ++i) ACLIGHT_TRY(element((*a)[i], index(ap, i)));
  return {};
}

Status read_sky_object(const json& jo, const std::string& q, SkyObject& o) {
  ACLIGHT_TRY(expect_object(jo, q));
  ACLIGHT_TRY(opt(jo, q, "begin_time", o.begin_time, read_f32));
  ACLIGHT_TRY(opt(jo, q, "end_time", o.end_time, read_f32));
  ACLIGHT_TRY(opt(jo, q, "begin_angle", o.begin_angle, read_f32));
  ACLIGHT_TRY(opt(jo, q, "end_angle", o.end_angle, read_f32));
  ACLIGHT_TRY(opt(jo, q, "tex_velocity_x", o.tex_velocity_x, read_f32));
  ACLIGHT_TRY(opt(jo, q, "tex_velocity_y", o.tex_velocity_y, read_f32));
  ACLIGHT_TRY(opt(jo, q, "default_gfx_object_id", o.default_gfx_object_id, read_u32));
  ACLIGHT_TRY(opt(jo, q, "default_pes_object_id", o.default_pes_object_id, read_u32));
  ACLIGHT_TRY(opt(jo, q, "properties", o.properties, read_u32));
  return {};
}

Status read_replace(const json& jr, const std::string& rq, std::size_t sky_objects,
                    SkyObjectReplace& r) {
  ACLIGHT_TRY(expect_object(jr, rq));
  ACLIGHT_TRY(opt(jr, rq, "object_index", r.object_index, read_u32));
  ACLIGHT_TRY(opt(jr, rq, "gfx_obj_id", r.gfx_obj_id, read_u32));
  ACLIGHT_TRY(opt(jr, rq, "rotate", r.rotate, read_f32));
  ACLIGHT_TRY(opt(jr, rq, "transparent", r.transparent, read_f32));
  ACLIGHT_TRY(opt(jr, rq, "luminosity", r.luminosity, read_f32));
  ACLIGHT_TRY(opt(jr, rq, "max_bright", r.max_bright, read_f32));
  // The binary decoder's rule (SkyDesc::UnPack resolves the index unchecked): no wild indices.
  if (r.object_index >= sky_objects) {
    return fail(ErrorCode::kBadIndex, join(rq, "object_index"),
                std::to_string(r.object_index) + " is out of range: the day group has " +
                    std::to_string(sky_objects) + " sky objects");
  }
  return {};
}

Status read_sky_time(const json& jt, const std::string& q, std::size_t sky_objects,
                     SkyTimeOfDay& k) {
  ACLIGHT_TRY(expect_object(jt, q));
  ACLIGHT_TRY(opt(jt, q, "begin", k.begin, read_f32));
  ACLIGHT_TRY(opt(jt, q, "dir_bright", k.dir_bright, read_f32));
  ACLIGHT_TRY(opt(jt, q, "dir_heading", k.dir_heading, read_f32));
  ACLIGHT_TRY(opt(jt, q, "dir_pitch", k.dir_pitch, read_f32));
  ACLIGHT_TRY(opt(jt, q, "dir_color", k.dir_color, read_u32));
  ACLIGHT_TRY(opt(jt, q, "amb_bright", k.amb_bright, read_f32));
  ACLIGHT_TRY(opt(jt, q, "amb_color", k.amb_color, read_u32));
  ACLIGHT_TRY(opt(jt, q, "min_world_fog", k.min_world_fog, read_f32));
  ACLIGHT_TRY(opt(jt, q, "max_world_fog", k.max_world_fog, read_f32));
  ACLIGHT_TRY(opt(jt, q, "world_fog_color", k.world_fog_color, read_u32));
  ACLIGHT_TRY(opt(jt, q, "world_fog", k.world_fog, read_flag_i32));
  return each(jt, q, "sky_obj_replace", [&](const json& jr, const std::string& rq) {
    return read_replace(jr, rq, sky_objects, k.sky_obj_replace.emplace_back());
  });
}

Status read_day_group(const json& jg, const std::string& p, DayGroup& g) {
  ACLIGHT_TRY(expect_object(jg, p));
  ACLIGHT_TRY(opt(jg, p, "chance_of_occur", g.chance_of_occur, read_f32));
  ACLIGHT_TRY(opt(jg, p, "name", g.name, read_string));
  ACLIGHT_TRY(each(jg, p, "sky_objects", [&](const json& jo, const std::string& q) {
    return read_sky_object(jo, q, g.sky_objects.emplace_back());
  }));
  return each(jg, p, "sky_times", [&](const json& jt, const std::string& q) {
    return read_sky_time(jt, q, g.sky_objects.size(), g.sky_times.emplace_back());
  });
}

Status read_sky(const json& js, const std::string& path, SkyDesc& sky) {
  ACLIGHT_TRY(expect_object(js, path));
  ACLIGHT_TRY(opt(js, path, "tick_size", sky.tick_size, read_f64));
  ACLIGHT_TRY(opt(js, path, "light_tick_size", sky.light_tick_size, read_f64));
  return each(js, path, "day_groups", [&](const json& jg, const std::string& p) {
    return read_day_group(jg, p, sky.day_groups.emplace_back());
  });
}

Status read_sound(const json& js, const std::string& path, SoundDesc& sound) {
  ACLIGHT_TRY(expect_object(js, path));
  return each(js, path, "stb_desc", [&](const json& jd, const std::string& p) -> Status {
    ACLIGHT_TRY(expect_object(jd, p));
    AmbientSTBDesc& d = sound.stb_desc.emplace_back();
    ACLIGHT_TRY(opt(jd, p, "stb_id", d.stb_id, read_u32));
    return each(jd, p, "ambient_sounds", [&](const json& ja, const std::string& q) -> Status {
      ACLIGHT_TRY(expect_object(ja, q));
      AmbientSoundDesc& a = d.ambient_sounds.emplace_back();
      ACLIGHT_TRY(opt(ja, q, "stype", a.stype, read_u32));
      ACLIGHT_TRY(opt(ja, q, "volume", a.volume, read_f32));
      ACLIGHT_TRY(opt(ja, q, "base_chance", a.base_chance, read_f32));
      ACLIGHT_TRY(opt(ja, q, "min_rate", a.min_rate, read_f32));
      return opt(ja, q, "max_rate", a.max_rate, read_f32);
    });
  });
}

Status read_u32_list(const json& obj, const std::string& path, const char* key,
                     std::vector<std::uint32_t>& out) {
  return each(obj, path, key, [&](const json& v, const std::string& q) -> Status {
    ACLIGHT_TRY_ASSIGN(out.emplace_back(), read_u32(v, q));
    return {};
  });
}

Status read_scene(const json& js, const std::string& path, SceneDesc& scene) {
  ACLIGHT_TRY(expect_object(js, path));
  return each(js, path, "scene_types", [&](const json& jt, const std::string& p) -> Status {
    ACLIGHT_TRY(expect_object(jt, p));
    SceneType& t = scene.scene_types.emplace_back();
    ACLIGHT_TRY(opt(jt, p, "stb_index", t.stb_index, read_u32));
    return read_u32_list(jt, p, "scenes", t.scenes);
  });
}

Status read_alpha_maps(const json& jm, const std::string& path, const char* key,
                       std::vector<TerrainAlphaMap>& out) {
  return each(jm, path, key, [&](const json& ja, const std::string& q) -> Status {
    ACLIGHT_TRY(expect_object(ja, q));
    TerrainAlphaMap& a = out.emplace_back();
    ACLIGHT_TRY(opt(ja, q, "tcode", a.tcode, read_u32));
    return opt(ja, q, "texture_id", a.texture_id, read_u32);
  });
}

Status read_terrain_tex(const json& jd, const std::string& q, TMTerrainDesc& d) {
  ACLIGHT_TRY(expect_object(jd, q));
  TerrainTex& x = d.tex;
  ACLIGHT_TRY(opt(jd, q, "terrain_type", d.terrain_type, read_u32));
  ACLIGHT_TRY(opt(jd, q, "tex_gid", x.tex_gid, read_u32));
  ACLIGHT_TRY(opt(jd, q, "tex_tiling", x.tex_tiling, read_u32));
  ACLIGHT_TRY(opt(jd, q, "max_vert_bright", x.max_vert_bright, read_u32));
  ACLIGHT_TRY(opt(jd, q, "min_vert_bright", x.min_vert_bright, read_u32));
  ACLIGHT_TRY(opt(jd, q, "max_vert_saturate", x.max_vert_saturate, read_u32));
  ACLIGHT_TRY(opt(jd, q, "min_vert_saturate", x.min_vert_saturate, read_u32));
  ACLIGHT_TRY(opt(jd, q, "max_vert_hue", x.max_vert_hue, read_u32));
  ACLIGHT_TRY(opt(jd, q, "min_vert_hue", x.min_vert_hue, read_u32));
  ACLIGHT_TRY(opt(jd, q, "detail_tex_tiling", x.detail_tex_tiling, read_u32));
  return opt(jd, q, "detail_tex_gid", x.detail_tex_gid, read_u32);
}

Status read_tex_merge(const json& jm, const std::string& p, TexMerge& m) {
  ACLIGHT_TRY(expect_object(jm, p));
  ACLIGHT_TRY(opt(jm, p, "base_tex_size", m.base_tex_size, read_u32));
  ACLIGHT_TRY(read_alpha_maps(jm, p, "corner_terrain_maps", m.corner_terrain_maps));
  ACLIGHT_TRY(read_alpha_maps(jm, p, "side_terrain_maps", m.side_terrain_maps));
  ACLIGHT_TRY(each(jm, p, "road_maps", [&](const json& ja, const std::string& q) -> Status {
    ACLIGHT_TRY(expect_object(ja, q));
    RoadAlphaMap& a = m.road_maps.emplace_back();
    ACLIGHT_TRY(opt(ja, q, "rcode", a.rcode, read_u32));
    return opt(ja, q, "texture_id", a.texture_id, read_u32);
  }));
  return each(jm, p, "terrain_desc", [&](const json& jd, const std::string& q) {
    return read_terrain_tex(jd, q, m.terrain_desc.emplace_back());
  });
}

// docs/terrain-texture.md "Region parts".
Status read_terrain(const json& jt, const std::string& path, TerrainDesc& t) {
  ACLIGHT_TRY(expect_object(jt, path));
  ACLIGHT_TRY(each(jt, path, "terrain_types", [&](const json& jy, const std::string& q) -> Status {
    ACLIGHT_TRY(expect_object(jy, q));
    TerrainType& tt = t.terrain_types.emplace_back();
    ACLIGHT_TRY(opt(jy, q, "name", tt.name, read_string));
    ACLIGHT_TRY(opt(jy, q, "color", tt.color, read_u32));
    return read_u32_list(jy, q, "scene_types", tt.scene_types);
  }));
  if (const json* jl = member(jt, "land_surf")) {
    const std::string lp = join(path, "land_surf");
    ACLIGHT_TRY(expect_object(*jl, lp));
    ACLIGHT_TRY(opt(*jl, lp, "selector", t.land_surf.selector, read_u32));
    // The binary decoder's rule: only TexMerge (selector 0) is supported.
    if (t.land_surf.selector != 0) {
      return fail(ErrorCode::kUnsupported, join(lp, "selector"),
                  std::to_string(t.land_surf.selector) +
                      ": a PalShift land surface (only TexMerge, selector 0, is supported)");
    }
    if (const json* jm = member(*jl, "tex_merge")) {
      ACLIGHT_TRY(read_tex_merge(*jm, join(lp, "tex_merge"), t.land_surf.tex_merge));
    }
  }
  return {};
}

// A part the mask announces must not be missing its object the other way round: an object whose
// bit is clear would be dropped by the encoder.
Status part_needs_bit(const json* v, std::uint32_t mask, std::uint32_t bit, const char* key) {
  if (v != nullptr && (mask & bit) == 0) {
    return fail(ErrorCode::kBadValue, "parts_mask",
                "lacks the bit " + detail::format_hex32(bit) + " but \"" + key + "\" is present");
  }
  return {};
}

Status read_land_defs(const json& jl, LandDefs& l) {
  const std::string p = "land_defs";
  ACLIGHT_TRY(expect_object(jl, p));
  ACLIGHT_TRY(opt(jl, p, "num_block_length", l.num_block_length, read_i32));
  ACLIGHT_TRY(opt(jl, p, "num_block_width", l.num_block_width, read_i32));
  ACLIGHT_TRY(opt(jl, p, "square_length", l.square_length, read_f32));
  ACLIGHT_TRY(opt(jl, p, "lblock_length", l.lblock_length, read_i32));
  ACLIGHT_TRY(opt(jl, p, "vertex_per_cell", l.vertex_per_cell, read_i32));
  ACLIGHT_TRY(opt(jl, p, "max_obj_height", l.max_obj_height, read_f32));
  ACLIGHT_TRY(opt(jl, p, "sky_height", l.sky_height, read_f32));
  ACLIGHT_TRY(opt(jl, p, "road_width", l.road_width, read_f32));
  if (const json* t = member(jl, "land_height_table")) {
    const std::string tp = "land_defs.land_height_table";
    ACLIGHT_TRY(expect_array(*t, tp));
    if (t->size() != l.land_height_table.size()) {
      return fail(ErrorCode::kBadCount, tp,
                  "has " + std::to_string(t->size()) + " entries, the record holds exactly 256");
    }
    for (std::size_t i = 0; i < t->size(); ++i) {
      ACLIGHT_TRY_ASSIGN(l.land_height_table[i], read_f32((*t)[i], index(tp, i)));
    }
  }
  return {};
}

Status read_game_time(const json& jg, GameTime& g) {
  const std::string p = "game_time";
  ACLIGHT_TRY(expect_object(jg, p));
  ACLIGHT_TRY(opt(jg, p, "zero_time_of_year", g.zero_time_of_year, read_f64));
  ACLIGHT_TRY(opt(jg, p, "zero_year", g.zero_year, read_i32));
  ACLIGHT_TRY(opt(jg, p, "day_length", g.day_length, read_f32));
  ACLIGHT_TRY(opt(jg, p, "days_per_year", g.days_per_year, read_i32));
  ACLIGHT_TRY(opt(jg, p, "year_spec", g.year_spec, read_string));
  ACLIGHT_TRY(each(jg, p, "times_of_day", [&](const json& jt, const std::string& q) -> Status {
    ACLIGHT_TRY(expect_object(jt, q));
    TimeOfDay& t = g.times_of_day.emplace_back();
    ACLIGHT_TRY(opt(jt, q, "start", t.start, read_f32));
    ACLIGHT_TRY(opt(jt, q, "is_night", t.is_night, read_bool32));
    return opt(jt, q, "name", t.name, read_string);
  }));
  ACLIGHT_TRY(each(jg, p, "days_of_the_week", [&](const json& jd, const std::string& q) -> Status {
    ACLIGHT_TRY_ASSIGN(g.days_of_the_week.emplace_back(), read_string(jd, q));
    return {};
  }));
  return each(jg, p, "seasons", [&](const json& js, const std::string& q) -> Status {
    ACLIGHT_TRY(expect_object(js, q));
    Season& s = g.seasons.emplace_back();
    ACLIGHT_TRY(opt(js, q, "start_date", s.start_date, read_i32));
    return opt(js, q, "name", s.name, read_string);
  });
}

Result<Region> read_region(const json& js) {
  Region region;
  const std::string root;
  ACLIGHT_TRY(expect_object(js, "(root)"));
  ACLIGHT_TRY(opt(js, root, "id", region.id, read_u32));
  ACLIGHT_TRY(opt(js, root, "number", region.number, read_u32));
  ACLIGHT_TRY(opt(js, root, "version", region.version, read_u32));
  if (region.version != 3) {
    return fail(ErrorCode::kBadVersion, "version",
                std::to_string(region.version) + " (the retail client requires exactly 3)");
  }
  ACLIGHT_TRY(opt(js, root, "name", region.name, read_string));
  if (const json* jl = member(js, "land_defs")) ACLIGHT_TRY(read_land_defs(*jl, region.land_defs));
  if (const json* jg = member(js, "game_time")) ACLIGHT_TRY(read_game_time(*jg, region.game_time));

  const json* jsky = member(js, "sky");
  if (jsky && jsky->is_null()) jsky = nullptr;
  if (const json* m = member(js, "parts_mask")) {
    ACLIGHT_TRY_ASSIGN(region.parts_mask, read_u32(*m, "parts_mask"));
    const bool has_bit = (region.parts_mask & kRegionPartSky) != 0;
    if (has_bit != (jsky != nullptr)) {
      return fail(ErrorCode::kBadValue, "parts_mask",
                  has_bit ? "has the sky bit 0x10 but there is no \"sky\""
                          : "lacks the sky bit 0x10 but \"sky\" is present");
    }
  } else {
    region.parts_mask = jsky ? kRegionPartSky : 0u;
  }
  if (jsky) ACLIGHT_TRY(read_sky(*jsky, "sky", region.sky.emplace()));
  const json* jsound = member(js, "sound");
  if (jsound && jsound->is_null()) jsound = nullptr;
  const json* jscene = member(js, "scene");
  if (jscene && jscene->is_null()) jscene = nullptr;
  ACLIGHT_TRY(part_needs_bit(jsound, region.parts_mask, kRegionPartSound, "sound"));
  ACLIGHT_TRY(part_needs_bit(jscene, region.parts_mask, kRegionPartScene, "scene"));
  if (jsound) ACLIGHT_TRY(read_sound(*jsound, "sound", region.sound.emplace()));
  if (jscene) ACLIGHT_TRY(read_scene(*jscene, "scene", region.scene.emplace()));
  if (const json* jt = member(js, "terrain"); jt && !jt->is_null()) {
    ACLIGHT_TRY(read_terrain(*jt, "terrain", region.terrain.emplace()));
  }

  if (const json* t = member(js, "tail")) {
    if (!t->is_string()) return fail(ErrorCode::kParse, "tail", "expected a base64 string");
    auto bytes = base64_decode(t->get_ref<const std::string&>());
    if (!bytes) return fail(ErrorCode::kParse, "tail", bytes.error().message);
    region.tail = std::move(bytes).value();
  }
  // The older form: no "terrain", and a tail holding the undecoded bytes after SkyDesc (a
  // Dereth export from before the terrain parts were fields). When those bytes decode as the
  // parts the mask announces, they become fields; any other tail stays opaque as written.
  if (!region.terrain && !region.tail.empty()) {
    auto decoded = decode_region(encode_region(region));
    if (decoded) return std::move(decoded).value();
  }
  return region;
}

}  // namespace

Result<Region> region_from_json(std::string_view text) {
  json js;
  try {
    js = json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {  // nlohmann reports parse errors by throwing
    return Error{ErrorCode::kParse, std::string("region JSON: ") + e.what()};
  }
  return read_region(js);
}

}  // namespace aclight
