// The fast PNG encoder of /frame (see view_png.hpp): signature, IHDR, one IDAT, IEND.
#include "view_png.hpp"

#include <zlib.h>

#include <array>
#include <string_view>

namespace aclight::cli {
inline namespace ACLIGHT_FILE_LOCAL {

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<std::uint8_t>(v >> s));
}

void chunk(std::vector<std::uint8_t>& out, std::string_view type, const std::uint8_t* data,
           std::size_t size) {
  put_u32(out, static_cast<std::uint32_t>(size));
  const std::size_t start = out.size();
  out.insert(out.end(), type.begin(), type.end());
  if (size) out.insert(out.end(), data, data + size);
  const uLong crc = crc32(0L, out.data() + start, static_cast<uInt>(out.size() - start));
  put_u32(out, static_cast<std::uint32_t>(crc));
}

}  // namespace ACLIGHT_FILE_LOCAL

Result<std::vector<std::uint8_t>> encode_png_fast(const RgbaImage& img) {
  if (img.width <= 0 || img.height <= 0 ||
      img.rgba.size() != static_cast<std::size_t>(img.width) * img.height * 4) {
    return Error{ErrorCode::kBadValue, "image buffer does not match its size"};
  }
  const std::size_t row = static_cast<std::size_t>(img.width) * 4;
  // Each row: filter byte 1 (Sub: every byte less the byte 4 to its left).
  std::vector<std::uint8_t> filtered((row + 1) * static_cast<std::size_t>(img.height));
  for (int y = 0; y < img.height; ++y) {
    const std::uint8_t* src = img.rgba.data() + row * static_cast<std::size_t>(y);
    std::uint8_t* dst = filtered.data() + (row + 1) * static_cast<std::size_t>(y);
    dst[0] = 1;
    for (std::size_t i = 0; i < row; ++i)
      dst[1 + i] = static_cast<std::uint8_t>(src[i] - (i >= 4 ? src[i - 4] : 0));
  }
  uLongf packed_size = compressBound(static_cast<uLong>(filtered.size()));
  std::vector<std::uint8_t> packed(packed_size);
  if (compress2(packed.data(), &packed_size, filtered.data(), static_cast<uLong>(filtered.size()),
                Z_BEST_SPEED) != Z_OK) {
    return Error{ErrorCode::kIo, "cannot encode PNG: zlib failed"};
  }
  std::vector<std::uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  out.reserve(packed_size + 64);
  std::array<std::uint8_t, 13> ihdr{};
  for (int k = 0; k < 4; ++k) {
    ihdr[static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(img.width >> (24 - 8 * k));
    ihdr[static_cast<std::size_t>(4 + k)] = static_cast<std::uint8_t>(img.height >> (24 - 8 * k));
  }
  ihdr[8] = 8;  // bit depth
  ihdr[9] = 6;  // colour type: RGBA
  chunk(out, "IHDR", ihdr.data(), ihdr.size());
  chunk(out, "IDAT", packed.data(), packed_size);
  chunk(out, "IEND", nullptr, 0);
  return out;
}

}  // namespace aclight::cli
