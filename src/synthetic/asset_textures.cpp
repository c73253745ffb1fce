// The synthetic textures (aclight/synthetic_assets.hpp, docs/assets.md "Synthetic assets"): one
// palette, and for every texture a RenderSurface in its pixel format, a one-level SurfaceTexture
// and the Surface that paints with it, plus two solid-colour Surfaces. Every texel is a closed
// formula of (x, y) so tests can work pixels out by hand; the colours are chosen exactly
// representable in each format (5/6-bit channels, one colour per DXT block) except where the
// format is lossy by nature (DXT5 alpha, JPEG).
#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <vector>

#include "aclight/palette.hpp"
#include "aclight/surface.hpp"
#include "aclight/texture.hpp"
#include "common/check.hpp"
#include "synthetic/asset_builder.hpp"

// libjpeg's header needs size_t and FILE declared first.
#include <jpeglib.h>

namespace aclight {

namespace {

using Bytes = std::vector<std::uint8_t>;
using PF = PixelFormat;

void put16(Bytes& b, unsigned v) {
  b.push_back(static_cast<std::uint8_t>(v & 0xFF));
  b.push_back(static_cast<std::uint8_t>(v >> 8));
}
unsigned rgb565(unsigned r5, unsigned g6, unsigned b5) {
  return (r5 << 11) | (g6 << 5) | b5;
}
unsigned rgb555(unsigned a1, unsigned r5, unsigned g5, unsigned b5) {
  return (a1 << 15) | (r5 << 10) | (g5 << 5) | b5;
}
// (2x − (w − 1))² + (2y − (h − 1))²: squared distance from the centre in half texels.
int d2(int x, int y, int w, int h) {
  const int dx = 2 * x - (w - 1), dy = 2 * y - (h - 1);
  return dx * dx + dy * dy;
}

// The palette: 0 transparent black; 1..15 moon greens (16e, 128 + 8e, 64); 16..31 roof reds
// (128 + 8(e − 16), 40 + 4(e − 16), 32); 32..255 grey e. Opaque except entry 0.
Palette synthetic_palette() {
  Palette p;
  p.id = kSynthPalette;
  for (unsigned e = 0; e < 256; ++e) {
    unsigned r = e, g = e, b = e, a = 0xFF;
    if (e == 0) {
      r = g = b = a = 0;
    } else if (e < 16) {
      r = 16 * e, g = 128 + 8 * e, b = 64;
    } else if (e < 32) {
      r = 128 + 8 * (e - 16), g = 40 + 4 * (e - 16), b = 32;
    }
    p.colors.push_back((a << 24) | (r << 16) | (g << 8) | b);
  }
  return p;
}

// DXT colour block of one colour, with index 3 (transparent black in 3-colour mode) where
// `hole` says: c0 = c1 = colour picks 3-colour mode, whose index 0 is the colour itself.
void dxt1_one_colour_block(Bytes& out, unsigned c, const bool hole[16]) {
  put16(out, c);
  put16(out, c);
  for (int row = 0; row < 4; ++row) {
    unsigned byte = 0;
    for (int col = 0; col < 4; ++col) byte |= (hole[4 * row + col] ? 3u : 0u) << (2 * col);
    out.push_back(static_cast<std::uint8_t>(byte));
  }
}

// DXT colour block (4-colour mode, as DXT3/DXT5 always decode) of at most two colours: c0 the
// larger, c1 the smaller, index 0 or 1 per texel, so both decode exactly.
void dxt_two_colour_block(Bytes& out, const unsigned texel[16]) {
  unsigned hi = texel[0], lo = texel[0];
  for (int i = 0; i < 16; ++i) hi = std::max(hi, texel[i]), lo = std::min(lo, texel[i]);
  put16(out, hi);
  put16(out, lo);
  for (int row = 0; row < 4; ++row) {
    unsigned byte = 0;
    for (int col = 0; col < 4; ++col) {
      const unsigned t = texel[4 * row + col];
      ACLIGHT_CHECK(t == hi || t == lo, "more than two colours in a DXT block");
      byte |= (t == hi ? 0u : 1u) << (2 * col);
    }
    out.push_back(static_cast<std::uint8_t>(byte));
  }
}

// DXT5 alpha block: a0 = block maximum, a1 = minimum (8-value mode when a0 > a1), each texel the
// nearest of the eight values (ties to the lower index), 3-bit indices packed little-endian.
void dxt5_alpha_block(Bytes& out, const unsigned alpha[16]) {
  unsigned a0 = 0, a1 = 255;
  for (int i = 0; i < 16; ++i) a0 = std::max(a0, alpha[i]), a1 = std::min(a1, alpha[i]);
  out.push_back(static_cast<std::uint8_t>(a0));
  out.push_back(static_cast<std::uint8_t>(a1));
  unsigned values[8] = {a0, a1};
  for (unsigned k = 1; k < 7; ++k) values[k + 1] = ((7 - k) * a0 + k * a1 + 3) / 7;
  std::uint64_t bits = 0;
  for (int i = 0; i < 16; ++i) {
    unsigned best = 0;
    int best_err = 1 << 30;
    for (unsigned k = 0; k < 8; ++k) {
      const int err = std::abs(static_cast<int>(values[k]) - static_cast<int>(alpha[i]));
      if (err < best_err) best = k, best_err = err;
    }
    if (a0 == a1) best = 0;
    bits |= static_cast<std::uint64_t>(best) << (3 * i);
  }
  for (int k = 0; k < 6; ++k) out.push_back(static_cast<std::uint8_t>(bits >> (8 * k)));
}

// A baseline 3-channel JPEG (quality 90, libjpeg's defaults otherwise).
Bytes encode_jpeg_rgb(int w, int h, const std::function<void(int, int, std::uint8_t*)>& rgb) {
  jpeg_compress_struct c;
  jpeg_error_mgr err;
  c.err = jpeg_std_error(&err);
  jpeg_create_compress(&c);
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&c, &buffer, &size);
  c.image_width = static_cast<JDIMENSION>(w);
  c.image_height = static_cast<JDIMENSION>(h);
  c.input_components = 3;
  c.in_color_space = JCS_RGB;
  jpeg_set_defaults(&c);
  jpeg_set_quality(&c, 90, TRUE);
  jpeg_start_compress(&c, TRUE);
  std::vector<std::uint8_t> row(static_cast<std::size_t>(w) * 3);
  while (c.next_scanline < c.image_height) {
    const int y = static_cast<int>(c.next_scanline);
    for (int x = 0; x < w; ++x) rgb(x, y, &row[static_cast<std::size_t>(x) * 3]);
    JSAMPROW p = row.data();
    jpeg_write_scanlines(&c, &p, 1);
  }
  jpeg_finish_compress(&c);
  jpeg_destroy_compress(&c);
  Bytes out(buffer, buffer + size);
  std::free(buffer);
  return out;
}

// --- the texels, one function per texture -------------------------------------------------

// Sun, A8R8G8B8 32 × 32: colour (255, 240, 160); alpha 255 for d2 ≤ 576 (radius 12), 0 for
// d2 ≥ 1024, else 255·(1024 − d2)/448 (integer division). Bytes b, g, r, a.
Bytes sun_texels() {
  Bytes b;
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) {
      const int d = d2(x, y, 32, 32);
      const int a = d <= 576 ? 255 : d >= 1024 ? 0 : 255 * (1024 - d) / 448;
      b.insert(b.end(), {160, 240, 255, static_cast<std::uint8_t>(a)});
    }
  }
  return b;
}

// Amber moon, R5G6B5 32 × 32: black outside d2 > 900; inside (31, 40, 8), and the crater
// (x − 10)² + (y − 12)² ≤ 9 is (20, 24, 4).
Bytes amber_moon_texels() {
  Bytes b;
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) {
      unsigned c = 0;
      if (d2(x, y, 32, 32) <= 900) {
        const bool crater = (x - 10) * (x - 10) + (y - 12) * (y - 12) <= 9;
        c = crater ? rgb565(20, 24, 4) : rgb565(31, 40, 8);
      }
      put16(b, c);
    }
  }
  return b;
}

// Green moon, P8 32 × 32 (clipmap): index 0 outside d2 > 900, inside 8·(1 + (x/4 + y/4) mod 8),
// i.e. palette entries 1..8 after the 256 → 2048 expansion.
Bytes green_moon_texels() {
  Bytes b;
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) {
      const int v = d2(x, y, 32, 32) <= 900 ? 8 * (1 + (x / 4 + y / 4) % 8) : 0;
      b.push_back(static_cast<std::uint8_t>(v));
    }
  }
  return b;
}

// Sky dome, R8G8B8 16 × 64: row y is (40 + 2y, 90 + 2y, 200 + y/2), zenith at the top row.
Bytes sky_dome_texels() {
  Bytes b;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 16; ++x) {
      b.insert(b.end(),
               {static_cast<std::uint8_t>(200 + y / 2), static_cast<std::uint8_t>(90 + 2 * y),
                static_cast<std::uint8_t>(40 + 2 * y)});
    }
  }
  return b;
}

// Horizon haze, X8R8G8B8 64 × 16: row y is (180 + 4y, 190 + 3y, 210 + 2y); the X byte is 0xFF.
Bytes horizon_texels() {
  Bytes b;
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 64; ++x) {
      b.insert(b.end(),
               {static_cast<std::uint8_t>(210 + 2 * y), static_cast<std::uint8_t>(190 + 3 * y),
                static_cast<std::uint8_t>(180 + 4 * y), 0xFF});
    }
  }
  return b;
}

// Cloud alpha at (x, y) of the 64 × 64 tile: the largest of five round puffs, each
// 255·(r² − d²)/r² for d < r (integer division), distances taken on the torus so the tile wraps.
unsigned cloud_alpha(int x, int y) {
  static constexpr int kPuffs[5][3] = {
      {16, 16, 14}, {44, 20, 12}, {30, 46, 16}, {56, 52, 10}, {6, 50, 9}};
  int best = 0;
  for (const auto& p : kPuffs) {
    int dx = std::abs(x - p[0]), dy = std::abs(y - p[1]);
    dx = std::min(dx, 64 - dx), dy = std::min(dy, 64 - dy);
    const int dd = dx * dx + dy * dy, rr = p[2] * p[2];
    if (dd < rr) best = std::max(best, 255 * (rr - dd) / rr);
  }
  return static_cast<unsigned>(best);
}

// Clouds, DXT5 64 × 64: colour white (0xFFFF) everywhere, alpha cloud_alpha through the block
// encoder above (exact where a texel holds its block's largest or smallest alpha).
Bytes cloud_texels() {
  Bytes b;
  for (int by = 0; by < 16; ++by) {
    for (int bx = 0; bx < 16; ++bx) {
      unsigned alpha[16], colour[16];
      for (int i = 0; i < 16; ++i) {
        alpha[i] = cloud_alpha(4 * bx + i % 4, 4 * by + i / 4);
        colour[i] = 0xFFFF;
      }
      dxt5_alpha_block(b, alpha);
      dxt_two_colour_block(b, colour);
    }
  }
  return b;
}

// Stars, A4R4G4B4 32 × 32: 0xFFFF where (7x + 13y) mod 29 = 0, else 0.
Bytes star_texels() {
  Bytes b;
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) put16(b, (7 * x + 13 * y) % 29 == 0 ? 0xFFFFu : 0u);
  }
  return b;
}

// Cloud mask, A8 32 × 32: alpha 8x + 4 (a left-to-right ramp).
Bytes cloud_mask_texels() {
  Bytes b;
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) b.push_back(static_cast<std::uint8_t>(8 * x + 4));
  }
  return b;
}

// Bark, X1R5G5B5 32 × 64: (14, 9, 4), with dark grooves (8, 5, 2) where x mod 8 = 0; X bit 1.
Bytes bark_texels() {
  Bytes b;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 32; ++x) put16(b, x % 8 == 0 ? rgb555(1, 8, 5, 2) : rgb555(1, 14, 9, 4));
  }
  return b;
}

// Leaves, DXT1 64 × 64: block (bx, by) is R5G6B5 (6, 34, 4) when bx + by is even, else
// (10, 44, 6); a texel is a hole (transparent black) where (3x + 5y) mod 11 = 0.
Bytes leaf_texels() {
  Bytes b;
  for (int by = 0; by < 16; ++by) {
    for (int bx = 0; bx < 16; ++bx) {
      bool hole[16];
      for (int i = 0; i < 16; ++i)
        hole[i] = (3 * (4 * bx + i % 4) + 5 * (4 * by + i / 4)) % 11 == 0;
      dxt1_one_colour_block(b, (bx + by) % 2 == 0 ? rgb565(6, 34, 4) : rgb565(10, 44, 6), hole);
    }
  }
  return b;
}

// Wall, CUSTOM_RAW_JPEG 64 × 64: plaster (210, 190, 150) with timber (90, 60, 30) where
// x mod 32 < 3 or y mod 32 < 3.
Bytes wall_texels() {
  return encode_jpeg_rgb(64, 64, [](int x, int y, std::uint8_t* p) {
    const bool timber = x % 32 < 3 || y % 32 < 3;
    p[0] = timber ? 90 : 210;
    p[1] = timber ? 60 : 190;
    p[2] = timber ? 30 : 150;
  });
}

// Roof, INDEX16 32 × 32: entry e = 16 + 2·((y/4) mod 8) + (x/8 + y/4) mod 2, index 8e + x mod 8
// (so index >> 3 = e, a roof red).
Bytes roof_texels() {
  Bytes b;
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) {
      const int e = 16 + 2 * ((y / 4) % 8) + (x / 8 + y / 4) % 2;
      put16(b, static_cast<unsigned>(8 * e + x % 8));
    }
  }
  return b;
}

// Door, A1R5G5B5 16 × 32: wood (1, 16, 10, 5), with a window of clear texels (all bits 0) at
// 4 ≤ x < 12, 4 ≤ y < 12.
Bytes door_texels() {
  Bytes b;
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 16; ++x) {
      const bool window = x >= 4 && x < 12 && y >= 4 && y < 12;
      put16(b, window ? 0u : rgb555(1, 16, 10, 5));
    }
  }
  return b;
}

// Flame, A8R8G8B8 16 × 32: colour (255, 120 + 4y, 32); alpha 255 inside the tongue
// |2x − 15| ≤ 2 + y/2, else 0.
Bytes flame_texels() {
  Bytes b;
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 16; ++x) {
      const bool inside = std::abs(2 * x - 15) <= 2 + y / 2;
      b.insert(b.end(), {32, static_cast<std::uint8_t>(120 + 4 * y), 255,
                         static_cast<std::uint8_t>(inside ? 255 : 0)});
    }
  }
  return b;
}

// Stone, DXT3 64 × 64: bricks 16 × 8, odd brick rows shifted by 8; mortar R5G6B5 (6, 12, 6) where
// y mod 8 = 0 or (x + 8·((y/8) mod 2)) mod 16 = 0; brick shade s = ((x + 8·row)/16 + 3·row) mod 4
// (row = y/8) gives (12 + 2s, 24 + 4s, 12 + 2s). Explicit alpha 15 everywhere.
Bytes stone_texels() {
  Bytes b;
  for (int by = 0; by < 16; ++by) {
    for (int bx = 0; bx < 16; ++bx) {
      unsigned colour[16];
      for (int i = 0; i < 16; ++i) {
        const int x = 4 * bx + i % 4, y = 4 * by + i / 4, row = y / 8;
        const bool mortar = y % 8 == 0 || (x + 8 * (row % 2)) % 16 == 0;
        const unsigned s = static_cast<unsigned>(((x + 8 * row) / 16 + 3 * row) % 4);
        colour[i] = mortar ? rgb565(6, 12, 6) : rgb565(12 + 2 * s, 24 + 4 * s, 12 + 2 * s);
      }
      for (int k = 0; k < 8; ++k) b.push_back(0xFF);
      dxt_two_colour_block(b, colour);
    }
  }
  return b;
}

// Floor, CUSTOM_LSCAPE_R8G8B8 32 × 32 (bytes b, g, r as the retail descriptor reads them):
// flagstones (110, 100, 90) where (x/8 + y/8) is odd, else (80, 75, 70).
Bytes floor_texels() {
  Bytes b;
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) {
      const bool light = (x / 8 + y / 8) % 2 == 1;
      b.insert(b.end(), {static_cast<std::uint8_t>(light ? 90 : 70),
                         static_cast<std::uint8_t>(light ? 100 : 75),
                         static_cast<std::uint8_t>(light ? 110 : 80)});
    }
  }
  return b;
}

// Ceiling, R5G6B5 32 × 32: (8, 16, 8), with beams (4, 8, 4) where y mod 16 = 0.
Bytes ceiling_texels() {
  Bytes b;
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) put16(b, y % 16 == 0 ? rgb565(4, 8, 4) : rgb565(8, 16, 8));
  }
  return b;
}

struct TextureSpec {
  std::uint32_t tex;
  PF format;
  std::uint32_t width, height;
  Bytes (*texels)();
  std::uint32_t surface_type;  // added to the textured bit(s)
  float translucency, luminosity;
};

constexpr std::uint32_t kImage = kSurfaceBase1Image;
constexpr std::uint32_t kClip = kSurfaceBase1ClipMap;

const TextureSpec kTextures[] = {
    {kSynthTexSun, PF::kA8R8G8B8, 32, 32, sun_texels, kImage | kSurfaceAlpha | kSurfaceLuminous,
     0.0f, 1.0f},
    {kSynthTexAmberMoon, PF::kR5G6B5, 32, 32, amber_moon_texels, kImage | kSurfaceAdditive, 0.0f,
     1.0f},
    {kSynthTexGreenMoon, PF::kP8, 32, 32, green_moon_texels, kClip, 0.0f, 1.0f},
    {kSynthTexSkyDome, PF::kR8G8B8, 16, 64, sky_dome_texels, kImage | kSurfaceLuminous, 0.0f, 1.0f},
    {kSynthTexHorizon, PF::kX8R8G8B8, 64, 16, horizon_texels, kImage | kSurfaceTranslucent, 0.5f,
     1.0f},
    {kSynthTexClouds, PF::kDxt5, 64, 64, cloud_texels, kImage | kSurfaceAlpha, 0.0f, 0.0f},
    {kSynthTexStars, PF::kA4R4G4B4, 32, 32, star_texels, kImage | kSurfaceAdditive, 0.0f, 1.0f},
    {kSynthTexCloudMask, PF::kA8, 32, 32, cloud_mask_texels, kImage | kSurfaceAlpha, 0.0f, 0.0f},
    {kSynthTexBark, PF::kX1R5G5B5, 32, 64, bark_texels, kImage, 0.0f, 0.0f},
    {kSynthTexLeaves, PF::kDxt1, 64, 64, leaf_texels, kClip, 0.0f, 0.0f},
    {kSynthTexWall, PF::kCustomRawJpeg, 64, 64, wall_texels, kImage, 0.0f, 0.0f},
    {kSynthTexRoof, PF::kIndex16, 32, 32, roof_texels, kImage, 0.0f, 0.0f},
    {kSynthTexDoor, PF::kA1R5G5B5, 16, 32, door_texels, kClip, 0.0f, 0.0f},
    {kSynthTexFlame, PF::kA8R8G8B8, 16, 32, flame_texels,
     kImage | kSurfaceAdditive | kSurfaceLuminous, 0.0f, 1.0f},
    {kSynthTexStone, PF::kDxt3, 64, 64, stone_texels, kImage, 0.0f, 0.0f},
    {kSynthTexFloor, PF::kCustomLscapeR8G8B8, 32, 32, floor_texels, kImage, 0.0f, 0.0f},
    {kSynthTexCeiling, PF::kR5G6B5, 32, 32, ceiling_texels, kImage, 0.0f, 0.0f},
};

Surface solid_surface(std::uint32_t id, std::uint32_t color) {
  Surface s;
  s.id = id;
  s.type = kSurfaceBase1Solid;
  s.color = color;
  s.diffuse = 1.0f;
  return s;
}

}  // namespace

void add_synthetic_textures(DatWriter& portal, const SyntheticAssetsOptions& options) {
  using synthetic::add_record;
  add_record(portal, kSynthPalette, encode_palette(synthetic_palette()), options);
  for (const TextureSpec& t : kTextures) {
    RenderSurface rs;
    rs.id = synth_render_surface(t.tex);
    rs.data_category = 4;  // object texture, as end-of-retail data
    rs.width = t.width;
    rs.height = t.height;
    rs.format = t.format;
    rs.data = t.texels();
    if (pixel_format_is_indexed(t.format)) rs.default_palette_id = kSynthPalette;
    const auto expected = render_surface_expected_length(t.format, t.width, t.height);
    ACLIGHT_CHECK(!expected || *expected == rs.data.size(), "texel bytes do not fit the size");
    add_record(portal, rs.id, encode_render_surface(rs), options);

    SurfaceTexture st;
    st.id = synth_surface_texture(t.tex);
    st.data_category = 0;
    st.levels = {rs.id};
    add_record(portal, st.id, encode_surface_texture(st), options);

    Surface s;
    s.id = synth_surface(t.tex);
    s.type = t.surface_type;
    s.texture_id = st.id;
    s.palette_id = rs.default_palette_id;
    s.translucency = t.translucency;
    s.luminosity = t.luminosity;
    s.diffuse = 1.0f;
    add_record(portal, s.id, encode_surface(s), options);
  }
  add_record(portal, kSynthSurfaceTorchHandle,
             encode_surface(solid_surface(kSynthSurfaceTorchHandle, 0xFF5A3A1Eu)), options);
  add_record(portal, kSynthSurfacePortal,
             encode_surface(solid_surface(kSynthSurfacePortal, 0xFF000000u)), options);
}

}  // namespace aclight
