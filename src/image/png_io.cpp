// PNG reading and writing through libpng's simplified API, which converts every colour type and
// bit depth to 8-bit sRGB RGBA and reports errors as messages instead of longjmp'ing into us.
#include <png.h>

#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <system_error>

#include "aclight/image.hpp"

namespace aclight {
namespace {

// After a successful png_image_begin_read_*: checks the size before allocating, then decodes
// to 8-bit RGBA. Frees the image in every case.
Result<RgbaImage> finish_read(png_image& image, const std::string& name) {
  const std::uint64_t pixels = std::uint64_t{image.width} * image.height;
  if (image.width == 0 || image.height == 0 || pixels > kMaxPngPixels ||
      image.width > static_cast<png_uint_32>(std::numeric_limits<int>::max()) ||
      image.height > static_cast<png_uint_32>(std::numeric_limits<int>::max())) {
    png_image_free(&image);
    return Error{ErrorCode::kBadValue, name + ": PNG size " + std::to_string(image.width) + "x" +
                                           std::to_string(image.height) + " is out of range"};
  }
  image.format = PNG_FORMAT_RGBA;
  RgbaImage out;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.rgba.resize(static_cast<std::size_t>(pixels) * 4);
  if (!png_image_finish_read(&image, nullptr, out.rgba.data(), 0, nullptr)) {
    std::string why = image.message;
    png_image_free(&image);
    return Error{ErrorCode::kIo, name + ": PNG decode failed: " + why};
  }
  png_image_free(&image);
  return out;
}

}  // namespace

Result<RgbaImage> read_png_rgba(const std::string& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) {
    std::string why = image.message;
    png_image_free(&image);
    return Error{ErrorCode::kIo, path + ": not a readable PNG: " + why};
  }
  return finish_read(image, path);
}

Result<RgbaImage> decode_png_rgba(std::span<const std::uint8_t> bytes, const std::string& name) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (bytes.empty() || !png_image_begin_read_from_memory(&image, bytes.data(), bytes.size())) {
    std::string why = bytes.empty() ? "no bytes" : image.message;
    png_image_free(&image);
    return Error{ErrorCode::kIo, name + ": not a readable PNG: " + why};
  }
  return finish_read(image, name);
}

Status write_png_rgba(const std::string& path, const RgbaImage& img) {
  if (img.width <= 0 || img.height <= 0 ||
      img.rgba.size() != static_cast<std::size_t>(img.width) * img.height * 4) {
    return Error{ErrorCode::kBadValue, path + ": image buffer does not match its size"};
  }
  const std::string tmp = path + ".tmp";
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(img.width);
  image.height = static_cast<png_uint_32>(img.height);
  image.format = PNG_FORMAT_RGBA;
  if (!png_image_write_to_file(&image, tmp.c_str(), 0, img.rgba.data(), 0, nullptr)) {
    std::string why = image.message;
    png_image_free(&image);
    std::remove(tmp.c_str());
    return Error{ErrorCode::kIo, path + ": cannot write PNG: " + why};
  }
  png_image_free(&image);
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    return Error{ErrorCode::kIo, path + ": cannot rename into place: " + ec.message()};
  }
  return {};
}

}  // namespace aclight
