// CUSTOM_RAW_JPEG through real libjpeg (docs/assets.md "JPEG"): the test encodes images with
// libjpeg, then checks decode_texture against libjpeg's own decode of the same bytes.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "aclight/texture.hpp"

// clang-format off
#include <jpeglib.h>
// clang-format on

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

std::vector<std::uint8_t> encode_jpeg(int w, int h, int components) {
  jpeg_compress_struct c;
  jpeg_error_mgr err;
  c.err = jpeg_std_error(&err);
  jpeg_create_compress(&c);
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&c, &buffer, &size);
  c.image_width = static_cast<JDIMENSION>(w);
  c.image_height = static_cast<JDIMENSION>(h);
  c.input_components = components;
  c.in_color_space = components == 3 ? JCS_RGB : JCS_GRAYSCALE;
  jpeg_set_defaults(&c);
  jpeg_set_quality(&c, 85, TRUE);
  jpeg_start_compress(&c, TRUE);
  std::vector<std::uint8_t> row(static_cast<std::size_t>(w) * components);
  while (c.next_scanline < c.image_height) {
    const int y = static_cast<int>(c.next_scanline);
    for (int x = 0; x < w; ++x) {
      for (int k = 0; k < components; ++k) {
        row[static_cast<std::size_t>(x) * components + k] =
            static_cast<std::uint8_t>((x * 23 + y * 41 + k * 90) % 256);
      }
    }
    JSAMPROW p = row.data();
    jpeg_write_scanlines(&c, &p, 1);
  }
  jpeg_finish_compress(&c);
  jpeg_destroy_compress(&c);
  std::vector<std::uint8_t> out(buffer, buffer + size);
  std::free(buffer);
  return out;
}

// libjpeg's own RGB decode, as the reference.
std::vector<std::uint8_t> libjpeg_rgb(const std::vector<std::uint8_t>& jpeg, int& w, int& h) {
  jpeg_decompress_struct d;
  jpeg_error_mgr err;
  d.err = jpeg_std_error(&err);
  jpeg_create_decompress(&d);
  jpeg_mem_src(&d, jpeg.data(), static_cast<unsigned long>(jpeg.size()));
  jpeg_read_header(&d, TRUE);
  d.out_color_space = JCS_RGB;
  jpeg_start_decompress(&d);
  w = static_cast<int>(d.output_width);
  h = static_cast<int>(d.output_height);
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(w) * h * 3);
  while (d.output_scanline < d.output_height) {
    JSAMPROW p = rgb.data() + static_cast<std::size_t>(d.output_scanline) * w * 3;
    jpeg_read_scanlines(&d, &p, 1);
  }
  jpeg_finish_decompress(&d);
  jpeg_destroy_decompress(&d);
  return rgb;
}

RenderSurface jpeg_surface(std::vector<std::uint8_t> data) {
  // The record's width and height (1 × 1 here) are ignored: the JPEG header gives the size.
  return RenderSurface{0x06000300u, 0, 1, 1, PixelFormat::kCustomRawJpeg, std::move(data), 0};
}

TEST(TextureJpeg, MatchesLibjpegsOwnDecodeWithOpaqueAlpha) {
  const auto jpeg = encode_jpeg(19, 11, 3);
  int w = 0, h = 0;
  const auto rgb = libjpeg_rgb(jpeg, w, h);
  auto img = decode_texture(jpeg_surface(jpeg), nullptr);
  ASSERT_TRUE(img.ok()) << img.error().message;
  ASSERT_EQ(img->width, 19);
  ASSERT_EQ(img->height, 11);
  ASSERT_EQ(w, 19);
  for (int i = 0; i < w * h; ++i) {
    ASSERT_EQ(img->rgba[4 * i + 0], rgb[3 * i + 0]) << i;
    ASSERT_EQ(img->rgba[4 * i + 1], rgb[3 * i + 1]) << i;
    ASSERT_EQ(img->rgba[4 * i + 2], rgb[3 * i + 2]) << i;
    ASSERT_EQ(img->rgba[4 * i + 3], 255) << i;
  }
}

TEST(TextureJpeg, OnlyThreeChannelJpegsLoad) {
  auto img = decode_texture(jpeg_surface(encode_jpeg(8, 8, 1)), nullptr);
  ASSERT_FALSE(img.ok());
  EXPECT_EQ(img.error().code, ErrorCode::kUnsupported);
  EXPECT_NE(img.error().message.find("1 channels"), std::string::npos) << img.error().message;
  EXPECT_NE(img.error().message.find("0x06000300"), std::string::npos);
}

TEST(TextureJpeg, GarbageTruncationAndSizeLimitsAreErrors) {
  auto garbage = decode_texture(jpeg_surface({1, 2, 3, 4, 5, 6, 7, 8}), nullptr);
  ASSERT_FALSE(garbage.ok());
  EXPECT_EQ(garbage.error().code, ErrorCode::kBadValue);
  EXPECT_NE(garbage.error().message.find("byte offset 24"), std::string::npos);

  EXPECT_FALSE(decode_texture(jpeg_surface({}), nullptr).ok());

  auto jpeg = encode_jpeg(32, 32, 3);
  jpeg.resize(jpeg.size() / 3);  // cut inside the header or the scan: an error or a decode
  auto cut = decode_texture(jpeg_surface(jpeg), nullptr);
  if (cut.ok()) {
    EXPECT_EQ(cut->width, 32);
  }

  TextureDecodeOptions small;
  small.max_pixels = 32 * 32 - 1;
  auto limited = decode_texture(jpeg_surface(encode_jpeg(32, 32, 3)), nullptr, small);
  ASSERT_FALSE(limited.ok());
  EXPECT_NE(limited.error().message.find("32 × 32"), std::string::npos) << limited.error().message;
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
