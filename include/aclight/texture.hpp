// Texture records and their pixels (docs/assets.md "Textures and surfaces"):
//   SurfaceTexture (0x05xxxxxx, retail ImgTex): a list of RenderSurface levels;
//   RenderSurface (0x06xxxxxx-0x07xxxxxx): width, height, pixel format, the texel bytes and, for
//   the indexed formats, a default Palette;
//   decode_texture: a RenderSurface to 8-bit RGBA exactly as the retail client would see it.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "aclight/export.hpp"
#include "aclight/image.hpp"
#include "aclight/palette.hpp"
#include "aclight/result.hpp"

namespace aclight {

// The pixel-format codes a RenderSurface stores (D3DFORMAT values where one exists, then the
// client's own CUSTOM_ codes and the DXT FourCCs). Any other u32 may occur in a record and is
// kept as it is; pixel_format_name gives nullptr for it.
enum class PixelFormat : std::uint32_t {
  kUnknown = 0x00,
  kR8G8B8 = 0x14,
  kA8R8G8B8 = 0x15,
  kX8R8G8B8 = 0x16,
  kR5G6B5 = 0x17,
  kX1R5G5B5 = 0x18,
  kA1R5G5B5 = 0x19,
  kA4R4G4B4 = 0x1A,
  kR3G3B2 = 0x1B,
  kA8 = 0x1C,
  kA8R3G3B2 = 0x1D,
  kX4R4G4B4 = 0x1E,
  kA2B10G10R10 = 0x1F,
  kA8B8G8R8 = 0x20,
  kX8B8G8R8 = 0x21,
  kA2R10G10B10 = 0x23,
  kA8P8 = 0x28,
  kP8 = 0x29,
  kL8 = 0x32,
  kA8L8 = 0x33,
  kA4L4 = 0x34,
  kV8U8 = 0x3C,
  kL6V5U5 = 0x3D,
  kX8L8V8U8 = 0x3E,
  kQ8W8V8U8 = 0x3F,
  kV16U16 = 0x40,
  kA2W10V10U10 = 0x43,
  kD16Lockable = 0x46,
  kD32 = 0x47,
  kD15S1 = 0x49,
  kD24S8 = 0x4B,
  kD24X8 = 0x4D,
  kD24X4S4 = 0x4F,
  kD16 = 0x50,
  kVertexData = 0x64,
  kIndex16 = 0x65,
  kIndex32 = 0x66,
  kCustomR8G8B8A8 = 0xF0,
  kCustomA8B8G8R8 = 0xF1,
  kCustomB8G8R8 = 0xF2,
  kCustomLscapeR8G8B8 = 0xF3,
  kCustomLscapeAlpha = 0xF4,
  kCustomRawJpeg = 0x1F4,
  kDxt1 = 0x31545844,  // "DXT1" as little-endian bytes
  kDxt2 = 0x32545844,
  kDxt3 = 0x33545844,
  kDxt4 = 0x34545844,
  kDxt5 = 0x35545844,
  kYuy2 = 0x32595559,
  kG8R8G8B8 = 0x42475247,
  kR8G8B8G8 = 0x47424752,
  kUyvy = 0x59565955,
  kInvalid = 0x7FFFFFFF,
};

// The format's name as docs/assets.md lists it ("DXT1", "P8", "R5G6B5", "CUSTOM_RAW_JPEG",
// "D16_LOCKABLE", ...); nullptr for a code outside that list.
ACLIGHT_API const char* pixel_format_name(PixelFormat format);
ACLIGHT_API const char* pixel_format_name(std::uint32_t code);

// Bits per pixel in the retail descriptor table (PixelFormatDesc::SetFormat); 0 for the formats
// that table rejects and for CUSTOM_RAW_JPEG (variable size).
ACLIGHT_API unsigned pixel_format_bits_per_pixel(PixelFormat format);
// P8 and INDEX16: the record carries a default palette id and texels are palette indices.
ACLIGHT_API bool pixel_format_is_indexed(PixelFormat format);
// Whether decode_texture turns the format into colours (every colour format retail loads; not
// the depth and bump formats, which the size rule accepts but which hold no colour).
ACLIGHT_API bool pixel_format_is_decodable(PixelFormat format);

// RenderSurface::Serialize's size rule: the data_length a record of this format and size must
// have, width × height × bpp / 8 computed in 64 bits; nullopt for CUSTOM_RAW_JPEG, whose data
// length is free. Formats retail does not know have bpp 0 and so need data_length 0.
ACLIGHT_API std::optional<std::uint64_t> render_surface_expected_length(PixelFormat format,
                                                                        std::uint32_t width,
                                                                        std::uint32_t height);

// ImgTex::Serialize: u32 id, u32 data category, u8 texture type, u32 count, count × u32 ids.
struct SurfaceTexture {
  std::uint32_t id = 0;
  std::uint32_t data_category = 0;
  std::uint8_t texture_type = 2;      // retail ignores it on read and writes 2; kept as read
  std::vector<std::uint32_t> levels;  // RenderSurface ids, high detail first
  friend bool operator==(const SurfaceTexture&, const SurfaceTexture&) = default;
};

ACLIGHT_API Result<SurfaceTexture> decode_surface_texture(std::span<const std::uint8_t> record);
ACLIGHT_API std::vector<std::uint8_t> encode_surface_texture(const SurfaceTexture& texture);

// ImgTex::GetSurfaceDID: one level → it; two → levels[0], or levels[1] with the "drop high
// detail" quality option; any other count is a data error (retail then draws no image).
ACLIGHT_API Result<std::uint32_t> surface_texture_level(const SurfaceTexture& texture,
                                                        bool drop_high_detail = false);

// RenderSurface::Serialize: u32 id, u32 data category, u32 width, u32 height, u32 format,
// u32 data length, the data (rows top to bottom, no padding), and for P8/INDEX16 a u32 palette id.
struct RenderSurface {
  std::uint32_t id = 0;
  std::uint32_t data_category = 0;  // 4 object texture, 6 UI texture in EoR data; kept as read
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  PixelFormat format = PixelFormat::kUnknown;
  std::vector<std::uint8_t> data;        // data_length = data.size()
  std::uint32_t default_palette_id = 0;  // read and written only for indexed formats
  friend bool operator==(const RenderSurface&, const RenderSurface&) = default;
};

// Decodes a RenderSurface record and applies the size rule (render_surface_expected_length).
// Errors name the record id and the byte offset of the field at fault.
ACLIGHT_API Result<RenderSurface> decode_render_surface(std::span<const std::uint8_t> record);
// Writes data.size() as the data length and the palette id only for indexed formats; it does not
// check the size rule. encode(decode(x)) == x for every record decode accepts.
ACLIGHT_API std::vector<std::uint8_t> encode_render_surface(const RenderSurface& surface);

// CUSTOM_LSCAPE_R8G8B8 byte order, an open question (docs/assets.md): the retail descriptor
// reads bytes B, G, R like R8G8B8; other implementations read R, G, B.
enum class LscapeByteOrder : std::uint8_t { kRetailBgr, kRgb };

// How interpolated DXT colours and alphas are rounded. Decoders differ here by ±1 and retail
// used whatever the GPU did: kNearest rounds the exact 2/3-1/3 (1/2, 1/7, 1/5) mix of the 8-bit
// endpoints to the nearest value (the D3D reference); kTruncate rounds down, as libsquish and
// many software decoders do.
enum class DxtRounding : std::uint8_t { kNearest, kTruncate };

struct TextureDecodeOptions {
  // The texture belongs to a clipmap Surface (type bit 0x4): palette indices below 8 become
  // transparent black and the palette's alpha is kept; otherwise indexed texels are opaque
  // (CSurface::InitEnd, ImgTex::CopyIntoData). load_surface sets it from the Surface.
  bool clipmap = false;
  bool expand_256_palette = true;  // Palette::InitLoad, see palette_lookup_table
  LscapeByteOrder lscape_byte_order = LscapeByteOrder::kRetailBgr;
  DxtRounding dxt_rounding = DxtRounding::kNearest;
  // 0xAARRGGBB given to an index past the end of the palette (retail reads out of bounds).
  std::uint32_t out_of_range_color = 0xFFFF00FFu;
  // Largest width × height accepted (the JPEG header's size for CUSTOM_RAW_JPEG), checked before
  // anything is allocated; each side is also limited to kMaxTextureSide.
  std::uint64_t max_pixels = std::uint64_t{1} << 24;
};

inline constexpr std::uint32_t kMaxTextureSide = 32768;

// Decodes the texels to RGBA8 (rows top to bottom, as the data). `palette` is the palette for
// P8/INDEX16 (normally the one default_palette_id names) and is ignored for other formats; an
// indexed texture without one is an error naming the palette id. Errors name the record id.
ACLIGHT_API Result<RgbaImage> decode_texture(const RenderSurface& surface, const Palette* palette,
                                             const TextureDecodeOptions& options = {});
// The same into `image`, reusing its buffer: nothing is allocated when it already holds
// width × height × 4 bytes (a renderer's staging image, the benchmarks). On error `image` is
// left as it was.
ACLIGHT_API Status decode_texture_into(const RenderSurface& surface, const Palette* palette,
                                       const TextureDecodeOptions& options, RgbaImage& image);

}  // namespace aclight
