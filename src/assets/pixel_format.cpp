// The pixel-format table (docs/assets.md "Pixel formats"): names, and the bits per pixel of the
// retail descriptor table (PixelFormatDesc::SetFormat), which the size rule of
// RenderSurface::Serialize uses.
#include <array>
#include <limits>

#include "aclight/texture.hpp"

namespace aclight {

namespace {

struct FormatRow {
  PixelFormat format;
  const char* name;
  unsigned bpp;  // 0: SetFormat rejects it (or CUSTOM_RAW_JPEG, variable size)
};

using F = PixelFormat;
constexpr std::array<FormatRow, 53> kFormats{{
    {F::kUnknown, "UNKNOWN", 0},
    {F::kR8G8B8, "R8G8B8", 24},
    {F::kA8R8G8B8, "A8R8G8B8", 32},
    {F::kX8R8G8B8, "X8R8G8B8", 32},
    {F::kR5G6B5, "R5G6B5", 16},
    {F::kX1R5G5B5, "X1R5G5B5", 16},
    {F::kA1R5G5B5, "A1R5G5B5", 16},
    {F::kA4R4G4B4, "A4R4G4B4", 16},
    {F::kR3G3B2, "R3G3B2", 0},
    {F::kA8, "A8", 8},
    {F::kA8R3G3B2, "A8R3G3B2", 0},
    {F::kX4R4G4B4, "X4R4G4B4", 16},
    {F::kA2B10G10R10, "A2B10G10R10", 32},
    {F::kA8B8G8R8, "A8B8G8R8", 32},
    {F::kX8B8G8R8, "X8B8G8R8", 32},
    {F::kA2R10G10B10, "A2R10G10B10", 32},
    {F::kA8P8, "A8P8", 0},
    {F::kP8, "P8", 8},
    {F::kL8, "L8", 0},
    {F::kA8L8, "A8L8", 0},
    {F::kA4L4, "A4L4", 0},
    {F::kV8U8, "V8U8", 16},
    {F::kL6V5U5, "L6V5U5", 0},
    {F::kX8L8V8U8, "X8L8V8U8", 0},
    {F::kQ8W8V8U8, "Q8W8V8U8", 0},
    {F::kV16U16, "V16U16", 0},
    {F::kA2W10V10U10, "A2W10V10U10", 0},
    {F::kD16Lockable, "D16_LOCKABLE", 16},
    {F::kD32, "D32", 32},
    {F::kD15S1, "D15S1", 16},
    {F::kD24S8, "D24S8", 32},
    {F::kD24X8, "D24X8", 32},
    {F::kD24X4S4, "D24X4S4", 32},
    {F::kD16, "D16", 16},
    {F::kVertexData, "VERTEXDATA", 0},
    {F::kIndex16, "INDEX16", 16},
    {F::kIndex32, "INDEX32", 0},
    {F::kCustomR8G8B8A8, "CUSTOM_R8G8B8A8", 32},
    {F::kCustomA8B8G8R8, "CUSTOM_A8B8G8R8", 32},
    {F::kCustomB8G8R8, "CUSTOM_B8G8R8", 24},
    {F::kCustomLscapeR8G8B8, "CUSTOM_LSCAPE_R8G8B8", 24},
    {F::kCustomLscapeAlpha, "CUSTOM_LSCAPE_ALPHA", 8},
    {F::kCustomRawJpeg, "CUSTOM_RAW_JPEG", 0},
    {F::kDxt1, "DXT1", 4},
    {F::kDxt2, "DXT2", 8},
    {F::kDxt3, "DXT3", 8},
    {F::kDxt4, "DXT4", 8},
    {F::kDxt5, "DXT5", 8},
    {F::kYuy2, "YUY2", 0},
    {F::kG8R8G8B8, "G8R8_G8B8", 0},
    {F::kR8G8B8G8, "R8G8_B8G8", 0},
    {F::kUyvy, "UYVY", 0},
    {F::kInvalid, "INVALID", 0},
}};

const FormatRow* find_row(PixelFormat format) {
  for (const FormatRow& row : kFormats) {
    if (row.format == format) return &row;
  }
  return nullptr;
}

}  // namespace

const char* pixel_format_name(PixelFormat format) {
  const FormatRow* row = find_row(format);
  return row ? row->name : nullptr;
}

const char* pixel_format_name(std::uint32_t code) {
  return pixel_format_name(static_cast<PixelFormat>(code));
}

unsigned pixel_format_bits_per_pixel(PixelFormat format) {
  const FormatRow* row = find_row(format);
  return row ? row->bpp : 0;
}

bool pixel_format_is_indexed(PixelFormat format) {
  return format == F::kP8 || format == F::kIndex16;
}

bool pixel_format_is_decodable(PixelFormat format) {
  switch (format) {
    case F::kR8G8B8:
    case F::kA8R8G8B8:
    case F::kX8R8G8B8:
    case F::kR5G6B5:
    case F::kX1R5G5B5:
    case F::kA1R5G5B5:
    case F::kA4R4G4B4:
    case F::kA8:
    case F::kX4R4G4B4:
    case F::kA2B10G10R10:
    case F::kA8B8G8R8:
    case F::kX8B8G8R8:
    case F::kA2R10G10B10:
    case F::kP8:
    case F::kIndex16:
    case F::kCustomR8G8B8A8:
    case F::kCustomA8B8G8R8:
    case F::kCustomB8G8R8:
    case F::kCustomLscapeR8G8B8:
    case F::kCustomLscapeAlpha:
    case F::kCustomRawJpeg:
    case F::kDxt1:
    case F::kDxt2:
    case F::kDxt3:
    case F::kDxt4:
    case F::kDxt5:
      return true;
    default:
      return false;
  }
}

std::optional<std::uint64_t> render_surface_expected_length(PixelFormat format, std::uint32_t width,
                                                            std::uint32_t height) {
  // Descriptor flag 0x10 (variable size) is set only for CUSTOM_RAW_JPEG.
  if (format == F::kCustomRawJpeg) return std::nullopt;
  // width · height < 2^64 always; times bpp (≤ 32) it could wrap, so a product that large
  // saturates: it can never equal a u32 data length anyway.
  const std::uint64_t pixels = std::uint64_t{width} * height;
  if (pixels > std::numeric_limits<std::uint64_t>::max() / 32) {
    return std::numeric_limits<std::uint64_t>::max();
  }
  return pixels * pixel_format_bits_per_pixel(format) / 8;
}

}  // namespace aclight
