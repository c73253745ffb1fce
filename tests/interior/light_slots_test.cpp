// The eight hardware slots (reset / add / enable with the cached-slot rule and the silent drop
// at 8), the per-draw selections and the device's stored lights, as sequences worked through
// by hand from the rules in docs/interior.md "Slots".
#include "aclight/light_slots.hpp"

#include <gtest/gtest.h>

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

SlotLight st(std::uint32_t id) {
  return SlotLight{LightClass::kStatic, id};
}
SlotLight dy(std::uint32_t id) {
  return SlotLight{LightClass::kDynamic, id};
}

using A = SlotAction;
constexpr A S = A::kSetAndEnable, C = A::kEnableCached, D = A::kDisable;

TEST(HardwareLightSlots, FirstFreeThenCachedInTheSameSlot) {
  HardwareLightSlots s;
  s.reset();
  EXPECT_EQ(s.add(st(1)), 0);
  EXPECT_EQ(s.add(st(2)), 1);
  EXPECT_EQ(s.add(dy(0)), 2);
  EXPECT_EQ(s.enable(), (SlotActions{S, S, S, D, D, D, D, D}));
  // Next state: dynamic 0 and static 1 again, in the other order, and a new static 3.
  //   dy0 held slot 2 before → slot 2, cached. st1 held slot 0 → slot 0, cached.
  //   st3 is new → first free, slot 1.
  s.reset();
  EXPECT_EQ(s.add(dy(0)), 2);
  EXPECT_EQ(s.add(st(1)), 0);
  EXPECT_EQ(s.add(st(3)), 1);
  EXPECT_EQ(s.enable(), (SlotActions{C, S, C, D, D, D, D, D}));
  // Same class and index only: static 0 is not dynamic 0.
  s.reset();
  EXPECT_EQ(s.add(st(0)), 0);
  EXPECT_EQ(s.enable()[0], S);
}

TEST(HardwareLightSlots, ReturningLightEvictsTheNewcomer) {
  HardwareLightSlots s;
  s.reset();
  s.add(st(1));  // slot 0
  s.add(st(2));  // slot 1
  // Next state: st9 comes first and takes slot 0; then st1, which held slot 0, takes it back
  // (cached) and st9 moves to the first free slot, 1; st2 (held slot 1) then finds slot 1
  // taken by st9, takes it back and st9 moves again, to slot 2, still to be sent.
  s.reset();
  EXPECT_EQ(s.add(st(9)), 0);
  EXPECT_EQ(s.add(st(1)), 0);
  EXPECT_EQ(s.current()[1]->light, st(9));
  EXPECT_EQ(s.add(st(2)), 1);
  EXPECT_EQ(s.current()[2]->light, st(9));
  EXPECT_FALSE(s.current()[2]->cached);
  EXPECT_EQ(s.enable(), (SlotActions{C, C, S, D, D, D, D, D}));
}

TEST(HardwareLightSlots, NinthLightIsSilentlyDropped) {
  HardwareLightSlots s;
  s.reset();
  for (std::uint32_t i = 0; i < 8; ++i) EXPECT_EQ(s.add(st(i)), static_cast<int>(i));
  EXPECT_EQ(s.add(st(8)), std::nullopt);
  EXPECT_EQ(s.occupied(), 8);
  // Even a light that held a slot in the previous state is dropped when all 8 are taken.
  s.reset();
  for (std::uint32_t i = 10; i < 18; ++i) s.add(st(i));
  EXPECT_EQ(s.add(st(3)), std::nullopt);
  EXPECT_EQ(s.enable(), (SlotActions{S, S, S, S, S, S, S, S}));
}

TEST(HardwareLightSlots, CachingOffSendsEverything) {
  HardwareLightSlots s;
  s.light_caching = false;
  s.reset();
  s.add(st(1));
  s.reset();
  s.add(st(1));
  EXPECT_TRUE(s.current()[0]->cached);
  EXPECT_EQ(s.enable()[0], S);
}

TEST(Selection, SunlightSetKeepsTheSunCached) {
  HardwareLightSlots s;
  EXPECT_EQ(use_sunlight_set(s), (SlotActions{S, D, D, D, D, D, D, D}));
  EXPECT_EQ(use_sunlight_set(s), (SlotActions{C, D, D, D, D, D, D, D}));
  EXPECT_EQ(s.current()[0]->light, (SlotLight{LightClass::kSun, 0}));
}

StaticLight point_at(Vec3 p, float falloff) {
  StaticLight l;
  l.position = p;
  l.falloff = falloff;
  return l;
}

TEST(Selection, ObjectLightingDynamicFirstAndOnlyLightsThatReach) {
  const Vec3 cell{0, 0, 0};
  LightList dynamics = LightList::dynamics(), statics = LightList::statics();
  dynamics.insert(0, player_light(Vec3{0, 0, 0}), cell);     // at (0, 0, 2), falloff 10
  dynamics.insert(1, point_at(Vec3{30, 0, 0}, 5.0f), cell);  // 30 away, reaches 5 + 1 = 6
  dynamics.insert(2, point_at(Vec3{5, 0, 0}, 4.5f), cell);   // 5 away, 4.5 + 1 = 5.5 reaches
  statics.insert(10, point_at(Vec3{0, 3, 0}, 2.0f), cell);   // 3 away, reaches exactly 2 + 1
  statics.insert(11, point_at(Vec3{0, 0, -9}, 2.0f), cell);  // 9 away: no
  StaticLight dir;
  dir.type = LightType::kDirectional;
  statics.insert(12, dir, cell);  // directional: always (and first in the list, distance 0)
  HardwareLightSlots s;
  const SlotActions a = minimize_object_lighting(s, dynamics, statics, Vec3{0, 0, 0}, 1.0f);
  // Dynamic first in list order (0 at distance² 4, 2 at 25; 1 skipped), then statics in list
  // order (12 at 0, 10 at 9; 11 skipped).
  EXPECT_EQ(s.current()[0]->light, dy(0));
  EXPECT_EQ(s.current()[1]->light, dy(2));
  EXPECT_EQ(s.current()[2]->light, st(12));
  EXPECT_EQ(s.current()[3]->light, st(10));
  EXPECT_EQ(s.occupied(), 4);
  EXPECT_EQ(a, (SlotActions{S, S, S, S, D, D, D, D}));
}

TEST(Selection, ObjectLightingCapsAtEight) {
  LightList dynamics(10), statics = LightList::statics();
  for (std::uint32_t i = 0; i < 5; ++i) dynamics.insert(i, point_at(Vec3{0, 0, 1}, 5), Vec3{});
  for (std::uint32_t i = 0; i < 40; ++i) statics.insert(i, point_at(Vec3{1, 0, 0}, 5), Vec3{});
  HardwareLightSlots s;
  minimize_object_lighting(s, dynamics, statics, Vec3{}, 0.5f);
  EXPECT_EQ(s.occupied(), 8);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(s.current()[k]->light.light_class, LightClass::kDynamic);
  for (int k = 5; k < 8; ++k)
    EXPECT_EQ(s.current()[k]->light, st(static_cast<std::uint32_t>(k - 5)));
}

TEST(Selection, EnvCellTakesEveryDynamicLightUpToEight) {
  LightList dynamics(10);
  for (std::uint32_t i = 0; i < 10; ++i) {
    dynamics.insert(i, point_at(Vec3{1000.0f + static_cast<float>(i), 0, 0}, 1), Vec3{});
  }
  HardwareLightSlots s;
  const SlotActions a = minimize_envcell_lighting(s, dynamics);
  EXPECT_EQ(s.occupied(), 8);  // no reach test for cells; the 9th and 10th are dropped
  EXPECT_EQ(s.current()[7]->light, dy(7));
  EXPECT_EQ(a, (SlotActions{S, S, S, S, S, S, S, S}));
}

TEST(Device, CachedSlotKeepsTheLightLastSent) {
  // A light that moves between two light states but stays in its slot is not sent again: the
  // device keeps lighting with the old position.
  HardwareLightSlots s;
  HardwareLightDevice dev;
  HardwareLight old_light, new_light;
  old_light.position = Vec3{1, 0, 0};
  new_light.position = Vec3{2, 0, 0};
  HardwareLight current = old_light;
  const auto light_for = [&](const SlotLight&) { return current; };
  s.reset();
  s.add(dy(0));
  dev.apply(s, s.enable(), light_for);
  EXPECT_EQ(dev.enabled_lights()[0], old_light);
  current = new_light;
  s.reset();
  s.add(dy(0));
  dev.apply(s, s.enable(), light_for);
  EXPECT_EQ(dev.enabled_lights()[0], old_light);  // stale
  // With caching off it is sent again.
  s.light_caching = false;
  s.reset();
  s.add(dy(0));
  dev.apply(s, s.enable(), light_for);
  EXPECT_EQ(dev.enabled_lights()[0], new_light);
  // An emptied slot is off.
  s.reset();
  dev.apply(s, s.enable(), light_for);
  EXPECT_FALSE(dev.enabled_lights()[0].has_value());
  EXPECT_EQ(dev.state(Color8{51, 255, 255, 255}).ambient, (Color8{51, 255, 255, 255}));
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
