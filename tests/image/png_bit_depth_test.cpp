// 16-bit PNGs read with the same encoding as 8-bit ones (docs/diff.md "Bit depth", issue 15):
// real files written here by libpng's low-level writer, which (unlike the simplified writer)
// writes no colour-space chunk unless asked, as most tools that store 16-bit samples do.
#include <gtest/gtest.h>
#include <png.h>

#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "aclight/image_diff.hpp"
#include "support/temp_dir.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

// Writes a width × 1 16-bit RGB PNG of the given samples (r, g, b per pixel); with gamma > 0 a
// gAMA chunk of that value is added, otherwise none (and no sRGB, iCCP or cHRM).
bool write_rgb16_row(const std::string& path, const std::vector<std::uint16_t>& rgb,
                     double gamma = 0.0) {
  const auto width = static_cast<png_uint_32>(rgb.size() / 3);
  std::vector<png_byte> row(rgb.size() * 2);
  for (std::size_t i = 0; i < rgb.size(); ++i) {  // PNG samples are big-endian
    row[i * 2] = static_cast<png_byte>(rgb[i] >> 8);
    row[i * 2 + 1] = static_cast<png_byte>(rgb[i] & 0xFF);
  }
  std::FILE* fp = std::fopen(path.c_str(), "wb");
  if (!fp) return false;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(fp);
    return false;
  }
  png_init_io(png, fp);
  png_set_IHDR(png, info, width, 1, 16, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (gamma > 0.0) png_set_gAMA(png, info, gamma);
  png_write_info(png, info);
  png_write_row(png, row.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return std::fclose(fp) == 0;
}

RgbaImage grey8(int w, std::uint8_t v) {
  RgbaImage img{w, 1, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * 4, v)};
  for (int i = 0; i < w; ++i) img.rgba[static_cast<std::size_t>(i) * 4 + 3] = 255;
  return img;
}

TEST(PngBitDepth, SixteenBitSamplesAreTheEightBitEncodingScaled) {
  test::TempDir dir;
  // Every 8-bit value v as the 16-bit v·257 (= v/255 of full scale exactly): red rising, green
  // falling, blue rising. Read as the same encoding, each comes back as v.
  std::vector<std::uint16_t> rgb;
  for (int v = 0; v < 256; ++v) {
    rgb.insert(rgb.end(),
               {static_cast<std::uint16_t>(v * 257), static_cast<std::uint16_t>((255 - v) * 257),
                static_cast<std::uint16_t>(v * 257)});
  }
  ASSERT_TRUE(write_rgb16_row(dir.file("ramp16.png"), rgb));
  auto img = read_png_rgba(dir.file("ramp16.png"));
  ASSERT_TRUE(img.ok()) << img.error().message;
  ASSERT_EQ(img->width, 256);
  for (int v = 0; v < 256; ++v) {
    EXPECT_EQ(img->rgba[v * 4 + 0], v) << "red " << v;
    EXPECT_EQ(img->rgba[v * 4 + 1], 255 - v) << "green " << v;
    EXPECT_EQ(img->rgba[v * 4 + 2], v) << "blue " << v;
    EXPECT_EQ(img->rgba[v * 4 + 3], 255);
  }
}

TEST(PngBitDepth, DiffOfSixteenAgainstEightBitGrey) {
  test::TempDir dir;
  ASSERT_TRUE(write_png_rgba(dir.file("g8.png"), grey8(4, 128)).ok());
  // 0x8080 = 128·257: the same grey, so no difference at all.
  ASSERT_TRUE(write_rgb16_row(dir.file("g8080.png"), std::vector<std::uint16_t>(12, 0x8080)));
  // 0x8000 = 32768/65535 = 128.498/255 of the same encoding: within one byte of 128. (Taken as
  // linear light it read as R +58, issue 15.)
  ASSERT_TRUE(write_rgb16_row(dir.file("g8000.png"), std::vector<std::uint16_t>(12, 0x8000)));
  auto a = read_png_rgba(dir.file("g8.png"));
  auto same = read_png_rgba(dir.file("g8080.png"));
  auto near = read_png_rgba(dir.file("g8000.png"));
  ASSERT_TRUE(a.ok() && same.ok() && near.ok());
  auto d0 = diff_images(*a, *same);
  ASSERT_TRUE(d0.ok()) << d0.error().message;
  for (int c = 0; c < 3; ++c) EXPECT_EQ(d0->mean_shift[c], 0.0);
  EXPECT_EQ(d0->delta_e_max, 0.0);
  auto d1 = diff_images(*a, *near);
  ASSERT_TRUE(d1.ok()) << d1.error().message;
  for (int c = 0; c < 3; ++c) EXPECT_LT(std::abs(d1->mean_shift[c]), 1.0) << c;
  EXPECT_EQ(d1->brightness, BrightnessVerdict::kSame);
}

TEST(PngBitDepth, AFileThatSaysLinearIsStillConverted) {
  // A gAMA of 1.0 declares linear samples: 0x8000 is then half the light, encoded for display as
  // 255·0.500008^(1/2.2) = 186.1 with the 2.2 power law libpng uses for 8-bit output, or 187.5
  // with the IEC 61966-2-1 curve (python3); nothing like 128.
  test::TempDir dir;
  ASSERT_TRUE(write_rgb16_row(dir.file("lin.png"),
                              std::vector<std::uint16_t>{0x8000, 0x8000, 0x8000}, 1.0));
  auto img = read_png_rgba(dir.file("lin.png"));
  ASSERT_TRUE(img.ok()) << img.error().message;
  EXPECT_GE(img->rgba[0], 185);
  EXPECT_LE(img->rgba[0], 189);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
