// JSON -> Region (docs/dat.md "Region JSON"; the conventions are listed in aclight/json.hpp).
// Every error names the JSON path of the offending value, e.g. sky.day_groups[2].sky_times[0].
// Each reader returns a Result and passes the first error on with ACLIGHT_TRY; the only
// exception handled here is nlohmann's parse error, caught where the parser is called.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "aclight/json.hpp"
#include "aclight/spelling.hpp"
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

// The members of one JSON object (docs/dat.md "Region JSON", "Strict and lenient reading"). In
// strict mode (the default) every scalar key region_to_json writes is required, and a key that is
// neither read nor a note ("aclight_sample") is an error; done() reports the first unknown key,
// else the first missing one, so that a typo (`amb_colour`) is named as itself rather than as the
// key it replaces. Lenient mode keeps the struct's default for a missing key and ignores unknown
// ones. Arrays may always be absent (empty).
class Fields {
 public:
  Fields(const json& obj, std::string path, bool lenient)
      : obj_(obj), path_(std::move(path)), lenient_(lenient) {}

  const std::string& path() const { return path_; }
  std::string at(const char* key) const { return join(path_, key); }

  // The member `key` (nullptr when absent or, for the optional parts, null), marked as read.
  const json* get(const char* key) {
    known_.push_back(key);
    return member(obj_, key);
  }

  // A required scalar: read it, or note that it is missing (an error in strict mode).
  template <class T, class Reader>
  Status req(const char* key, T& out, Reader reader) {
    if (const json* v = get(key)) {
      ACLIGHT_TRY_ASSIGN(out, reader(*v, at(key)));
    } else if (!lenient_ && missing_.empty()) {
      missing_ = key;
    }
    return {};
  }
  // An optional scalar: left at its default when absent, in either mode.
  template <class T, class Reader>
  Status opt(const char* key, T& out, Reader reader) {
    if (const json* v = get(key)) {
      ACLIGHT_TRY_ASSIGN(out, reader(*v, at(key)));
    }
    return {};
  }
  // Each element of the optional array `key`: element(value, path of the element).
  template <class Element>
  Status each(const char* key, Element element) {
    const json* a = get(key);
    if (a == nullptr) return {};
    const std::string ap = at(key);
    ACLIGHT_TRY(expect_array(*a, ap));
    for (std::size_t i = 0; i < a->size(); ++i) ACLIGHT_TRY(element((*a)[i], index(ap, i)));
    return {};
  }
  // A required nested object, read by read(value, path).
  template <class Read>
  Status object(const char* key, Read read) {
    if (const json* v = get(key)) {
      ACLIGHT_TRY(read(*v, at(key)));
    } else if (!lenient_ && missing_.empty()) {
      missing_ = key;
    }
    return {};
  }

  Status done() const {
    if (lenient_) return {};
    for (auto it = obj_.begin(); it != obj_.end(); ++it) {
      const std::string& key = it.key();
      if (key == "aclight_sample") continue;  // a note, ignored (data/builtin_region.json)
      bool known = false;
      for (const char* k : known_) known = known || key == k;
      if (!known) return fail(ErrorCode::kParse, join(path_, key.c_str()), unknown_why(key));
    }
    if (!missing_.empty()) {
      return fail(ErrorCode::kParse, join(path_, missing_.c_str()), "missing required key");
    }
    return {};
  }

 private:
  // "unknown key", with the nearest key of this object when it is within two edits.
  std::string unknown_why(const std::string& key) const {
    std::string why = "unknown key";
    std::size_t best = 3;
    const char* nearest = nullptr;
    for (const char* k : known_) {
      const std::size_t d = edit_distance(key, k);
      if (d < best) {
        best = d;
        nearest = k;
      }
    }
    if (nearest != nullptr) why += std::string(" (did you mean \"") + nearest + "\"?)";
    return why + " (--lenient ignores it)";
  }
  const json& obj_;
  std::string path_;
  bool lenient_;
  std::vector<const char*> known_;
  std::string missing_;
};

// What every reader below shares: strict or lenient.
struct Reading {
  bool lenient = false;
  Fields fields(const json& obj, const std::string& path) const {
    return Fields(obj, path, lenient);
  }
};

Status read_sky_object(const Reading& rd, const json& jo, const std::string& q, SkyObject& o) {
  ACLIGHT_TRY(expect_object(jo, q));
  Fields fo = rd.fields(jo, q);
  ACLIGHT_TRY(fo.req("begin_time", o.begin_time, read_f32));
  ACLIGHT_TRY(fo.req("end_time", o.end_time, read_f32));
  ACLIGHT_TRY(fo.req("begin_angle", o.begin_angle, read_f32));
  ACLIGHT_TRY(fo.req("end_angle", o.end_angle, read_f32));
  ACLIGHT_TRY(fo.req("tex_velocity_x", o.tex_velocity_x, read_f32));
  ACLIGHT_TRY(fo.req("tex_velocity_y", o.tex_velocity_y, read_f32));
  ACLIGHT_TRY(fo.req("default_gfx_object_id", o.default_gfx_object_id, read_u32));
  ACLIGHT_TRY(fo.req("default_pes_object_id", o.default_pes_object_id, read_u32));
  ACLIGHT_TRY(fo.req("properties", o.properties, read_u32));
  return fo.done();
}

Status read_replace(const Reading& rd, const json& jr, const std::string& rq,
                    std::size_t sky_objects, SkyObjectReplace& r) {
  ACLIGHT_TRY(expect_object(jr, rq));
  Fields fr = rd.fields(jr, rq);
  ACLIGHT_TRY(fr.req("object_index", r.object_index, read_u32));
  ACLIGHT_TRY(fr.req("gfx_obj_id", r.gfx_obj_id, read_u32));
  ACLIGHT_TRY(fr.req("rotate", r.rotate, read_f32));
  ACLIGHT_TRY(fr.req("transparent", r.transparent, read_f32));
  ACLIGHT_TRY(fr.req("luminosity", r.luminosity, read_f32));
  ACLIGHT_TRY(fr.req("max_bright", r.max_bright, read_f32));
  ACLIGHT_TRY(fr.done());
  // The binary decoder's rule (SkyDesc::UnPack resolves the index unchecked): no wild indices.
  if (r.object_index >= sky_objects) {
    return fail(ErrorCode::kBadIndex, join(rq, "object_index"),
                std::to_string(r.object_index) + " is out of range: the day group has " +
                    std::to_string(sky_objects) + " sky objects");
  }
  return {};
}

Status read_sky_time(const Reading& rd, const json& jt, const std::string& q,
                     std::size_t sky_objects, SkyTimeOfDay& k) {
  ACLIGHT_TRY(expect_object(jt, q));
  Fields ft = rd.fields(jt, q);
  ACLIGHT_TRY(ft.req("begin", k.begin, read_f32));
  ACLIGHT_TRY(ft.req("dir_bright", k.dir_bright, read_f32));
  ACLIGHT_TRY(ft.req("dir_heading", k.dir_heading, read_f32));
  ACLIGHT_TRY(ft.req("dir_pitch", k.dir_pitch, read_f32));
  ACLIGHT_TRY(ft.req("dir_color", k.dir_color, read_u32));
  ACLIGHT_TRY(ft.req("amb_bright", k.amb_bright, read_f32));
  ACLIGHT_TRY(ft.req("amb_color", k.amb_color, read_u32));
  ACLIGHT_TRY(ft.req("min_world_fog", k.min_world_fog, read_f32));
  ACLIGHT_TRY(ft.req("max_world_fog", k.max_world_fog, read_f32));
  ACLIGHT_TRY(ft.req("world_fog_color", k.world_fog_color, read_u32));
  ACLIGHT_TRY(ft.req("world_fog", k.world_fog, read_flag_i32));
  ACLIGHT_TRY(ft.each("sky_obj_replace", [&](const json& jr, const std::string& rq) {
    return read_replace(rd, jr, rq, sky_objects, k.sky_obj_replace.emplace_back());
  }));
  return ft.done();
}

Status read_day_group(const Reading& rd, const json& jg, const std::string& p, DayGroup& g) {
  ACLIGHT_TRY(expect_object(jg, p));
  Fields fg = rd.fields(jg, p);
  ACLIGHT_TRY(fg.req("chance_of_occur", g.chance_of_occur, read_f32));
  ACLIGHT_TRY(fg.req("name", g.name, read_string));
  ACLIGHT_TRY(fg.each("sky_objects", [&](const json& jo, const std::string& q) {
    return read_sky_object(rd, jo, q, g.sky_objects.emplace_back());
  }));
  ACLIGHT_TRY(fg.each("sky_times", [&](const json& jt, const std::string& q) {
    return read_sky_time(rd, jt, q, g.sky_objects.size(), g.sky_times.emplace_back());
  }));
  return fg.done();
}

Status read_sky(const Reading& rd, const json& js, const std::string& path, SkyDesc& sky) {
  ACLIGHT_TRY(expect_object(js, path));
  Fields fs = rd.fields(js, path);
  ACLIGHT_TRY(fs.req("tick_size", sky.tick_size, read_f64));
  ACLIGHT_TRY(fs.req("light_tick_size", sky.light_tick_size, read_f64));
  ACLIGHT_TRY(fs.each("day_groups", [&](const json& jg, const std::string& p) {
    return read_day_group(rd, jg, p, sky.day_groups.emplace_back());
  }));
  return fs.done();
}

Status read_sound(const Reading& rd, const json& js, const std::string& path, SoundDesc& sound) {
  ACLIGHT_TRY(expect_object(js, path));
  Fields fs = rd.fields(js, path);
  ACLIGHT_TRY(fs.each("stb_desc", [&](const json& jd, const std::string& p) -> Status {
    ACLIGHT_TRY(expect_object(jd, p));
    Fields fd = rd.fields(jd, p);
    AmbientSTBDesc& d = sound.stb_desc.emplace_back();
    ACLIGHT_TRY(fd.req("stb_id", d.stb_id, read_u32));
    ACLIGHT_TRY(fd.each("ambient_sounds", [&](const json& ja, const std::string& q) -> Status {
      ACLIGHT_TRY(expect_object(ja, q));
      Fields fa = rd.fields(ja, q);
      AmbientSoundDesc& a = d.ambient_sounds.emplace_back();
      ACLIGHT_TRY(fa.req("stype", a.stype, read_u32));
      ACLIGHT_TRY(fa.req("volume", a.volume, read_f32));
      ACLIGHT_TRY(fa.req("base_chance", a.base_chance, read_f32));
      ACLIGHT_TRY(fa.req("min_rate", a.min_rate, read_f32));
      ACLIGHT_TRY(fa.req("max_rate", a.max_rate, read_f32));
      return fa.done();
    }));
    return fd.done();
  }));
  return fs.done();
}

Status read_u32_list(Fields& obj, const char* key, std::vector<std::uint32_t>& out) {
  return obj.each(key, [&](const json& v, const std::string& q) -> Status {
    ACLIGHT_TRY_ASSIGN(out.emplace_back(), read_u32(v, q));
    return {};
  });
}

Status read_scene(const Reading& rd, const json& js, const std::string& path, SceneDesc& scene) {
  ACLIGHT_TRY(expect_object(js, path));
  Fields fs = rd.fields(js, path);
  ACLIGHT_TRY(fs.each("scene_types", [&](const json& jt, const std::string& p) -> Status {
    ACLIGHT_TRY(expect_object(jt, p));
    Fields ft = rd.fields(jt, p);
    SceneType& t = scene.scene_types.emplace_back();
    ACLIGHT_TRY(ft.req("stb_index", t.stb_index, read_u32));
    ACLIGHT_TRY(read_u32_list(ft, "scenes", t.scenes));
    return ft.done();
  }));
  return fs.done();
}

Status read_alpha_maps(const Reading& rd, Fields& fm, const char* key,
                       std::vector<TerrainAlphaMap>& out) {
  return fm.each(key, [&](const json& ja, const std::string& q) -> Status {
    ACLIGHT_TRY(expect_object(ja, q));
    Fields fa = rd.fields(ja, q);
    TerrainAlphaMap& a = out.emplace_back();
    ACLIGHT_TRY(fa.req("tcode", a.tcode, read_u32));
    ACLIGHT_TRY(fa.req("texture_id", a.texture_id, read_u32));
    return fa.done();
  });
}

Status read_terrain_tex(const Reading& rd, const json& jd, const std::string& q, TMTerrainDesc& d) {
  ACLIGHT_TRY(expect_object(jd, q));
  Fields fd = rd.fields(jd, q);
  TerrainTex& x = d.tex;
  ACLIGHT_TRY(fd.req("terrain_type", d.terrain_type, read_u32));
  ACLIGHT_TRY(fd.req("tex_gid", x.tex_gid, read_u32));
  ACLIGHT_TRY(fd.req("tex_tiling", x.tex_tiling, read_u32));
  ACLIGHT_TRY(fd.req("max_vert_bright", x.max_vert_bright, read_u32));
  ACLIGHT_TRY(fd.req("min_vert_bright", x.min_vert_bright, read_u32));
  ACLIGHT_TRY(fd.req("max_vert_saturate", x.max_vert_saturate, read_u32));
  ACLIGHT_TRY(fd.req("min_vert_saturate", x.min_vert_saturate, read_u32));
  ACLIGHT_TRY(fd.req("max_vert_hue", x.max_vert_hue, read_u32));
  ACLIGHT_TRY(fd.req("min_vert_hue", x.min_vert_hue, read_u32));
  ACLIGHT_TRY(fd.req("detail_tex_tiling", x.detail_tex_tiling, read_u32));
  ACLIGHT_TRY(fd.req("detail_tex_gid", x.detail_tex_gid, read_u32));
  return fd.done();
}

Status read_tex_merge(const Reading& rd, const json& jm, const std::string& p, TexMerge& m) {
  ACLIGHT_TRY(expect_object(jm, p));
  Fields fm = rd.fields(jm, p);
  ACLIGHT_TRY(fm.req("base_tex_size", m.base_tex_size, read_u32));
  ACLIGHT_TRY(read_alpha_maps(rd, fm, "corner_terrain_maps", m.corner_terrain_maps));
  ACLIGHT_TRY(read_alpha_maps(rd, fm, "side_terrain_maps", m.side_terrain_maps));
  ACLIGHT_TRY(fm.each("road_maps", [&](const json& ja, const std::string& q) -> Status {
    ACLIGHT_TRY(expect_object(ja, q));
    Fields fa = rd.fields(ja, q);
    RoadAlphaMap& a = m.road_maps.emplace_back();
    ACLIGHT_TRY(fa.req("rcode", a.rcode, read_u32));
    ACLIGHT_TRY(fa.req("texture_id", a.texture_id, read_u32));
    return fa.done();
  }));
  ACLIGHT_TRY(fm.each("terrain_desc", [&](const json& jd, const std::string& q) {
    return read_terrain_tex(rd, jd, q, m.terrain_desc.emplace_back());
  }));
  return fm.done();
}

Status read_land_surf(const Reading& rd, const json& jl, const std::string& lp, LandSurf& s) {
  ACLIGHT_TRY(expect_object(jl, lp));
  Fields fl = rd.fields(jl, lp);
  ACLIGHT_TRY(fl.req("selector", s.selector, read_u32));
  // The binary decoder's rule: only TexMerge (selector 0) is supported.
  if (s.selector != 0) {
    return fail(ErrorCode::kUnsupported, join(lp, "selector"),
                std::to_string(s.selector) +
                    ": a PalShift land surface (only TexMerge, selector 0, is supported)");
  }
  ACLIGHT_TRY(fl.object("tex_merge", [&](const json& jm, const std::string& mp) {
    return read_tex_merge(rd, jm, mp, s.tex_merge);
  }));
  return fl.done();
}

// docs/terrain-texture.md "Region parts".
Status read_terrain(const Reading& rd, const json& jt, const std::string& path, TerrainDesc& t) {
  ACLIGHT_TRY(expect_object(jt, path));
  Fields ft = rd.fields(jt, path);
  ACLIGHT_TRY(ft.each("terrain_types", [&](const json& jy, const std::string& q) -> Status {
    ACLIGHT_TRY(expect_object(jy, q));
    Fields fy = rd.fields(jy, q);
    TerrainType& tt = t.terrain_types.emplace_back();
    ACLIGHT_TRY(fy.req("name", tt.name, read_string));
    ACLIGHT_TRY(fy.req("color", tt.color, read_u32));
    ACLIGHT_TRY(read_u32_list(fy, "scene_types", tt.scene_types));
    return fy.done();
  }));
  ACLIGHT_TRY(ft.object("land_surf", [&](const json& jl, const std::string& lp) {
    return read_land_surf(rd, jl, lp, t.land_surf);
  }));
  return ft.done();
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

Status read_land_defs(const Reading& rd, const json& jl, const std::string& p, LandDefs& l) {
  ACLIGHT_TRY(expect_object(jl, p));
  Fields fl = rd.fields(jl, p);
  ACLIGHT_TRY(fl.req("num_block_length", l.num_block_length, read_i32));
  ACLIGHT_TRY(fl.req("num_block_width", l.num_block_width, read_i32));
  ACLIGHT_TRY(fl.req("square_length", l.square_length, read_f32));
  ACLIGHT_TRY(fl.req("lblock_length", l.lblock_length, read_i32));
  ACLIGHT_TRY(fl.req("vertex_per_cell", l.vertex_per_cell, read_i32));
  ACLIGHT_TRY(fl.req("max_obj_height", l.max_obj_height, read_f32));
  ACLIGHT_TRY(fl.req("sky_height", l.sky_height, read_f32));
  ACLIGHT_TRY(fl.req("road_width", l.road_width, read_f32));
  // The height table has a fixed length: required in strict mode like a scalar.
  ACLIGHT_TRY(fl.object("land_height_table", [&](const json& t, const std::string& tp) -> Status {
    ACLIGHT_TRY(expect_array(t, tp));
    if (t.size() != l.land_height_table.size()) {
      return fail(ErrorCode::kBadCount, tp,
                  "has " + std::to_string(t.size()) + " entries, the record holds exactly 256");
    }
    for (std::size_t i = 0; i < t.size(); ++i) {
      ACLIGHT_TRY_ASSIGN(l.land_height_table[i], read_f32(t[i], index(tp, i)));
    }
    return {};
  }));
  return fl.done();
}

Status read_game_time(const Reading& rd, const json& jg, const std::string& p, GameTime& g) {
  ACLIGHT_TRY(expect_object(jg, p));
  Fields fg = rd.fields(jg, p);
  ACLIGHT_TRY(fg.req("zero_time_of_year", g.zero_time_of_year, read_f64));
  ACLIGHT_TRY(fg.req("zero_year", g.zero_year, read_i32));
  ACLIGHT_TRY(fg.req("day_length", g.day_length, read_f32));
  ACLIGHT_TRY(fg.req("days_per_year", g.days_per_year, read_i32));
  ACLIGHT_TRY(fg.req("year_spec", g.year_spec, read_string));
  ACLIGHT_TRY(fg.each("times_of_day", [&](const json& jt, const std::string& q) -> Status {
    ACLIGHT_TRY(expect_object(jt, q));
    Fields ft = rd.fields(jt, q);
    TimeOfDay& t = g.times_of_day.emplace_back();
    ACLIGHT_TRY(ft.req("start", t.start, read_f32));
    ACLIGHT_TRY(ft.req("is_night", t.is_night, read_bool32));
    ACLIGHT_TRY(ft.req("name", t.name, read_string));
    return ft.done();
  }));
  ACLIGHT_TRY(fg.each("days_of_the_week", [&](const json& jd, const std::string& q) -> Status {
    ACLIGHT_TRY_ASSIGN(g.days_of_the_week.emplace_back(), read_string(jd, q));
    return {};
  }));
  ACLIGHT_TRY(fg.each("seasons", [&](const json& js, const std::string& q) -> Status {
    ACLIGHT_TRY(expect_object(js, q));
    Fields fs = rd.fields(js, q);
    Season& s = g.seasons.emplace_back();
    ACLIGHT_TRY(fs.req("start_date", s.start_date, read_i32));
    ACLIGHT_TRY(fs.req("name", s.name, read_string));
    return fs.done();
  }));
  return fg.done();
}

// An optional part: absent or null means the region does not have it.
const json* part(Fields& f, const char* key) {
  const json* v = f.get(key);
  return v != nullptr && v->is_null() ? nullptr : v;
}

Result<Region> read_region(const Reading& rd, const json& js) {
  Region region;
  ACLIGHT_TRY(expect_object(js, "(root)"));
  Fields fr = rd.fields(js, "");
  ACLIGHT_TRY(fr.req("id", region.id, read_u32));
  ACLIGHT_TRY(fr.req("number", region.number, read_u32));
  ACLIGHT_TRY(fr.req("version", region.version, read_u32));
  if (region.version != 3) {
    return fail(ErrorCode::kBadVersion, "version",
                std::to_string(region.version) + " (the retail client requires exactly 3)");
  }
  ACLIGHT_TRY(fr.req("name", region.name, read_string));
  ACLIGHT_TRY(fr.object("land_defs", [&](const json& jl, const std::string& p) {
    return read_land_defs(rd, jl, p, region.land_defs);
  }));
  ACLIGHT_TRY(fr.object("game_time", [&](const json& jg, const std::string& p) {
    return read_game_time(rd, jg, p, region.game_time);
  }));

  const json* jsky = part(fr, "sky");
  if (const json* m = fr.get("parts_mask")) {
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
  if (jsky) ACLIGHT_TRY(read_sky(rd, *jsky, "sky", region.sky.emplace()));
  const json* jsound = part(fr, "sound");
  const json* jscene = part(fr, "scene");
  ACLIGHT_TRY(part_needs_bit(jsound, region.parts_mask, kRegionPartSound, "sound"));
  ACLIGHT_TRY(part_needs_bit(jscene, region.parts_mask, kRegionPartScene, "scene"));
  if (jsound) ACLIGHT_TRY(read_sound(rd, *jsound, "sound", region.sound.emplace()));
  if (jscene) ACLIGHT_TRY(read_scene(rd, *jscene, "scene", region.scene.emplace()));
  if (const json* jt = part(fr, "terrain")) {
    ACLIGHT_TRY(read_terrain(rd, *jt, "terrain", region.terrain.emplace()));
  }

  if (const json* t = fr.get("tail")) {
    if (!t->is_string()) return fail(ErrorCode::kParse, "tail", "expected a base64 string");
    auto bytes = base64_decode(t->get_ref<const std::string&>());
    if (!bytes) return fail(ErrorCode::kParse, "tail", bytes.error().message);
    region.tail = std::move(bytes).value();
  }
  ACLIGHT_TRY(fr.done());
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

Result<Region> region_from_json(std::string_view text, const RegionJsonOptions& options) {
  json js;
  try {
    js = json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {  // nlohmann reports parse errors by throwing
    return Error{ErrorCode::kParse, std::string("region JSON: ") + e.what()};
  }
  return read_region(Reading{options.lenient}, js);
}

}  // namespace aclight
