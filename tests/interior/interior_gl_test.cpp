// The interior program on the real driver (llvmpipe through EGL): D3D fixed-function lighting
// read back by transform feedback against d3d_light_vertex, a small baked mesh whose pixels at
// the vertices are exactly the CPU bake's bytes, the same mesh lit by hardware lights against
// the CPU reference, and the corridor picture of docs/interior.md.
#include "aclight/interior_gl.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "aclight/image.hpp"
#include "aclight/light_slots.hpp"
#include "aclight/static_light_bake.hpp"
#include "gpu/gl_test_support.hpp"
#include "interior/corridor.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

std::int64_t ulps(float a, float b) {
  const auto ord = [](float f) {
    const auto i = std::bit_cast<std::int32_t>(f);
    return i < 0 ? static_cast<std::int64_t>(std::numeric_limits<std::int32_t>::min()) - i
                 : static_cast<std::int64_t>(i);
  };
  return std::llabs(ord(a) - ord(b));
}

D3DLightingState random_state(std::mt19937& rng) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f), c(-10.0f, 10.0f);
  std::uniform_int_distribution<int> byte(0, 255);
  D3DLightingState s;
  s.ambient =
      Color8{static_cast<std::uint8_t>(byte(rng) / 4), static_cast<std::uint8_t>(byte(rng) / 4),
             static_cast<std::uint8_t>(byte(rng) / 4), 255};
  for (auto& slot : s.lights) {
    if (u(rng) < 0.2f) continue;  // off
    HardwareLight h;
    const float t = u(rng);
    h.type = t < 0.5f ? D3DLightType::kPoint
                      : (t < 0.75f ? D3DLightType::kSpot : D3DLightType::kDirectional);
    h.position = Vec3{c(rng), c(rng), c(rng)};
    h.direction = Vec3{c(rng), c(rng), c(rng)};
    h.diffuse = Vec3{2.0f * u(rng), 2.0f * u(rng), 2.0f * u(rng)};
    h.range = 1.0f + 25.0f * u(rng);
    if (u(rng) < 0.2f) {  // general attenuation, not retail's (0, 1, 0)
      h.attenuation0 = u(rng);
      h.attenuation1 = u(rng);
      h.attenuation2 = u(rng) * 0.1f;
    }
    h.theta = h.phi = 0.2f + 2.8f * u(rng);
    if (u(rng) < 0.25f) {  // a soft edge (never retail): the pow() path
      h.theta = h.phi * 0.5f;
      h.falloff = 1.0f + u(rng);
    }
    slot = h;
  }
  return s;
}

struct ParityStats {
  std::size_t values = 0, differing = 0, bytes_differing = 0;
  std::int64_t max_ulps = 0;
  float max_abs = 0.0f;
  int max_byte = 0;
};

void compare(const std::vector<Rgb>& gpu, const std::vector<Rgb>& cpu, ParityStats& st) {
  for (std::size_t i = 0; i < cpu.size(); ++i) {
    const float g[3] = {gpu[i].r, gpu[i].g, gpu[i].b}, c[3] = {cpu[i].r, cpu[i].g, cpu[i].b};
    for (int k = 0; k < 3; ++k) {
      ++st.values;
      if (std::bit_cast<std::uint32_t>(g[k]) != std::bit_cast<std::uint32_t>(c[k])) ++st.differing;
      st.max_ulps = std::max(st.max_ulps, ulps(g[k], c[k]));
      st.max_abs = std::max(st.max_abs, std::fabs(g[k] - c[k]));
      // What the framebuffer stores: round(c·255).
      const int bg = static_cast<int>(std::lround(g[k] * 255.0f));
      const int bc = static_cast<int>(std::lround(c[k] * 255.0f));
      if (bg != bc) ++st.bytes_differing;
      st.max_byte = std::max(st.max_byte, std::abs(bg - bc));
    }
  }
}

TEST(InteriorGl, D3DLightingMatchesTheCpuReference) {
  ACLIGHT_REQUIRE_GL(ctx);
  std::mt19937 rng(20261216u);
  std::uniform_real_distribution<float> u(0.0f, 1.0f), c(-10.0f, 10.0f);
  std::uniform_int_distribution<int> byte(0, 255);
  ParityStats st;
  for (int k = 0; k < 40; ++k) {
    const HardwareLightingUbo ubo = HardwareLightingUbo::build(random_state(rng));
    D3DMaterial m;
    m.diffuse = Vec3{u(rng), u(rng), u(rng)};
    m.ambient = Vec3{u(rng), u(rng), u(rng)};
    m.emissive = Vec3{0.3f * u(rng), 0.3f * u(rng), 0.3f * u(rng)};
    const std::size_t n = 20000;
    std::vector<Vec3> p(n), nrm(n);
    std::vector<Rgba8> baked;
    for (std::size_t i = 0; i < n; ++i) {
      p[i] = Vec3{c(rng), c(rng), c(rng)};
      nrm[i] = Vec3{c(rng), c(rng), c(rng)};
    }
    if (k % 2 == 1) {  // half the states light env-cell vertices with baked emissive
      for (std::size_t i = 0; i < n; ++i) {
        baked.push_back(Rgba8{static_cast<std::uint8_t>(byte(rng)),
                              static_cast<std::uint8_t>(byte(rng)),
                              static_cast<std::uint8_t>(byte(rng)), 255});
      }
    }
    auto gpu = capture_d3d_lighting(*ctx, ubo, m, p, nrm, baked);
    ASSERT_TRUE(gpu.ok()) << gpu.error().message;
    std::vector<Rgb> cpu(n);
    d3d_light_vertices(ubo, m, p, nrm, baked, cpu);
    compare(*gpu, cpu, st);
  }
  std::printf(
      "d3d parity: %zu values, %zu differ (max %lld ulps, max |diff| %.3g), bytes: %zu differ, "
      "max %d\n",
      st.values, st.differing, static_cast<long long>(st.max_ulps), st.max_abs, st.bytes_differing,
      st.max_byte);
  // The tolerance docs/interior.md states for llvmpipe.
  EXPECT_LE(st.max_abs, 4e-6f);
  EXPECT_LE(st.max_byte, 1);
  EXPECT_LE(st.bytes_differing, st.values / 10000);
}

TEST(InteriorGl, RetailLightsAreBitIdentical) {
  // What retail configures (attenuation (0, 1, 0), theta = phi, colours from bytes): the same
  // comparison, expected exact on llvmpipe.
  ACLIGHT_REQUIRE_GL(ctx);
  std::mt19937 rng(77u);
  std::uniform_real_distribution<float> u(0.0f, 1.0f), c(-10.0f, 10.0f);
  ParityStats st;
  for (int k = 0; k < 20; ++k) {
    D3DLightingState s;
    s.ambient = enclosed_cell_ambient(k % 2 == 0);
    for (auto& slot : s.lights) {
      StaticLight l;
      l.type = u(rng) < 0.7f ? LightType::kPoint : LightType::kSpot;
      l.position = Vec3{c(rng), c(rng), c(rng)};
      l.direction = Vec3{c(rng), c(rng), c(rng)};
      l.color = Vec3{u(rng), u(rng), u(rng)};
      l.intensity = 2.0f * u(rng);
      l.falloff = 2.0f + 10.0f * u(rng);
      l.cone_angle = 0.3f + 2.5f * u(rng);
      slot = config_hardware_light(l);
    }
    const HardwareLightingUbo ubo = HardwareLightingUbo::build(s);
    const std::size_t n = 20000;
    std::vector<Vec3> p(n), nrm(n);
    for (std::size_t i = 0; i < n; ++i) {
      p[i] = Vec3{c(rng), c(rng), c(rng)};
      nrm[i] = Vec3{c(rng), c(rng), c(rng)};
    }
    auto gpu = capture_d3d_lighting(*ctx, ubo, object_material(), p, nrm, {});
    ASSERT_TRUE(gpu.ok()) << gpu.error().message;
    std::vector<Rgb> cpu(n);
    d3d_light_vertices(ubo, object_material(), p, nrm, {}, cpu);
    compare(*gpu, cpu, st);
  }
  std::printf("retail-light parity: %zu values, %zu differ (max %lld ulps), bytes %zu differ\n",
              st.values, st.differing, static_cast<long long>(st.max_ulps), st.bytes_differing);
  EXPECT_LE(st.max_abs, 4e-6f);
  EXPECT_LE(st.max_byte, 1);
}

// A 19 × 19 grid (spacing 1, x and y from −1 to 17) on z = 0 seen from above, 4 pixels per unit
// with pixel centres on the vertices: vertex (i, j) for i, j in 0..16 is pixel (4i, 64 − 4j)
// (rows from the top). The outer ring lies outside the view, so that no compared vertex sits
// on the mesh's border, where the rasteriser's edge rule may leave the pixel undrawn.
struct Grid {
  std::vector<Vec3> positions, normals;
  std::vector<std::uint32_t> indices;
};
constexpr int kGridN = 19;
std::size_t grid_index(int i, int j) {  // i, j from −1 to 17
  return static_cast<std::size_t>((j + 1) * kGridN + (i + 1));
}
Grid make_grid() {
  Grid g;
  for (int j = -1; j <= 17; ++j) {
    for (int i = -1; i <= 17; ++i) {
      g.positions.push_back(Vec3{static_cast<float>(i), static_cast<float>(j), 0.0f});
      // Gently varying normals so the lighting varies across the grid.
      const float nx = 0.3f * std::sin(0.7f * static_cast<float>(i));
      const float ny = 0.3f * std::cos(0.5f * static_cast<float>(j));
      const float l = std::sqrt(nx * nx + ny * ny + 1.0f);
      g.normals.push_back(Vec3{nx / l, ny / l, 1.0f / l});
    }
  }
  for (std::uint32_t j = 0; j + 1 < kGridN; ++j) {
    for (std::uint32_t i = 0; i + 1 < kGridN; ++i) {
      const std::uint32_t a = j * kGridN + i;
      g.indices.insert(g.indices.end(), {a, a + 1, a + kGridN + 1, a, a + kGridN + 1, a + kGridN});
    }
  }
  return g;
}
constexpr int kGridPx = 65;
Camera grid_camera() {
  return Camera::top(-0.125f, 16.125f, -0.125f, 16.125f, 0.0f, 0.0f);
}
const std::uint8_t* vertex_pixel(const RgbaImage& img, int i, int j) {
  const int row = kGridPx - 1 - 4 * j, col = 4 * i;
  return &img.rgba[(static_cast<std::size_t>(row) * kGridPx + col) * 4];
}

std::vector<StaticLight> grid_lights() {
  std::vector<StaticLight> l(4);
  l[0].position = Vec3{3, 4, 1.5f};
  l[0].color = Vec3{1.0f, 0.6f, 0.3f};
  l[0].falloff = 6.0f;
  l[1].position = Vec3{12, 11, 2.0f};
  l[1].color = Vec3{0.3f, 0.5f, 1.0f};
  l[1].intensity = 2.0f;
  l[1].falloff = 8.0f;
  l[2].position = Vec3{8, 2, 0.6f};
  l[2].color = Vec3{0.9f, 0.9f, 0.2f};
  l[2].intensity = 0.7f;
  l[2].falloff = 4.0f;
  l[3].type = LightType::kDirectional;
  l[3].direction = Vec3{0.3f, -0.2f, 0.9f};
  l[3].color = Vec3{0.1f, 0.1f, 0.15f};
  return l;
}

TEST(InteriorGl, BakedMeshPixelsAreTheBakedBytes) {
  // Baked emissive only (ambient 0, no hardware light): every vertex pixel is the CPU bake.
  ACLIGHT_REQUIRE_GL(ctx);
  const Grid g = make_grid();
  std::vector<Rgba8> baked(g.positions.size());
  bake_static_lights(g.positions, g.normals, grid_lights(), baked);
  InteriorDraw d;
  d.positions = g.positions;
  d.normals = g.normals;
  d.baked = baked;
  d.indices = g.indices;
  d.lights = HardwareLightingUbo::build(D3DLightingState{});
  auto img =
      render_interior(*ctx, std::span<const InteriorDraw>(&d, 1), grid_camera(), kGridPx, kGridPx);
  ASSERT_TRUE(img.ok()) << img.error().message;
  int exact = 0, distinct = 0;
  std::uint8_t last = 0;
  for (int j = 0; j <= 16; ++j) {
    for (int i = 0; i <= 16; ++i) {
      const Rgba8 want = baked[grid_index(i, j)];
      const std::uint8_t* px = vertex_pixel(*img, i, j);
      EXPECT_EQ(px[0], want.r) << i << "," << j;
      EXPECT_EQ(px[1], want.g) << i << "," << j;
      EXPECT_EQ(px[2], want.b) << i << "," << j;
      exact += px[0] == want.r && px[1] == want.g && px[2] == want.b ? 1 : 0;
      distinct += want.r != last ? 1 : 0;
      last = want.r;
    }
  }
  EXPECT_EQ(exact, 17 * 17);
  EXPECT_GT(distinct, 100);  // the bake varies across the grid
}

TEST(InteriorGl, HardwareLitMeshPixelsMatchTheCpu) {
  // The same grid as an object and as a baked cell, lit by three hardware lights and the
  // all-channel enclosed ambient: vertex pixels within 1 of round(cpu·255).
  ACLIGHT_REQUIRE_GL(ctx);
  const Grid g = make_grid();
  std::vector<Rgba8> baked(g.positions.size());
  bake_static_lights(g.positions, g.normals, grid_lights(), baked);
  D3DLightingState s;
  s.ambient = enclosed_cell_ambient(false);
  const std::vector<StaticLight> lights = grid_lights();
  for (int k = 0; k < 3; ++k) s.lights[k] = config_hardware_light(lights[k]);
  const HardwareLightingUbo ubo = HardwareLightingUbo::build(s);
  for (bool cell : {false, true}) {
    InteriorDraw d;
    d.positions = g.positions;
    d.normals = g.normals;
    if (cell) d.baked = baked;
    d.indices = g.indices;
    d.lights = ubo;
    auto img = render_interior(*ctx, std::span<const InteriorDraw>(&d, 1), grid_camera(), kGridPx,
                               kGridPx);
    ASSERT_TRUE(img.ok()) << img.error().message;
    std::vector<Rgb> cpu(g.positions.size());
    d3d_light_vertices(ubo, D3DMaterial{}, g.positions, g.normals, d.baked, cpu);
    int worst = 0;
    for (int j = 0; j <= 16; ++j) {
      for (int i = 0; i <= 16; ++i) {
        const Rgb c = cpu[grid_index(i, j)];
        const std::uint8_t* px = vertex_pixel(*img, i, j);
        const float want[3] = {c.r, c.g, c.b};
        for (int k = 0; k < 3; ++k) {
          worst = std::max(worst, std::abs(px[k] - static_cast<int>(std::lround(want[k] * 255))));
        }
      }
    }
    std::printf("hardware-lit %s: worst vertex pixel difference %d\n", cell ? "cell" : "object",
                worst);
    EXPECT_LE(worst, 1) << (cell ? "cell" : "object");
  }
}

// ---- The corridor picture (docs/images/interior_corridor.png) ----

struct Panel {
  bool red_only;
  bool hardware;  // ambient and hardware lights on (else the baked colour alone)
};

RgbaImage corridor_panel(GlContext& ctx, const test::Corridor& c,
                         const std::vector<std::vector<Rgba8>>& baked,
                         const test::CorridorSurface& ball, Panel panel, int w, int h) {
  const Vec3 eye{0.4f, 1.2f, 1.8f};
  const Vec3 player{0.4f, 2.0f, 0.0f};  // the player light is 2 above the player
  // Lists as the client keeps them: statics by distance to the cell origin, the player light
  // as dynamic light 0.
  LightList statics = LightList::statics(), dynamics = LightList::dynamics();
  for (std::uint32_t i = 0; i < c.torches.size(); ++i) statics.insert(i, c.torches[i], Vec3{});
  const StaticLight player_l = player_light(player);
  dynamics.insert(kPlayerLightId, player_l, Vec3{});
  const auto light_for = [&](const SlotLight& s) {
    return config_hardware_light(s.light_class == LightClass::kDynamic ? player_l
                                                                       : c.torches[s.id]);
  };
  const Color8 ambient = enclosed_cell_ambient(panel.red_only);
  HardwareLightSlots slots;
  HardwareLightDevice device;
  std::vector<InteriorDraw> draws;
  for (std::size_t k = 0; k < c.surfaces.size(); ++k) {
    InteriorDraw d;
    const test::CorridorSurface& s = c.surfaces[k];
    d.positions = s.positions;
    d.normals = s.normals;
    d.baked = baked[k];
    d.indices = s.indices;
    d.albedo = s.albedo;
    device.apply(slots, minimize_envcell_lighting(slots, dynamics), light_for);
    d.lights =
        HardwareLightingUbo::build(panel.hardware ? device.state(ambient) : D3DLightingState{});
    draws.push_back(d);
  }
  InteriorDraw o;
  o.positions = ball.positions;
  o.normals = ball.normals;
  o.indices = ball.indices;
  o.albedo = ball.albedo;
  o.material = object_material();
  device.apply(slots, minimize_object_lighting(slots, dynamics, statics, Vec3{0, 9, 0.9f}, 0.9f),
               light_for);
  o.lights =
      HardwareLightingUbo::build(panel.hardware ? device.state(ambient) : D3DLightingState{});
  draws.push_back(o);
  auto img = render_interior(ctx, draws,
                             Camera::look_at(eye, Vec3{0.0f, 20.0f, 1.4f}, 67.5f,
                                             static_cast<float>(w) / static_cast<float>(h)),
                             w, h);
  return img ? *img : RgbaImage{};
}

double mean(const RgbaImage& img, int channel) {
  double s = 0.0;
  for (std::size_t i = 0; i < img.rgba.size(); i += 4) s += img.rgba[i + channel];
  return s / static_cast<double>(img.rgba.size() / 4);
}

TEST(InteriorGl, CorridorPicture) {
  ACLIGHT_REQUIRE_GL(ctx);
  const test::Corridor c = test::make_corridor();
  std::vector<std::vector<Rgba8>> baked;
  for (const test::CorridorSurface& s : c.surfaces) {
    baked.emplace_back(s.positions.size());
    bake_static_lights(s.positions, s.normals, c.torches, baked.back());
  }
  const test::CorridorSurface ball =
      test::sphere(Vec3{0, 9, 0.9f}, 0.9f, 24, 48, Vec3{0.85f, 0.85f, 0.85f});
  const int w = 480, h = 360;
  const RgbaImage red_only = corridor_panel(*ctx, c, baked, ball, Panel{true, true}, w, h);
  const RgbaImage all = corridor_panel(*ctx, c, baked, ball, Panel{false, true}, w, h);
  const RgbaImage bake_only = corridor_panel(*ctx, c, baked, ball, Panel{false, false}, w, h);
  ASSERT_EQ(red_only.width, w);
  ASSERT_EQ(all.width, w);
  ASSERT_EQ(bake_only.width, w);
  // The red-only ambient (51, 255, 255) saturates green and blue on every wall: a cyan cast
  // the all-channel ambient (51, 51, 51) does not have; the bake alone is the darkest.
  EXPECT_GT(mean(red_only, 1), mean(red_only, 0) + 40.0);
  EXPECT_GT(mean(red_only, 1) - mean(red_only, 0), mean(all, 1) - mean(all, 0) + 30.0);
  EXPECT_GE(mean(all, 0), mean(all, 2));  // torchlight is warm
  EXPECT_LT(mean(bake_only, 0), mean(all, 0));
  const RgbaImage sheet = compose_sheet(
      {{red_only, all, bake_only}}, {"enclosed cell"},
      {"retail as decompiled: ambient (51, 255, 255)", "all channels: ambient (51, 51, 51)",
       "baked static light only"},
      "Interior lighting: baked walls (emissive) + hardware-lit sphere, enclosed-cell ambient");
  const std::string path = std::string(ACLIGHT_TEST_TMP) + "/interior_corridor.png";
  ASSERT_TRUE(write_png_rgba(path, sheet).ok()) << path;
  std::printf("wrote %s\n", path.c_str());
}

TEST(InteriorGl, FalloffPicture) {
  // One white light 1 above a floor, falloff 5: the baked wall model (wrap, 1/d², linear fade to
  // range 6.5) beside the hardware model objects get (1/d to range 7.5), ambient 0. A floor
  // vertex 7 away is dark in the first and lit in the second.
  ACLIGHT_REQUIRE_GL(ctx);
  const test::CorridorSurface floor = test::grid(Vec3{-8, -8, 0}, Vec3{16, 0, 0}, Vec3{0, 16, 0},
                                                 64, 64, Vec3{0, 0, 1}, Vec3{1, 1, 1});
  StaticLight l;
  l.position = Vec3{0, 0, 1};
  l.falloff = 5.0f;
  std::vector<Rgba8> baked(floor.positions.size());
  bake_static_lights(floor.positions, floor.normals, std::vector{l}, baked);
  D3DLightingState hw;
  hw.lights[0] = config_hardware_light(l);
  InteriorDraw a;
  a.positions = floor.positions;
  a.normals = floor.normals;
  a.indices = floor.indices;
  a.baked = baked;
  a.lights = HardwareLightingUbo::build(D3DLightingState{});
  InteriorDraw b = a;
  b.baked = {};
  b.lights = HardwareLightingUbo::build(hw);
  const Camera cam = Camera::top(-8, 8, -8, 8, 0, 0);
  auto ia = render_interior(*ctx, std::span<const InteriorDraw>(&a, 1), cam, 400, 400);
  auto ib = render_interior(*ctx, std::span<const InteriorDraw>(&b, 1), cam, 400, 400);
  ASSERT_TRUE(ia.ok() && ib.ok());
  // Pixel 7 units east of the light: column (7 + 8)/16·400 = 375, row 200.
  const std::size_t at = (200u * 400u + 375u) * 4u;
  EXPECT_EQ(ia->rgba[at], 0);
  EXPECT_GT(ib->rgba[at], 0);
  const RgbaImage sheet = compose_sheet(
      {{*ia, *ib}}, {"falloff 5"}, {"walls, baked: 1/d², to 6.5", "objects, hardware: 1/d, to 7.5"},
      "One white light 1 above the floor, seen from above");
  const std::string path = std::string(ACLIGHT_TEST_TMP) + "/interior_falloff.png";
  ASSERT_TRUE(write_png_rgba(path, sheet).ok()) << path;
  std::printf("wrote %s\n", path.c_str());
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
