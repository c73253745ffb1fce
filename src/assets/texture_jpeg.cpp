// CUSTOM_RAW_JPEG texels (docs/assets.md "JPEG"): RenderSurface::CreateFromSourceData decodes
// the data as an ordinary JPEG into a 24-bit surface, takes width and height from the JPEG
// header (not from the record) and fails unless the image has exactly 3 channels. The result
// is the JPEG's RGB with A = 255. Decoded here through libjpeg(-turbo).
//
// libjpeg reports fatal errors through error_exit, which must not return: it longjmps back to
// run_decompress. Only C objects and raw pointers live in that function's frame, so the jump
// skips no destructor; the output vector belongs to the caller.
#include <csetjmp>
#include <cstddef>
#include <cstdio>
#include <string>

#include "assets/texture_internal.hpp"

// jpeglib.h uses size_t and FILE without declaring them: it must follow <cstddef> and <cstdio>.
// clang-format off
#include <jpeglib.h>
// clang-format on

namespace aclight::assets {

namespace {

struct ErrorManager {
  jpeg_error_mgr base;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

extern "C" void on_jpeg_error(j_common_ptr cinfo) {
  auto* err = reinterpret_cast<ErrorManager*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, err->message);
  std::longjmp(err->jump, 1);
}

// Warnings (corrupt but decodable data) are not printed; the image decodes as libjpeg sees it.
extern "C" void on_jpeg_message(j_common_ptr) {}

enum class Stage { kOk, kLibjpegError, kNotRgb, kTooLarge };

struct Decoded {
  Stage stage = Stage::kOk;
  std::uint32_t width = 0, height = 0;
  int channels = 0;
  char message[JMSG_LENGTH_MAX] = {};
};

// Reads the header, checks the channel count and the size bounds, sizes `out` to
// width × height × 4 and decodes into it.
Decoded run_decompress(const std::uint8_t* data, std::size_t size, std::uint64_t max_pixels,
                       std::vector<std::uint8_t>& out) {
  Decoded d;
  jpeg_decompress_struct cinfo;
  ErrorManager err;
  cinfo.err = jpeg_std_error(&err.base);
  err.base.error_exit = on_jpeg_error;
  err.base.output_message = on_jpeg_message;
  JSAMPROW row = nullptr;
  if (setjmp(err.jump)) {
    // Locals changed since setjmp are indeterminate here: report from a fresh value.
    jpeg_destroy_decompress(&cinfo);
    Decoded failed;
    failed.stage = Stage::kLibjpegError;
    std::snprintf(failed.message, sizeof failed.message, "%s", err.message);
    return failed;
  }
  jpeg_create_decompress(&cinfo);
  jpeg_mem_src(&cinfo, data, static_cast<unsigned long>(size));
  jpeg_read_header(&cinfo, TRUE);
  d.width = cinfo.image_width;
  d.height = cinfo.image_height;
  d.channels = cinfo.num_components;
  if (cinfo.num_components != 3) {
    jpeg_destroy_decompress(&cinfo);
    d.stage = Stage::kNotRgb;
    return d;
  }
  const std::uint64_t pixels = std::uint64_t{d.width} * d.height;
  if (d.width == 0 || d.height == 0 || d.width > kMaxTextureSide || d.height > kMaxTextureSide ||
      pixels > max_pixels) {
    jpeg_destroy_decompress(&cinfo);
    d.stage = Stage::kTooLarge;
    return d;
  }
  cinfo.out_color_space = JCS_RGB;
  jpeg_start_decompress(&cinfo);
  out.assign(pixels * 4, 255);
  // Decode each row as RGB into the end of its RGBA row, then spread it out left to right.
  const std::size_t stride = std::size_t{d.width} * 4;
  while (cinfo.output_scanline < cinfo.output_height) {
    std::uint8_t* dst = out.data() + cinfo.output_scanline * stride;
    row = dst + d.width;  // the last 3·width bytes of the row
    jpeg_read_scanlines(&cinfo, &row, 1);
    for (std::uint32_t x = 0; x < d.width; ++x) {
      const std::uint8_t r = row[3 * x], g = row[3 * x + 1], b = row[3 * x + 2];
      dst[4 * x] = r;
      dst[4 * x + 1] = g;
      dst[4 * x + 2] = b;
      dst[4 * x + 3] = 255;
    }
  }
  jpeg_finish_decompress(&cinfo);
  jpeg_destroy_decompress(&cinfo);
  return d;
}

}  // namespace

Result<RgbaImage> decode_jpeg_texture(const RenderSurface& surface,
                                      const TextureDecodeOptions& options) {
  const std::string what = texture_what(surface) + ": CUSTOM_RAW_JPEG data at byte offset 24";
  if (surface.data.empty()) return Error{ErrorCode::kTruncated, what + " is empty"};
  std::vector<std::uint8_t> pixels;
  const Decoded d =
      run_decompress(surface.data.data(), surface.data.size(), options.max_pixels, pixels);
  switch (d.stage) {
    case Stage::kLibjpegError:
      return Error{ErrorCode::kBadValue, what + " is not a JPEG libjpeg can decode: " + d.message};
    case Stage::kNotRgb:
      return Error{ErrorCode::kUnsupported, what + " has " + std::to_string(d.channels) +
                                                " channels; the client loads only 3-channel JPEGs"};
    case Stage::kTooLarge:
      ACLIGHT_TRY(check_texture_size(surface, d.width, d.height, options, "its JPEG header"));
      return Error{ErrorCode::kBadValue, what + " has an unusable size"};
    case Stage::kOk:
      break;
  }
  RgbaImage image;
  image.width = static_cast<int>(d.width);
  image.height = static_cast<int>(d.height);
  image.rgba = std::move(pixels);
  return image;
}

}  // namespace aclight::assets
