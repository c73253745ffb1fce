// Where the merge's images come from (docs/terrain-texture.md "Source images"): memory, or dat
// records through the assets decoders. TerrainTex::InitEnd and FindTerrainAlpha load an ImgTex
// from its SurfaceTexture id; ImgTex::GetSurfaceDID picks the level; the merge then reads the
// RenderSurface's texels as stored (A8R8G8B8: 4 bytes B, G, R, A; CUSTOM_LSCAPE_ALPHA: 1 byte).
#include <string>

#include "aclight/landtex_merge.hpp"
#include "aclight/palette.hpp"
#include "aclight/record_id.hpp"
#include "aclight/texture.hpp"

namespace aclight {

namespace {

std::string hex(std::uint32_t v) {
  return format_record_id(v);
}

Error wrap(const char* what, std::uint32_t id, const Error& e) {
  return Error{e.code, std::string(what) + " " + hex(id) + ": " + e.message};
}

// SurfaceTexture -> chosen level -> RenderSurface.
Result<RenderSurface> read_level(const RecordReader& read, std::uint32_t id, bool drop_high) {
  ACLIGHT_TRY_ASSIGN(const std::vector<std::uint8_t> bytes, read(id));
  ACLIGHT_TRY_ASSIGN(const SurfaceTexture tex, decode_surface_texture(bytes));
  ACLIGHT_TRY_ASSIGN(const std::uint32_t level, surface_texture_level(tex, drop_high));
  ACLIGHT_TRY_ASSIGN(const std::vector<std::uint8_t> rs_bytes, read(level));
  return decode_render_surface(rs_bytes);
}

}  // namespace

TerrainImageSource::~TerrainImageSource() = default;

Status MemoryTerrainImages::add_colour(TerrainColourImage image) {
  if (image.bgra.size() != std::size_t{image.width} * image.height * 4) {
    return Error{ErrorCode::kBadValue, "terrain texture " + hex(image.id) + ": " +
                                           std::to_string(image.bgra.size()) + " bytes for " +
                                           std::to_string(image.width) + " x " +
                                           std::to_string(image.height) + " texels of 4 bytes"};
  }
  const std::uint32_t id = image.id;
  colour_[id] = std::make_shared<const TerrainColourImage>(std::move(image));
  return {};
}

Status MemoryTerrainImages::add_alpha(TerrainAlphaImage image) {
  if (image.alpha.size() != std::size_t{image.width} * image.height) {
    return Error{ErrorCode::kBadValue, "alpha map " + hex(image.id) + ": " +
                                           std::to_string(image.alpha.size()) + " bytes for " +
                                           std::to_string(image.width) + " x " +
                                           std::to_string(image.height) + " texels of 1 byte"};
  }
  const std::uint32_t id = image.id;
  alpha_[id] = std::make_shared<const TerrainAlphaImage>(std::move(image));
  return {};
}

Result<std::shared_ptr<const TerrainColourImage>> MemoryTerrainImages::colour(std::uint32_t id) {
  auto it = colour_.find(id);
  if (it == colour_.end()) {
    return Error{ErrorCode::kNotFound, "terrain texture " + hex(id) + " is not in the images"};
  }
  return it->second;
}

Result<std::shared_ptr<const TerrainAlphaImage>> MemoryTerrainImages::alpha(std::uint32_t id) {
  auto it = alpha_.find(id);
  if (it == alpha_.end()) {
    return Error{ErrorCode::kNotFound, "alpha map " + hex(id) + " is not in the images"};
  }
  return it->second;
}

DatTerrainImages::DatTerrainImages(RecordReader read, DatTerrainImageOptions options)
    : read_(std::move(read)), options_(options) {}

Result<std::shared_ptr<const TerrainColourImage>> DatTerrainImages::colour(std::uint32_t id) {
  if (auto it = colour_.find(id); it != colour_.end()) return it->second;
  auto rs = read_level(read_, id, options_.drop_high_detail);
  if (!rs) return wrap("terrain texture", id, rs.error());
  TerrainColourImage img;
  img.id = id;
  img.width = rs->width;
  img.height = rs->height;
  if (rs->format == PixelFormat::kA8R8G8B8 || rs->format == PixelFormat::kX8R8G8B8) {
    img.bgra = std::move(rs->data);  // the merge's 4-byte walk reads the stored bytes
  } else {
    // Not retail's terrain format: decoded, then stored in the A8R8G8B8 byte order.
    std::optional<Palette> palette;
    if (pixel_format_is_indexed(rs->format)) {
      auto bytes = read_(rs->default_palette_id);
      if (!bytes) return wrap("terrain texture", id, bytes.error());
      auto p = decode_palette(*bytes);
      if (!p) return wrap("terrain texture", id, p.error());
      palette = std::move(*p);
    }
    auto rgba = decode_texture(*rs, palette ? &*palette : nullptr);
    if (!rgba) return wrap("terrain texture", id, rgba.error());
    img.bgra.resize(rgba->rgba.size());
    for (std::size_t i = 0; i < img.bgra.size(); i += 4) {
      img.bgra[i] = rgba->rgba[i + 2];
      img.bgra[i + 1] = rgba->rgba[i + 1];
      img.bgra[i + 2] = rgba->rgba[i];
      img.bgra[i + 3] = rgba->rgba[i + 3];
    }
  }
  if (img.bgra.size() != std::size_t{img.width} * img.height * 4) {
    return Error{ErrorCode::kBadValue,
                 "terrain texture " + hex(id) + ": RenderSurface " + hex(rs->id) + " holds " +
                     std::to_string(img.bgra.size()) + " bytes, not " + std::to_string(img.width) +
                     " x " + std::to_string(img.height) + " x 4"};
  }
  auto shared = std::make_shared<const TerrainColourImage>(std::move(img));
  colour_[id] = shared;
  return shared;
}

Result<std::shared_ptr<const TerrainAlphaImage>> DatTerrainImages::alpha(std::uint32_t id) {
  if (auto it = alpha_.find(id); it != alpha_.end()) return it->second;
  auto rs = read_level(read_, id, options_.drop_high_detail);
  if (!rs) return wrap("alpha map", id, rs.error());
  if (rs->format != PixelFormat::kCustomLscapeAlpha && rs->format != PixelFormat::kA8 &&
      rs->format != PixelFormat::kL8) {
    const char* name = pixel_format_name(rs->format);
    return Error{ErrorCode::kUnsupported,
                 "alpha map " + hex(id) + ": RenderSurface " + hex(rs->id) + " has format " +
                     (name ? std::string(name) : hex(static_cast<std::uint32_t>(rs->format))) +
                     ", not CUSTOM_LSCAPE_ALPHA (one byte per texel)"};
  }
  if (rs->data.size() != std::size_t{rs->width} * rs->height) {
    return Error{ErrorCode::kBadValue, "alpha map " + hex(id) + ": RenderSurface " + hex(rs->id) +
                                           " holds " + std::to_string(rs->data.size()) +
                                           " bytes, not " + std::to_string(rs->width) + " x " +
                                           std::to_string(rs->height)};
  }
  TerrainAlphaImage img{id, rs->width, rs->height, std::move(rs->data)};
  auto shared = std::make_shared<const TerrainAlphaImage>(std::move(img));
  alpha_[id] = shared;
  return shared;
}

}  // namespace aclight
