// Rendered images against the CPU reference (issue 5): a multi-block terrain seen from the top
// matches the CPU evaluation at vertex-coincident pixels within 1/255 and, following image-test
// practice, within 5/255 for all but 0.1 % of the interior pixels; and level ground at noon is
// the retail truncated noon colour in every pixel.
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "aclight/builtin_terrain.hpp"
#include "aclight/load_region.hpp"
#include "aclight/synthetic.hpp"
#include "gpu/gl_test_support.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

AtmosphereSnapshot low_sun_snapshot() {
  // A low, coloured sun so that slopes differ strongly in colour.
  AtmosphereSnapshot s;
  s.amb_bright = 0.35f;
  s.amb_color_raw = Color8{120, 130, 200, 255};
  s.sun = Vec3{0.55f, -0.35f, 0.45f};
  s.dir_color_raw = Color8{255, 210, 160, 255};
  s.fog = FogState{true, 0.0f, 400.0f, Color8{40, 60, 90, 255}};  // not drawn in top views
  return s;
}

struct Sample {
  std::uint8_t rgb[3];
};

Sample pixel(const RgbaImage& img, int col, int row_from_top) {
  const std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(row_from_top) * img.width + col) * 4];
  return Sample{{p[0], p[1], p[2]}};
}

int max_channel_diff(const Sample& a, const double b[3]) {
  int m = 0;
  for (int c = 0; c < 3; ++c) {
    m = std::max(m, std::abs(static_cast<int>(a.rgb[c]) - static_cast<int>(std::lround(b[c]))));
  }
  return m;
}

TEST(GlRenderTests, MultiBlockTopViewMatchesCpu) {
  ACLIGHT_REQUIRE_GL(ctx);
  const std::array<float, 256> table = synthetic_height_table();
  const TerrainArea area{0xA9, 0xB4, 3};
  auto blocks = builtin_terrain(area, table);
  ASSERT_TRUE(blocks.ok()) << blocks.error().message;
  const TerrainScene scene = make_terrain_scene(*blocks, table);
  ASSERT_EQ(scene.blocks.size(), 9u);

  // Pixel centres on the vertices: 8 pixels per 24-unit cell, the view extended by half a pixel
  // (1.5 units) on every side, 3·64 + 1 = 193 pixels. Pixel (c, r) counted from the bottom has
  // its centre at scene (3c, 3r).
  constexpr int kPx = 193;
  constexpr float kUnit = 3.0f;
  const float ext = 576.0f;
  TerrainRenderSettings settings;
  settings.width = settings.height = kPx;
  settings.camera =
      Camera::top(-1.5f, ext + 1.5f, -1.5f, ext + 1.5f, scene.bounds.min.z, scene.bounds.max.z);
  settings.model = LightingModel::preset(LightingModelKind::kRetailTerrain);
  settings.albedo = AlbedoMode::kWhite;
  settings.sky = SkyMode::kNone;
  const AtmosphereSnapshot snap = low_sun_snapshot();
  auto img = render_terrain(*ctx, scene, snap, settings);
  ASSERT_TRUE(img.ok()) << img.error().message;

  // CPU: each block's vertex colours, light_vertices then retail truncation to bytes.
  const FrameLighting frame = make_frame_lighting(snap.lighting(), settings.model);
  std::vector<std::vector<Rgba8>> bytes;
  for (const TerrainBlock& b : scene.blocks) {
    std::vector<Rgba8> out(b.vertex_normals.size());
    light_vertices(frame, std::span<const Vec3>(b.vertex_normals), std::span<Rgba8>(out));
    bytes.push_back(std::move(out));
  }
  // The lighting must actually vary, or the comparison proves little.
  int distinct_r = 0;
  {
    std::vector<bool> seen(256);
    for (const auto& v : bytes)
      for (const Rgba8& c : v) {
        if (!seen[c.r]) ++distinct_r;
        seen[c.r] = true;
      }
  }
  EXPECT_GT(distinct_r, 20);

  // 1. Vertex-coincident pixels: within 1/255 of one of the blocks that have a vertex there
  // (a vertex on a block edge exists once per block, each with its own normal).
  int checked = 0, boundary_skipped = 0, seam_vertices = 0;
  for (int gx = 0; gx <= 24; ++gx) {
    for (int gy = 0; gy <= 24; ++gy) {
      std::vector<Rgba8> candidates;
      for (std::size_t k = 0; k < scene.blocks.size(); ++k) {
        const TerrainBlock& b = scene.blocks[k];
        const int bx = static_cast<int>((b.origin_x() - scene.origin_x) / 192.0f);
        const int by = static_cast<int>((b.origin_y() - scene.origin_y) / 192.0f);
        const int x = gx - 8 * bx, y = gy - 8 * by;
        if (x >= 0 && x <= 8 && y >= 0 && y <= 8)
          candidates.push_back(bytes[k][b.vertex_index(x, y)]);
      }
      ASSERT_FALSE(candidates.empty());
      if (candidates.size() > 1) ++seam_vertices;
      const int col = gx * 8, row = kPx - 1 - gy * 8;
      const Sample s = pixel(*img, col, row);
      const bool outer = gx == 0 || gy == 0 || gx == 24 || gy == 24;
      if (outer && s.rgb[0] == 0 && s.rgb[1] == 0 && s.rgb[2] == 0) {
        ++boundary_skipped;  // the pixel centre is on the terrain's outer edge: the fill rule
        continue;            // may leave it to the clear colour (black)
      }
      int best = 256;
      for (const Rgba8& c : candidates) {
        const double v[3] = {double(c.r), double(c.g), double(c.b)};
        best = std::min(best, max_channel_diff(s, v));
      }
      EXPECT_LE(best, 1) << "vertex (" << gx << ", " << gy << ")";
      ++checked;
    }
  }
  EXPECT_GE(checked, 23 * 23);
  EXPECT_GT(seam_vertices, 0);

  // 2. Every interior pixel: the CPU interpolation of the vertex bytes over the triangle that
  // contains the pixel centre (any of them when it lies on an edge), converted as the framebuffer
  // does (round to nearest).
  long beyond = 0, total = 0;
  int worst = 0;
  for (int r = 1; r < kPx - 1; ++r) {
    for (int c = 1; c < kPx - 1; ++c) {
      const double X = kUnit * c, Y = kUnit * r;
      int best = 256;
      for (std::size_t k = 0; k < scene.blocks.size(); ++k) {
        const TerrainBlock& b = scene.blocks[k];
        const double lx = X - (b.origin_x() - scene.origin_x),
                     ly = Y - (b.origin_y() - scene.origin_y);
        if (lx < 0 || ly < 0 || lx > 192 || ly > 192) continue;
        for (std::size_t t = 0; t < b.triangles.size(); ++t) {
          const auto& tri = b.triangles[t];
          const Vec3 A = b.positions[tri[0]], B = b.positions[tri[1]], C = b.positions[tri[2]];
          if (std::max({A.x, B.x, C.x}) < lx || std::min({A.x, B.x, C.x}) > lx) continue;
          if (std::max({A.y, B.y, C.y}) < ly || std::min({A.y, B.y, C.y}) > ly) continue;
          const double det = (B.y - C.y) * (A.x - C.x) + (C.x - B.x) * (A.y - C.y);
          const double w0 = ((B.y - C.y) * (lx - C.x) + (C.x - B.x) * (ly - C.y)) / det;
          const double w1 = ((C.y - A.y) * (lx - C.x) + (A.x - C.x) * (ly - C.y)) / det;
          const double w2 = 1.0 - w0 - w1;
          if (w0 < -1e-9 || w1 < -1e-9 || w2 < -1e-9) continue;
          const Rgba8 a = bytes[k][tri[0]], bb = bytes[k][tri[1]], cc = bytes[k][tri[2]];
          const double v[3] = {w0 * a.r + w1 * bb.r + w2 * cc.r, w0 * a.g + w1 * bb.g + w2 * cc.g,
                               w0 * a.b + w1 * bb.b + w2 * cc.b};
          best = std::min(best, max_channel_diff(pixel(*img, c, kPx - 1 - r), v));
        }
      }
      ASSERT_LT(best, 256) << "no triangle covers pixel " << c << "," << r;
      worst = std::max(worst, best);
      if (best > 5) ++beyond;
      ++total;
    }
  }
  std::printf(
      "interior pixels: %ld, beyond 5/255: %ld, worst %d/255; vertices checked %d, boundary "
      "skipped %d\n",
      total, beyond, worst, checked, boundary_skipped);
  EXPECT_LE(static_cast<double>(beyond), 0.001 * static_cast<double>(total));
}

TEST(GlRenderTests, FlatGroundAtNoonIsTheTruncatedNoonColour) {
  ACLIGHT_REQUIRE_GL(ctx);
  const Region& region = builtin_region();
  Moment m;
  m.t = 0.5f;
  m.group = 0;
  auto snap = snapshot_at(region, m);
  ASSERT_TRUE(snap.ok()) << snap.error().message;
  auto blocks = flat_terrain(TerrainArea{0x20, 0x30, 2});
  ASSERT_TRUE(blocks.ok());
  const auto table = terrain_height_table(region);
  const TerrainScene scene = make_terrain_scene(*blocks, table);
  TerrainRenderSettings settings;
  settings.width = 256;
  settings.height = 200;  // not square: the top view still fits the terrain edge to edge
  settings.camera = Camera::top(scene);
  settings.model = LightingModel::preset(LightingModelKind::kRetailTerrain);
  settings.albedo = AlbedoMode::kWhite;
  auto img = render_terrain(*ctx, scene, *snap, settings);
  ASSERT_TRUE(img.ok()) << img.error().message;
  const Rgba8 want =
      to_rgba8(light_vertex(make_frame_lighting(snap->lighting(), settings.model), Vec3{0, 0, 1}));
  long bad = 0;
  for (std::size_t i = 0; i < img->rgba.size(); i += 4) {
    if (img->rgba[i] != want.r || img->rgba[i + 1] != want.g || img->rgba[i + 2] != want.b) ++bad;
  }
  EXPECT_EQ(bad, 0) << "want " << int(want.r) << "," << int(want.g) << "," << int(want.b)
                    << " got first " << int(img->rgba[0]) << "," << int(img->rgba[1]) << ","
                    << int(img->rgba[2]);
}

TEST(GlRenderTests, EveryPresetRendersAPerspectiveView) {
  ACLIGHT_REQUIRE_GL(ctx);
  const std::array<float, 256> table = synthetic_height_table();
  auto blocks = builtin_terrain(TerrainArea{0xA9, 0xB4, 2}, table);
  ASSERT_TRUE(blocks.ok());
  const TerrainScene scene = make_terrain_scene(*blocks, table);
  auto renderer = TerrainRenderer::create(*ctx, scene, 160, 90);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  for (std::string_view name : lighting_model_names()) {
    TerrainRenderSettings s;
    s.width = 160;
    s.height = 90;
    s.camera = Camera::perspective_view(scene, 160.0f / 90.0f);
    s.model = *LightingModel::from_name(name);
    AtmosphereSnapshot snap = low_sun_snapshot();
    snap.fog.max = 3000.0f;  // a clear day: the terrain shows through the fog
    Status st = (*renderer)->draw(snap, s);
    ASSERT_TRUE(st.ok()) << name << ": " << st.error().message;
    const RgbaImage img = (*renderer)->read_image();
    // The bottom row sees terrain, the top row sky: they differ.
    const Sample top = pixel(img, 80, 0), bottom = pixel(img, 80, 89);
    EXPECT_NE(std::make_tuple(top.rgb[0], top.rgb[1], top.rgb[2]),
              std::make_tuple(bottom.rgb[0], bottom.rgb[1], bottom.rgb[2]))
        << name;
  }
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
