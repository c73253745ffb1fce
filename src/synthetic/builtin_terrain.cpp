// The builtin procedural landscape and level ground (include/aclight/builtin_terrain.hpp).
// One smooth height function over the whole area is sampled at every vertex, so shared block
// edges agree; terrain types follow height and slope.
#include "aclight/builtin_terrain.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

#include "aclight/record_id.hpp"
#include "aclight/synthetic.hpp"

namespace aclight::embedded {
extern const unsigned char builtin_terrain_json[];
extern const std::size_t builtin_terrain_json_size;
}  // namespace aclight::embedded

namespace aclight {

namespace {

struct Bump {
  double u, v, radius, height;
};
struct Wave {
  double amplitude, wavelength, angle;
};
struct Params {
  TerrainArea area;
  double base = 0, water = 0, deep = 0, sand = 0, snow = 0, rock_slope = 1, water_floor = 1;
  std::vector<Bump> hills, lakes;
  std::vector<std::array<double, 2>> valley;
  double valley_width = 0.1, valley_depth = 0;
  std::vector<Wave> waves;
};

Result<Params> load_params() {
  const std::string text(reinterpret_cast<const char*>(embedded::builtin_terrain_json),
                         embedded::builtin_terrain_json_size);
  try {
    const auto j = nlohmann::json::parse(text);
    Params p;
    const std::string first = j.at("first_block").get<std::string>();
    const std::optional<std::uint32_t> parsed = parse_record_id(first);
    if (!parsed || *parsed > 0xFFFF)
      throw std::runtime_error("first_block \"" + first + "\" is not 0xXXYY");
    const std::uint32_t id = *parsed;
    p.area.block_x = static_cast<int>((id >> 8) & 0xFF);
    p.area.block_y = static_cast<int>(id & 0xFF);
    p.area.blocks = j.at("blocks").get<int>();
    p.base = j.at("base_height").get<double>();
    for (const auto& h : j.at("hills")) {
      p.hills.push_back({h.at("u"), h.at("v"), h.at("radius"), h.at("height")});
    }
    for (const auto& h : j.at("lakes")) {
      p.lakes.push_back({h.at("u"), h.at("v"), h.at("radius"), h.at("depth")});
    }
    for (const auto& pt : j.at("valley").at("points")) p.valley.push_back({pt.at(0), pt.at(1)});
    p.valley_width = j.at("valley").at("width");
    p.valley_depth = j.at("valley").at("depth");
    for (const auto& w : j.at("undulation")) {
      p.waves.push_back({w.at("amplitude"), w.at("wavelength"), w.at("angle")});
    }
    p.water = j.at("water_level");
    p.deep = j.at("deep_water");
    p.sand = j.at("sand_band");
    p.snow = j.at("snow_level");
    p.rock_slope = j.at("rock_slope");
    p.water_floor = j.at("water_floor_scale");
    return p;
  } catch (const std::exception& e) {
    return Error{ErrorCode::kParse, std::string("data/builtin_terrain.json: ") + e.what()};
  }
}

const Result<Params>& params() {
  static const Result<Params> p = load_params();
  return p;
}

double distance_to_segment(double u, double v, const std::array<double, 2>& a,
                           const std::array<double, 2>& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((u - a[0]) * dx + (v - a[1]) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = a[0] + t * dx - u, ey = a[1] + t * dy - v;
  return std::sqrt(ex * ex + ey * ey);
}

// Height in world units at area coordinates (u, v) and world offsets (x, y) from the area's SW.
double height_at(const Params& p, double u, double v, double x, double y) {
  double h = p.base;
  for (const Bump& b : p.hills) {
    const double du = u - b.u, dv = v - b.v;
    h += b.height * std::exp(-(du * du + dv * dv) / (2.0 * b.radius * b.radius));
  }
  for (const Bump& b : p.lakes) {
    const double du = u - b.u, dv = v - b.v;
    h -= b.height * std::exp(-(du * du + dv * dv) / (2.0 * b.radius * b.radius));
  }
  double d = 1e9;
  for (std::size_t i = 0; i + 1 < p.valley.size(); ++i) {
    d = std::min(d, distance_to_segment(u, v, p.valley[i], p.valley[i + 1]));
  }
  h -= p.valley_depth * std::exp(-(d * d) / (2.0 * p.valley_width * p.valley_width));
  for (const Wave& w : p.waves) {
    const double a = w.angle * 3.14159265358979323846 / 180.0;
    h += w.amplitude * std::sin((x * std::cos(a) + y * std::sin(a)) * 2.0 * 3.14159265358979323846 /
                                w.wavelength);
  }
  return h;
}

std::uint8_t nearest_index(std::span<const float, 256> table, double h) {
  const auto it = std::lower_bound(table.begin(), table.end(), static_cast<float>(h));
  if (it == table.begin()) return 0;
  if (it == table.end()) return 255;
  const auto i = static_cast<std::size_t>(it - table.begin());
  return static_cast<std::uint8_t>(std::fabs(table[i] - h) < std::fabs(table[i - 1] - h) ? i
                                                                                         : i - 1);
}

std::uint16_t terrain_word(int type) {
  return static_cast<std::uint16_t>((type & 0x1F) << 2);
}

}  // namespace

TerrainArea builtin_terrain_area() {
  const auto& p = params();
  return p ? p->area : TerrainArea{};
}

Status validate_terrain_area(const TerrainArea& a) {
  if (a.blocks < 1 || a.blocks > 64) {
    return Error{ErrorCode::kBadValue,
                 "--blocks " + std::to_string(a.blocks) + " out of range (1..64)"};
  }
  if (a.block_x < 0 || a.block_y < 0 || a.block_x + a.blocks > 255 || a.block_y + a.blocks > 255) {
    return Error{ErrorCode::kBadValue, "blocks " + std::to_string(a.block_x) + "," +
                                           std::to_string(a.block_y) + " + " +
                                           std::to_string(a.blocks) + " leave the 255 x 255 grid"};
  }
  return {};
}

Result<std::vector<Landblock>> builtin_terrain(const TerrainArea& area,
                                               std::span<const float, 256> table) {
  if (Status st = validate_terrain_area(area); !st) return st.error();
  const auto& pr = params();
  if (!pr) return pr.error();
  const Params& p = *pr;
  const double extent = area.blocks * 192.0;
  std::vector<Landblock> out;
  for (int bx = 0; bx < area.blocks; ++bx) {
    for (int by = 0; by < area.blocks; ++by) {
      Landblock b;
      b.id = landblock_id(area.block_x + bx, area.block_y + by);
      for (int x = 0; x < 9; ++x) {
        for (int y = 0; y < 9; ++y) {
          const double wx = bx * 192.0 + x * 24.0, wy = by * 192.0 + y * 24.0;
          const auto h_of = [&](double ox, double oy) {
            return height_at(p, (wx + ox) / extent, (wy + oy) / extent, wx + ox, wy + oy);
          };
          double h = h_of(0, 0);
          const double slope =
              std::hypot(h_of(12, 0) - h_of(-12, 0), h_of(0, 12) - h_of(0, -12)) / 24.0;
          int type;
          if (h < p.water - p.deep) {
            type = 20;  // WaterDeepSea
          } else if (h < p.water) {
            type = 18;  // WaterShallowSea
          } else if (h < p.water + p.sand) {
            type = 10;  // SandYellow
          } else if (h > p.snow) {
            type = 15;  // Snow
          } else if (slope > p.rock_slope) {
            type = 13;  // SedimentaryRock
          } else if (slope > p.rock_slope * 0.7) {
            type = 14;  // SemiBarrenRock
          } else if (h > p.snow - 50.0) {
            type = 9;  // PatchyGrassland
          } else {
            type = h < p.base ? 3 : 1;  // LushGrass in the lowlands, Grassland above
          }
          // Under water the ground is squashed towards the surface, so lakes read as water.
          if (h < p.water) h = p.water - 1.5 + (h - p.water) * p.water_floor;
          b.height[Landblock::index(x, y)] = nearest_index(table, h);
          b.terrain[Landblock::index(x, y)] = terrain_word(type);
        }
      }
      out.push_back(b);
    }
  }
  return out;
}

Result<std::vector<Landblock>> flat_terrain(const TerrainArea& area) {
  if (Status st = validate_terrain_area(area); !st) return st.error();
  std::vector<Landblock> out;
  for (int bx = 0; bx < area.blocks; ++bx) {
    for (int by = 0; by < area.blocks; ++by) {
      Landblock b;
      b.id = landblock_id(area.block_x + bx, area.block_y + by);
      b.terrain.fill(terrain_word(1));
      out.push_back(b);
    }
  }
  return out;
}

std::array<float, 256> terrain_height_table(const Region& region) {
  const auto& t = region.land_defs.land_height_table;
  const bool monotonic = std::is_sorted(t.begin(), t.end());
  const bool nonzero = std::any_of(t.begin(), t.end(), [](float v) { return v != 0.0f; });
  return monotonic && nonzero ? t : synthetic_height_table();
}

}  // namespace aclight
