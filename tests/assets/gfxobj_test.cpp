// GfxObj and GfxObjDegradeInfo records against the worked example and the end-of-retail vector
// of docs/assets.md "GfxObj", byte for byte in both directions, and malformed records.
#include "aclight/gfxobj.hpp"

#include <gtest/gtest.h>

#include "assets/asset_bytes.hpp"
#include "assets/spec_bytes.hpp"
#include "assets/worked_examples.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

using test::hex;
using namespace test;

Vertex vertex(std::uint16_t id, Vec3 p, Uv uv) {
  return Vertex{id, p, Vec3{0, 0, 1}, {uv}};
}

// The same object built field by field from the table's "Meaning" column.
GfxObj worked_example_struct() {
  GfxObj g;
  g.id = 0x01000001;
  g.flags = kGfxObjHasDrawing;
  g.surfaces = {0x08000001};
  g.vertices = {vertex(0, {0, 0, 0}, {0, 0}), vertex(1, {1, 0, 0}, {1, 0}),
                vertex(2, {0, 1, 0}, {0, 1})};
  g.sort_center = {0.25f, 0.25f, 0};
  Polygon p;
  p.vertex_ids = {0, 1, 2};
  p.pos_uv_indices = {0, 0, 0};
  g.polygons = {p};
  BspNode root;
  root.tag = kBspBPOL;
  root.plane = Plane{{0, 0, 1}, 0};
  root.sphere = Sphere{{0.5f, 0.5f, 0}, 0.70710677f};
  root.polygons = {0};
  g.drawing_bsp.nodes = {root};
  return g;
}

TEST(GfxObj, WorkedExampleDecodes) {
  const auto bytes = gfxobj_worked_example();
  ASSERT_EQ(bytes.size(), 205u);
  auto g = decode_gfxobj(bytes);
  ASSERT_TRUE(g.ok()) << g.error().message;
  EXPECT_EQ(*g, worked_example_struct());
  EXPECT_EQ(g->vertices[2].uvs[0], (Uv{0, 1}));
  EXPECT_EQ(g->polygons[0].neg_surface, -1);
  EXPECT_FALSE(g->degrade_id.has_value());
  EXPECT_TRUE(g->physics_bsp.empty());
  // 0x3F3504F3 is the float nearest 1/√2.
  EXPECT_EQ(test::float_bits(g->drawing_bsp.nodes[0].sphere.radius), 0x3F3504F3u);
}

TEST(GfxObj, WorkedExampleEncodes) {
  EXPECT_EQ(encode_gfxobj(worked_example_struct()), gfxobj_worked_example());
}

TEST(GfxObj, FlagsFollowContent) {
  GfxObj g = worked_example_struct();
  g.flags = 0x4 | kGfxObjHasPhysics;  // 0x4 is kept; 0x1 without a physics tree is dropped
  g.degrade_id = 0x11000005;
  auto bytes = encode_gfxobj(g);
  EXPECT_EQ(bytes[4], 0x4 | 0x2 | 0x8);
  // The degrade id is the last field: 205 + 4 bytes.
  ASSERT_EQ(bytes.size(), 209u);
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.end() - 4, bytes.end()), hex("05 00 00 11"));
  auto back = decode_gfxobj(bytes);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->degrade_id, 0x11000005u);
  EXPECT_EQ(back->flags, 0xEu);
}

// EoR 0x010005E8 (DatReaderWriter GfxObjTests): flags HasDrawing only, 1 surface 0x080001B8,
// 4 vertices, the first at (0.05, 0, -0.0759375) with normal (0, -1, 0) and one UV (1, 1),
// sort_center (0.024821, 0, 0.0127083), 1 polygon, drawing root BPOL without children listing
// polygon 0 with sphere radius 0.126001. The other three vertices are not quoted; a quad in the
// y = 0 plane is made up around the first.
TEST(GfxObj, EndOfRetail010005E8Layout) {
  GfxObj g;
  g.id = 0x010005E8;
  g.flags = kGfxObjHasDrawing;
  g.surfaces = {0x080001B8};
  for (std::uint16_t i = 0; i < 4; ++i) {
    const float x = (i == 0 || i == 3) ? 0.05f : -0.05f;
    const float z = i < 2 ? -0.0759375f : 0.0759375f;
    g.vertices.push_back(Vertex{i, {x, 0, z}, {0, -1, 0}, {{1, 1}}});
  }
  g.sort_center = {0.024821f, 0, 0.0127083f};
  Polygon quad;
  quad.vertex_ids = {0, 1, 2, 3};
  quad.pos_uv_indices = {0, 0, 0, 0};
  g.polygons = {quad};
  BspNode root;
  root.tag = kBspBPOL;
  root.plane = Plane{{0, -1, 0}, 0};
  root.sphere = Sphere{{0, 0, 0}, 0.126001f};
  root.polygons = {0};
  g.drawing_bsp.nodes = {root};

  const auto bytes = encode_gfxobj(g);
  // Offsets by hand: id 4 + flags 4 + count 1 + surface 4 = 13; vertex_type and count to 21;
  // vertex 0's id and uv count at 21, its position at 25, normal at 37, uv at 49.
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + 9, bytes.begin() + 13), hex("B8 01 00 08"));
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + 21, bytes.begin() + 25), hex("00 00 01 00"));
  // 0.05f = 0x3D4CCCCD.
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + 25, bytes.begin() + 29), hex("CD CC 4C 3D"));
  // normal y = -1.0f = 0xBF800000 at 37 + 4.
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + 41, bytes.begin() + 45), hex("00 00 80 BF"));
  // 4 vertices of 36 bytes end at 21 + 144 = 165; sort centre 12 bytes; polygon count at 177.
  EXPECT_EQ(bytes[177], 0x01);
  // Polygon: 12 + 2·4 + 4 = 24 bytes, so the BPOL tag sits at 178 + 24 = 202.
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + 202, bytes.begin() + 206),
            hex("4C 4F 50 42"));
  // tag 4 + plane 16 + sphere 16 + count 4 + 1 ref 2: the record is 202 + 42 = 244 bytes.
  EXPECT_EQ(bytes.size(), 244u);

  auto back = decode_gfxobj(bytes);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(*back, g);
  EXPECT_EQ(back->vertices[0].position, (Vec3{0.05f, 0, -0.0759375f}));
  EXPECT_EQ(back->vertices[0].uvs, (std::vector<Uv>{{1, 1}}));
  EXPECT_EQ(back->drawing_bsp.nodes.size(), 1u);
  EXPECT_EQ(back->drawing_bsp.nodes[0].sphere.radius, 0.126001f);
  EXPECT_EQ(encode_gfxobj(*back), bytes);
}

// A physics block: two physics polygons, a physics tree BPnN with two leaves, hand-typed.
// Physics leaf: index, solid, sphere, refs; physics internal: plane, children, sphere.
TEST(GfxObj, PhysicsBlockHandTyped) {
  const auto bytes =
      hex("02 00 00 01 "                                // Id 0x01000002
          "01 00 00 00 "                                // flags HasPhysics
          "00 "                                         // no surfaces
          "01 00 00 00 03 00 00 00 "                    // vertex_type 1, 3 vertices, no uvs
          "00 00 00 00 00*24 "                          // v0
          "01 00 00 00 00 00 80 3F 00*20 "              // v1 (1, 0, 0)
          "02 00 00 00 00 00 00 00 00 00 80 3F 00*16 "  // v2 (0, 1, 0)
          "02 "                                         // 2 physics polygons
          "00 00 03 04 00 00 00 00 FF FF FF FF 00 00 01 00 02 00 "  // id 0, stippling 4: no uvs
          "01 00 03 0C 02 00 00 00 FF FF FF FF 02 00 01 00 00 00 "  // sides 2, stippling 0xC: none
          "4E 6E 50 42 "                                            // BPnN
          "00 00 00 00 00 00 00 00 00 00 80 3F 00 00 00 00 "        // plane z = 0
          "46 41 45 4C 01 00 00 00 01 00 00 00 "                    // pos LEAF 1, solid 1
          "00*12 00 00 80 3F "                                      // sphere r 1
          "01 00 00 00 00 00 "                                      // refs [0]
          "46 41 45 4C 02 00 00 00 00 00 00 00 "                    // neg LEAF 2, solid 0
          "00*16 "                                                  // sphere
          "01 00 00 00 01 00 "                                      // refs [1]
          "00*12 00 00 00 40 "                                      // internal sphere (0, 0, 0) r 2
          "00 00 00 3F 00 00 00 3F 00 00 00 00");                   // sort centre
  auto g = decode_gfxobj(bytes);
  ASSERT_TRUE(g.ok()) << g.error().message;
  ASSERT_EQ(g->physics_polygons.size(), 2u);
  EXPECT_TRUE(g->physics_polygons[0].pos_uv_indices.empty());
  EXPECT_TRUE(g->physics_polygons[1].neg_uv_indices.empty());
  const auto& n = g->physics_bsp.nodes;
  ASSERT_EQ(n.size(), 3u);
  EXPECT_EQ(n[0].tag, kBspBPnN);
  EXPECT_EQ(n[0].pos_child, 1);
  EXPECT_EQ(n[0].neg_child, 2);
  EXPECT_EQ(n[0].sphere.radius, 2.0f);
  EXPECT_EQ(n[1].leaf_index, 1);
  EXPECT_EQ(n[1].solid, 1);
  EXPECT_EQ(n[1].polygons, (std::vector<std::uint16_t>{0}));
  EXPECT_EQ(n[2].polygons, (std::vector<std::uint16_t>{1}));
  EXPECT_EQ(g->sort_center, (Vec3{0.5f, 0.5f, 0}));
  EXPECT_TRUE(g->drawing_bsp.empty());
  EXPECT_EQ(encode_gfxobj(*g), bytes);
}

// The compressed u32 examples of docs/assets.md "Encodings", both directions.
TEST(GfxObj, CompressedCounts) {
  const std::pair<std::uint32_t, const char*> cases[] = {{0, "00"},
                                                         {0x7F, "7F"},
                                                         {0x80, "80 80"},
                                                         {0x3FFF, "BF FF"},
                                                         {0x4000, "C0 00 00 40"},
                                                         {0x12345678, "D2 34 78 56"}};
  for (const auto& [value, text] : cases) {
    detail::ByteWriter w;
    detail::write_compressed_u32(w, value);
    EXPECT_EQ(w.bytes(), hex(text)) << value;
    const auto b = hex(text);
    detail::ByteReader r(b, "test");
    EXPECT_EQ(detail::read_compressed_u32(r, "n"), value);
    EXPECT_FALSE(r.failed());
    EXPECT_EQ(r.remaining(), 0u);
  }
  // A value in a longer form than it needs: retail never writes one.
  for (const char* text : {"80 05", "C0 00 FF 3F"}) {  // 5 and 0x3FFF
    const auto b = hex(text);
    detail::ByteReader r(b, "test");
    detail::read_compressed_u32(r, "n");
    EXPECT_TRUE(r.failed()) << text;
    EXPECT_EQ(r.error().code, ErrorCode::kBadValue);
  }
}

void expect_error(const std::vector<std::uint8_t>& bytes, ErrorCode code,
                  const std::string& where) {
  auto g = decode_gfxobj(bytes);
  ASSERT_FALSE(g.ok());
  EXPECT_EQ(g.error().code, code) << g.error().message;
  EXPECT_NE(g.error().message.find("0x01000001"), std::string::npos) << g.error().message;
  EXPECT_NE(g.error().message.find(where), std::string::npos) << g.error().message;
}

TEST(GfxObj, EveryTruncationIsAnError) {
  const auto bytes = gfxobj_worked_example();
  for (std::size_t n = 4; n < bytes.size(); ++n) {
    auto g = decode_gfxobj(std::span(bytes).first(n));
    ASSERT_FALSE(g.ok()) << n;
    EXPECT_TRUE(g.error().code == ErrorCode::kTruncated || g.error().code == ErrorCode::kBadCount)
        << n << ": " << g.error().message;
    EXPECT_NE(g.error().message.find("gfxobj record 0x01000001"), std::string::npos);
    EXPECT_NE(g.error().message.find("byte offset"), std::string::npos);
  }
}

TEST(GfxObj, MalformedRecords) {
  auto b = gfxobj_worked_example();
  test::put(b, 0x11, hex("FF FF FF FF"));  // 4 billion vertices
  expect_error(b, ErrorCode::kBadCount, "byte offset 17");

  b = gfxobj_worked_example();
  b[0x08] = 0x7F;  // 127 surfaces need 508 bytes; 196 remain after the count
  expect_error(b, ErrorCode::kBadCount, "byte offset 8");

  b = gfxobj_worked_example();
  test::put(b, 0x0D, hex("02 00 00 00"));  // vertex_type 2
  expect_error(b, ErrorCode::kBadValue, "byte offset 13");

  b = gfxobj_worked_example();
  b[0x9E] = 3;  // third vertex id 3 of 3 vertices (vertex ids at 0x9A, the third at 0x9E = 158)
  expect_error(b, ErrorCode::kBadIndex, "byte offset 158");

  b = gfxobj_worked_example();
  b[0x96] = 1;  // pos_surface 1 with one surface (surfaces at 0x96 = 150)
  expect_error(b, ErrorCode::kBadIndex, "byte offset 150");

  b = gfxobj_worked_example();
  b[0xCB] = 1;  // BSP poly ref 1 with one polygon (the ref at 0xCB = 203)
  expect_error(b, ErrorCode::kBadIndex, "byte offset 203");

  b = gfxobj_worked_example();
  b.push_back(0);  // a byte after the record
  expect_error(b, ErrorCode::kBadValue, "byte offset 205");

  b = gfxobj_worked_example();
  test::put(b, 0x8D, hex("80"));  // a 2-byte compressed count cut short by the next byte: 0x0000
  expect_error(b, ErrorCode::kBadValue, "byte offset 141");
}

// A drawing tree 5000 BPnn nodes deep (each: tag, plane, its child, sphere, 0 refs) ends in a
// LEAF: deeper than kMaxBspDepth, an error rather than a stack overflow.
TEST(GfxObj, DeepBspIsAnError) {
  auto head = gfxobj_worked_example();
  head.resize(0xA3);  // up to the drawing tree
  std::vector<std::uint8_t> b = head;
  const int depth = 5000;
  for (int i = 0; i < depth; ++i) test::append(b, hex("6E 6E 50 42 00*16"));
  test::append(b, hex("46 41 45 4C 00 00 00 00"));
  for (int i = 0; i < depth; ++i) test::append(b, hex("00*16 00 00 00 00"));
  expect_error(b, ErrorCode::kTreeTooDeep, "deeper than 4096");

  // The same shape 100 deep is fine and re-encodes exactly.
  b = head;
  for (int i = 0; i < 100; ++i) test::append(b, hex("6E 6E 50 42 00*16"));
  test::append(b, hex("46 41 45 4C 00 00 00 00"));
  for (int i = 0; i < 100; ++i) test::append(b, hex("00*16 00 00 00 00"));
  auto g = decode_gfxobj(b);
  ASSERT_TRUE(g.ok()) << g.error().message;
  EXPECT_EQ(g->drawing_bsp.nodes.size(), 101u);
  EXPECT_EQ(encode_gfxobj(*g), b);
}

TEST(GfxObjDegradeInfo, RoundTripByHand) {
  // Id 0x11000001, 2 levels: (0x01000010, mode 1, 0, 10, 25) and (0x01000011, mode 1, 20, 50,
  // 1000); 10 = 0x41200000, 25 = 0x41C80000, 20 = 0x41A00000, 50 = 0x42480000,
  // 1000 = 0x447A0000.
  const auto bytes =
      hex("01 00 00 11 02 00 00 00 "
          "10 00 00 01 01 00 00 00 00 00 00 00 00 00 20 41 00 00 C8 41 "
          "11 00 00 01 01 00 00 00 00 00 A0 41 00 00 48 42 00 00 7A 44");
  auto d = decode_gfxobj_degrade(bytes);
  ASSERT_TRUE(d.ok()) << d.error().message;
  ASSERT_EQ(d->degrades.size(), 2u);
  EXPECT_EQ(d->degrades[1], (GfxObjDegrade{0x01000011, 1, 20, 50, 1000}));
  EXPECT_EQ(encode_gfxobj_degrade(*d), bytes);
  auto truncated = decode_gfxobj_degrade(std::span(bytes).first(30));
  ASSERT_FALSE(truncated.ok());
  EXPECT_EQ(truncated.error().code, ErrorCode::kBadCount);
  EXPECT_NE(truncated.error().message.find("0x11000001"), std::string::npos);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
