// Synthetic terrain textures and alpha maps (see aclight/synthetic_terrain_textures.hpp and
// docs/terrain-texture.md "Synthetic textures"). Colour: the type's colour times two octaves of
// periodic value noise (period = the texture side, so 2 x 2 tiling shows no seam), with a
// per-type contrast (water calm, rock and dirt rough). Masks: a smooth step across a noisy
// boundary; 0 (the new layer) inside the shape, 255 (what is there) outside.
#include "aclight/synthetic_terrain_textures.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "aclight/texture.hpp"

namespace aclight {

namespace {

std::uint32_t mix(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7FEB352Du;
  x ^= x >> 15;
  x *= 0x846CA68Bu;
  x ^= x >> 16;
  return x;
}

// Value noise on a lattice of `cells` per side, periodic over the unit square; in [0, 1].
double lattice(std::uint32_t seed, int cells, int i, int j) {
  i = ((i % cells) + cells) % cells;
  j = ((j % cells) + cells) % cells;
  return static_cast<double>(mix(seed ^ mix(static_cast<std::uint32_t>(i * 7919 + j))) & 0xFFFF) /
         65535.0;
}
double noise(std::uint32_t seed, int cells, double u, double v) {
  const double x = u * cells, y = v * cells;
  const int i = static_cast<int>(std::floor(x)), j = static_cast<int>(std::floor(y));
  const double fx = x - i, fy = y - j;
  const double sx = fx * fx * (3 - 2 * fx), sy = fy * fy * (3 - 2 * fy);
  const double a = lattice(seed, cells, i, j), b = lattice(seed, cells, i + 1, j);
  const double c = lattice(seed, cells, i, j + 1), d = lattice(seed, cells, i + 1, j + 1);
  return (a + (b - a) * sx) * (1 - sy) + (c + (d - c) * sx) * sy;
}
double fractal(std::uint32_t seed, double u, double v) {
  return 0.5 * noise(seed, 4, u, v) + 0.3 * noise(seed + 1, 8, u, v) +
         0.2 * noise(seed + 2, 32, u, v);
}

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

// How rough each type looks: water and snow calm, rock and dirt rough.
double contrast(std::uint32_t type) {
  if (type >= 16 && type <= 20) return 0.10;                             // water
  if (type == 2 || type == 15 || type == 27) return 0.08;                // ice, snow
  if (type == 0 || type == 12 || type == 13 || type == 14) return 0.35;  // rock
  if (type == kRoadTerrainType) return 0.22;
  return 0.25;
}

std::vector<std::uint8_t> colour_texels(std::uint32_t side, std::uint32_t argb, std::uint32_t type,
                                        std::uint32_t seed) {
  std::vector<std::uint8_t> px(static_cast<std::size_t>(side) * side * 4);
  const double k = contrast(type);
  const double rgb[3] = {static_cast<double>((argb >> 16) & 0xFF),
                         static_cast<double>((argb >> 8) & 0xFF), static_cast<double>(argb & 0xFF)};
  for (std::uint32_t y = 0; y < side; ++y) {
    for (std::uint32_t x = 0; x < side; ++x) {
      const double u = (x + 0.5) / side, v = (y + 0.5) / side;
      const double n = fractal(seed, u, v) - 0.5;
      const double tint = fractal(seed + 17, u, v) - 0.5;  // a little hue variation
      std::uint8_t* p = px.data() + (static_cast<std::size_t>(y) * side + x) * 4;
      const double f = 1.0 + 2.0 * k * n;
      const double r = rgb[0] * f * (1.0 + 0.15 * tint), g = rgb[1] * f,
                   b = rgb[2] * f * (1.0 - 0.15 * tint);
      p[0] = static_cast<std::uint8_t>(std::clamp(b, 0.0, 255.0));  // memory order B, G, R, A
      p[1] = static_cast<std::uint8_t>(std::clamp(g, 0.0, 255.0));
      p[2] = static_cast<std::uint8_t>(std::clamp(r, 0.0, 255.0));
      p[3] = 255;
    }
  }
  return px;
}

// A mask from a signed "inside" distance d(u, v) (< 0 inside the shape): 0 well inside, 255
// well outside, a noisy soft edge between.
template <class Inside>
std::vector<std::uint8_t> mask_texels(std::uint32_t side, std::uint32_t seed, double edge,
                                      Inside inside) {
  std::vector<std::uint8_t> px(static_cast<std::size_t>(side) * side);
  for (std::uint32_t y = 0; y < side; ++y) {
    for (std::uint32_t x = 0; x < side; ++x) {
      const double u = (x + 0.5) / side, v = (y + 0.5) / side;  // v = 0 is the north edge
      const double wobble = 0.12 * (fractal(seed, u, v) - 0.5);
      const double a = smoothstep(-edge, edge, inside(u, v) + wobble);
      px[static_cast<std::size_t>(y) * side + x] = static_cast<std::uint8_t>(std::lround(255 * a));
    }
  }
  return px;
}

// Shapes in alpha-map coordinates (u east, v south, (0, 0) = NW), by code: the corner or
// corners the overlay covers (SW 1, SE 2, NE 4, NW 8).
double terrain_shape(std::uint32_t code, double u, double v) {
  const double cu[4] = {0, 1, 1, 0}, cv[4] = {1, 1, 0, 0};  // SW, SE, NE, NW
  double d = 1e9;
  for (int k = 0; k < 4; ++k) {
    if (code & (1u << k)) d = std::min(d, std::hypot(u - cu[k], v - cv[k]));
  }
  if (code == 9 || code == 3 || code == 6 || code == 12) {  // a side: distance to that edge
    d = code == 9 ? u : code == 6 ? 1 - u : code == 12 ? v : 1 - v;
    return d - 0.5;
  }
  return d - 0.55;
}

double road_shape(std::uint32_t code, double u, double v) {
  const double half = 0.17;  // half the road's width, in cells
  const double cu[4] = {0, 1, 1, 0}, cv[4] = {1, 1, 0, 0};
  if (code == 5 || code == 10) {  // a diagonal between two opposite corners
    const double d = code == 10 ? std::abs(u - v) : std::abs(u + v - 1);
    return d / std::sqrt(2.0) - half;
  }
  if (code == 9 || code == 3 || code == 6 || code == 12) {  // along one edge
    const double d = code == 9 ? u : code == 6 ? 1 - u : code == 12 ? v : 1 - v;
    return d - half;
  }
  double d = 1e9;  // a corner: a quarter disc
  for (int k = 0; k < 4; ++k) {
    if (code & (1u << k)) d = std::min(d, std::hypot(u - cu[k], v - cv[k]));
  }
  return d - 2 * half;
}

void add_image(std::vector<DatWriteRecord>& out, std::uint32_t tex_id, std::uint32_t side,
               PixelFormat format, std::vector<std::uint8_t> texels) {
  const std::uint32_t rs = synthetic_render_surface_id(tex_id);
  SurfaceTexture t;
  t.id = tex_id;
  t.levels = {rs};
  out.push_back({tex_id, encode_surface_texture(t)});
  out.push_back(
      {rs, encode_render_surface(RenderSurface{rs, 0, side, side, format, std::move(texels), 0})});
}

}  // namespace

std::uint32_t synthetic_render_surface_id(std::uint32_t surface_texture_id) {
  return 0x06000000u | (surface_texture_id & 0x00FFFFFFu);
}

std::vector<DatWriteRecord> synthetic_terrain_texture_records(const TexMerge& merge,
                                                              const std::vector<TerrainType>& types,
                                                              std::uint32_t seed) {
  std::vector<DatWriteRecord> out;
  std::set<std::uint32_t> done;
  const std::uint32_t base = std::clamp<std::uint32_t>(merge.base_tex_size, 8, 4096);
  for (const TMTerrainDesc& d : merge.terrain_desc) {
    if (!done.insert(d.tex.tex_gid).second) continue;
    const std::uint32_t side =
        std::max<std::uint32_t>(1, base / std::max<std::uint32_t>(1, d.tex.tex_tiling));
    const std::uint32_t t = d.terrain_type;
    const std::uint32_t argb = t < types.size()        ? types[t].color
                               : t == kRoadTerrainType ? 0xFF8A7A66u
                                                       : 0xFF808080u;
    add_image(out, d.tex.tex_gid, side, PixelFormat::kA8R8G8B8,
              colour_texels(side, argb, t, seed * 101u + t));
  }
  const std::uint32_t aside = std::max<std::uint32_t>(1, base / 2);
  std::uint32_t variant = 0;
  const auto terrain_map = [&](const TerrainAlphaMap& m) {
    if (!done.insert(m.texture_id).second) return;
    add_image(out, m.texture_id, aside, PixelFormat::kCustomLscapeAlpha,
              mask_texels(aside, seed * 977u + 31u * ++variant, 0.08,
                          [&](double u, double v) { return terrain_shape(m.tcode, u, v); }));
  };
  for (const auto& m : merge.corner_terrain_maps) terrain_map(m);
  for (const auto& m : merge.side_terrain_maps) terrain_map(m);
  for (const auto& m : merge.road_maps) {
    if (!done.insert(m.texture_id).second) continue;
    add_image(out, m.texture_id, aside, PixelFormat::kCustomLscapeAlpha,
              mask_texels(aside, seed * 977u + 31u * ++variant, 0.03,
                          [&](double u, double v) { return road_shape(m.rcode, u, v); }));
  }
  return out;
}

}  // namespace aclight
