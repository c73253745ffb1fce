// The pixel decoders behind decode_texture (src/assets/texture_decode.cpp), one per family of
// formats; docs/assets.md "Decoding to RGBA". Each writes width × height RGBA8 texels to `out`;
// the caller has checked the sizes and that `data` holds every texel.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>

#include "aclight/texture.hpp"
#include "common/bytes.hpp"

namespace aclight::assets {

// 0xAARRGGBB → the 4 bytes r, g, b, a as one word in memory order (little-endian load).
inline std::uint32_t argb_to_rgba_word(std::uint32_t argb) {
  const std::uint32_t r = (argb >> 16) & 0xFFu, g = (argb >> 8) & 0xFFu, b = argb & 0xFFu;
  return r | (g << 8) | (b << 16) | (argb & 0xFF000000u);
}
// One 4-byte store on little-endian hosts (the byte-wise store_u32_le is not always merged).
inline void store_rgba_word(std::uint8_t* p, std::uint32_t word) {
  if constexpr (std::endian::native == std::endian::little) {
    std::memcpy(p, &word, 4);
  } else {
    detail::store_u32_le(p, word);
  }
}

// Two texels with one 8-byte store (first at p, second at p + 4).
inline void store_rgba_word_pair(std::uint8_t* p, std::uint32_t first, std::uint32_t second) {
  if constexpr (std::endian::native == std::endian::little) {
    const std::uint64_t pair = first | (std::uint64_t{second} << 32);
    std::memcpy(p, &pair, 8);
  } else {
    detail::store_u32_le(p, first);
    detail::store_u32_le(p + 4, second);
  }
}

// "render surface 0x06000001", for messages.
inline std::string texture_what(const RenderSurface& s) {
  return "render surface " + format_record_id(s.id);
}

// The mask-described formats (R8G8B8 … CUSTOM_LSCAPE_ALPHA): PixelOp::ConvertPixel's channel
// extraction with n-bit → 8-bit expansion. `format` must be one of them.
void decode_mask_texels(PixelFormat format, LscapeByteOrder lscape, const std::uint8_t* data,
                        std::uint64_t texels, std::uint8_t* out);

// P8 (one byte per texel) or INDEX16 (little-endian u16) through `table`, the palette's lookup
// table (palette_lookup_table), with the clipmap and alpha rules of CSurface::InitEnd.
void decode_indexed_texels(bool index16, const std::uint8_t* data, std::uint64_t texels,
                           std::span<const std::uint32_t> table, bool clipmap,
                           std::uint32_t out_of_range_argb, std::uint8_t* out);

// DXT1-5 blocks (DXT2 as DXT3, DXT4 as DXT5: D3D9 samples the stored, premultiplied colours).
// `data` holds ceil(w/4) × ceil(h/4) blocks.
// `allow_simd` false keeps to the scalar path (the tests compare the two).
void decode_dxt_texels(PixelFormat format, DxtRounding rounding, const std::uint8_t* data,
                       std::uint32_t width, std::uint32_t height, std::uint8_t* out,
                       bool allow_simd = true);
// The DXT1 blocks that lie wholly inside the image, with SSSE3 byte shuffles; false (nothing
// written) where the CPU lacks SSSE3 or is not x86, and then the scalar path decodes them all.
// Gives exactly the scalar path's bytes.
bool decode_dxt1_whole_blocks_ssse3(const std::uint8_t* data, std::uint32_t width,
                                    std::uint32_t height, bool nearest, std::uint8_t* out);
inline std::uint64_t dxt_block_bytes(PixelFormat format) {
  return format == PixelFormat::kDxt1 ? 8 : 16;
}

// CUSTOM_RAW_JPEG: the data is a baseline JPEG with exactly 3 channels; the size comes from
// the JPEG header (RenderSurface::CreateFromSourceData).
Result<RgbaImage> decode_jpeg_texture(const RenderSurface& surface,
                                      const TextureDecodeOptions& options);

// The side and pixel-count bounds of TextureDecodeOptions, with a message naming the texture.
Status check_texture_size(const RenderSurface& surface, std::uint64_t width, std::uint64_t height,
                          const TextureDecodeOptions& options, const char* source);

}  // namespace aclight::assets
