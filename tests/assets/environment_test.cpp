// Environment records and their cell structs (docs/assets.md "Environment"): the worked example
// byte for byte in both directions, the end-of-retail vector rebuilt, malformed records.
#include "aclight/environment.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "assets/spec_bytes.hpp"
#include "assets/worked_examples.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

using test::hex;
using namespace test;

BspNode leaf(std::int32_t index) {
  BspNode n;
  n.leaf_index = index;
  return n;
}

Environment worked_example_struct() {
  CellStruct c;
  const Vec3 p[6] = {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}, {10, 0, 3}, {10, 10, 3}};
  for (std::uint16_t i = 0; i < 6; ++i) c.vertices.push_back(Vertex{i, p[i], {0, 0, 1}, {{0, 0}}});
  Polygon floor;
  floor.vertex_ids = {0, 1, 2, 3};
  floor.pos_uv_indices = {0, 0, 0, 0};
  Polygon portal;
  portal.id = 1;
  portal.stippling = kStipplingNoPosUvs;
  portal.vertex_ids = {1, 2, 5, 4};
  c.polygons = {floor, portal};
  c.portals = {1};
  c.cell_bsp.nodes = {leaf(0)};
  Polygon phys;
  phys.stippling = kStipplingNoPosUvs;
  phys.pos_surface = -1;
  phys.vertex_ids = {0, 1, 2, 3};
  c.physics_polygons = {phys};
  BspNode pleaf = leaf(0);
  pleaf.solid = 1;
  pleaf.sphere = Sphere{{5, 5, 0}, test::bits_to_float(0x40E24630)};  // 7.0710678
  pleaf.polygons = {0};
  c.physics_bsp.nodes = {pleaf};
  c.has_drawing_bsp = 1;
  BspNode port;
  port.tag = kBspPort;
  port.plane = Plane{{1, 0, 0}, -10};
  port.pos_child = 1;
  port.neg_child = 2;
  port.sphere = Sphere{{5, 5, 1.5f}, 7.5f};
  port.polygons = {0};
  port.portals = {BspPortalRef{1, 0}};
  c.drawing_bsp.nodes = {port, leaf(1), leaf(0)};
  return Environment{0x0D000001, {c}};
}

TEST(Environment, WorkedExampleBothDirections) {
  const auto bytes = environment_worked_example();
  ASSERT_EQ(bytes.size(), 428u);
  auto e = decode_environment(bytes);
  ASSERT_TRUE(e.ok()) << e.error().message;
  EXPECT_EQ(*e, worked_example_struct());
  EXPECT_EQ(encode_environment(worked_example_struct()), bytes);
}

TEST(Environment, DrawingTreeFlagFollowsTree) {
  Environment e = worked_example_struct();
  e.cell_structs[0].drawing_bsp = {};
  e.cell_structs[0].has_drawing_bsp = 7;  // no tree: written as 0
  auto bytes = encode_environment(e);
  // The flag ends at 0x166 + 4 = 0x16A = 362, 2 past a multiple of 4: two pad bytes end the
  // cell struct at 364.
  ASSERT_EQ(bytes.size(), 364u);
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + 0x166, bytes.end()), hex("00*6"));
  auto back = decode_environment(bytes);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_TRUE(back->cell_structs[0].drawing_bsp.empty());
  // A kept non-zero value with a tree is written as stored.
  e = worked_example_struct();
  e.cell_structs[0].has_drawing_bsp = 7;
  bytes = encode_environment(e);
  EXPECT_EQ(bytes[0x166], 7);
  back = decode_environment(bytes);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->cell_structs[0].has_drawing_bsp, 7u);
}

// EoR 0x0D00062E (DatReaderWriter EnvironmentTests): 1 cell struct with 8 vertices (vertex 0 at
// (4, -0.6, 1.8)), 6 polygons, the first stippling 0x04, sides 0, pos_surface 0, neg_surface -1,
// vertices 0, 1, 2, 3 and the last 7, 6, 5, 4; cell BSP root BPnn with d = -1.8; 6 physics
// polygons with pos_surface -1, the first with vertices 3, 2, 1, 0; physics BSP root BPnN,
// d = 1.8, positive child a LEAF with index 0; drawing root BPIn, d = -1.8. The unquoted parts
// (other vertices, the middle polygons, the trees' other nodes) are a made-up box room.
TEST(Environment, EndOfRetail0D00062ERebuilt) {
  CellStruct c;
  for (std::uint16_t i = 0; i < 8; ++i) {
    const float x = (i & 1) ? -4.0f : 4.0f;
    const float y = (i & 2) ? 0.6f : -0.6f;
    const float z = (i & 4) ? -1.8f : 1.8f;
    c.vertices.push_back(Vertex{i, {x, y, z}, {0, 0, 1}, {}});
  }
  const std::uint16_t faces[6][4] = {{0, 1, 2, 3}, {0, 1, 5, 4}, {1, 3, 7, 5},
                                     {3, 2, 6, 7}, {2, 0, 4, 6}, {7, 6, 5, 4}};
  for (std::uint16_t i = 0; i < 6; ++i) {
    Polygon p;
    p.id = i;
    p.stippling = kStipplingNoPosUvs;
    p.vertex_ids.assign(faces[i], faces[i] + 4);
    c.polygons.push_back(p);
    Polygon q = p;
    q.pos_surface = -1;
    q.vertex_ids.assign(faces[i], faces[i] + 4);
    std::reverse(q.vertex_ids.begin(), q.vertex_ids.end());
    c.physics_polygons.push_back(q);
  }
  auto internal = [](std::uint32_t tag, float d, std::int32_t pos, std::int32_t neg) {
    BspNode n;
    n.tag = tag;
    n.plane = Plane{{0, 0, 1}, d};
    n.pos_child = pos;
    n.neg_child = neg;
    return n;
  };
  c.cell_bsp.nodes = {internal(kBspBPnn, -1.8f, 1, -1), leaf(0)};
  BspNode pl = leaf(0), nl = leaf(1);
  pl.polygons = {0, 1, 2};
  nl.polygons = {3, 4, 5};
  c.physics_bsp.nodes = {internal(kBspBPnN, 1.8f, 1, 2), pl, nl};
  c.has_drawing_bsp = 1;
  BspNode droot = internal(kBspBPIn, -1.8f, 1, -1);
  droot.polygons = {0, 1, 2, 3, 4, 5};
  c.drawing_bsp.nodes = {droot, leaf(0)};
  const Environment e{0x0D00062E, {c}};

  const auto bytes = encode_environment(e);
  // By hand: header 8, cell-struct head 16 (to 24), vertex array 8 + 8 × 28 (to 256), six
  // polygons of 12 + 8 bytes with no UV bytes (to 376), no portals and no pad; the cell tree's
  // BPnn tag at 376, its normal at 380 and d = -1.8f = 0xBFE66666 at 392.
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + 376, bytes.begin() + 380),
            hex("6E 6E 50 42"));
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + 392, bytes.begin() + 396),
            hex("66 66 E6 BF"));
  // The first vertex's position (4, -0.6, 1.8) at 24 + 8 + 4: -0.6f = 0xBF19999A.
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + 36, bytes.begin() + 48),
            hex("00 00 80 40 9A 99 19 BF 66 66 E6 3F"));
  auto back = decode_environment(bytes);
  ASSERT_TRUE(back.ok()) << back.error().message;
  ASSERT_EQ(*back, e);
  const CellStruct& b = back->cell_structs[0];
  EXPECT_EQ(b.polygons[5].vertex_ids, (std::vector<std::uint16_t>{7, 6, 5, 4}));
  EXPECT_EQ(b.physics_polygons[0].vertex_ids, (std::vector<std::uint16_t>{3, 2, 1, 0}));
  EXPECT_EQ(b.physics_bsp.nodes[0].plane.d, 1.8f);
  EXPECT_EQ(b.physics_bsp.nodes[1].tag, kBspLeaf);
  EXPECT_EQ(b.drawing_bsp.nodes[0].tag, kBspBPIn);
  EXPECT_EQ(encode_environment(*back), bytes);
}

void expect_error(const std::vector<std::uint8_t>& bytes, ErrorCode code,
                  const std::string& where) {
  auto e = decode_environment(bytes);
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error().code, code) << e.error().message;
  EXPECT_NE(e.error().message.find("environment record 0x0D000001"), std::string::npos)
      << e.error().message;
  EXPECT_NE(e.error().message.find(where), std::string::npos) << e.error().message;
}

TEST(Environment, MalformedRecords) {
  const auto good = environment_worked_example();
  for (std::size_t n = 4; n < good.size(); ++n) {
    auto e = decode_environment(std::span(good).first(n));
    ASSERT_FALSE(e.ok()) << n;
    EXPECT_NE(e.error().message.find("byte offset"), std::string::npos) << e.error().message;
  }
  auto b = good;
  b[0x124] = 2;  // portal polygon 2 of 2 polygons
  expect_error(b, ErrorCode::kBadIndex, "byte offset 292");
  b = good;
  b[0x126] = 1;  // a non-zero pad byte after the portal list
  expect_error(b, ErrorCode::kBadValue, "byte offset 294");
  b = good;
  test::put(b, 0x00C, hex("FF FF FF 0F"));  // 268 million polygons
  expect_error(b, ErrorCode::kBadCount, "byte offset 12");
  b = good;
  test::put(b, 0x004, hex("00 01 00 00"));  // 256 cell structs
  expect_error(b, ErrorCode::kBadCount, "byte offset 4");
  b = good;
  b[0x11C] = 6;  // a vertex id past the 6 vertices
  expect_error(b, ErrorCode::kBadIndex, "byte offset 284");
  b = good;
  b[0x1A8] = 2;  // drawing PORT portal ref naming polygon 2
  expect_error(b, ErrorCode::kBadIndex, "byte offset 424");
  b = good;
  b.insert(b.end(), {0, 0, 0, 0});
  expect_error(b, ErrorCode::kBadValue, "byte offset 428");
}

TEST(Environment, TriangulateWithTheCellsSurfaces) {
  const Environment e = worked_example_struct();
  // Both polygons use surface 0; with one surface the floor (2 triangles) and the portal
  // (2 triangles) are drawn; with none, both are skipped.
  TriangleMesh mesh = triangulate(e.cell_structs[0], 1);
  ASSERT_EQ(mesh.subsets.size(), 1u);
  EXPECT_EQ(mesh.subsets[0].triangle_count(), 4u);
  EXPECT_TRUE(mesh.subsets[0].wrap);  // the portal polygon has stippling 0x04
  mesh = triangulate(e.cell_structs[0], 0);
  EXPECT_TRUE(mesh.subsets.empty());
  EXPECT_EQ(mesh.skipped_faces, 2u);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
