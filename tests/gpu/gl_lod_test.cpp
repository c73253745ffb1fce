// The LOD window on the real driver (docs/gpu.md "Terrain LOD"): 11 × 11 builtin blocks around a
// viewer block, each drawn at its ring's poly size and lit from its own (coarse) normals. Pixel
// centres sit on the 24-unit grid; where every block touching a grid point has a vertex there,
// the pixel is within 1/255 of the CPU bytes of one of those blocks (light_vertices of the coarse
// normals, truncated as retail), and many of those bytes differ from what full-resolution normals
// would give, so the test sees the coarse lighting.
#include <cmath>
#include <map>

#include "aclight/builtin_terrain.hpp"
#include "aclight/synthetic.hpp"
#include "gpu/gl_test_support.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

TEST(GlLodTests, RingsAreLitFromTheirCoarseNormals) {
  ACLIGHT_REQUIRE_GL(ctx);
  const std::array<float, 256> table = synthetic_height_table();
  const TerrainArea area{0x50, 0x50, 11};
  auto lbs = builtin_terrain(area, table);
  ASSERT_TRUE(lbs.ok());
  const TerrainScene scene = make_terrain_scene(*lbs, table, LodMode::kRetail, 0x55, 0x55);
  ASSERT_EQ(scene.blocks.size(), 121u);
  const TerrainScene full = make_terrain_scene(*lbs, table);

  constexpr int kUnit = 6, kExtent = 11 * 192, kPx = kExtent / kUnit + 1;  // 353
  TerrainRenderSettings settings;
  settings.width = settings.height = kPx;
  settings.camera = Camera::top(-3.0f, kExtent + 3.0f, -3.0f, kExtent + 3.0f, scene.bounds.min.z,
                                scene.bounds.max.z);
  settings.model = LightingModel::preset(LightingModelKind::kRetailTerrain);
  settings.albedo = AlbedoMode::kWhite;
  AtmosphereSnapshot snap;
  snap.amb_bright = 0.3f;
  snap.amb_color_raw = Color8{120, 130, 200, 255};
  snap.sun = Vec3{0.55f, -0.35f, 0.45f};
  snap.dir_color_raw = Color8{255, 210, 160, 255};
  auto img = render_terrain(*ctx, scene, snap, settings);
  ASSERT_TRUE(img.ok()) << img.error().message;

  const FrameLighting frame = make_frame_lighting(snap.lighting(), settings.model);
  const auto bytes_of = [&](const TerrainBlock& b) {
    std::vector<Rgba8> out(b.vertex_normals.size());
    light_vertices(frame, std::span<const Vec3>(b.vertex_normals), std::span<Rgba8>(out));
    return out;
  };
  // (grid x, grid y) in 24-unit steps → the bytes of every block with a vertex there, and the
  // number of blocks whose square contains the point.
  std::map<std::pair<int, int>, std::vector<Rgba8>> at;
  std::map<std::pair<int, int>, int> touching;
  std::map<std::pair<int, int>, Rgba8> full_bytes;
  for (const TerrainBlock& b : scene.blocks) {
    const std::vector<Rgba8> c = bytes_of(b);
    const int gx0 = static_cast<int>((b.origin_x() - scene.origin_x) / 24.0f);
    const int gy0 = static_cast<int>((b.origin_y() - scene.origin_y) / 24.0f);
    for (int x = 0; x <= 8; ++x)
      for (int y = 0; y <= 8; ++y) ++touching[{gx0 + x, gy0 + y}];
    for (int x = 0; x < b.side_vertex_count; ++x)
      for (int y = 0; y < b.side_vertex_count; ++y)
        at[{gx0 + x * b.poly_size, gy0 + y * b.poly_size}].push_back(c[b.vertex_index(x, y)]);
  }
  for (const TerrainBlock& b : full.blocks) {
    const std::vector<Rgba8> c = bytes_of(b);
    const int gx0 = static_cast<int>((b.origin_x() - full.origin_x) / 24.0f);
    const int gy0 = static_cast<int>((b.origin_y() - full.origin_y) / 24.0f);
    for (int x = 0; x <= 8; ++x)
      for (int y = 0; y <= 8; ++y) full_bytes[{gx0 + x, gy0 + y}] = c[b.vertex_index(x, y)];
  }
  int checked = 0, coarse_differs = 0, skipped_edge = 0;
  for (const auto& [g, cands] : at) {
    if (static_cast<int>(cands.size()) != touching[g]) continue;  // a T-junction: skipped
    const int col = g.first * 24 / kUnit, row = kPx - 1 - g.second * 24 / kUnit;
    const std::uint8_t* p = &img->rgba[(static_cast<std::size_t>(row) * kPx + col) * 4];
    const bool outer = g.first == 0 || g.second == 0 || g.first == 88 || g.second == 88;
    if (outer && p[0] == 0 && p[1] == 0 && p[2] == 0) {
      ++skipped_edge;  // the fill rule left the scene's outer edge to the clear colour
      continue;
    }
    int best = 256;
    for (const Rgba8& c : cands) {
      best = std::min(best,
                      std::max({std::abs(p[0] - c.r), std::abs(p[1] - c.g), std::abs(p[2] - c.b)}));
    }
    EXPECT_LE(best, 1) << "grid " << g.first << "," << g.second;
    ++checked;
    const Rgba8 f = full_bytes[g];
    bool differs = true;
    for (const Rgba8& c : cands) differs = differs && !(c.r == f.r && c.g == f.g && c.b == f.b);
    coarse_differs += differs;
  }
  std::printf(
      "LOD top view: %d vertex pixels checked (%d on the outer edge skipped), %d lit "
      "differently from full resolution\n",
      checked, skipped_edge, coarse_differs);
  // At least the 12² = 144 block-corner points (every block has a vertex at its corners).
  EXPECT_GE(checked, 144);
  EXPECT_GT(coarse_differs, 100);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
