// GameSky on the CPU (docs/gpu.md "Sky pass"): orientation R_y(−rotation)·R_z(−heading),
// placement, sticky percentages, recreation, texture scroll and the two passes. Expected values
// are worked from the rules (rotations of the axes by hand, percentages / 100).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <random>

#include "aclight/scene_sky.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

constexpr double kPi = 3.14159265358979323846;

void expect_near(Vec3 a, Vec3 b, float tol = 1e-6f) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(SkyOrientation, AxesByHand) {
  // Identity when both are 0.
  EXPECT_EQ(sky_orientation(0.0f, 0.0f), Quaternion{});
  // R_z(−90°): north (+y) turns to east (+x), a clockwise compass yaw.
  expect_near(rotate_vector(sky_orientation(90.0f, 0.0f), Vec3{0, 1, 0}), Vec3{1, 0, 0});
  // R_y(−90°): east (+x) turns up (+z), up turns west (−x).
  const Quaternion r = sky_orientation(0.0f, 90.0f);
  expect_near(rotate_vector(r, Vec3{1, 0, 0}), Vec3{0, 0, 1});
  expect_near(rotate_vector(r, Vec3{0, 0, 1}), Vec3{-1, 0, 0});
  // Both: heading first, then the arc about world +Y: north → east → up.
  expect_near(rotate_vector(sky_orientation(90.0f, 90.0f), Vec3{0, 1, 0}), Vec3{0, 0, 1});
  // A heading of 450 is 90 (fmod 360).
  expect_near(rotate_vector(sky_orientation(450.0f, 0.0f), Vec3{0, 1, 0}), Vec3{1, 0, 0});
}

TEST(SkyOrientation, MatchesTheMatrixProduct) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> ang(-400.0f, 400.0f);
  for (int k = 0; k < 500; ++k) {
    const float h = ang(rng), rot = ang(rng);
    const double a = -h * kPi / 180.0, b = -rot * kPi / 180.0;
    // R_y(b)·R_z(a) applied to each axis.
    const auto ref = [&](Vec3 v) {
      const double x = std::cos(a) * v.x - std::sin(a) * v.y,
                   y = std::sin(a) * v.x + std::cos(a) * v.y;
      const double z = v.z;
      return Vec3{static_cast<float>(std::cos(b) * x + std::sin(b) * z), static_cast<float>(y),
                  static_cast<float>(-std::sin(b) * x + std::cos(b) * z)};
    };
    const Quaternion q = sky_orientation(h, rot);
    for (Vec3 axis : {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}})
      expect_near(rotate_vector(q, axis), ref(axis), 2e-6f);
  }
}

SkyObjectState object(std::uint32_t gfx, std::uint32_t props = 0) {
  SkyObjectState s;
  s.gfx_id = gfx;
  s.properties = props;
  return s;
}

TEST(GameSkyObjects, StickyValuesUntilRecreated) {
  GameSkyObjects sky;
  std::vector<SkyObjectState> p = {object(0x01001348)};
  p[0].luminosity = 50.0f;
  p[0].max_bright = 80.0f;
  p[0].transparent = 25.0f;
  sky.use_time(p, true, 0.0);
  ASSERT_TRUE(sky.objects()[0]);
  // float(v·0.01f): the float product, exact in double and rounded once. 50 and 25 round to
  // 0.5 and 0.25; 80·0.01f = 0.7999999821 rounds to 0x3F4CCCCC (0.8f is 0x3F4CCCCD).
  EXPECT_EQ(*sky.objects()[0]->luminosity, 0.5f);
  EXPECT_EQ(*sky.objects()[0]->diffuse, static_cast<float>(80.0 * static_cast<double>(0.01f)));
  EXPECT_EQ(std::bit_cast<std::uint32_t>(*sky.objects()[0]->diffuse), 0x3F4CCCCCu);
  EXPECT_EQ(*sky.objects()[0]->translucency, 0.25f);
  // −1 ("not specified") leaves them as they were.
  p[0].luminosity = p[0].max_bright = p[0].transparent = -1.0f;
  sky.use_time(p, true, 1.0);
  EXPECT_EQ(*sky.objects()[0]->luminosity, 0.5f);
  EXPECT_EQ(*sky.objects()[0]->translucency, 0.25f);
  EXPECT_FALSE(sky.objects()[0]->hidden());
  // Transparent 100 hides; 0 luminosity is "not specified" too (only > 0 sets it).
  p[0].transparent = 100.0f;
  p[0].luminosity = 0.0f;
  sky.use_time(p, true, 2.0);
  EXPECT_TRUE(sky.objects()[0]->hidden());
  EXPECT_EQ(*sky.objects()[0]->luminosity, 0.5f);
  // A different gfx id recreates the object: the defaults (unset) come back.
  p[0] = object(0x01001F67);
  sky.use_time(p, true, 3.0);
  EXPECT_FALSE(sky.objects()[0]->luminosity);
  EXPECT_FALSE(sky.objects()[0]->translucency);
  EXPECT_EQ(sky.objects()[0]->created_at, 3.0);
  // A zero id (outside its window) removes it.
  p[0] = object(0);
  sky.use_time(p, true, 4.0);
  EXPECT_FALSE(sky.objects()[0]);
}

TEST(GameSkyObjects, FramesAndPlacement) {
  GameSkyObjects sky;
  std::vector<SkyObjectState> p = {object(0x01001348),
                                   object(0x02000714, kSkyWeather | kSkyAfterPass),
                                   object(0x02000715, kSkyWeather | kSkyWeatherKeepZ)};
  p[0].rotation = 90.0f;
  p[1].heading = 90.0f;
  sky.use_time(p, true, 0.0);
  sky.update_position(Vec3{100.0f, 50.0f, 30.0f}, 0xA9B40021u);
  const auto& o = sky.objects();
  // Non-weather: the viewer landblock's origin, turned by the arc.
  EXPECT_EQ(o[0]->frame.origin, (Vec3{0, 0, 0}));
  EXPECT_EQ(o[0]->frame.orientation, sky_orientation(0.0f, 90.0f));
  // Weather: the viewer's x, y and z = −120, or the viewer's z with bit 0x8.
  EXPECT_EQ(o[1]->frame.origin, (Vec3{100.0f, 50.0f, -120.0f}));
  EXPECT_EQ(o[1]->frame.orientation, sky_orientation(90.0f, 0.0f));
  EXPECT_EQ(o[2]->frame.origin, (Vec3{100.0f, 50.0f, 30.0f}));
  for (const auto& x : o) EXPECT_EQ(x->cell_id, 0xA9B40021u);
}

TEST(GameSkyObjects, WeatherToggleAndTheTwoPasses) {
  GameSkyObjects sky;
  std::vector<SkyObjectState> p = {object(1), object(2, kSkyAfterPass), object(3, kSkyWeather),
                                   object(4, kSkyOverrideHide)};
  sky.use_time(p, false, 0.0);
  EXPECT_FALSE(sky.objects()[2]);  // MakeObject makes no weather object with weather off
  SkyPassContext c;
  c.weather_enabled = false;
  SkyPass before = sky.pass(false, c);
  EXPECT_TRUE(before.drawn);
  EXPECT_TRUE(before.state.depth_test_always);
  EXPECT_FALSE(before.state.depth_write);
  EXPECT_EQ(before.state.far_scale, 4.0f);
  EXPECT_FALSE(before.state.fog_enable);
  ASSERT_EQ(before.objects.size(), 2u);  // 1 and 4; 2 is an after-pass object
  EXPECT_EQ(before.objects[0]->gfx_id, 1u);
  EXPECT_EQ(before.objects[1]->gfx_id, 4u);
  EXPECT_FALSE(sky.pass(true, c).drawn);  // no weather pass with weather off
  // Weather on: the toggle recreates weather objects.
  sky.use_time(p, true, 5.0);
  ASSERT_TRUE(sky.objects()[2]);
  EXPECT_EQ(sky.objects()[2]->created_at, 5.0);
  EXPECT_EQ(sky.objects()[0]->created_at, 0.0);  // the others are kept
  c.weather_enabled = true;
  SkyPass after = sky.pass(true, c);
  ASSERT_TRUE(after.drawn);
  ASSERT_EQ(after.objects.size(), 1u);
  EXPECT_EQ(after.objects[0]->gfx_id, 2u);
  EXPECT_EQ(sky.pass(false, c).objects.size(), 3u);  // 1, 3, 4
  // Indoors only the before pass runs.
  c.outdoors = false;
  EXPECT_FALSE(sky.pass(true, c).drawn);
  EXPECT_TRUE(sky.pass(false, c).drawn);
  // An environs override turns fog on for the sky and hides bit-0x2 objects, unless the
  // player's option has fog off.
  c.outdoors = true;
  c.override_enabled = true;
  before = sky.pass(false, c);
  EXPECT_TRUE(before.state.fog_enable);
  ASSERT_EQ(before.objects.size(), 2u);  // 1, 3
  c.fog_user_disabled = true;
  before = sky.pass(false, c);
  EXPECT_FALSE(before.state.fog_enable);
  EXPECT_EQ(before.objects.size(), 3u);
}

TEST(GameSkyObjects, TextureScroll) {
  GameSkyObjects sky;
  std::vector<SkyObjectState> p = {object(0x01004C36)};
  p[0].tex_velocity = Vec3{-0.013f, 0.013f, 0.0f};
  sky.use_time(p, true, 10.0);
  const SkyObjectInstance& o = *sky.objects()[0];
  // 100 s later: (−1.3, 1.3) wrapped into [0, 1) = (0.7, 0.3).
  const Uv uv = o.uv_offset(110.0);
  EXPECT_NEAR(uv.u, 0.7f, 1e-6f);
  EXPECT_NEAR(uv.v, 0.3f, 1e-6f);
  EXPECT_EQ(o.uv_offset(10.0), (Uv{0.0f, 0.0f}));
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
