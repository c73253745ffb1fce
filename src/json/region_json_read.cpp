// JSON -> Region (DESIGN.md "Region JSON"; the conventions are listed in aclight/json.hpp).
// Every error names the JSON path of the offending value, e.g. sky.day_groups[2].sky_times[0].
#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

#include "aclight/json.hpp"
#include "common/hex.hpp"

namespace aclight {

namespace {

using nlohmann::json;

struct ReadError {
  Error error;
};

[[noreturn]] void fail(ErrorCode code, const std::string& path, const std::string& why) {
  throw ReadError{Error{code, "region JSON: " + path + ": " + why}};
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

void expect_object(const json& v, const std::string& path) {
  if (!v.is_object()) fail(ErrorCode::kParse, path, "expected an object");
}
const json& expect_array(const json& v, const std::string& path) {
  if (!v.is_array()) fail(ErrorCode::kParse, path, "expected an array");
  return v;
}

// "0x..." (hex) or a decimal string into a u64 (common/hex.hpp), or fails.
std::uint64_t parse_uint_string(const std::string& s, const std::string& path) {
  const std::optional<std::uint64_t> v = detail::parse_uint(s);
  if (!v) fail(ErrorCode::kParse, path, "\"" + s + "\" is not an integer");
  return *v;
}

std::uint32_t read_u32(const json& v, const std::string& path) {
  std::uint64_t x = 0;
  if (v.is_number_unsigned()) {
    x = v.get<std::uint64_t>();
  } else if (v.is_number_integer()) {
    fail(ErrorCode::kBadValue, path, "negative value where an unsigned 32-bit integer is expected");
  } else if (v.is_string()) {
    x = parse_uint_string(v.get<std::string>(), path);
  } else {
    fail(ErrorCode::kParse, path, "expected an unsigned integer or a \"0x...\" string");
  }
  if (x > 0xFFFFFFFFull) fail(ErrorCode::kBadValue, path, "value does not fit in 32 bits");
  return static_cast<std::uint32_t>(x);
}

std::int32_t read_i32(const json& v, const std::string& path) {
  if (!v.is_number_integer()) fail(ErrorCode::kParse, path, "expected an integer");
  if (v.is_number_unsigned()) {
    auto x = v.get<std::uint64_t>();
    if (x > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max())) {
      fail(ErrorCode::kBadValue, path, "value does not fit in a signed 32-bit integer");
    }
    return static_cast<std::int32_t>(x);
  }
  auto x = v.get<std::int64_t>();
  if (x < std::numeric_limits<std::int32_t>::min() ||
      x > std::numeric_limits<std::int32_t>::max()) {
    fail(ErrorCode::kBadValue, path, "value does not fit in a signed 32-bit integer");
  }
  return static_cast<std::int32_t>(x);
}

// A u32 bool: true/false or an integer (kept whole).
std::uint32_t read_bool32(const json& v, const std::string& path) {
  if (v.is_boolean()) return v.get<bool>() ? 1u : 0u;
  return read_u32(v, path);
}
std::int32_t read_flag_i32(const json& v, const std::string& path) {
  if (v.is_boolean()) return v.get<bool>() ? 1 : 0;
  return read_i32(v, path);
}

// Non-finite values arrive as strings (see json.hpp): "inf", "-inf", "nan" or "nan:0x<bits>".
struct Special {
  double value = 0.0;
  bool has_bits = false;
  std::uint64_t bits = 0;
};
Special read_special(const std::string& s, const std::string& path) {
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
    out.bits = parse_uint_string(s.substr(4), path);
  } else {
    fail(ErrorCode::kParse, path, "\"" + s + "\" is not a number");
  }
  return out;
}

float read_f32(const json& v, const std::string& path) {
  if (v.is_string()) {
    Special sp = read_special(v.get<std::string>(), path);
    if (!sp.has_bits) return static_cast<float>(sp.value);
    float f;
    auto b32 = static_cast<std::uint32_t>(sp.bits);
    std::memcpy(&f, &b32, 4);
    if (sp.bits > 0xFFFFFFFFull || !std::isnan(f)) {
      fail(ErrorCode::kBadValue, path, "not a float NaN bit pattern");
    }
    return f;
  }
  if (!v.is_number()) fail(ErrorCode::kParse, path, "expected a number");
  // The file holds the float's shortest decimal form; the nearest double rounds back to it.
  float f = static_cast<float>(v.get<double>());
  if (std::isinf(f)) fail(ErrorCode::kBadValue, path, "value out of float range");
  return f;
}

double read_f64(const json& v, const std::string& path) {
  if (v.is_string()) {
    Special sp = read_special(v.get<std::string>(), path);
    if (!sp.has_bits) return sp.value;
    double d;
    std::memcpy(&d, &sp.bits, 8);
    if (!std::isnan(d)) fail(ErrorCode::kBadValue, path, "not a double NaN bit pattern");
    return d;
  }
  if (!v.is_number()) fail(ErrorCode::kParse, path, "expected a number");
  return v.get<double>();
}

std::string read_string(const json& v, const std::string& path) {
  if (!v.is_string()) fail(ErrorCode::kParse, path, "expected a string");
  auto r = utf8_to_cp1252(v.get_ref<const std::string&>());
  if (!r) fail(r.error().code, path, r.error().message);
  return std::move(r).value();
}

// Optional-member readers: leave the default when the key is absent.
template <class T, class F>
void opt(const json& obj, const std::string& path, const char* key, T& out, F reader) {
  if (const json* v = member(obj, key)) out = reader(*v, join(path, key));
}

void read_sky(const json& js, const std::string& path, SkyDesc& sky) {
  expect_object(js, path);
  opt(js, path, "tick_size", sky.tick_size, read_f64);
  opt(js, path, "light_tick_size", sky.light_tick_size, read_f64);
  const json* groups = member(js, "day_groups");
  if (!groups) return;
  std::string gpath = join(path, "day_groups");
  expect_array(*groups, gpath);
  for (std::size_t gi = 0; gi < groups->size(); ++gi) {
    const json& jg = (*groups)[gi];
    std::string p = index(gpath, gi);
    expect_object(jg, p);
    DayGroup& g = sky.day_groups.emplace_back();
    opt(jg, p, "chance_of_occur", g.chance_of_occur, read_f32);
    opt(jg, p, "name", g.name, read_string);
    if (const json* objs = member(jg, "sky_objects")) {
      std::string op = join(p, "sky_objects");
      expect_array(*objs, op);
      for (std::size_t oi = 0; oi < objs->size(); ++oi) {
        const json& jo = (*objs)[oi];
        std::string q = index(op, oi);
        expect_object(jo, q);
        SkyObject& o = g.sky_objects.emplace_back();
        opt(jo, q, "begin_time", o.begin_time, read_f32);
        opt(jo, q, "end_time", o.end_time, read_f32);
        opt(jo, q, "begin_angle", o.begin_angle, read_f32);
        opt(jo, q, "end_angle", o.end_angle, read_f32);
        opt(jo, q, "tex_velocity_x", o.tex_velocity_x, read_f32);
        opt(jo, q, "tex_velocity_y", o.tex_velocity_y, read_f32);
        opt(jo, q, "default_gfx_object_id", o.default_gfx_object_id, read_u32);
        opt(jo, q, "default_pes_object_id", o.default_pes_object_id, read_u32);
        opt(jo, q, "properties", o.properties, read_u32);
      }
    }
    if (const json* times = member(jg, "sky_times")) {
      std::string tp = join(p, "sky_times");
      expect_array(*times, tp);
      for (std::size_t ti = 0; ti < times->size(); ++ti) {
        const json& jt = (*times)[ti];
        std::string q = index(tp, ti);
        expect_object(jt, q);
        SkyTimeOfDay& k = g.sky_times.emplace_back();
        opt(jt, q, "begin", k.begin, read_f32);
        opt(jt, q, "dir_bright", k.dir_bright, read_f32);
        opt(jt, q, "dir_heading", k.dir_heading, read_f32);
        opt(jt, q, "dir_pitch", k.dir_pitch, read_f32);
        opt(jt, q, "dir_color", k.dir_color, read_u32);
        opt(jt, q, "amb_bright", k.amb_bright, read_f32);
        opt(jt, q, "amb_color", k.amb_color, read_u32);
        opt(jt, q, "min_world_fog", k.min_world_fog, read_f32);
        opt(jt, q, "max_world_fog", k.max_world_fog, read_f32);
        opt(jt, q, "world_fog_color", k.world_fog_color, read_u32);
        opt(jt, q, "world_fog", k.world_fog, read_flag_i32);
        if (const json* reps = member(jt, "sky_obj_replace")) {
          std::string rp = join(q, "sky_obj_replace");
          expect_array(*reps, rp);
          for (std::size_t ri = 0; ri < reps->size(); ++ri) {
            const json& jr = (*reps)[ri];
            std::string rq = index(rp, ri);
            expect_object(jr, rq);
            SkyObjectReplace& r = k.sky_obj_replace.emplace_back();
            opt(jr, rq, "object_index", r.object_index, read_u32);
            opt(jr, rq, "gfx_obj_id", r.gfx_obj_id, read_u32);
            opt(jr, rq, "rotate", r.rotate, read_f32);
            opt(jr, rq, "transparent", r.transparent, read_f32);
            opt(jr, rq, "luminosity", r.luminosity, read_f32);
            opt(jr, rq, "max_bright", r.max_bright, read_f32);
            // Same rule as the binary decoder (retail-behaviour §2.1): no wild indices.
            if (r.object_index >= g.sky_objects.size()) {
              fail(ErrorCode::kBadIndex, join(rq, "object_index"),
                   std::to_string(r.object_index) + " is out of range: the day group has " +
                       std::to_string(g.sky_objects.size()) + " sky objects");
            }
          }
        }
      }
    }
  }
}

Region read_region(const json& js) {
  Region region;
  const std::string root;
  expect_object(js, "(root)");
  opt(js, root, "id", region.id, read_u32);
  opt(js, root, "number", region.number, read_u32);
  opt(js, root, "version", region.version, read_u32);
  if (region.version != 3) {
    fail(ErrorCode::kBadVersion, "version",
         std::to_string(region.version) + " (the retail client requires exactly 3)");
  }
  opt(js, root, "name", region.name, read_string);

  if (const json* jl = member(js, "land_defs")) {
    const std::string p = "land_defs";
    expect_object(*jl, p);
    LandDefs& l = region.land_defs;
    opt(*jl, p, "num_block_length", l.num_block_length, read_i32);
    opt(*jl, p, "num_block_width", l.num_block_width, read_i32);
    opt(*jl, p, "square_length", l.square_length, read_f32);
    opt(*jl, p, "lblock_length", l.lblock_length, read_i32);
    opt(*jl, p, "vertex_per_cell", l.vertex_per_cell, read_i32);
    opt(*jl, p, "max_obj_height", l.max_obj_height, read_f32);
    opt(*jl, p, "sky_height", l.sky_height, read_f32);
    opt(*jl, p, "road_width", l.road_width, read_f32);
    if (const json* t = member(*jl, "land_height_table")) {
      std::string tp = "land_defs.land_height_table";
      expect_array(*t, tp);
      if (t->size() != l.land_height_table.size()) {
        fail(ErrorCode::kBadCount, tp,
             "has " + std::to_string(t->size()) + " entries, the record holds exactly 256");
      }
      for (std::size_t i = 0; i < t->size(); ++i) {
        l.land_height_table[i] = read_f32((*t)[i], index(tp, i));
      }
    }
  }

  if (const json* jg = member(js, "game_time")) {
    const std::string p = "game_time";
    expect_object(*jg, p);
    GameTime& g = region.game_time;
    opt(*jg, p, "zero_time_of_year", g.zero_time_of_year, read_f64);
    opt(*jg, p, "zero_year", g.zero_year, read_i32);
    opt(*jg, p, "day_length", g.day_length, read_f32);
    opt(*jg, p, "days_per_year", g.days_per_year, read_i32);
    opt(*jg, p, "year_spec", g.year_spec, read_string);
    if (const json* a = member(*jg, "times_of_day")) {
      std::string ap = "game_time.times_of_day";
      expect_array(*a, ap);
      for (std::size_t i = 0; i < a->size(); ++i) {
        std::string q = index(ap, i);
        expect_object((*a)[i], q);
        TimeOfDay& t = g.times_of_day.emplace_back();
        opt((*a)[i], q, "start", t.start, read_f32);
        opt((*a)[i], q, "is_night", t.is_night, read_bool32);
        opt((*a)[i], q, "name", t.name, read_string);
      }
    }
    if (const json* a = member(*jg, "days_of_the_week")) {
      std::string ap = "game_time.days_of_the_week";
      expect_array(*a, ap);
      for (std::size_t i = 0; i < a->size(); ++i) {
        g.days_of_the_week.push_back(read_string((*a)[i], index(ap, i)));
      }
    }
    if (const json* a = member(*jg, "seasons")) {
      std::string ap = "game_time.seasons";
      expect_array(*a, ap);
      for (std::size_t i = 0; i < a->size(); ++i) {
        std::string q = index(ap, i);
        expect_object((*a)[i], q);
        Season& s = g.seasons.emplace_back();
        opt((*a)[i], q, "start_date", s.start_date, read_i32);
        opt((*a)[i], q, "name", s.name, read_string);
      }
    }
  }

  const json* jsky = member(js, "sky");
  if (jsky && jsky->is_null()) jsky = nullptr;
  if (const json* m = member(js, "parts_mask")) {
    region.parts_mask = read_u32(*m, "parts_mask");
    bool has_bit = (region.parts_mask & kRegionPartSky) != 0;
    if (has_bit != (jsky != nullptr)) {
      fail(ErrorCode::kBadValue, "parts_mask",
           has_bit ? "has the sky bit 0x10 but there is no \"sky\""
                   : "lacks the sky bit 0x10 but \"sky\" is present");
    }
  } else {
    region.parts_mask = jsky ? kRegionPartSky : 0u;
  }
  if (jsky) {
    region.sky.emplace();
    read_sky(*jsky, "sky", *region.sky);
  }

  if (const json* t = member(js, "tail")) {
    if (!t->is_string()) fail(ErrorCode::kParse, "tail", "expected a base64 string");
    auto bytes = base64_decode(t->get_ref<const std::string&>());
    if (!bytes) fail(ErrorCode::kParse, "tail", bytes.error().message);
    region.tail = std::move(bytes).value();
  }
  return region;
}

}  // namespace

Result<Region> region_from_json(std::string_view text) {
  json js;
  try {
    js = json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {
    return Error{ErrorCode::kParse, std::string("region JSON: ") + e.what()};
  }
  try {
    return read_region(js);
  } catch (const ReadError& e) {
    return e.error;
  } catch (const json::exception& e) {
    return Error{ErrorCode::kParse, std::string("region JSON: ") + e.what()};
  }
}

}  // namespace aclight
