// Retail fog on the real driver (docs/gpu.md "Fog"): the vertex stage's fog factor is
// bit-identical to fog_factor(fog_distance(...)); a top-down render of flat white terrain through
// black fog matches the radial formula at every pixel within 2/255; the clear colour is black.
#include <bit>
#include <cmath>
#include <random>

#include "aclight/builtin_terrain.hpp"
#include "aclight/fog.hpp"
#include "gpu/gl_test_support.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

SceneLightingUbo fog_ubo(float start, float end) {
  AtmosphereSnapshot s;
  s.fog = FogState{true, start, end, Color8{0, 0, 0, 255}};
  s.fog_on = true;
  return SceneLightingUbo::build(s, LightingModel::preset(LightingModelKind::kRetailTerrain));
}

void run_fog_parity(GlContext& ctx, ProgramKind kind, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> coord(-3000.0f, 3000.0f);
  std::uniform_real_distribution<float> range(0.0f, 2500.0f);
  std::size_t total = 0, bad = 0;
  for (int k = 0; k < 40; ++k) {
    float start = range(rng), end = range(rng);
    if (k % 10 == 3) end = start;                 // the step case
    if (k % 10 == 5) std::swap(start, end);       // start above end
    if (k % 10 == 0) start = 0.0f, end = 400.0f;  // a night range of the Sunny table
    const Vec3 eye{coord(rng), coord(rng), coord(rng) * 0.1f};
    std::vector<Vec3> p(5000);
    for (Vec3& v : p)
      v = Vec3{eye.x + coord(rng) * 0.5f, eye.y + coord(rng) * 0.5f, coord(rng) * 0.1f};
    p[0] = eye;  // distance 0 (or 0.01 for the terrain)
    auto gpu = capture_vertex_fog(ctx, kind, fog_ubo(start, end), eye, p);
    ASSERT_TRUE(gpu.ok()) << gpu.error().message;
    for (std::size_t i = 0; i < p.size(); ++i) {
      Vec3 drawn = p[i];
      if (kind == ProgramKind::kTerrain) drawn.z = drawn.z - 0.01f;  // zFightTerrainAdjust
      const float want = fog_factor(fog_distance(eye, drawn), start, end);
      if (std::bit_cast<std::uint32_t>((*gpu)[i]) != std::bit_cast<std::uint32_t>(want) &&
          bad++ < 3) {
        ADD_FAILURE() << program_name(kind) << " range " << start << ".." << end << " vertex " << i
                      << ": gpu " << (*gpu)[i] << " cpu " << want;
      }
    }
    total += p.size();
  }
  EXPECT_EQ(bad, 0u) << "of " << total;
}

TEST(GlFogTests, VertexFogFactorBitIdentical) {
  ACLIGHT_REQUIRE_GL(ctx);
  run_fog_parity(*ctx, ProgramKind::kTerrain, 20261222u);
  run_fog_parity(*ctx, ProgramKind::kMesh, 20261223u);
}

TEST(GlFogTests, FogFactorFormula) {
  // f = clamp01((end − d)/(end − start)) on the radial distance.
  EXPECT_EQ(fog_distance(Vec3{1, 2, 3}, Vec3{4, 6, 15}), 13.0f);  // 3, 4, 12
  EXPECT_EQ(fog_factor(100.0f, 150.0f, 2400.0f), 1.0f);
  EXPECT_EQ(fog_factor(2400.0f, 150.0f, 2400.0f), 0.0f);
  EXPECT_EQ(fog_factor(3000.0f, 150.0f, 2400.0f), 0.0f);
  EXPECT_EQ(fog_factor(1275.0f, 150.0f, 2400.0f), 0.5f);  // (2400 − 1275)/2250
  EXPECT_EQ(fog_factor(399.0f, 400.0f, 400.0f), 1.0f);
  EXPECT_EQ(fog_factor(400.0f, 400.0f, 400.0f), 0.0f);
  const Rgb c = apply_fog(Rgb{1.0f, 0.5f, 0.0f}, 0.25f, Rgb{0.0f, 0.0f, 1.0f});
  EXPECT_EQ(c, (Rgb{0.25f, 0.125f, 0.75f}));
  EXPECT_TRUE(fog_applies(true, false, false));
  EXPECT_FALSE(fog_applies(false, false, false));
  EXPECT_FALSE(fog_applies(true, true, false));  // map / look-down views
  EXPECT_FALSE(fog_applies(true, false, true));  // additive surfaces
}

// Flat white terrain seen straight down from height H through black fog. Expected values come
// from the formula, not the renderer: the pixel centre's ray meets the drawn ground (z = −0.01)
// at (x, y), d = sqrt(x² + y² + (H + 0.01)²), f = clamp01((E − d)/(E − S)), and the pixel is
// round(255·f) (lit white, fog black, the framebuffer rounds). The renderer interpolates f
// linearly between vertices 24 units apart; over a cell (diagonal 34) the radial distance departs
// from its linear interpolation by at most 34²/8 · (1/H) ≈ 0.36 units here, 0.0017 in f (0.4/255),
// inside the stated 2/255.
TEST(GlFogTests, TopDownFlatWhiteThroughBlackFogIsTheRadialFormula) {
  ACLIGHT_REQUIRE_GL(ctx);
  auto blocks = flat_terrain(TerrainArea{0x20, 0x30, 3});
  ASSERT_TRUE(blocks.ok());
  std::array<float, 256> table{};
  const TerrainScene scene = make_terrain_scene(*blocks, table);
  constexpr int kN = 256;
  constexpr float kH = 400.0f, kS = 380.0f, kE = 600.0f, kFov = 67.5f;
  AtmosphereSnapshot snap;
  snap.amb_bright = 0.5f;  // 1·1 + 0.5 white: every vertex lights to 1.0, byte 255
  snap.amb_color_raw = Color8{255, 255, 255, 255};
  snap.sun = Vec3{0.0f, 0.0f, 1.0f};
  snap.dir_color_raw = Color8{255, 255, 255, 255};
  snap.fog = FogState{true, kS, kE, Color8{0, 0, 0, 255}};
  snap.fog_on = true;
  TerrainRenderSettings settings;
  settings.width = settings.height = kN;
  settings.camera =
      Camera::look_at(Vec3{288.0f, 288.0f, kH}, Vec3{288.0f, 288.0f, 0.0f}, kFov, 1.0f);
  settings.model = LightingModel::preset(LightingModelKind::kRetailTerrain);
  settings.albedo = AlbedoMode::kWhite;
  auto img = render_terrain(*ctx, scene, snap, settings);
  ASSERT_TRUE(img.ok()) << img.error().message;

  const double tan_half = std::tan(kFov * 0.5 * 3.14159265358979323846 / 180.0);
  const double h = static_cast<double>(kH) + 0.01;
  int worst = 0, lo = 255, hi = 0;
  for (int row = 0; row < kN; ++row) {
    for (int col = 0; col < kN; ++col) {
      const double nx = 2.0 * (col + 0.5) / kN - 1.0, ny = 1.0 - 2.0 * (row + 0.5) / kN;
      const double x = nx * tan_half * h, y = ny * tan_half * h;  // east right, north up
      const double d = std::sqrt(x * x + y * y + h * h);
      const double f = std::clamp((kE - d) / (kE - kS), 0.0, 1.0);
      const int want = static_cast<int>(std::lround(255.0 * f));
      const std::uint8_t* p = &img->rgba[(static_cast<std::size_t>(row) * kN + col) * 4];
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(p[c] - want));
      lo = std::min(lo, int(p[0]));
      hi = std::max(hi, int(p[0]));
    }
  }
  EXPECT_LE(worst, 2);
  // The fog really varies across the image: centre f = 200/220, corners (d ≈ 550) f ≈ 0.23.
  EXPECT_GT(hi - lo, 150);
  std::printf("top-down fog: worst %d/255, pixel range %d..%d\n", worst, lo, hi);

  // Keyframes that stop flagging fog leave FOGENABLE on with the held range (LScape::UseTime):
  // the same picture.
  AtmosphereSnapshot held = snap;
  held.fog.enabled = false;
  auto same = render_terrain(*ctx, scene, held, settings);
  ASSERT_TRUE(same.ok());
  EXPECT_EQ(same->rgba, img->rgba);
  // No tick yet (fog_on false): no fog.
  held.fog_on = false;
  auto none = render_terrain(*ctx, scene, held, settings);
  ASSERT_TRUE(none.ok());
  EXPECT_EQ(none->rgba[0], 255);

  // The player's "Disable distance fog": every pixel is the lit white.
  settings.fog = false;
  auto off = render_terrain(*ctx, scene, snap, settings);
  ASSERT_TRUE(off.ok());
  long not_white = 0;
  for (std::size_t i = 0; i < off->rgba.size(); i += 4) not_white += off->rgba[i] != 255;
  EXPECT_EQ(not_white, 0);
}

TEST(GlFogTests, StraightDownHasNorthUpAndEastRight) {
  // docs/gpu.md "Command line": looking straight down, +y is up in the image. 2 × 2 flat blocks,
  // only the north-west one (block (0, 1)) snow (terrain type 15), the rest grassland (1): from
  // above the centre, the top-left quadrant is the snow albedo and the others green.
  ACLIGHT_REQUIRE_GL(ctx);
  std::vector<Landblock> blocks;
  for (int bx = 0; bx < 2; ++bx) {
    for (int by = 0; by < 2; ++by) {
      Landblock lb;
      lb.id = landblock_id(0x40 + bx, 0x40 + by);
      const int type = bx == 0 && by == 1 ? 15 : 1;
      lb.terrain.fill(static_cast<std::uint16_t>(type << 2));
      blocks.push_back(lb);
    }
  }
  std::array<float, 256> table{};
  const TerrainScene scene = make_terrain_scene(blocks, table);
  AtmosphereSnapshot snap;
  snap.amb_bright = 1.0f;  // lit white: the pixel is the albedo
  snap.amb_color_raw = Color8{255, 255, 255, 255};
  TerrainRenderSettings settings;
  settings.width = settings.height = 64;
  settings.camera =
      Camera::look_at(Vec3{192.0f, 192.0f, 200.0f}, Vec3{192.0f, 192.0f, 0.0f}, 67.5f, 1.0f);
  auto img = render_terrain(*ctx, scene, snap, settings);
  ASSERT_TRUE(img.ok()) << img.error().message;
  const Color8 snow = terrain_albedo(15), grass = terrain_albedo(1);
  const auto px = [&](int c, int r) {
    const std::uint8_t* p = &img->rgba[(static_cast<std::size_t>(r) * 64 + c) * 4];
    return Color8{p[0], p[1], p[2], 255};
  };
  EXPECT_EQ(px(16, 16), snow);   // top left: north-west
  EXPECT_EQ(px(48, 16), grass);  // top right: north-east
  EXPECT_EQ(px(16, 48), grass);  // bottom left: south-west
  EXPECT_EQ(px(48, 48), grass);
}

TEST(GlFogTests, ClearColourIsBlack) {
  // Looking level over flat ground: the upper half of the image is sky, which retail clears to
  // black whatever the fog colour.
  ACLIGHT_REQUIRE_GL(ctx);
  auto blocks = flat_terrain(TerrainArea{0x20, 0x30, 2});
  ASSERT_TRUE(blocks.ok());
  std::array<float, 256> table{};
  const TerrainScene scene = make_terrain_scene(*blocks, table);
  AtmosphereSnapshot snap;
  snap.amb_bright = 0.5f;
  snap.amb_color_raw = Color8{255, 255, 255, 255};
  snap.fog = FogState{true, 0.0f, 300.0f, Color8{195, 200, 220, 255}};
  snap.fog_on = true;
  TerrainRenderSettings settings;
  settings.width = 64;
  settings.height = 64;
  settings.camera =
      Camera::look_at(Vec3{10.0f, 10.0f, 2.0f}, Vec3{300.0f, 300.0f, 2.0f}, 67.5f, 1.0f);
  auto img = render_terrain(*ctx, scene, snap, settings);
  ASSERT_TRUE(img.ok()) << img.error().message;
  for (int col = 0; col < 64; ++col) {
    const std::uint8_t* p = &img->rgba[static_cast<std::size_t>(col) * 4];  // top row
    EXPECT_EQ(p[0] + p[1] + p[2], 0) << col;
  }
  // The bottom row is ground, near enough to show its fogged colour, not the clear colour.
  const std::uint8_t* q = &img->rgba[(63u * 64u + 32u) * 4];
  EXPECT_GT(q[0] + q[1] + q[2], 0);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
