// Render::insert_light: sorted by squared distance to the cell origin, nearest kept, caps 40 and
// 7 (docs/interior.md "Light lists").
#include <gtest/gtest.h>

#include "aclight/light_slots.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

StaticLight at(float x, float y, float z) {
  StaticLight l;
  l.position = Vec3{x, y, z};
  return l;
}

std::vector<std::uint32_t> ids(const LightList& l) {
  std::vector<std::uint32_t> out;
  for (const ListedLight& x : l.lights()) out.push_back(x.id);
  return out;
}

TEST(LightList, SortedByDistanceToTheCellOrigin) {
  const Vec3 origin{100, 100, 0};
  LightList list(4);
  // Squared distances: id 1 at (103, 104, 0): 9 + 16 = 25; id 2 at (100, 100, 2): 4;
  // id 3 at (110, 100, 0): 100; id 4 directional: 0.
  EXPECT_TRUE(list.insert(1, at(103, 104, 0), origin));
  EXPECT_TRUE(list.insert(2, at(100, 100, 2), origin));
  EXPECT_TRUE(list.insert(3, at(110, 100, 0), origin));
  StaticLight sun_like;
  sun_like.type = LightType::kDirectional;
  sun_like.position = Vec3{1000, 1000, 1000};  // ignored: directional lights have distance 0
  EXPECT_TRUE(list.insert(4, sun_like, origin));
  EXPECT_EQ(ids(list), (std::vector<std::uint32_t>{4, 2, 1, 3}));
  EXPECT_EQ(list.lights()[1].distance_sq, 4.0f);
  EXPECT_EQ(list.lights()[2].distance_sq, 25.0f);
  // Full: a nearer light pushes the farthest (id 3) out; a farther one is refused.
  EXPECT_TRUE(list.insert(5, at(100, 103, 0), origin));  // 9
  EXPECT_EQ(ids(list), (std::vector<std::uint32_t>{4, 2, 5, 1}));
  EXPECT_FALSE(list.insert(6, at(200, 100, 0), origin));
  // Equal to the farthest listed (25): goes after it, so it is not kept either.
  EXPECT_FALSE(list.insert(7, at(104, 103, 0), origin));
  EXPECT_EQ(ids(list), (std::vector<std::uint32_t>{4, 2, 5, 1}));
}

TEST(LightList, TiesKeepArrivalOrder) {
  LightList list(8);
  for (std::uint32_t i = 0; i < 4; ++i) list.insert(i, at(3, 4, 0), Vec3{});  // all 25
  list.insert(9, at(0, 0, 1), Vec3{});
  EXPECT_EQ(ids(list), (std::vector<std::uint32_t>{9, 0, 1, 2, 3}));
}

TEST(LightList, RetailCaps) {
  LightList statics = LightList::statics(), dynamics = LightList::dynamics();
  EXPECT_EQ(statics.capacity(), 40u);
  EXPECT_EQ(dynamics.capacity(), 7u);
  // 50 static lights at distances 50, 49, ..., 1: the 40 nearest (1..40) stay, nearest first.
  for (std::uint32_t i = 0; i < 50; ++i) {
    statics.insert(i, at(static_cast<float>(50 - i), 0, 0), Vec3{});
    dynamics.insert(i, at(static_cast<float>(50 - i), 0, 0), Vec3{});
  }
  ASSERT_EQ(statics.lights().size(), 40u);
  EXPECT_EQ(statics.lights().front().id, 49u);  // distance 1
  EXPECT_EQ(statics.lights().back().id, 10u);   // distance 40
  ASSERT_EQ(dynamics.lights().size(), 7u);
  EXPECT_EQ(dynamics.lights().back().id, 43u);  // distance 7
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
