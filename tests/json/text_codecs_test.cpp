#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>

#include "aclight/json.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

TEST(FloatShortest, KnownValues) {
  EXPECT_EQ(format_float_shortest(0.16f), "0.16");
  EXPECT_EQ(format_float_shortest(24.0f), "24.0");
  EXPECT_EQ(format_float_shortest(-23.0f), "-23.0");
  EXPECT_EQ(format_float_shortest(-0.0f), "-0.0");
  EXPECT_EQ(format_float_shortest(0.1f), "0.1");
  // 1/16 is exact in binary and decimal.
  EXPECT_EQ(format_float_shortest(0.0625f), "0.0625");
  EXPECT_EQ(format_double_shortest(3600.0), "3600.0");
  EXPECT_EQ(format_double_shortest(0.1), "0.1");
}

TEST(FloatShortest, RoundTripsThroughDouble) {
  // A JSON reader parses the text as a double and rounds it to float; that must give back the
  // same bits for every finite float. Sampled over the whole bit space with a fixed LCG.
  std::uint32_t s = 12345;
  for (int n = 0; n < 300000; ++n) {
    s = s * 1664525u + 1013904223u;
    float f;
    std::memcpy(&f, &s, 4);
    if (!std::isfinite(f)) continue;
    std::string text = format_float_shortest(f);
    float back = static_cast<float>(std::strtod(text.c_str(), nullptr));
    std::uint32_t b;
    std::memcpy(&b, &back, 4);
    ASSERT_EQ(b, s) << text;
  }
}

TEST(Cp1252, KnownMappings) {
  EXPECT_EQ(cp1252_to_utf8("Caf\xE9"), "Caf\xC3\xA9");
  EXPECT_EQ(cp1252_to_utf8("\x80"), "\xE2\x82\xAC");  // euro sign U+20AC
  EXPECT_EQ(cp1252_to_utf8("\x99"), "\xE2\x84\xA2");  // trade mark U+2122
  EXPECT_EQ(cp1252_to_utf8("\x81"), "\xC2\x81");      // undefined byte -> U+0081
  auto r = utf8_to_cp1252(
      "\xE2\x82\xAC"
      "Caf\xC3\xA9");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(*r,
            "\x80"
            "Caf\xE9");
}

TEST(Cp1252, EveryByteRoundTrips) {
  std::string all;
  for (int i = 0; i < 256; ++i) all += static_cast<char>(i);
  auto back = utf8_to_cp1252(cp1252_to_utf8(all));
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(*back, all);
}

TEST(Cp1252, UnrepresentableAndInvalidAreErrors) {
  auto r = utf8_to_cp1252("\xE6\x97\xA5");  // U+65E5
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kParse);
  EXPECT_FALSE(utf8_to_cp1252("\xC3").ok());
  EXPECT_FALSE(utf8_to_cp1252("\xFF").ok());
}

TEST(Base64, Rfc4648Vectors) {
  auto enc = [](const std::string& s) {
    return base64_encode(std::span(reinterpret_cast<const std::uint8_t*>(s.data()), s.size()));
  };
  EXPECT_EQ(enc(""), "");
  EXPECT_EQ(enc("f"), "Zg==");
  EXPECT_EQ(enc("fo"), "Zm8=");
  EXPECT_EQ(enc("foo"), "Zm9v");
  EXPECT_EQ(enc("foob"), "Zm9vYg==");
  EXPECT_EQ(enc("fooba"), "Zm9vYmE=");
  EXPECT_EQ(enc("foobar"), "Zm9vYmFy");
  auto d = base64_decode("Zm9vYmE=");
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(std::string(d->begin(), d->end()), "fooba");
  EXPECT_FALSE(base64_decode("Zm9").ok());
  EXPECT_FALSE(base64_decode("Zm9*").ok());
  EXPECT_FALSE(base64_decode("Z=9v").ok());
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
