// Polygons to triangles (docs/assets.md "Polygons and triangles"): fan order, the three sides
// types, the UV index rules, counter-clockwise front faces, texture addressing and skipped faces.
#include <gtest/gtest.h>

#include "aclight/gfxobj.hpp"
#include "aclight/polygon.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

// A unit square in z = 0, corners counter-clockwise seen from +z, vertex i with UV sets
// (i, 0) and (i, 10) and normal (0, 0, 1).
std::vector<Vertex> square() {
  const Vec3 p[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  std::vector<Vertex> v;
  for (std::uint16_t i = 0; i < 4; ++i) {
    const float f = i;
    v.push_back(Vertex{i, p[i], {0, 0, 1}, {{f, 0}, {f, 10}}});
  }
  return v;
}

Polygon quad(std::int32_t sides) {
  Polygon p;
  p.sides_type = sides;
  p.pos_surface = 0;
  p.neg_surface = 1;
  p.vertex_ids = {0, 1, 2, 3};
  p.pos_uv_indices = {0, 0, 0, 0};
  if (sides == kSidesBoth) p.neg_uv_indices = {1, 1, 1, 1};
  return p;
}

// The x coordinate of the UV set-0 value at each emitted corner is the vertex index, so
// reading them back gives the corner order.
std::vector<int> corners(const SurfaceTriangles& s) {
  std::vector<int> out;
  for (std::size_t i = 0; i < s.positions.size(); ++i) {
    const Vec3& p = s.positions[i];
    out.push_back(p.x == 0 ? (p.y == 0 ? 0 : 3) : (p.y == 0 ? 1 : 2));
  }
  return out;
}

TEST(Triangulate, FanFrontFace) {
  const auto v = square();
  const std::vector<Polygon> polys = {quad(kSidesSingle)};
  const TriangleMesh mesh = triangulate(v, polys, 1);
  ASSERT_EQ(mesh.subsets.size(), 1u);
  const SurfaceTriangles& s = mesh.subsets[0];
  EXPECT_EQ(s.surface_index, 0);
  // Triangle t uses corners (0, t+1, t+2).
  EXPECT_EQ(corners(s), (std::vector<int>{0, 1, 2, 0, 2, 3}));
  for (const Vec3& n : s.normals) EXPECT_EQ(n, (Vec3{0, 0, 1}));
  EXPECT_EQ(s.uvs[1], (Uv{1, 0}));
  EXPECT_FALSE(s.wrap);
  EXPECT_EQ(mesh.skipped_faces, 0u);
}

// Front faces are counter-clockwise seen from the side the polygon faces: for each triangle,
// (b − a) × (c − a) points along +z, as the vertex normals and make_plane say.
TEST(Triangulate, FrontFacesAreCounterClockwise) {
  const auto v = square();
  const std::vector<Polygon> polys = {quad(kSidesSame)};
  const TriangleMesh mesh = triangulate(v, polys, 1);
  const SurfaceTriangles& s = mesh.subsets[0];
  ASSERT_EQ(s.triangle_count(), 4u);
  for (std::size_t t = 0; t < 4; ++t) {
    const Vec3 a = s.positions[3 * t], b = s.positions[3 * t + 1], c = s.positions[3 * t + 2];
    const float cross_z = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    // The front (t < 2) winds along its normal +z; the back face (t >= 2) along its −z.
    EXPECT_EQ(cross_z > 0, s.normals[3 * t].z > 0) << t;
  }
  const Plane plane = polygon_plane(v, polys[0]);
  EXPECT_EQ(plane.n, (Vec3{0, 0, 1}));
  EXPECT_EQ(plane.d, 0.0f);
}

TEST(Triangulate, SidesTypeSameAddsReversedBackFace) {
  const auto v = square();
  const std::vector<Polygon> polys = {quad(kSidesSame)};  // neg_surface 1 is ignored
  const TriangleMesh mesh = triangulate(v, polys, 2);
  ASSERT_EQ(mesh.subsets.size(), 1u);
  const SurfaceTriangles& s = mesh.subsets[0];
  // Back face: corners (0, t+2, t+1), same surface and UVs, negated normals.
  EXPECT_EQ(corners(s), (std::vector<int>{0, 1, 2, 0, 2, 3, 0, 2, 1, 0, 3, 2}));
  EXPECT_EQ(s.normals[6], (Vec3{-0.0f, -0.0f, -1}));
  EXPECT_EQ(s.uvs[7], (Uv{2, 0}));
}

TEST(Triangulate, SidesTypeBothUsesNegSurfaceAndUvs) {
  const auto v = square();
  const std::vector<Polygon> polys = {quad(kSidesBoth)};
  TriangleMesh mesh = triangulate(v, polys, 2);
  ASSERT_EQ(mesh.subsets.size(), 2u);
  const SurfaceTriangles& back = mesh.subsets[1];
  EXPECT_EQ(back.surface_index, 1);
  EXPECT_EQ(corners(back), (std::vector<int>{0, 2, 1, 0, 3, 2}));  // reversed (default)
  EXPECT_EQ(back.uvs[1], (Uv{2, 10}));                             // neg UV index 1
  EXPECT_EQ(back.normals[0], (Vec3{-0.0f, -0.0f, -1}));
  // The decompile's literal reading: the back face keeps the front's corner order.
  mesh = triangulate(v, polys, 2, TriangulateOptions{false});
  EXPECT_EQ(corners(mesh.subsets[1]), (std::vector<int>{0, 1, 2, 0, 2, 3}));
  // NO_NEG_UVS: UV set 0 at every back corner.
  std::vector<Polygon> no_neg = polys;
  no_neg[0].stippling = kStipplingNoNegUvs;
  no_neg[0].neg_uv_indices.clear();
  mesh = triangulate(v, no_neg, 2);
  EXPECT_EQ(mesh.subsets[1].uvs[1], (Uv{2, 0}));
  // sides_type 3 behaves like 0.
  mesh = triangulate(v, std::vector<Polygon>{quad(3)}, 2);
  ASSERT_EQ(mesh.subsets.size(), 1u);
  EXPECT_EQ(mesh.subsets[0].triangle_count(), 2u);
}

TEST(Triangulate, UvIndexRules) {
  auto v = square();
  Polygon p = quad(kSidesSingle);
  p.pos_uv_indices = {1, 0, 5, 1};  // 5 is past the two UV sets
  v[3].uvs.clear();                 // vertex 3 has none at all
  TriangleMesh mesh = triangulate(v, std::vector<Polygon>{p}, 1);
  const auto& uvs = mesh.subsets[0].uvs;  // corners 0 1 2 0 2 3
  EXPECT_EQ(uvs[0], (Uv{0, 10}));
  EXPECT_EQ(uvs[1], (Uv{1, 0}));
  EXPECT_EQ(uvs[2], (Uv{0, 0}));  // index 5: (0, 0)
  EXPECT_EQ(uvs[5], (Uv{0, 0}));  // no UV sets: (0, 0)
  // NO_POS_UVS: UV set 0 everywhere, and stippling != 0 makes the subset WRAP.
  p.stippling = kStipplingNoPosUvs;
  p.pos_uv_indices.clear();
  mesh = triangulate(square(), std::vector<Polygon>{p}, 1);
  EXPECT_EQ(mesh.subsets[0].uvs[2], (Uv{2, 0}));
  EXPECT_TRUE(mesh.subsets[0].wrap);
}

TEST(Triangulate, SkippedAndDegenerateFaces) {
  const auto v = square();
  Polygon none = quad(kSidesSingle);
  none.pos_surface = -1;
  Polygon out_of_range = quad(kSidesSingle);
  out_of_range.pos_surface = 4;
  Polygon bad_vertex = quad(kSidesSingle);
  bad_vertex.vertex_ids[2] = 9;
  Polygon line = quad(kSidesSingle);
  line.vertex_ids = {0, 1};
  line.pos_uv_indices = {0, 0};
  const TriangleMesh mesh =
      triangulate(v, std::vector<Polygon>{none, out_of_range, bad_vertex, line}, 2);
  EXPECT_TRUE(mesh.subsets.empty());
  EXPECT_EQ(mesh.skipped_faces, 3u);
  EXPECT_EQ(polygon_plane(v, line), Plane{});
}

// The GfxObj overload over the drawing polygons and surfaces; a pentagon fans into 3 triangles.
TEST(Triangulate, GfxObjPentagon) {
  GfxObj g;
  g.surfaces = {0x08000001, 0x08000002};
  for (std::uint16_t i = 0; i < 5; ++i)
    g.vertices.push_back(Vertex{i, {static_cast<float>(i), static_cast<float>(i * i), 0}, {}, {}});
  Polygon p;
  p.pos_surface = 1;
  p.stippling = kStipplingNoPosUvs;
  p.vertex_ids = {0, 1, 2, 3, 4};
  g.polygons = {p};
  const TriangleMesh mesh = triangulate(g);
  ASSERT_EQ(mesh.subsets.size(), 1u);
  EXPECT_EQ(mesh.subsets[0].surface_index, 1);
  ASSERT_EQ(mesh.subsets[0].triangle_count(), 3u);
  // Triangle 2 is corners (0, 3, 4): positions (0, 0), (3, 9), (4, 16).
  EXPECT_EQ(mesh.subsets[0].positions[6], (Vec3{0, 0, 0}));
  EXPECT_EQ(mesh.subsets[0].positions[7], (Vec3{3, 9, 0}));
  EXPECT_EQ(mesh.subsets[0].positions[8], (Vec3{4, 16, 0}));
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
