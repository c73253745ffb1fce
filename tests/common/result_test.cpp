#include <gtest/gtest.h>

#include <cstring>

#include "aclight/result.hpp"
#include "aclight/types.hpp"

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
  // spec retail-behaviour §0.2: 0xAARRGGBB, red = bits 16..23.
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
  EXPECT_EQ(bits, 0x3B808081u);  // spec §0.1 table
}

}  // namespace aclight
