// PNG reading and writing through libpng's simplified API, which converts every colour type and
// bit depth to 8-bit sRGB RGBA and reports errors as messages instead of longjmp'ing into us.
// 16-bit samples are read with the same encoding as 8-bit ones (docs/diff.md "Bit depth").
#include <png.h>

#include <limits>
#include <string>

#include "aclight/file_io.hpp"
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
  // libpng takes a 16-bit file without an sRGB or gAMA chunk to hold linear light and would
  // brighten it (mid grey by about 60 bytes); PNG_IMAGE_FLAG_16BIT_sRGB makes it read such a file
  // as sRGB encoded, like an 8-bit one: v/65535 is the encoded value, so 0x8080 gives exactly 128
  // (docs/diff.md "Bit depth"). Files that say what they hold are converted as they say.
  image.flags |= PNG_IMAGE_FLAG_16BIT_sRGB;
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

Result<std::vector<std::uint8_t>> encode_png_rgba(const RgbaImage& img) {
  if (img.width <= 0 || img.height <= 0 ||
      img.rgba.size() != static_cast<std::size_t>(img.width) * img.height * 4) {
    return Error{ErrorCode::kBadValue, "image buffer does not match its size"};
  }
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(img.width);
  image.height = static_cast<png_uint_32>(img.height);
  image.format = PNG_FORMAT_RGBA;
  // First call with no buffer: libpng reports the size the encoded image needs.
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&image, nullptr, &size, 0, img.rgba.data(), 0, nullptr)) {
    std::string why = image.message;
    png_image_free(&image);
    return Error{ErrorCode::kIo, "cannot encode PNG: " + why};
  }
  std::vector<std::uint8_t> out(size);
  if (!png_image_write_to_memory(&image, out.data(), &size, 0, img.rgba.data(), 0, nullptr)) {
    std::string why = image.message;
    png_image_free(&image);
    return Error{ErrorCode::kIo, "cannot encode PNG: " + why};
  }
  png_image_free(&image);
  out.resize(size);
  return out;
}

Status write_png_rgba(const std::string& path, const RgbaImage& img) {
  auto bytes = encode_png_rgba(img);
  if (!bytes) return Error{bytes.error().code, path + ": " + bytes.error().message};
  return write_file_atomic(path, *bytes);
}

}  // namespace aclight
