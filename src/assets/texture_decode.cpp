// decode_texture: a RenderSurface's texels to RGBA8 (docs/assets.md "Decoding to RGBA"). This
// file checks what every format needs — a colour format, a size within bounds, data that holds
// every texel, a palette for the indexed formats — and hands the texels to the decoder of the
// format's family (texture_mask_formats.cpp, texture_indexed.cpp, texture_dxt.cpp,
// texture_jpeg.cpp).
#include <string>

#include "assets/texture_internal.hpp"

namespace aclight {

namespace assets {

Status check_texture_size(const RenderSurface& surface, std::uint64_t width, std::uint64_t height,
                          const TextureDecodeOptions& options, const char* source) {
  if (width == 0 || height == 0) {
    return Error{ErrorCode::kBadValue, texture_what(surface) + ": " + source + " gives " +
                                           std::to_string(width) + " × " + std::to_string(height) +
                                           " texels, an empty image"};
  }
  if (width > kMaxTextureSide || height > kMaxTextureSide || width * height > options.max_pixels) {
    return Error{ErrorCode::kBadValue, texture_what(surface) + ": " + source + " gives " +
                                           std::to_string(width) + " × " + std::to_string(height) +
                                           " texels, more than the decoder accepts (" +
                                           std::to_string(kMaxTextureSide) + " per side, " +
                                           std::to_string(options.max_pixels) + " in all)"};
  }
  return {};
}

}  // namespace assets

namespace {

using F = PixelFormat;

bool is_dxt(F f) {
  return f == F::kDxt1 || f == F::kDxt2 || f == F::kDxt3 || f == F::kDxt4 || f == F::kDxt5;
}

std::string name_of(F f) {
  const char* name = pixel_format_name(f);
  return name ? name : "format " + format_record_id(static_cast<std::uint32_t>(f));
}

}  // namespace

Status decode_texture_into(const RenderSurface& surface, const Palette* palette,
                           const TextureDecodeOptions& options, RgbaImage& image) {
  const F f = surface.format;
  if (!pixel_format_is_decodable(f)) {
    return Error{
        ErrorCode::kUnsupported,
        assets::texture_what(surface) + ": " + name_of(f) + " (format at byte offset 16) " +
            (pixel_format_bits_per_pixel(f) != 0 ? "holds depth or bump values, not colours"
                                                 : "is a format the client cannot load")};
  }
  if (f == F::kCustomRawJpeg) {
    ACLIGHT_TRY_ASSIGN(image, assets::decode_jpeg_texture(surface, options));
    return {};
  }

  ACLIGHT_TRY(assets::check_texture_size(surface, surface.width, surface.height, options,
                                         "the record (width, height at byte offset 8)"));
  const std::uint64_t texels = std::uint64_t{surface.width} * surface.height;
  const std::uint64_t needed = is_dxt(f)
                                   ? std::uint64_t{(surface.width + 3) / 4} *
                                         ((surface.height + 3) / 4) * assets::dxt_block_bytes(f)
                                   : texels * pixel_format_bits_per_pixel(f) / 8;
  if (surface.data.size() < needed) {
    return Error{ErrorCode::kTruncated,
                 assets::texture_what(surface) + ": the data at byte offset 24 holds " +
                     std::to_string(surface.data.size()) + " bytes, but " +
                     std::to_string(surface.width) + " × " + std::to_string(surface.height) + " " +
                     name_of(f) + " needs " + std::to_string(needed) +
                     (is_dxt(f) ? " (whole 4 × 4 blocks)" : "")};
  }
  if (pixel_format_is_indexed(f) && palette == nullptr) {
    return Error{ErrorCode::kNotFound,
                 assets::texture_what(surface) + ": its " + name_of(f) +
                     " texels need a palette and none was given (default_palette_id " +
                     format_record_id(surface.default_palette_id) + " at byte offset " +
                     std::to_string(24 + surface.data.size()) + ")"};
  }

  image.width = static_cast<int>(surface.width);
  image.height = static_cast<int>(surface.height);
  image.rgba.resize(texels * 4);  // every byte is written below
  std::uint8_t* out = image.rgba.data();
  const std::uint8_t* data = surface.data.data();
  if (is_dxt(f)) {
    assets::decode_dxt_texels(f, options.dxt_rounding, data, surface.width, surface.height, out);
  } else if (pixel_format_is_indexed(f)) {
    const std::vector<std::uint32_t> table =
        palette_lookup_table(*palette, options.expand_256_palette);
    assets::decode_indexed_texels(f == F::kIndex16, data, texels, table, options.clipmap,
                                  options.out_of_range_color, out);
  } else {
    assets::decode_mask_texels(f, options.lscape_byte_order, data, texels, out);
  }
  return {};
}

Result<RgbaImage> decode_texture(const RenderSurface& surface, const Palette* palette,
                                 const TextureDecodeOptions& options) {
  RgbaImage image;
  ACLIGHT_TRY(decode_texture_into(surface, palette, options, image));
  return image;
}

}  // namespace aclight
