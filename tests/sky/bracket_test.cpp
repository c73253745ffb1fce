// Bracket: DayGroup::GetTimeOfDay (docs/sky.md "Day groups, brackets, lerps"). Ratios computed with
// python3: r = float((t − before.begin)/(after.begin − before.begin)) in double from float
// operands, or float((t − last.begin)/(1.0 − last.begin)) from the last key.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>

#include "aclight/sky.hpp"
#include "sky/fixtures.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

using test::bits;

DayGroup group_with_begins(std::initializer_list<float> begins) {
  DayGroup g;
  for (float b : begins) {
    SkyTimeOfDay k;
    k.begin = b;
    g.sky_times.push_back(k);
  }
  return g;
}

TEST(Bracket, NoKeyframesFails) {
  EXPECT_FALSE(bracket(DayGroup{}, 0.5f).has_value());
}

TEST(Bracket, InsideABracket) {
  const DayGroup g = group_with_begins({0.0f, 0.25f, 0.5f, 0.75f});
  const auto b = bracket(g, 0.3f);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->before, 1u);
  EXPECT_EQ(b->after, 2u);
  EXPECT_EQ(bits(b->ratio), 0x3E4CCCD0u);  // (0.3f − 0.25)/0.25 = 0.20000004768371582
}

TEST(Bracket, ExactlyOnAKeyStartsThatKey) {
  const auto b = bracket(group_with_begins({0.0f, 0.25f, 0.5f, 0.75f}), 0.25f);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->before, 1u);
  EXPECT_EQ(b->after, 2u);
  EXPECT_EQ(b->ratio, 0.0f);
}

TEST(Bracket, LastKeyWrapsToKeyZeroOverOneMinusBegin) {
  const DayGroup g = group_with_begins({0.0f, 0.25f, 0.5f, 0.75f});
  auto b = bracket(g, 0.8f);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->before, 3u);
  EXPECT_EQ(b->after, 0u);
  EXPECT_EQ(bits(b->ratio), 0x3E4CCCD0u);  // (0.8f − 0.75)/(1 − 0.75)
  b = bracket(g, 1.0f);                    // t = 1.0 gives ratio 1 exactly: key 0's values
  EXPECT_EQ(b->ratio, 1.0f);
}

TEST(Bracket, WrapDenominatorIgnoresKeyZerosBegin) {
  // keys 0.2, 0.6 at t = 0.8: (0.8f − 0.6f)/(1.0 − 0.6f) = 0.5 exactly, not 0.2/0.6.
  const auto b = bracket(group_with_begins({0.2f, 0.6f}), 0.8f);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->before, 1u);
  EXPECT_EQ(b->after, 0u);
  EXPECT_EQ(b->ratio, 0.5f);
}

TEST(Bracket, BeforeKeyZeroExtrapolatesTowardKeyOne) {
  // Key 0 is never compared: t = 0.1 < 0.2 stays in bracket 0 with r = (0.1f − 0.2f)/(0.6f − 0.2f).
  const auto b = bracket(group_with_begins({0.2f, 0.6f}), 0.1f);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->before, 0u);
  EXPECT_EQ(b->after, 1u);
  EXPECT_EQ(bits(b->ratio), 0xBE7FFFFFu);  // −0.2499999850988388
}

TEST(Bracket, OneKeyframeIsBothEnds) {
  // r = (0.1f − 0.3f)/(1 − 0.3f) = −0.2857142984867096 (arbitrary, harmless: x lerps to x).
  const auto b = bracket(group_with_begins({0.3f}), 0.1f);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->before, 0u);
  EXPECT_EQ(b->after, 0u);
  EXPECT_EQ(bits(b->ratio), 0xBE924925u);
}

TEST(Bracket, LastBeginOfOneDividesByZero) {
  const DayGroup g = group_with_begins({0.0f, 1.0f});
  auto b = bracket(g, 1.0f);  // 0/0
  ASSERT_TRUE(b);
  EXPECT_EQ(b->before, 1u);
  EXPECT_TRUE(std::isnan(b->ratio));
  b = bracket(g, 1.5f);  // 0.5/0
  EXPECT_TRUE(std::isinf(b->ratio));
}

TEST(Bracket, KeysAreNotSorted) {
  // Retail scans in file order: keys 0, 0.6, 0.3 at t = 0.5 stop at 0.6 → (0, 1), r = 0.5/0.6.
  const DayGroup g = group_with_begins({0.0f, 0.6f, 0.3f});
  auto b = bracket(g, 0.5f);
  EXPECT_EQ(b->before, 0u);
  EXPECT_EQ(b->after, 1u);
  EXPECT_EQ(bits(b->ratio), 0x3F555555u);
  b = bracket(g, 0.7f);  // passes 0.6 and 0.3: the last key, r = (0.7f − 0.3f)/(1 − 0.3f)
  EXPECT_EQ(b->before, 2u);
  EXPECT_EQ(b->after, 0u);
  EXPECT_EQ(bits(b->ratio), 0x3F124924u);
}

TEST(Bracket, ClampedRatioIsNonRetailOption) {
  SkyOptions o;
  o.clamped_ratio = true;
  EXPECT_EQ(bracket(group_with_begins({0.2f, 0.6f}), 0.1f, o)->ratio, 0.0f);
  EXPECT_EQ(bracket(group_with_begins({0.0f, 1.0f}), 1.5f, o)->ratio, 1.0f);
  EXPECT_EQ(bracket(group_with_begins({0.0f, 1.0f}), 1.0f, o)->ratio, 0.0f);  // NaN → 0
  EXPECT_EQ(bits(bracket(group_with_begins({0.0f, 0.25f}), 0.3f, o)->ratio),
            bits(bracket(group_with_begins({0.0f, 0.25f}), 0.3f)->ratio));
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
