// DayGroup: SkyDesc::CalcPresentDayGroup (docs/sky.md "Day groups, brackets, lerps").
// x = (1782775218·(d + P·Y) − 1967253934) mod 2³², g = (x·n) >> 32.
#include <gtest/gtest.h>

#include <string>

#include "aclight/sky.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

TEST(DayGroup, SpecTestVectors) {
  // SkyDesc::CalcPresentDayGroup (docs/sky.md "Day groups, brackets, lerps"): (d, P, Y, n) → x, g.
  EXPECT_EQ(day_group_hash(0, 360, 0), 0x8ABE1652u);
  EXPECT_EQ(present_day_group(0, 360, 0, 4), 2);
  EXPECT_EQ(day_group_hash(0, 360, 10), 0xD8CDAD72u);
  EXPECT_EQ(present_day_group(0, 360, 10, 4), 3);
  EXPECT_EQ(day_group_hash(100, 360, 10), 0x5AF8C6FAu);
  EXPECT_EQ(present_day_group(100, 360, 10, 4), 1);
  EXPECT_EQ(day_group_hash(359, 360, 10), 0xDCBF7210u);
  EXPECT_EQ(present_day_group(359, 360, 10, 7), 6);
  EXPECT_EQ(day_group_hash(0, 0, 0), 0x8ABE1652u);
  EXPECT_EQ(present_day_group(0, 0, 0, 3), 1);
}

TEST(DayGroup, WrapsIn32Bits) {
  // python3: (1782775218·(−5 + 360·−3) − 1967253934) mod 2³² = 0x2CD0DAE8; (x·20) >> 32 = 3.
  EXPECT_EQ(day_group_hash(-5, 360, -3), 0x2CD0DAE8u);
  EXPECT_EQ(present_day_group(-5, 360, -3, 20), 3);
  // 20 groups (Dereth's count), day 0 of year 10: (0xD8CDAD72·20) >> 32 = 16.
  EXPECT_EQ(present_day_group(0, 360, 10, 20), 16);
}

TEST(DayGroup, OneOrNoGroups) {
  EXPECT_EQ(present_day_group(123, 360, 10, 1), 0);
  EXPECT_EQ(present_day_group(123, 360, 10, 0), 0);
}

TEST(DayGroup, WholeYear10WithFourGroups) {
  // python3: ''.join(str(((1782775218*(d+3600) - 1967253934) % 2**32 * 4) >> 32)
  //                  for d in range(360))
  const std::string expected =
      "31202313023130201312023130201312023130201312023130201312023130231302013120231302013120"
      "23130201312023130201312023130231302013120231302013120231302013120231302013120231302313"
      "02013120231302013120231302013120231302013120231302313020131202313020131202313020131202"
      "31302013120231202313020131202313020131202313020131202313020131202312023130201312023130"
      "2013120231302013";
  std::string got;
  for (int d = 0; d < 360; ++d) got += std::to_string(present_day_group(d, 360, 10, 4));
  EXPECT_EQ(got, expected);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
