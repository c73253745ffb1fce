// diff_images and PNG I/O on real files in a temporary directory.
#include "aclight/image_diff.hpp"

#include <gtest/gtest.h>
#include <png.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <span>
#include <string>
#include <thread>
#include <vector>

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

namespace fs = std::filesystem;

class ImageDiffTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("aclight_image_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

RgbaImage uniform(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  RgbaImage img{w, h, {}};
  for (int i = 0; i < w * h; ++i) img.rgba.insert(img.rgba.end(), {r, g, b, 255});
  return img;
}

void set_pixel(RgbaImage& img, int i, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  img.rgba[i * 4 + 0] = r;
  img.rgba[i * 4 + 1] = g;
  img.rgba[i * 4 + 2] = b;
}

TEST_F(ImageDiffTest, PngRoundTripThroughFiles) {
  RgbaImage img{3, 2, {}};
  for (int i = 0; i < 3 * 2 * 4; ++i) img.rgba.push_back(static_cast<std::uint8_t>(i * 11));
  ASSERT_TRUE(write_png_rgba(path("a.png"), img).ok());
  EXPECT_FALSE(fs::exists(path("a.png.tmp")));
  auto back = read_png_rgba(path("a.png"));
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->width, 3);
  EXPECT_EQ(back->height, 2);
  EXPECT_EQ(back->rgba, img.rgba);
}

// Two threads writing the same PNG path (write_png_rgba goes through write_file_atomic): every
// write succeeds and the file always reads back as one of the two images, whole.
TEST_F(ImageDiffTest, ConcurrentPngWritersNeverMix) {
  const RgbaImage a = uniform(256, 256, 10, 20, 30), b = uniform(256, 255, 200, 100, 50);
  const std::string file = path("shared.png");
  std::vector<Status> results_a, results_b;
  auto writer = [&](const RgbaImage& img, std::vector<Status>& results) {
    for (int i = 0; i < 20; ++i) results.push_back(write_png_rgba(file, img));
  };
  std::thread ta(writer, std::cref(a), std::ref(results_a));
  std::thread tb(writer, std::cref(b), std::ref(results_b));
  ta.join();
  tb.join();
  for (const Status& s : results_a) EXPECT_TRUE(s.ok()) << s.error().message;
  for (const Status& s : results_b) EXPECT_TRUE(s.ok()) << s.error().message;
  auto back = read_png_rgba(file);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_TRUE(back->rgba == a.rgba || back->rgba == b.rgba);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++files;
  EXPECT_EQ(files, 1u);  // no temporary file left beside it
}

TEST_F(ImageDiffTest, GreyPngIsExpandedToRgba) {
  // Written by libpng directly as an 8-bit grey PNG: each grey byte v must read back as
  // (v,v,v,255).
  const std::uint8_t grey[4] = {0, 64, 128, 255};
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = 2;
  image.height = 2;
  image.format = PNG_FORMAT_GRAY;
  ASSERT_TRUE(png_image_write_to_file(&image, path("g.png").c_str(), 0, grey, 0, nullptr));
  auto img = read_png_rgba(path("g.png"));
  ASSERT_TRUE(img.ok()) << img.error().message;
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(img->rgba[i * 4 + 0], grey[i]);
    EXPECT_EQ(img->rgba[i * 4 + 1], grey[i]);
    EXPECT_EQ(img->rgba[i * 4 + 2], grey[i]);
    EXPECT_EQ(img->rgba[i * 4 + 3], 255);
  }
}

TEST_F(ImageDiffTest, BadFilesAreErrorsNamingThePath) {
  auto missing = read_png_rgba(path("missing.png"));
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("missing.png"), std::string::npos);

  { std::ofstream(path("junk.png"), std::ios::binary) << "this is not a png file at all"; }
  auto junk = read_png_rgba(path("junk.png"));
  ASSERT_FALSE(junk.ok());
  EXPECT_NE(junk.error().message.find("junk.png"), std::string::npos);

  // A real PNG cut short in its image data.
  ASSERT_TRUE(write_png_rgba(path("full.png"), uniform(64, 64, 1, 2, 3)).ok());
  const auto size = fs::file_size(path("full.png"));
  fs::copy_file(path("full.png"), path("cut.png"));
  fs::resize_file(path("cut.png"), size / 2);
  auto cut = read_png_rgba(path("cut.png"));
  ASSERT_FALSE(cut.ok());
  EXPECT_NE(cut.error().message.find("cut.png"), std::string::npos);
}

TEST_F(ImageDiffTest, PngBytesInMemory) {
  // fuzz/corpus/fuzz_png/palette_2x2.png, built byte by byte: a 2x2 palette PNG with palette
  // (255,0,0), (0,0,255), tRNS alphas 255 and 64, rows [0 1] [1 0].
  std::ifstream in(std::string(ACLIGHT_SOURCE_DIR) + "/fuzz/corpus/fuzz_png/palette_2x2.png",
                   std::ios::binary);
  const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), {}};
  ASSERT_EQ(bytes.size(), 101u);
  auto img = decode_png_rgba(bytes, "palette");
  ASSERT_TRUE(img.ok()) << img.error().message;
  EXPECT_EQ(img->width, 2);
  EXPECT_EQ(img->height, 2);
  EXPECT_EQ(img->rgba, (std::vector<std::uint8_t>{255, 0, 0, 255, 0, 0, 255, 64,  //
                                                  0, 0, 255, 64, 255, 0, 0, 255}));
  // Cut short, or no bytes at all: errors naming the source.
  auto cut = decode_png_rgba(std::span(bytes).first(60), "cut palette");
  ASSERT_FALSE(cut.ok());
  EXPECT_EQ(cut.error().message.rfind("cut palette: ", 0), 0u) << cut.error().message;
  auto none = decode_png_rgba({}, "nothing");
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().message, "nothing: not a readable PNG: no bytes");
}

TEST_F(ImageDiffTest, DifferentSizesAreAnError) {
  auto d = diff_images(uniform(4, 4, 0, 0, 0), uniform(4, 5, 0, 0, 0));
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error().message.find("4x4 vs 4x5"), std::string::npos);
}

TEST_F(ImageDiffTest, IdenticalImagesHaveNoDifference) {
  RgbaImage a = uniform(5, 4, 12, 200, 77);
  auto d = diff_images(a, a);
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->pixels, 20u);
  EXPECT_EQ(d->mean_shift[0], 0.0);
  EXPECT_EQ(d->delta_e_mean, 0.0);
  EXPECT_EQ(d->delta_e_p95, 0.0);
  EXPECT_EQ(d->verdict, WarmthVerdict::kNeutral);
}

TEST_F(ImageDiffTest, MeanShiftPercentileAndWarmerVerdict) {
  // 20 pixels of grey (100,100,100) in A; B equals A except pixel 3 = (110,100,90) and pixel 17 =
  // (120,100,100). Per-pixel ΔE2000 from an independent python3 evaluation of docs/diff.md:
  //   grey100 → (110,100,90): 6.658846101;  grey100 → (120,100,100): 9.827279451.
  // mean ΔE = (6.658846101 + 9.827279451) / 20 = 0.82430627760
  // nearest-rank p95: rank ceil(0.95·20) = 19 of [0 ×18, 6.6588, 9.8273] → 6.658846101; max 9.8273
  // mean shift = (30/20, 0, −10/20) = (1.5, 0, −0.5); warmth = 1.5 − (−0.5) = 2.0 > 1 → warmer.
  RgbaImage a = uniform(5, 4, 100, 100, 100);
  RgbaImage b = a;
  set_pixel(b, 3, 110, 100, 90);
  set_pixel(b, 17, 120, 100, 100);
  ASSERT_TRUE(write_png_rgba(path("a.png"), a).ok());
  ASSERT_TRUE(write_png_rgba(path("b.png"), b).ok());
  auto ra = read_png_rgba(path("a.png"));
  auto rb = read_png_rgba(path("b.png"));
  ASSERT_TRUE(ra.ok() && rb.ok());
  auto d = diff_images(*ra, *rb);
  ASSERT_TRUE(d.ok());
  EXPECT_DOUBLE_EQ(d->mean_shift[0], 1.5);
  EXPECT_DOUBLE_EQ(d->mean_shift[1], 0.0);
  EXPECT_DOUBLE_EQ(d->mean_shift[2], -0.5);
  EXPECT_NEAR(d->delta_e_mean, 0.82430627760, 1e-9);
  EXPECT_NEAR(d->delta_e_p95, 6.658846101, 1e-8);
  EXPECT_NEAR(d->delta_e_max, 9.827279451, 1e-8);
  EXPECT_DOUBLE_EQ(d->warmth, 2.0);
  EXPECT_EQ(d->verdict, WarmthVerdict::kWarmer);
  // Both changed pixels moved toward yellow: b* 7.111383 and 2.991060256 (python3, as above),
  // mean over 20 pixels 0.505122160.
  EXPECT_NEAR(d->mean_delta_lab[2], 0.505122160, 1e-8);

  // Swapping the arguments reverses the shift and the verdict.
  auto back = diff_images(*rb, *ra);
  ASSERT_TRUE(back.ok());
  EXPECT_DOUBLE_EQ(back->warmth, -2.0);
  EXPECT_EQ(back->verdict, WarmthVerdict::kCooler);
}

TEST_F(ImageDiffTest, VerdictThresholdIsOneByte) {
  // 4 pixels, red raised by 1 in two of them: warmth = 0.5 bytes ≤ 1 → neutral.
  RgbaImage a = uniform(2, 2, 50, 50, 50);
  RgbaImage b = a;
  set_pixel(b, 0, 51, 50, 50);
  set_pixel(b, 1, 51, 50, 50);
  auto d = diff_images(a, b);
  ASSERT_TRUE(d.ok());
  EXPECT_DOUBLE_EQ(d->warmth, 0.5);
  EXPECT_EQ(d->verdict, WarmthVerdict::kNeutral);
  // All blue pixels up by 10: cooler.
  auto c = diff_images(a, uniform(2, 2, 50, 50, 60));
  ASSERT_TRUE(c.ok());
  EXPECT_DOUBLE_EQ(c->warmth, -10.0);
  EXPECT_EQ(c->verdict, WarmthVerdict::kCooler);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
