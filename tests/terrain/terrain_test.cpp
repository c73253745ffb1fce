// Terrain geometry (CLandBlockStruct::generate, CLandBlockStruct::calc_lighting, docs/terrain.md).
// Expected numbers come from the documented test vectors and from
// tests/terrain/terrain_reference.py, an independent Python evaluation written from the documented
// behaviour (doubles as x87, struct-packed float32 at each storage point). Float bit patterns are
// written next to the decimals so a one-ulp change fails.
#include "aclight/terrain.hpp"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstdint>

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

// H[i] = 2·i, exact in float; every case below uses it.
std::array<float, 256> table_2i() {
  std::array<float, 256> t{};
  for (int i = 0; i < 256; ++i) t[i] = static_cast<float>(2 * i);
  return t;
}

Landblock make_block(int bx, int by, int (*height)(int x, int y)) {
  Landblock b;
  b.id = landblock_id(bx, by);
  for (int x = 0; x < 9; ++x)
    for (int y = 0; y < 9; ++y)
      b.height[Landblock::index(x, y)] = static_cast<std::uint8_t>(height(x, y));
  return b;
}

std::uint32_t bits(float f) {
  return std::bit_cast<std::uint32_t>(f);
}

void expect_bits(Vec3 v, std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  EXPECT_EQ(bits(v.x), x) << v.x;
  EXPECT_EQ(bits(v.y), y) << v.y;
  EXPECT_EQ(bits(v.z), z) << v.z;
}

TEST(SplitHashTests, SpecVectors) {
  // CLandBlockStruct::ConstructPolygons (docs/terrain.md) (also reproduced by
  // terrain_reference.py).
  EXPECT_EQ(split_hash(0, 0), 0xAE6470DBu);
  EXPECT_EQ(split_hash(1, 0), 0x6C488D1Eu);
  EXPECT_EQ(split_hash(0, 1), 0x1A7F3662u);
  EXPECT_EQ(split_hash(1, 1), 0xE52E12D8u);
  EXPECT_EQ(split_hash(1000, 1000), 0x7540A0ABu);
  EXPECT_EQ(split_hash(1355, 1445), 0x7EBDEBD4u);
  EXPECT_TRUE(sw_to_ne_cut(0, 0));
  EXPECT_FALSE(sw_to_ne_cut(1, 0));
  EXPECT_FALSE(sw_to_ne_cut(0, 1));
  EXPECT_TRUE(sw_to_ne_cut(1, 1));
  EXPECT_FALSE(sw_to_ne_cut(1000, 1000));
  EXPECT_FALSE(sw_to_ne_cut(1355, 1445));
}

TEST(TerrainTests, TrianglesFollowTheGlobalCut) {
  // Block 0x0000 cell (0,0) is cut = 1: (SW, SE, NE), (SW, NE, NW) = (0, 9, 10), (0, 10, 1).
  // Cell (1,0) (gx = 1, gy = 0) is cut = 0: (SW, SE, NW), (NE, NW, SE) = (9, 18, 10), (19, 10, 18).
  // Cell (1,0) is cell index c = j + i·8 = 8, triangles 16 and 17.
  const auto table = table_2i();
  Landblock b = make_block(0, 0, [](int, int) { return 0; });
  const TerrainBlock t = build_terrain_block(b, table);
  ASSERT_EQ(t.triangles.size(), 128u);
  EXPECT_EQ(t.sw_to_ne_cut[0], 1);
  EXPECT_EQ(t.triangles[0], (std::array<std::uint16_t, 3>{0, 9, 10}));
  EXPECT_EQ(t.triangles[1], (std::array<std::uint16_t, 3>{0, 10, 1}));
  EXPECT_EQ(t.sw_to_ne_cut[8], 0);
  EXPECT_EQ(t.triangles[16], (std::array<std::uint16_t, 3>{9, 18, 10}));
  EXPECT_EQ(t.triangles[17], (std::array<std::uint16_t, 3>{19, 10, 18}));
  // The hash runs on global cells: block (0xA9, 0xB4) column x = 3 has cuts 1,1,0,0,0,0,1,1
  // (terrain_reference.py), gx = 0xA9·8 + 3 = 1355, gy = 0xB4·8 + j = 1440 + j.
  Landblock r = make_block(0xA9, 0xB4, [](int, int) { return 0; });
  const TerrainBlock tr = build_terrain_block(r, table);
  const int expect[8] = {1, 1, 0, 0, 0, 0, 1, 1};
  for (int j = 0; j < 8; ++j) EXPECT_EQ(tr.sw_to_ne_cut[j + 3 * 8], expect[j]) << j;
  EXPECT_EQ(tr.sw_to_ne_cut[5 + 3 * 8], sw_to_ne_cut(1355, 1445) ? 1 : 0);
}

TEST(TerrainTests, FlatBlock) {
  // By hand: every cross product is (0, 0, 576) → N = (0, 0, 1), d = -(3z)/3 = -z; every vertex
  // sum is (0, 0, k) → normal (0, 0, 1). Positions are (24x, 24y, H[h]).
  const auto table = table_2i();
  Landblock b = make_block(3, 7, [](int, int) { return 17; });
  const TerrainBlock t = build_terrain_block(b, table);
  ASSERT_EQ(t.positions.size(), 81u);
  EXPECT_EQ(t.positions[t.vertex_index(5, 2)], (Vec3{120.0f, 48.0f, 34.0f}));
  EXPECT_EQ(t.origin_x(), 576.0f);
  EXPECT_EQ(t.origin_y(), 1344.0f);
  for (const Plane& p : t.planes) {
    EXPECT_EQ(p.n, (Vec3{0.0f, 0.0f, 1.0f}));
    EXPECT_EQ(p.d, -34.0f);
  }
  for (const Vec3& n : t.vertex_normals) EXPECT_EQ(n, (Vec3{0.0f, 0.0f, 1.0f}));
}

TEST(TerrainTests, TiltedPlane) {
  // Height index 3x + y → z = 6x + 2y: the plane's unit normal is (-1/4, -1/12, 1)/|·|
  // = (-0.2417468..., -0.0805822..., 0.9669875...). make_plane's storage points give the bits
  // below for triangles 0 and 1 (terrain_reference.py); d differs between them only by the
  // rounding of -(Σ N·v)/3 (≈ -1.39e-7 and -2.78e-7 instead of 0).
  const auto table = table_2i();
  Landblock b = make_block(0x12, 0x34, [](int x, int y) { return 3 * x + y; });
  const TerrainBlock t = build_terrain_block(b, table);
  expect_bits(t.planes[0].n, 0xBE778C7Fu, 0xBDA50855u, 0x3F778C80u);
  EXPECT_EQ(bits(t.planes[0].d), 0xB4155555u);
  expect_bits(t.planes[1].n, 0xBE778C7Fu, 0xBDA50855u, 0x3F778C80u);
  EXPECT_EQ(bits(t.planes[1].d), 0xB4955555u);
  // Re-normalising the float sums moves each component down one ulp, at every vertex, corners
  // (one or two triangles) and interior (six) alike.
  for (int v : {0, 8, 40, 72, 80}) {
    SCOPED_TRACE(v);
    expect_bits(t.vertex_normals[v], 0xBE778C7Eu, 0xBDA50854u, 0x3F778C7Fu);
  }
}

TEST(TerrainTests, Ridge) {
  // Ridge along x = 4: height index 10·(4 - |x - 4|), block (0xA9, 0xB4). The flanks have
  // normal (∓20, 0, 24)/|·| = (∓0.6401844, 0, 0.7682213). On the crest the sum depends on how
  // many triangles of each flank touch the vertex, which the split hash decides: (4,4) cancels
  // exactly, (4,0) and (4,8) lean to opposite sides (terrain_reference.py).
  const auto table = table_2i();
  Landblock b =
      make_block(0xA9, 0xB4, [](int x, int) { return 10 * (4 - (x > 4 ? x - 4 : 4 - x)); });
  const TerrainBlock t = build_terrain_block(b, table);
  expect_bits(t.vertex_normals[t.vertex_index(4, 4)], 0x00000000u, 0x00000000u, 0x3F800000u);
  expect_bits(t.vertex_normals[t.vertex_index(3, 4)], 0xBF23E320u, 0x00000000u, 0x3F44AA26u);
  expect_bits(t.vertex_normals[t.vertex_index(5, 4)], 0x3F23E320u, 0x00000000u, 0x3F44AA26u);
  expect_bits(t.vertex_normals[t.vertex_index(4, 0)], 0x3E89089Fu, 0x00000000u, 0x3F76A91Cu);
  expect_bits(t.vertex_normals[t.vertex_index(4, 8)], 0xBE89089Fu, 0x00000000u, 0x3F76A91Cu);
  expect_bits(t.vertex_normals[t.vertex_index(0, 0)], 0xBF23E320u, 0x00000000u, 0x3F44AA26u);
}

TEST(TerrainTests, ReusedStorageBuildsTheSameBlock) {
  // build_terrain_block(out, ...) overwrites every field: a full-resolution ridge built into the
  // storage of a coarse block with TransAdjust, and that into the ridge's, match fresh builds.
  const auto table = table_2i();
  const Landblock ridge =
      make_block(0xA9, 0xB4, [](int x, int) { return 10 * (4 - (x > 4 ? x - 4 : 4 - x)); });
  const Landblock bowl = make_block(0x12, 0x34, [](int x, int y) { return (x - 4) * (x - 4) + y; });
  auto same = [](const TerrainBlock& a, const TerrainBlock& b) {
    EXPECT_EQ(a.block_id, b.block_id);
    EXPECT_EQ(a.poly_size, b.poly_size);
    EXPECT_EQ(a.side_vertex_count, b.side_vertex_count);
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_EQ(a.terrain_type, b.terrain_type);
    EXPECT_EQ(a.sw_to_ne_cut, b.sw_to_ne_cut);
    EXPECT_EQ(a.triangles, b.triangles);
    ASSERT_EQ(a.planes.size(), b.planes.size());
    for (std::size_t p = 0; p < a.planes.size(); ++p) {
      EXPECT_EQ(a.planes[p].n, b.planes[p].n);
      EXPECT_EQ(bits(a.planes[p].d), bits(b.planes[p].d));
    }
    EXPECT_EQ(a.vertex_normals, b.vertex_normals);
  };
  TerrainBlock reused;
  build_terrain_block(reused, ridge, table);
  same(reused, build_terrain_block(ridge, table));
  build_terrain_block(reused, bowl, table, 2, BlockDirection::kNorth);
  same(reused, build_terrain_block(bowl, table, 2, BlockDirection::kNorth));
  build_terrain_block(reused, ridge, table);
  same(reused, build_terrain_block(ridge, table));
  expect_bits(reused.vertex_normals[reused.vertex_index(3, 4)], 0xBF23E320u, 0x00000000u,
              0x3F44AA26u);
}

TEST(TerrainTests, BlockEdgesSeeOnlyTheirOwnSide) {
  // Block (0x20, 0x30) is flat at index 50; its east neighbour (0x21, 0x30) rises eastward with
  // index 50 + 5x (slope 10/24). The shared edge has the same positions in world space, but the
  // west block's edge normal is straight up while the east block's is its slope's normal
  // (-10, 0, 24)/26 = (-0.3846154, 0, 0.9230769) (terrain_reference.py).
  const auto table = table_2i();
  const TerrainBlock w =
      build_terrain_block(make_block(0x20, 0x30, [](int, int) { return 50; }), table);
  const TerrainBlock e =
      build_terrain_block(make_block(0x21, 0x30, [](int x, int) { return 50 + 5 * x; }), table);
  EXPECT_EQ(w.origin_x() + w.positions[w.vertex_index(8, 4)].x,
            e.origin_x() + e.positions[e.vertex_index(0, 4)].x);
  EXPECT_EQ(w.positions[w.vertex_index(8, 4)].z, e.positions[e.vertex_index(0, 4)].z);
  expect_bits(w.vertex_normals[w.vertex_index(8, 4)], 0x00000000u, 0x00000000u, 0x3F800000u);
  expect_bits(e.vertex_normals[e.vertex_index(0, 4)], 0xBEC4EC4Fu, 0x00000000u, 0x3F6C4EC5u);
  expect_bits(e.vertex_normals[e.vertex_index(0, 0)], 0xBEC4EC4Fu, 0x00000000u, 0x3F6C4EC5u);
  // Interior: six triangles summed, one ulp smaller in x.
  expect_bits(e.vertex_normals[e.vertex_index(4, 4)], 0xBEC4EC4Eu, 0x00000000u, 0x3F6C4EC5u);
}

TEST(TerrainTests, DegenerateSumFallsBackToUp) {
  // CLandBlockStruct::calc_lighting (docs/lighting.md "retail-terrain"): a zero accumulated normal
  // (impossible from real triangles) gives +Z. Force it by handing compute_planes_and_normals a
  // vertex no triangle touches.
  const auto table = table_2i();
  TerrainBlock t = build_terrain_block(make_block(1, 1, [](int x, int) { return 3 * x; }), table);
  t.positions.push_back(Vec3{1.0f, 2.0f, 3.0f});
  compute_planes_and_normals(t);
  EXPECT_EQ(t.vertex_normals.back(), (Vec3{0.0f, 0.0f, 1.0f}));
}

TEST(TerrainTests, CoarseLodSampling) {
  // CLandBlockStruct::ConstructVertices (docs/terrain.md): poly size 2 → 5×5 vertices, 48 apart,
  // sampling height[2·(9x + y)]: vertex (1,2) is full-res (2,4), index 3·2 + 4 = 10 → z = 20. Block
  // (0x12, 0x34) cell (0,0) at this LOD hashes gx = 0x90, gy = 0x1A0 (the fine-cell coordinates):
  // cut 0 → (SW, SE, NW) = (0, 5, 1), (NE, NW, SE) = (6, 1, 5). The plane is still the tilted one.
  const auto table = table_2i();
  Landblock b = make_block(0x12, 0x34, [](int x, int y) { return 3 * x + y; });
  const TerrainBlock t2 = build_terrain_block(b, table, 2);
  EXPECT_EQ(t2.side_cell_count, 4);
  EXPECT_EQ(t2.side_vertex_count, 5);
  ASSERT_EQ(t2.positions.size(), 25u);
  ASSERT_EQ(t2.triangles.size(), 32u);
  EXPECT_EQ(t2.positions[t2.vertex_index(1, 2)], (Vec3{48.0f, 96.0f, 20.0f}));
  EXPECT_EQ(t2.triangles[0], (std::array<std::uint16_t, 3>{0, 5, 1}));
  EXPECT_EQ(t2.triangles[1], (std::array<std::uint16_t, 3>{6, 1, 5}));
  expect_bits(t2.vertex_normals[t2.vertex_index(2, 2)], 0xBE778C7Eu, 0xBDA50854u, 0x3F778C7Fu);

  const TerrainBlock t4 = build_terrain_block(b, table, 4);
  EXPECT_EQ(t4.side_vertex_count, 3);
  EXPECT_EQ(t4.positions[t4.vertex_index(1, 1)], (Vec3{96.0f, 96.0f, 32.0f}));

  // Poly size 8: the four corners; cell (0,0) cut 0 → (0, 2, 1), (3, 1, 2).
  const TerrainBlock t8 = build_terrain_block(b, table, 8);
  ASSERT_EQ(t8.positions.size(), 4u);
  EXPECT_EQ(t8.positions[0], (Vec3{0.0f, 0.0f, 0.0f}));
  EXPECT_EQ(t8.positions[1], (Vec3{0.0f, 192.0f, 16.0f}));
  EXPECT_EQ(t8.positions[2], (Vec3{192.0f, 0.0f, 48.0f}));
  EXPECT_EQ(t8.positions[3], (Vec3{192.0f, 192.0f, 64.0f}));
  EXPECT_EQ(t8.triangles[0], (std::array<std::uint16_t, 3>{0, 2, 1}));
  EXPECT_EQ(t8.triangles[1], (std::array<std::uint16_t, 3>{3, 1, 2}));
  expect_bits(t8.vertex_normals[0], 0xBE778C7Eu, 0xBDA50854u, 0x3F778C7Fu);
}

TEST(TerrainTests, TransAdjustNorth) {
  // A 4×4 block north of the viewer (trans_dir N), by hand (CLandBlockStruct::TransAdjust,
  // docs/terrain.md): item 1, north edge y = 4 (full-res y = 8), odd x: z(1,4) = (z(0,4) +
  // z(2,4))·0.5 and z(3,4) = (z(2,4) + z(4,4))·0.5. With full-res north heights h(0)=7, h(4)=8,
  // h(8)=5 → H = 14, 16, 10: z(1,4) = 15, z(3,4) = 13. item 2, south edge y = 0 (samples 9k): H(k)
  // = 2·h(k,0) with h = 0,20,30,10,0,5,50,5,0: odd 1 (p = 2): z = 60, 2H(1) - H(0) = 80, 2H(3) -
  // H(4) = 40 → 40; odd 3 (p = 6): z = 100, 2H(5) - H(4) = 20, 2H(7) - H(8) = 20 → 20.
  const auto table = table_2i();
  Landblock b = make_block(5, 5, [](int x, int y) {
    static const int south[9] = {0, 20, 30, 10, 0, 5, 50, 5, 0};
    static const int north[9] = {7, 99, 99, 99, 8, 99, 99, 99, 5};
    if (y == 0) return south[x];
    if (y == 8) return north[x];
    return 1;
  });
  const TerrainBlock plain = build_terrain_block(b, table, 2);
  EXPECT_EQ(plain.positions[plain.vertex_index(1, 4)].z, 198.0f);
  EXPECT_EQ(plain.positions[plain.vertex_index(1, 0)].z, 60.0f);
  const TerrainBlock t = build_terrain_block(b, table, 2, BlockDirection::kNorth);
  EXPECT_EQ(t.positions[t.vertex_index(1, 4)].z, 15.0f);
  EXPECT_EQ(t.positions[t.vertex_index(3, 4)].z, 13.0f);
  EXPECT_EQ(t.positions[t.vertex_index(1, 0)].z, 40.0f);
  EXPECT_EQ(t.positions[t.vertex_index(3, 0)].z, 20.0f);
  EXPECT_EQ(t.positions[t.vertex_index(2, 4)].z, 16.0f);  // even vertices untouched
  // A 4×4 block with a corner direction gets item 1 only (both edges) and no item 2.
  const TerrainBlock c = build_terrain_block(b, table, 2, BlockDirection::kNorthWest);
  EXPECT_EQ(c.positions[c.vertex_index(1, 4)].z, 15.0f);
  EXPECT_EQ(c.positions[c.vertex_index(1, 0)].z, 60.0f);
  // z(0,1) = (z(0,0) + z(0,2))·0.5 = (0 + 2)/2 = 1 (h(0,4) = 1).
  EXPECT_EQ(c.positions[c.vertex_index(0, 1)].z, 1.0f);
  // Poly size 1 and 8 never adjust (CLandBlockStruct::generate, docs/terrain.md).
  const TerrainBlock f = build_terrain_block(b, table, 1, BlockDirection::kNorth);
  EXPECT_EQ(f.positions[f.vertex_index(2, 8)].z, 198.0f);
}

TEST(TerrainTests, BlockOrient) {
  using D = BlockDirection;
  EXPECT_EQ(block_orient(0, 0), (BlockOrient{1, D::kInViewerBlock}));
  EXPECT_EQ(block_orient(1, 0), (BlockOrient{1, D::kEast}));
  EXPECT_EQ(block_orient(1, 1), (BlockOrient{1, D::kNorthEast}));
  EXPECT_EQ(block_orient(-1, 1), (BlockOrient{1, D::kNorthWest}));
  EXPECT_EQ(block_orient(0, -1), (BlockOrient{1, D::kSouth}));
  EXPECT_EQ(block_orient(2, 0), (BlockOrient{2, D::kEast}));
  EXPECT_EQ(block_orient(2, -2), (BlockOrient{2, D::kSouthEast}));
  EXPECT_EQ(block_orient(-1, -2), (BlockOrient{2, D::kSouth}));
  EXPECT_EQ(block_orient(3, 0), (BlockOrient{4, D::kInViewerBlock}));
  EXPECT_EQ(block_orient(4, 3), (BlockOrient{4, D::kEast}));
  EXPECT_EQ(block_orient(-4, -4), (BlockOrient{4, D::kSouthWest}));
  EXPECT_EQ(block_orient(-4, 2), (BlockOrient{4, D::kWest}));
  EXPECT_EQ(block_orient(5, 0), (BlockOrient{8, D::kInViewerBlock}));
  EXPECT_EQ(block_orient(0, -7), (BlockOrient{8, D::kInViewerBlock}));
}

TEST(TerrainTests, LandCellId) {
  // CLandBlockStruct::ConstructPolygons (docs/terrain.md): block 0xA9B4, cell (0,0) → 0xA9B40001;
  // cell (3,5) → 5 + 8·3 + 1 = 30 = 0x1E.
  EXPECT_EQ(land_cell_id(0xA9B4FFFFu, 0, 0), 0xA9B40001u);
  EXPECT_EQ(land_cell_id(0xA9B4FFFFu, 3, 5), 0xA9B4001Eu);
  EXPECT_EQ(land_cell_id(0xA9B4FFFFu, 7, 7), 0xA9B40040u);
}

// The vertex and cell arrays are sized from 8 / poly_size, so any other poly size stops the
// program in every build instead of indexing past them.
TEST(TerrainDeathTest, PolySizeOutsideTheLodsStops) {
  const Landblock flat{};
  std::array<float, 256> table{};
  EXPECT_DEATH(build_terrain_block(flat, table, 3), "poly_size must be 1, 2, 4 or 8");
  EXPECT_DEATH(build_terrain_block(flat, table, 16), "poly_size must be 1, 2, 4 or 8");
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
