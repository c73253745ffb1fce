// to_byte / to_rgba8: retail's truncating float → byte (ACRender::landPolyDraw, docs/lighting.md
// "retail-terrain", "Float versus x87 double"), computed in float (docs/lighting.md "Bytes"). The
// reference is the x87 evaluation trunc(double(c)·255.0), exact since c has 24 significant bits and
// 255 has 8.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>

#include "aclight/lighting.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

int reference_byte(float c) {
  if (!(c > 0.0f)) return 0;  // NaN, -0, negatives
  if (c >= 1.0f) return 255;
  return static_cast<int>(std::trunc(static_cast<double>(c) * 255.0));
}

TEST(ToByte, WorkedValues) {
  // ACRender::landPolyDraw (docs/lighting.md "retail-terrain"): 1.0 → 255, 0.999 → 254 (truncation,
  // 254.745).
  EXPECT_EQ(to_byte(1.0f), 255);
  EXPECT_EQ(to_byte(0.999f), 254);
  EXPECT_EQ(to_byte(0.0f), 0);
  EXPECT_EQ(to_byte(0.5f), 127);  // 127.5 truncates
  EXPECT_EQ(to_byte(-0.0f), 0);
  EXPECT_EQ(to_byte(-3.0f), 0);
  EXPECT_EQ(to_byte(7.0f), 255);
  EXPECT_EQ(to_byte(std::numeric_limits<float>::infinity()), 255);
  EXPECT_EQ(to_byte(-std::numeric_limits<float>::infinity()), 0);
  EXPECT_EQ(to_byte(std::numeric_limits<float>::quiet_NaN()), 0);
  // b2f(c) → byte is lossless for every byte (RGBColor::SetColor32, docs/sky.md "Pre-multiplied
  // colours").
  for (int b = 0; b < 256; ++b) EXPECT_EQ(to_byte(static_cast<float>(b) * kByteToFloat), b) << b;
  EXPECT_EQ(to_rgba8(Rgb{1.0f, 0.5f, 0.0f}), (Rgba8{255, 127, 0, 255}));
}

// Every float in [2^-9, 1] (75,497,473 values: every one whose byte can be non-zero, since
// c·255 < 1 below 1/255 > 2^-9), and every 61st float of [0, 2^-9) (the ~990 million floats
// there all give 0), against the double reference; the SIMD kernels' naive form
// trunc(float(c·255)) too.
TEST(ToByte, MatchesDoubleTruncationOverTheUnitInterval) {
  const std::uint32_t one = std::bit_cast<std::uint32_t>(1.0f);
  const std::uint32_t low = std::bit_cast<std::uint32_t>(1.0f / 512.0f);
  std::uint64_t checked = 0, mismatches = 0;
  std::uint32_t first_bad = 0;
  std::uint64_t naive_mismatches = 0;
  auto check = [&](std::uint32_t b) {
    const float c = std::bit_cast<float>(b);
    ++checked;
    const int want = reference_byte(c);
    if (to_byte(c) != want && mismatches++ == 0) first_bad = b;
    // The SIMD kernels' form: truncate the rounded float product. It agrees too (the rounded
    // product never crosses an integer for c in [0, 1]); batch_test checks the kernels.
    if (static_cast<int>(c * 255.0f) != want) ++naive_mismatches;
  };
  for (std::uint32_t b = 0; b < low; b += 61) check(b);
  for (std::uint32_t b = low; b <= one; ++b) check(b);
  EXPECT_EQ(mismatches, 0u) << "first at bits 0x" << std::hex << first_bad;
  EXPECT_EQ(naive_mismatches, 0u);
  EXPECT_GT(checked, 75000000u);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
