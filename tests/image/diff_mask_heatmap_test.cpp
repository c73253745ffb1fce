// diff_images' lighter/darker verdict and mask, and the ΔE2000 heat map (docs/diff.md "Lighter /
// darker", "Mask", "Heat map"; issue 15). Expected values: CIE L* of sRGB greys and the ΔE2000 of
// grey pairs from an independent python3 evaluation of docs/diff.md's pipeline.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <limits>

#include "aclight/image_diff.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

RgbaImage uniform(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b,
                  std::uint8_t a = 255) {
  RgbaImage img{w, h, {}};
  for (int i = 0; i < w * h; ++i) img.rgba.insert(img.rgba.end(), {r, g, b, a});
  return img;
}

void set_pixel(RgbaImage& img, int i, std::array<std::uint8_t, 4> c) {
  for (int k = 0; k < 4; ++k) img.rgba[i * 4 + k] = c[static_cast<std::size_t>(k)];
}

// L* of sRGB greys (python3: Y = decode(v/255), L* = 116·∛Y − 16):
//   100: 42.374603257   102: 43.192289563   103: 43.600073732   104: 44.007161569
constexpr double kL100 = 42.374603257, kL102 = 43.192289563, kL103 = 43.600073732,
                 kL104 = 44.007161569;

TEST(DiffLightness, VerdictAtOneUnitOfLStar) {
  const RgbaImage a = uniform(2, 2, 100, 100, 100);
  // 100 → 102: ΔL* 0.818 < 1, the same lightness.
  auto same = diff_images(a, uniform(2, 2, 102, 102, 102));
  ASSERT_TRUE(same.ok());
  EXPECT_NEAR(same->mean_delta_lab[0], kL102 - kL100, 1e-8);
  EXPECT_EQ(same->brightness, BrightnessVerdict::kSame);
  EXPECT_EQ(brightness_verdict_name(same->brightness), "same");
  // 100 → 103: ΔL* 1.225 >= 1, lighter; and the other way round, darker.
  auto lighter = diff_images(a, uniform(2, 2, 103, 103, 103));
  ASSERT_TRUE(lighter.ok());
  EXPECT_NEAR(lighter->mean_delta_lab[0], kL103 - kL100, 1e-8);
  EXPECT_EQ(lighter->brightness, BrightnessVerdict::kLighter);
  EXPECT_EQ(brightness_verdict_name(lighter->brightness), "lighter");
  EXPECT_EQ(lighter->verdict, WarmthVerdict::kNeutral);  // a grey shift is neither warm nor cool
  auto darker = diff_images(uniform(2, 2, 103, 103, 103), a);
  ASSERT_TRUE(darker.ok());
  EXPECT_EQ(darker->brightness, BrightnessVerdict::kDarker);
  EXPECT_EQ(brightness_verdict_name(darker->brightness), "darker");
}

TEST(DiffMask, MaskedPixelsDoNotCount) {
  // 2x2 grey 100; B raises pixels 0 and 1 to 104 and turns pixel 3 red. Unmasked: mean ΔL* over
  // 4 pixels includes the red one. The mask keeps pixels 0 and 1 only (2 is black, 3 transparent
  // white): mean ΔL* = kL104 − kL100 = 1.633, shift (+4, +4, +4), lighter, and ΔE2000 of grey
  // 100 → 104 for both.
  const RgbaImage a = uniform(2, 2, 100, 100, 100);
  RgbaImage b = a;
  set_pixel(b, 0, {104, 104, 104, 255});
  set_pixel(b, 1, {104, 104, 104, 255});
  set_pixel(b, 3, {255, 0, 0, 255});
  RgbaImage mask = uniform(2, 2, 255, 255, 255);
  set_pixel(mask, 1, {1, 0, 0, 255});      // not black: included
  set_pixel(mask, 2, {0, 0, 0, 255});      // black: excluded
  set_pixel(mask, 3, {255, 255, 255, 0});  // transparent: excluded
  auto d = diff_images(a, b, &mask);
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_EQ(d->pixels, 2u);
  EXPECT_EQ(d->masked, 2u);
  for (int c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(d->mean_shift[c], 4.0);
  EXPECT_NEAR(d->mean_delta_lab[0], kL104 - kL100, 1e-8);
  EXPECT_EQ(d->brightness, BrightnessVerdict::kLighter);
  EXPECT_EQ(d->verdict, WarmthVerdict::kNeutral);
  EXPECT_EQ(d->delta_e_p95, d->delta_e_max);
  // Without the mask the red pixel counts: R shift (4 + 4 + 155) / 4, warmer.
  auto all = diff_images(a, b);
  ASSERT_TRUE(all.ok());
  EXPECT_EQ(all->pixels, 4u);
  EXPECT_EQ(all->masked, 0u);
  EXPECT_DOUBLE_EQ(all->mean_shift[0], 163.0 / 4.0);
  EXPECT_EQ(all->verdict, WarmthVerdict::kWarmer);
  // The masked pixels' values are irrelevant: changing B under them changes nothing.
  RgbaImage b2 = b;
  set_pixel(b2, 2, {0, 255, 0, 255});
  auto d2 = diff_images(a, b2, &mask);
  ASSERT_TRUE(d2.ok());
  EXPECT_EQ(d2->delta_e_mean, d->delta_e_mean);
  EXPECT_EQ(d2->mean_delta_lab[1], d->mean_delta_lab[1]);
}

TEST(DiffMask, BadMasksAreErrors) {
  const RgbaImage a = uniform(2, 2, 100, 100, 100);
  const RgbaImage wrong_size = uniform(2, 3, 255, 255, 255);
  auto d = diff_images(a, a, &wrong_size);
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().message, "mask is 2x3, the images 2x2");
  const RgbaImage none = uniform(2, 2, 0, 0, 0);
  auto e = diff_images(a, a, &none);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message.find("mask excludes every pixel"), std::string::npos);
  EXPECT_FALSE(delta_e_heatmap(a, a, &none).ok());
}

TEST(DiffHeatmap, ColourScale) {
  using C = std::array<std::uint8_t, 4>;
  EXPECT_EQ(heatmap_colour(0.0), (C{0, 0, 0, 255}));
  EXPECT_EQ(heatmap_colour(2.5), (C{64, 64, 64, 255}));      // 255·0.25 = 63.75
  EXPECT_EQ(heatmap_colour(5.0), (C{128, 128, 128, 255}));   // 127.5 rounds away from zero
  EXPECT_EQ(heatmap_colour(9.99), (C{255, 255, 255, 255}));  // 254.745
  EXPECT_EQ(heatmap_colour(10.0), (C{255, 0, 0, 255}));
  EXPECT_EQ(heatmap_colour(57.0), (C{255, 0, 0, 255}));
  EXPECT_EQ(heatmap_colour(std::numeric_limits<double>::quiet_NaN()), (C{255, 0, 0, 255}));
}

TEST(DiffHeatmap, PixelsOfAMaskedPair) {
  // 2x2 grey 100. ΔE2000 (python3, as in image_diff_test.cpp): grey 100 → (110, 100, 90)
  // 6.658846101 → round(25.5·6.658846101 = 169.80) = 170; grey 100 → (120, 100, 100)
  // 9.827279451 → round(250.60) = 251; pixel 2 unchanged → 0; pixel 3 → white, ΔE2000 far above
  // 10 → red; with the mask excluding pixel 2: (0, 0, 0, 0).
  const RgbaImage a = uniform(2, 2, 100, 100, 100);
  RgbaImage b = a;
  set_pixel(b, 0, {110, 100, 90, 255});
  set_pixel(b, 1, {120, 100, 100, 255});
  set_pixel(b, 3, {255, 255, 255, 255});
  auto h = delta_e_heatmap(a, b);
  ASSERT_TRUE(h.ok()) << h.error().message;
  EXPECT_EQ(h->width, 2);
  EXPECT_EQ(h->height, 2);
  EXPECT_EQ(h->rgba, (std::vector<std::uint8_t>{170, 170, 170, 255, 251, 251, 251, 255,  //
                                                0, 0, 0, 255, 255, 0, 0, 255}));
  RgbaImage mask = uniform(2, 2, 255, 255, 255);
  set_pixel(mask, 2, {0, 0, 0, 0});
  auto hm = delta_e_heatmap(a, b, &mask);
  ASSERT_TRUE(hm.ok());
  EXPECT_EQ(hm->rgba, (std::vector<std::uint8_t>{170, 170, 170, 255, 251, 251, 251, 255,  //
                                                 0, 0, 0, 0, 255, 0, 0, 255}));
  EXPECT_FALSE(delta_e_heatmap(a, uniform(2, 1, 0, 0, 0)).ok());
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
