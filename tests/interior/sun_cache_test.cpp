// The object-sun caching quirk: outdoor objects keep the sun of the last light-set change
// (docs/interior.md "The object-sun cache").
#include "aclight/sun_cache.hpp"

#include <gtest/gtest.h>

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

FrameLighting sun(float x, float r) {
  FrameLighting f;
  f.sun = Vec3{x, 0.0f, 0.8f};
  f.sun_rgb = Vec3{r, r, r};
  f.ambient_rgb = Vec3{x, x, x};  // stands for this frame's ambient
  return f;
}

TEST(SunCache, OutdoorFramesKeepTheFirstSunUntilEvicted) {
  SunCache cache(true);
  const FrameLighting a = sun(0.1f, 0.5f), b = sun(0.2f, 0.7f), c = sun(0.3f, 0.9f);
  // Frame 1: the sun enters slot 0 (the previous state is empty): sent.
  FrameLighting got = cache.outdoor_light_set(a);
  EXPECT_TRUE(cache.last_sent());
  EXPECT_EQ(got, a);
  // Frame 2, after a light tick built sun b: slot 0 held the sun before, so no SetLight; the
  // objects keep sun a. The ambient (a render state) is this frame's.
  got = cache.outdoor_light_set(b);
  EXPECT_FALSE(cache.last_sent());
  EXPECT_EQ(got.sun, a.sun);
  EXPECT_EQ(got.sun_rgb, a.sun_rgb);
  EXPECT_EQ(got.ambient_rgb, b.ambient_rgb);
  // An indoor or portal view in between: the next outdoor set sends the current sun.
  cache.other_light_set();
  got = cache.outdoor_light_set(c);
  EXPECT_TRUE(cache.last_sent());
  EXPECT_EQ(got, c);
  got = cache.outdoor_light_set(b);
  EXPECT_EQ(got.sun, c.sun);
}

TEST(SunCache, DisabledByDefaultGivesTheCurrentSun) {
  SunCache cache;
  EXPECT_FALSE(cache.enabled());
  const FrameLighting a = sun(0.1f, 0.5f), b = sun(0.2f, 0.7f);
  EXPECT_EQ(cache.outdoor_light_set(a), a);
  EXPECT_EQ(cache.outdoor_light_set(b), b);
  EXPECT_FALSE(cache.last_sent());  // what retail would have done is still tracked
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
