// BSP trees of all three types with every node tag (docs/assets.md "BSP trees"): the body
// layout per tag and tree type, pinned by record sizes worked out by hand, and the structural
// checks that keep a hand-built tree from being written.
#include "aclight/bsp.hpp"

#include <gtest/gtest.h>

#include "aclight/gfxobj.hpp"
#include "assets/geometry_codec.hpp"
#include "assets/spec_bytes.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

constexpr std::uint32_t kUnknownTag = 0x23232323;  // "####", the constructor default

// Pre-order: 0 BPIN(1, 4) · 1 BPIn(2) · 2 BPnn(3) · 3 BPFL · 4 BpIN(-, 5) · 5 BpnN(-, 6) ·
// 6 BPnN(7, 10) · 7 PORT(8, 9) · 8 LEAF · 9 "####" · 10 BPOL. Fields a tree type does not store
// stay at their defaults, so the tree decodes back equal.
BspTree every_tag_tree(BspTreeType type) {
  const std::uint32_t tags[11] = {kBspBPIN, kBspBPIn, kBspBPnn, kBspBPFL,    kBspBpIN, kBspBpnN,
                                  kBspBPnN, kBspPort, kBspLeaf, kUnknownTag, kBspBPOL};
  const std::int32_t pos[11] = {1, 2, 3, -1, -1, -1, 7, 8, -1, -1, -1};
  const std::int32_t neg[11] = {4, -1, -1, -1, 5, 6, 10, 9, -1, -1, -1};
  BspTree t;
  for (int i = 0; i < 11; ++i) {
    BspNode n;
    n.tag = tags[i];
    n.pos_child = pos[i];
    n.neg_child = neg[i];
    const bool leaf = n.tag == kBspLeaf;
    const bool port = n.tag == kBspPort;
    if (!leaf) n.plane = Plane{{0, 0, 1}, -static_cast<float>(i)};
    if (leaf) n.leaf_index = 42;
    if (type == BspTreeType::kDrawing && !leaf) {
      n.sphere = Sphere{{1, 2, 3}, static_cast<float>(i)};
      n.polygons = {static_cast<std::uint16_t>(i % 2)};
      if (port) n.portals = {BspPortalRef{1, 7}};
    }
    if (type == BspTreeType::kPhysics) {
      if (leaf) {
        n.solid = 1;
        n.polygons = {1};
      }
      if (!port) n.sphere = Sphere{{4, 5, 6}, 0.5f};
    }
    t.nodes.push_back(n);
  }
  return t;
}

std::vector<std::uint8_t> write(const BspTree& t, BspTreeType type) {
  detail::ByteWriter w;
  detail::write_bsp(w, t, type, 2);
  return std::move(w.bytes());
}

TEST(Bsp, EveryTagInEveryTreeType) {
  // Bytes per node, by hand (drawing internal nodes and PORT carry one polygon ref, PORT one
  // portal ref, physics leaves one polygon ref):
  //   drawing: internal 4 + 16 + 16 + 4 + 2 = 42, PORT 4 + 16 + 16 + 4 + 4 + 2 + 4 = 50, LEAF 8
  //   physics: internal 4 + 16 + 16 = 36, PORT 4 + 16 = 20, LEAF 4 + 4 + 4 + 16 + 4 + 2 = 34
  //   cell:    internal 20, PORT 20, LEAF 8
  // with nine internal nodes, one PORT and one LEAF.
  const std::pair<BspTreeType, std::size_t> cases[] = {{BspTreeType::kDrawing, 9 * 42 + 50 + 8},
                                                       {BspTreeType::kPhysics, 9 * 36 + 20 + 34},
                                                       {BspTreeType::kCell, 9 * 20 + 20 + 8}};
  for (const auto& [type, size] : cases) {
    const BspTree tree = every_tag_tree(type);
    ASSERT_TRUE(validate_bsp_tree(tree, type, 2).ok());
    const auto bytes = write(tree, type);
    EXPECT_EQ(bytes.size(), size) << static_cast<int>(type);
    detail::ByteReader r(bytes, "bsp");
    BspTree back;
    detail::read_bsp(r, type, 2, back);
    ASSERT_FALSE(r.failed()) << r.error().message;
    EXPECT_EQ(r.remaining(), 0u);
    EXPECT_EQ(back, tree) << static_cast<int>(type);
  }
}

// Pins the order inside a drawing PORT body: plane, both children, sphere, num_polys,
// num_portals, the polygon ids, then (poly_id, portal_index) pairs.
TEST(Bsp, DrawingPortLayoutHandTyped) {
  const auto bytes = test::hex(
      "54 52 4F 50 00 00 80 3F 00*8 00 00 20 C1 "  // PORT, plane x = 10
      "46 41 45 4C 01 00 00 00 "                   // pos LEAF 1
      "46 41 45 4C 00 00 00 00 "                   // neg LEAF 0
      "00*12 00 00 80 40 "                         // sphere r 4
      "02 00 00 00 01 00 00 00 "                   // 2 polys, 1 portal
      "00 00 01 00 "                               // polys 0, 1
      "01 00 03 00");                              // portal: poly 1, portal index 3
  detail::ByteReader r(bytes, "bsp");
  BspTree t;
  detail::read_bsp(r, BspTreeType::kDrawing, 2, t);
  ASSERT_FALSE(r.failed()) << r.error().message;
  ASSERT_EQ(t.nodes.size(), 3u);
  EXPECT_EQ(t.nodes[0].plane, (Plane{{1, 0, 0}, -10}));
  EXPECT_EQ(t.nodes[0].polygons, (std::vector<std::uint16_t>{0, 1}));
  EXPECT_EQ(t.nodes[0].portals, (std::vector<BspPortalRef>{{1, 3}}));
  EXPECT_EQ(t.nodes[1].leaf_index, 1);
  EXPECT_EQ(write(t, BspTreeType::kDrawing), bytes);
  // Read as a physics tree, the leaves' longer bodies swallow the next node: the first leaf's
  // poly count lands on the sphere's radius bytes (00 00 80 40, 0x40800000 refs), which the
  // bytes that remain cannot hold.
  detail::ByteReader rp(bytes, "bsp");
  BspTree tp;
  detail::read_bsp(rp, BspTreeType::kPhysics, 2, tp);
  ASSERT_TRUE(rp.failed());
  EXPECT_EQ(rp.error().code, ErrorCode::kBadCount);
}

TEST(Bsp, TagChildren) {
  EXPECT_TRUE(bsp_tag_has_pos_child(kBspBPnn));
  EXPECT_FALSE(bsp_tag_has_neg_child(kBspBPnn));
  EXPECT_FALSE(bsp_tag_has_pos_child(kBspBpnN));
  EXPECT_TRUE(bsp_tag_has_neg_child(kBspBpIN));
  EXPECT_TRUE(bsp_tag_has_pos_child(kBspPort) && bsp_tag_has_neg_child(kBspPort));
  EXPECT_FALSE(bsp_tag_has_pos_child(kBspLeaf) || bsp_tag_has_neg_child(kBspLeaf));
  EXPECT_FALSE(bsp_tag_has_pos_child(kBspBPOL) || bsp_tag_has_neg_child(kBspBPFL));
  EXPECT_FALSE(bsp_tag_has_pos_child(kUnknownTag) || bsp_tag_has_neg_child(kUnknownTag));
  // The file stores the tag's u32 little-endian: "LEAF" appears as the bytes F A E L.
  detail::ByteWriter w;
  w.u32(kBspLeaf);
  EXPECT_EQ(w.bytes(), test::hex("46 41 45 4C"));
}

BspNode inner(std::uint32_t tag, std::int32_t pos, std::int32_t neg) {
  BspNode n;
  n.tag = tag;
  n.pos_child = pos;
  n.neg_child = neg;
  return n;
}

TEST(Bsp, ValidateRejectsBadHandBuiltTrees) {
  const BspNode leaf;
  auto code = [](const BspTree& t) {
    Status s = validate_bsp_tree(t, BspTreeType::kCell, 0);
    return s.ok() ? std::string("ok") : std::string(error_code_name(s.error().code));
  };
  EXPECT_EQ(code(BspTree{}), "ok");
  EXPECT_EQ(code(BspTree{{inner(kBspBPnn, 1, -1), leaf}}), "ok");
  // A cycle: the root is its own child.
  EXPECT_EQ(code(BspTree{{inner(kBspBPnn, 0, -1)}}), error_code_name(ErrorCode::kTreeLoop));
  // Both children the same node.
  EXPECT_EQ(code(BspTree{{inner(kBspBPIN, 1, 1), leaf}}), error_code_name(ErrorCode::kTreeLoop));
  // A child index past the list, a child the tag does not announce, a missing child, an orphan.
  EXPECT_EQ(code(BspTree{{inner(kBspBPnn, 5, -1)}}), error_code_name(ErrorCode::kBadIndex));
  EXPECT_EQ(code(BspTree{{inner(kBspBPnn, 1, 2), leaf, leaf}}),
            error_code_name(ErrorCode::kBadValue));
  EXPECT_EQ(code(BspTree{{inner(kBspBPIN, 1, -1), leaf}}), error_code_name(ErrorCode::kBadIndex));
  EXPECT_EQ(code(BspTree{{leaf, leaf}}), error_code_name(ErrorCode::kBadValue));
  // Polygon refs beyond the polygon list, in a tree type that stores them.
  BspNode bpol = inner(kBspBPOL, -1, -1);
  bpol.polygons = {3};
  EXPECT_FALSE(validate_bsp_tree(BspTree{{bpol}}, BspTreeType::kDrawing, 3).ok());
  EXPECT_TRUE(validate_bsp_tree(BspTree{{bpol}}, BspTreeType::kDrawing, 4).ok());
  // A chain deeper than the limit.
  BspTree deep;
  for (std::size_t i = 0; i < kMaxBspDepth; ++i)
    deep.nodes.push_back(inner(kBspBPnn, static_cast<std::int32_t>(i + 1), -1));
  deep.nodes.push_back(leaf);
  EXPECT_EQ(code(deep), error_code_name(ErrorCode::kTreeTooDeep));
  deep.nodes.erase(deep.nodes.begin());
  for (auto& n : deep.nodes)
    if (n.pos_child > 0) --n.pos_child;
  EXPECT_EQ(code(deep), "ok");
}

TEST(BspDeathTest, EncodingACyclicTreeStops) {
  GfxObj g;
  g.drawing_bsp.nodes = {inner(kBspBPnn, 0, -1)};
  EXPECT_DEATH(encode_gfxobj(g), "reached twice");
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
