#include "aclight/result.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "aclight/types.hpp"
#include "common/check.hpp"

namespace aclight {

TEST(Result, HoldsValueOrError) {
  Result<int> good = 7;
  ASSERT_TRUE(good.ok());
  EXPECT_EQ(*good, 7);
  Result<int> bad = Error{ErrorCode::kTruncated, "record 0x13000000: truncated at byte 12"};
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, ErrorCode::kTruncated);
  EXPECT_STREQ(error_code_name(bad.error().code), "truncated");
}

TEST(Color8, ArgbWordIsAarrggbb) {
  // RGBColor::SetColor32 (docs/sky.md "Pre-multiplied colours"): 0xAARRGGBB, red = bits 16..23.
  Color8 c = Color8::from_argb(0x80C864FFu);
  EXPECT_EQ(c.a, 0x80);
  EXPECT_EQ(c.r, 200);
  EXPECT_EQ(c.g, 100);
  EXPECT_EQ(c.b, 255);
  EXPECT_EQ(c.argb(), 0x80C864FFu);
}

TEST(Color8, ByteToFloatFactorIsRetailBits) {
  float f = kByteToFloat;
  std::uint32_t bits;
  static_assert(sizeof bits == sizeof f);
  std::memcpy(&bits, &f, sizeof f);
  EXPECT_EQ(bits, 0x3B808081u);  // docs/lighting.md "Float versus x87 double"
}

}  // namespace aclight

namespace ACLIGHT_TEST_LOCAL {

aclight::Result<int> half_of_even(int v) {
  if (v % 2) return aclight::Error{aclight::ErrorCode::kBadValue, std::to_string(v) + " is odd"};
  return v / 2;
}

aclight::Result<int> quarter(int v) {
  ACLIGHT_TRY_ASSIGN(int h, half_of_even(v));
  ACLIGHT_TRY_ASSIGN(h, half_of_even(h));
  return h;
}

aclight::Status check_even(int v) {
  ACLIGHT_TRY(half_of_even(v));
  return {};
}

TEST(ResultMacros, TryAssignPassesValuesAndReturnsTheFirstError) {
  EXPECT_EQ(*quarter(12), 3);
  auto r = quarter(6);  // 6 -> 3, then 3 is odd
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, aclight::ErrorCode::kBadValue);
  EXPECT_EQ(r.error().message, "3 is odd");
}

TEST(ResultMacros, TryReturnsTheErrorFromAStatusFunction) {
  EXPECT_TRUE(check_even(4).ok());
  aclight::Status s = check_even(5);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message, "5 is odd");
}

void needs_four(int n) {
  ACLIGHT_CHECK(n == 4, "n must be four");
}

TEST(CheckDeathTest, AViolatedPreconditionAbortsWithItsMessage) {
  needs_four(4);
  EXPECT_DEATH(needs_four(3), "precondition failed in needs_four .*n == 4: n must be four");
}

}  // namespace ACLIGHT_TEST_LOCAL
