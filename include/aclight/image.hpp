// RGBA8 images and PNG files: the picture type every renderer, texture decoder and tool shares.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "aclight/export.hpp"
#include "aclight/result.hpp"

namespace aclight {

// An 8-bit sRGB image, 4 bytes per pixel (r, g, b, a), rows top to bottom, no padding.
struct RgbaImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes
};

// The largest image the PNG readers accept, in pixels (checked before allocating).
inline constexpr std::uint64_t kMaxPngPixels = std::uint64_t{1} << 28;

// Reads any PNG (grey, palette, 16-bit, with or without alpha) as 8-bit RGBA. Errors name the
// file and what libpng reported.
ACLIGHT_API Result<RgbaImage> read_png_rgba(const std::string& path);
// The same from PNG bytes in memory; `name` stands for the source in error messages.
ACLIGHT_API Result<RgbaImage> decode_png_rgba(std::span<const std::uint8_t> bytes,
                                              const std::string& name = "PNG data");
// Encodes an 8-bit RGBA PNG in memory (the image's buffer must match its size).
ACLIGHT_API Result<std::vector<std::uint8_t>> encode_png_rgba(const RgbaImage& image);
// Writes an 8-bit RGBA PNG with write_file_atomic (aclight/file_io.hpp).
ACLIGHT_API Status write_png_rgba(const std::string& path, const RgbaImage& image);

}  // namespace aclight
