// A Surface's load-time resolution (docs/assets.md "Loading a Surface"), CSurface::InitEnd with
// ImgTex::InitLoad:
//   1. a textured record (type & 0x6) loads its SurfaceTexture and the RenderSurface level that
//      ImgTex::GetSurfaceDID picks;
//   2. the palette is the RenderSurface's default palette, which also replaces the record's
//      orig_palette_id in memory (the stored id is not used for colour);
//   3. P8/INDEX16 texels are combined through it (clipmap: indices < 8 transparent, palette
//      alpha kept; otherwise opaque); a missing palette leaves the surface untextured;
//   4. translucency > 0.0002 sets type bit 0x10;
//   5. a solid surface, or one whose texture failed, is drawn with a 1 × 1 texture of
//      (color_value & 0x00FFFFFF) | trunc((1 − translucency)·255) << 24 — the colour's own alpha
//      byte is ignored (D3DPolyRender::SetSurface).
#include <string>

#include "aclight/record_id.hpp"
#include "aclight/surface.hpp"

namespace aclight {

std::uint8_t translucency_alpha(float translucency) {
  // (1 − t)·255 in float, then truncated toward zero; out-of-range and NaN inputs clamp.
  const float v = (1.0f - translucency) * 255.0f;
  if (!(v > 0.0f)) return 0;
  if (v >= 255.0f) return 255;
  return static_cast<std::uint8_t>(v);
}

namespace {

RgbaImage swatch(std::uint32_t color, float translucency) {
  RgbaImage img;
  img.width = img.height = 1;
  img.rgba = {static_cast<std::uint8_t>(color >> 16), static_cast<std::uint8_t>(color >> 8),
              static_cast<std::uint8_t>(color), translucency_alpha(translucency)};
  return img;
}

// Steps 1-3 for a textured record; fills the texture fields of `out` or returns why it failed.
Status load_texture(const Surface& surface, const RecordReader& read,
                    const SurfaceLoadOptions& options, LoadedSurface& out) {
  ACLIGHT_TRY_ASSIGN(const std::vector<std::uint8_t> st_bytes, read(surface.texture_id));
  ACLIGHT_TRY_ASSIGN(const SurfaceTexture st, decode_surface_texture(st_bytes));
  ACLIGHT_TRY_ASSIGN(const std::uint32_t level,
                     surface_texture_level(st, options.drop_high_detail));
  ACLIGHT_TRY_ASSIGN(const std::vector<std::uint8_t> rs_bytes, read(level));
  ACLIGHT_TRY_ASSIGN(const RenderSurface rs, decode_render_surface(rs_bytes));
  out.render_surface_id = level;
  out.format = rs.format;
  const bool indexed = pixel_format_is_indexed(rs.format);
  out.surface.palette_id = indexed ? rs.default_palette_id : 0;

  TextureDecodeOptions texture_options = options.texture;
  texture_options.clipmap = (surface.type & kSurfaceBase1ClipMap) != 0;
  Palette palette;
  if (indexed) {
    auto palette_bytes = read(rs.default_palette_id);
    if (!palette_bytes) {
      return Error{palette_bytes.error().code,
                   "the palette " + format_record_id(rs.default_palette_id) +
                       " of render surface " + format_record_id(rs.id) +
                       " cannot be read: " + palette_bytes.error().message};
    }
    ACLIGHT_TRY_ASSIGN(palette, decode_palette(*palette_bytes));
  }
  ACLIGHT_TRY_ASSIGN(out.image, decode_texture(rs, indexed ? &palette : nullptr, texture_options));
  out.textured = true;
  out.palette_texture = indexed;
  return {};
}

}  // namespace

LoadedSurface load_surface(const Surface& surface, const RecordReader& read,
                           const SurfaceLoadOptions& options) {
  LoadedSurface out;
  out.surface = surface;
  if (surface.translucency > kSurfaceTranslucencyThreshold) {
    out.surface.type |= kSurfaceTranslucent;
  }
  if (surface.textured()) {
    Status s = load_texture(surface, read, options, out);
    if (s) return out;
    out.texture_error =
        Error{s.error().code, "surface " + format_record_id(surface.id) + " (texture " +
                                  format_record_id(surface.texture_id) + "): " + s.error().message};
    out.textured = false;
    out.palette_texture = false;
  }
  out.image = swatch(surface.color, surface.translucency);
  return out;
}

}  // namespace aclight
