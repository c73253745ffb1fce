// The shared helpers of src/common: little-endian bytes, hex text and the colour conversion.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <limits>

#include "aclight/record_id.hpp"
#include "common/bytes.hpp"
#include "common/colour.hpp"
#include "common/hex.hpp"

namespace aclight::detail {
namespace ACLIGHT_TEST_LOCAL {

TEST(Bytes, LittleEndianOrder) {
  const std::uint8_t b[8] = {0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08};
  EXPECT_EQ(load_u16_le(b), 0x0201u);
  EXPECT_EQ(load_u32_le(b), 0x04030201u);
  EXPECT_EQ(load_u64_le(b), 0x0807060504030201ull);
  std::uint8_t out[8] = {};
  store_u32_le(out, 0xAABBCCDDu);
  EXPECT_EQ(out[0], 0xDD);
  EXPECT_EQ(out[3], 0xAA);
  store_u64_le(out, 0x0807060504030201ull);
  EXPECT_EQ(std::memcmp(out, b, 8), 0);
  store_f32_le(out, 1.0f);  // 0x3F800000
  EXPECT_EQ(load_u32_le(out), 0x3F800000u);
  EXPECT_EQ(load_f32_le(out), 1.0f);
}

TEST(Hex, FormatsAndParsesTheOneWay) {
  EXPECT_EQ(format_hex32(0xFF171728u), "0xFF171728");
  EXPECT_EQ(format_hex32(5), "0x00000005");
  EXPECT_EQ(format_hex64(0x7FF8000000000001ull), "0x7FF8000000000001");
  EXPECT_EQ(format_record_id(0x13000000u), "0x13000000");
  EXPECT_EQ(parse_uint("0x10"), 16u);
  EXPECT_EQ(parse_uint("0XfF"), 255u);
  EXPECT_EQ(parse_uint("42"), 42u);
  EXPECT_EQ(parse_uint("0xFFFFFFFFFFFFFFFF"), std::numeric_limits<std::uint64_t>::max());
  for (const char* bad : {"", "0x", "-1", "+1", "12a", "0x1g", "0x10000000000000000", " 1"}) {
    EXPECT_FALSE(parse_uint(bad).has_value()) << bad;
  }
  EXPECT_EQ(parse_record_id("0xFFFFFFFF"), 0xFFFFFFFFu);
  EXPECT_FALSE(parse_record_id("0x100000000").has_value());
}

TEST(Colour, ByteToFloatIsSetColor32) {
  // kByteToFloat = float(1/255) = 0x3B808081. 1 · f = 0x3B808081 exactly; 128 · f = f · 2^7
  // = 0x3F008081 (exponent + 7); 255 · f = 1.0000000591… which rounds to 1.0f = 0x3F800000
  // (half an ulp at 1 is 5.96e-8).
  EXPECT_EQ(std::bit_cast<std::uint32_t>(byte_to_float(0)), 0u);
  EXPECT_EQ(std::bit_cast<std::uint32_t>(byte_to_float(1)), 0x3B808081u);
  EXPECT_EQ(std::bit_cast<std::uint32_t>(byte_to_float(128)), 0x3F008081u);
  EXPECT_EQ(std::bit_cast<std::uint32_t>(byte_to_float(255)), 0x3F800000u);
}

TEST(Colour, ScaleColorHasTheBitsOfTheFloatProducts) {
  // The two forms the library had (float(c)·k·bright in float; float(double(c)·double(k)) then
  // float(double(unit)·double(bright))) and scale_color agree bit for bit on every byte.
  for (const float bright : {0.0f, 1e-3f, 0.25f, 0.4f, 0.61f, 1.0f, 1.7f, 3.0e5f}) {
    for (int v = 0; v < 256; ++v) {
      const auto b = static_cast<std::uint8_t>(v);
      const float in_float = static_cast<float>(b) * kByteToFloat * bright;
      const float unit =
          static_cast<float>(static_cast<double>(b) * static_cast<double>(kByteToFloat));
      const float in_double =
          static_cast<float>(static_cast<double>(unit) * static_cast<double>(bright));
      const Vec3 c = scale_color(Color8{b, b, b, 255}, bright);
      ASSERT_EQ(std::bit_cast<std::uint32_t>(c.x), std::bit_cast<std::uint32_t>(in_float)) << v;
      ASSERT_EQ(std::bit_cast<std::uint32_t>(c.x), std::bit_cast<std::uint32_t>(in_double)) << v;
    }
  }
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight::detail
