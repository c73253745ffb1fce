// Region -> JSON (docs/dat.md "Region JSON"). Written by hand rather than through nlohmann::json so
// floats can be emitted in float-shortest form (nlohmann prints the double, which for most floats
// is a long string like 0.15999999642372131).
#include <cmath>
#include <cstdio>
#include <cstring>

#include "aclight/json.hpp"
#include "common/hex.hpp"

namespace aclight {

namespace {

// A minimal pretty printer. Arrays of scalars stay on one line; objects and arrays of objects
// open one line per member.
class JsonOut {
 public:
  explicit JsonOut(int indent) : indent_(indent) {}

  void begin_object() { open('{'); }
  void end_object() { close('}'); }
  void begin_array(bool inline_items) {
    open('[');
    inline_.back() = inline_items;
  }
  void end_array() { close(']'); }

  void key(const char* k) {
    separator();
    string_literal(k);
    out_ += indent_ < 0 ? ":" : ": ";
    after_key_ = true;
  }
  void raw(const std::string& v) {
    separator();
    out_ += v;
  }
  void string(std::string_view cp1252) { raw_string(cp1252_to_utf8(cp1252)); }
  void raw_string(const std::string& utf8) {
    separator();
    string_literal(utf8);
  }

  std::string take() { return std::move(out_); }

 private:
  void open(char c) {
    separator();
    out_ += c;
    first_.push_back(true);
    inline_.push_back(false);
  }
  void close(char c) {
    bool empty = first_.back();
    bool inl = inline_.back();
    first_.pop_back();
    inline_.pop_back();
    if (!empty && !inl) newline();
    out_ += c;
  }
  void separator() {
    if (after_key_) {
      after_key_ = false;
      return;
    }
    if (first_.empty()) return;
    if (!first_.back()) out_ += ',';
    if (inline_.back()) {
      if (!first_.back() && indent_ >= 0) out_ += ' ';
    } else {
      newline();
    }
    first_.back() = false;
  }
  void newline() {
    if (indent_ < 0) return;
    out_ += '\n';
    out_.append(first_.size() * static_cast<std::size_t>(indent_), ' ');
  }
  void string_literal(std::string_view s) {
    out_ += '"';
    for (char ch : s) {
      auto c = static_cast<unsigned char>(ch);
      switch (c) {
        case '"':
          out_ += "\\\"";
          break;
        case '\\':
          out_ += "\\\\";
          break;
        case '\n':
          out_ += "\\n";
          break;
        case '\r':
          out_ += "\\r";
          break;
        case '\t':
          out_ += "\\t";
          break;
        case '\b':
          out_ += "\\b";
          break;
        case '\f':
          out_ += "\\f";
          break;
        default:
          if (c < 0x20 || c == 0x7F) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04X", c);
            out_ += buf;
          } else {
            out_ += ch;
          }
      }
    }
    out_ += '"';
  }

  int indent_;
  std::string out_;
  std::vector<bool> first_;
  std::vector<bool> inline_;
  bool after_key_ = false;
};

// `text` in double quotes (a JSON string of characters that need no escape).
std::string quoted(const std::string& text) {
  std::string out;
  out.reserve(text.size() + 2);
  out += '"';
  out += text;
  out += '"';
  return out;
}

std::string float_value(float f) {
  if (std::isfinite(f)) return format_float_shortest(f);
  if (std::isinf(f)) return f > 0 ? "\"inf\"" : "\"-inf\"";
  std::uint32_t bits;
  std::memcpy(&bits, &f, 4);
  return quoted("nan:" + detail::format_hex32(bits));
}

std::string double_value(double d) {
  if (std::isfinite(d)) return format_double_shortest(d);
  if (std::isinf(d)) return d > 0 ? "\"inf\"" : "\"-inf\"";
  std::uint64_t bits;
  std::memcpy(&bits, &d, 8);
  return quoted("nan:" + detail::format_hex64(bits));
}

std::string color_value(std::uint32_t argb) {
  return quoted(detail::format_hex32(argb));
}

void f(JsonOut& o, const char* k, float v) {
  o.key(k);
  o.raw(float_value(v));
}
void d(JsonOut& o, const char* k, double v) {
  o.key(k);
  o.raw(double_value(v));
}
void u(JsonOut& o, const char* k, std::uint32_t v) {
  o.key(k);
  o.raw(std::to_string(v));
}
void i(JsonOut& o, const char* k, std::int32_t v) {
  o.key(k);
  o.raw(std::to_string(v));
}
void c(JsonOut& o, const char* k, std::uint32_t v) {
  o.key(k);
  o.raw(color_value(v));
}
void s(JsonOut& o, const char* k, const std::string& v) {
  o.key(k);
  o.string(v);
}
// A u32 bool: true/false for 0/1, the whole integer otherwise (kept for exact round trips).
void b(JsonOut& o, const char* k, std::uint32_t v) {
  o.key(k);
  o.raw(v == 0 ? "false" : v == 1 ? "true" : std::to_string(v));
}

void write_sky(JsonOut& o, const SkyDesc& sky) {
  o.begin_object();
  d(o, "tick_size", sky.tick_size);
  d(o, "light_tick_size", sky.light_tick_size);
  o.key("day_groups");
  o.begin_array(false);
  for (const auto& g : sky.day_groups) {
    o.begin_object();
    f(o, "chance_of_occur", g.chance_of_occur);
    s(o, "name", g.name);
    o.key("sky_objects");
    o.begin_array(false);
    for (const auto& so : g.sky_objects) {
      o.begin_object();
      f(o, "begin_time", so.begin_time);
      f(o, "end_time", so.end_time);
      f(o, "begin_angle", so.begin_angle);
      f(o, "end_angle", so.end_angle);
      f(o, "tex_velocity_x", so.tex_velocity_x);
      f(o, "tex_velocity_y", so.tex_velocity_y);
      u(o, "default_gfx_object_id", so.default_gfx_object_id);
      u(o, "default_pes_object_id", so.default_pes_object_id);
      u(o, "properties", so.properties);
      o.end_object();
    }
    o.end_array();
    o.key("sky_times");
    o.begin_array(false);
    for (const auto& k : g.sky_times) {
      o.begin_object();
      f(o, "begin", k.begin);
      f(o, "dir_bright", k.dir_bright);
      f(o, "dir_heading", k.dir_heading);
      f(o, "dir_pitch", k.dir_pitch);
      c(o, "dir_color", k.dir_color);
      f(o, "amb_bright", k.amb_bright);
      c(o, "amb_color", k.amb_color);
      f(o, "min_world_fog", k.min_world_fog);
      f(o, "max_world_fog", k.max_world_fog);
      c(o, "world_fog_color", k.world_fog_color);
      i(o, "world_fog", k.world_fog);
      o.key("sky_obj_replace");
      o.begin_array(false);
      for (const auto& r : k.sky_obj_replace) {
        o.begin_object();
        u(o, "object_index", r.object_index);
        u(o, "gfx_obj_id", r.gfx_obj_id);
        f(o, "rotate", r.rotate);
        f(o, "transparent", r.transparent);
        f(o, "luminosity", r.luminosity);
        f(o, "max_bright", r.max_bright);
        o.end_object();
      }
      o.end_array();
      o.end_object();
    }
    o.end_array();
    o.end_object();
  }
  o.end_array();
  o.end_object();
}

void write_sound(JsonOut& o, const SoundDesc& sound) {
  o.begin_object();
  o.key("stb_desc");
  o.begin_array(false);
  for (const auto& sd : sound.stb_desc) {
    o.begin_object();
    u(o, "stb_id", sd.stb_id);
    o.key("ambient_sounds");
    o.begin_array(false);
    for (const auto& a : sd.ambient_sounds) {
      o.begin_object();
      u(o, "stype", a.stype);
      f(o, "volume", a.volume);
      f(o, "base_chance", a.base_chance);
      f(o, "min_rate", a.min_rate);
      f(o, "max_rate", a.max_rate);
      o.end_object();
    }
    o.end_array();
    o.end_object();
  }
  o.end_array();
  o.end_object();
}

void write_scene(JsonOut& o, const SceneDesc& scene) {
  o.begin_object();
  o.key("scene_types");
  o.begin_array(false);
  for (const auto& t : scene.scene_types) {
    o.begin_object();
    u(o, "stb_index", t.stb_index);
    o.key("scenes");
    o.begin_array(true);
    for (std::uint32_t id : t.scenes) o.raw(std::to_string(id));
    o.end_array();
    o.end_object();
  }
  o.end_array();
  o.end_object();
}

void write_alpha_maps(JsonOut& o, const char* k, const std::vector<TerrainAlphaMap>& maps) {
  o.key(k);
  o.begin_array(false);
  for (const auto& m : maps) {
    o.begin_object();
    u(o, "tcode", m.tcode);
    u(o, "texture_id", m.texture_id);
    o.end_object();
  }
  o.end_array();
}

// docs/terrain-texture.md "Region parts": the key names of the terrain part.
void write_terrain(JsonOut& o, const TerrainDesc& t) {
  o.begin_object();
  o.key("terrain_types");
  o.begin_array(false);
  for (const auto& tt : t.terrain_types) {
    o.begin_object();
    s(o, "name", tt.name);
    c(o, "color", tt.color);
    o.key("scene_types");
    o.begin_array(true);
    for (std::uint32_t i : tt.scene_types) o.raw(std::to_string(i));
    o.end_array();
    o.end_object();
  }
  o.end_array();
  o.key("land_surf");
  o.begin_object();
  u(o, "selector", t.land_surf.selector);
  const TexMerge& m = t.land_surf.tex_merge;
  o.key("tex_merge");
  o.begin_object();
  u(o, "base_tex_size", m.base_tex_size);
  write_alpha_maps(o, "corner_terrain_maps", m.corner_terrain_maps);
  write_alpha_maps(o, "side_terrain_maps", m.side_terrain_maps);
  o.key("road_maps");
  o.begin_array(false);
  for (const auto& r : m.road_maps) {
    o.begin_object();
    u(o, "rcode", r.rcode);
    u(o, "texture_id", r.texture_id);
    o.end_object();
  }
  o.end_array();
  o.key("terrain_desc");
  o.begin_array(false);
  for (const auto& dsc : m.terrain_desc) {
    const TerrainTex& x = dsc.tex;
    o.begin_object();
    u(o, "terrain_type", dsc.terrain_type);
    u(o, "tex_gid", x.tex_gid);
    u(o, "tex_tiling", x.tex_tiling);
    u(o, "max_vert_bright", x.max_vert_bright);
    u(o, "min_vert_bright", x.min_vert_bright);
    u(o, "max_vert_saturate", x.max_vert_saturate);
    u(o, "min_vert_saturate", x.min_vert_saturate);
    u(o, "max_vert_hue", x.max_vert_hue);
    u(o, "min_vert_hue", x.min_vert_hue);
    u(o, "detail_tex_tiling", x.detail_tex_tiling);
    u(o, "detail_tex_gid", x.detail_tex_gid);
    o.end_object();
  }
  o.end_array();
  o.end_object();
  o.end_object();
  o.end_object();
}

}  // namespace

std::string region_to_json(const Region& region, int indent) {
  JsonOut o(indent);
  o.begin_object();
  u(o, "id", region.id);
  u(o, "number", region.number);
  u(o, "version", region.version);
  s(o, "name", region.name);

  const LandDefs& l = region.land_defs;
  o.key("land_defs");
  o.begin_object();
  i(o, "num_block_length", l.num_block_length);
  i(o, "num_block_width", l.num_block_width);
  f(o, "square_length", l.square_length);
  i(o, "lblock_length", l.lblock_length);
  i(o, "vertex_per_cell", l.vertex_per_cell);
  f(o, "max_obj_height", l.max_obj_height);
  f(o, "sky_height", l.sky_height);
  f(o, "road_width", l.road_width);
  o.key("land_height_table");
  o.begin_array(true);
  for (float h : l.land_height_table) o.raw(float_value(h));
  o.end_array();
  o.end_object();

  const GameTime& g = region.game_time;
  o.key("game_time");
  o.begin_object();
  d(o, "zero_time_of_year", g.zero_time_of_year);
  i(o, "zero_year", g.zero_year);
  f(o, "day_length", g.day_length);
  i(o, "days_per_year", g.days_per_year);
  s(o, "year_spec", g.year_spec);
  o.key("times_of_day");
  o.begin_array(false);
  for (const auto& t : g.times_of_day) {
    o.begin_object();
    f(o, "start", t.start);
    b(o, "is_night", t.is_night);
    s(o, "name", t.name);
    o.end_object();
  }
  o.end_array();
  o.key("days_of_the_week");
  o.begin_array(true);
  for (const auto& w : g.days_of_the_week) o.string(w);
  o.end_array();
  o.key("seasons");
  o.begin_array(false);
  for (const auto& se : g.seasons) {
    o.begin_object();
    i(o, "start_date", se.start_date);
    s(o, "name", se.name);
    o.end_object();
  }
  o.end_array();
  o.end_object();

  u(o, "parts_mask", region.parts_mask);
  if (region.parts_mask & kRegionPartSky) {
    o.key("sky");
    write_sky(o, region.sky ? *region.sky : SkyDesc{});
  }
  if (region.sound) {
    o.key("sound");
    write_sound(o, *region.sound);
  }
  if (region.scene) {
    o.key("scene");
    write_scene(o, *region.scene);
  }
  if (region.terrain) {
    o.key("terrain");
    write_terrain(o, *region.terrain);
  }
  o.key("tail");
  o.raw_string(base64_encode(region.tail));
  o.end_object();
  return o.take();
}

}  // namespace aclight
