// The palette code, layer, road and alpha-map choices against LandSurf, TexMerge::GetTerrain,
// TexMerge::GetRoadCode (docs/terrain-texture.md "Palette code", "The cache", "The merge", "Layers,
// roads and alpha maps"), the worked examples and the hash vectors of docs/terrain-texture.md
// "Worked examples".
#include <gtest/gtest.h>

#include "aclight/landtex.hpp"
#include "landtex/dereth_tex_merge.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

constexpr std::uint32_t kGrass = 1, kDirt = 8;  // Grassland, PatchyDirt

std::uint16_t word(std::uint32_t type, std::uint32_t road = 0) {
  return static_cast<std::uint16_t>((type << 2) | road);
}

TEST(PaletteCode, WorkedExamples) {
  // The grass, grass, dirt, dirt example (docs/terrain-texture.md "Worked examples"): SW, SE grass;
  // NE, NW dirt.
  EXPECT_EQ(palette_code({word(kGrass), word(kGrass), word(kDirt), word(kDirt)}, 1), 0x10008508u);
  // The NE-dirt corner example (docs/terrain-texture.md "Worked examples"): NE dirt only.
  EXPECT_EQ(palette_code({word(kGrass), word(kGrass), word(kDirt), word(kGrass)}, 1), 0x10008501u);
  EXPECT_EQ(palette_code({word(kGrass), word(kGrass), word(kDirt), word(kGrass)}, 4), 0x40008501u);
  // The west-road example (docs/terrain-texture.md "Worked examples"): the grass, grass, dirt, dirt
  // example with roads at SW and NW.
  EXPECT_EQ(palette_code({word(kGrass, 1), word(kGrass), word(kDirt), word(kDirt, 1)}, 1),
            0x14108508u);
}

TEST(PaletteCode, ReadsCornerWordsOfTheBlock) {
  // Cell (3, 5): SW = vertex (3, 5), SE = (4, 5), NE = (4, 6), NW = (3, 6); entry 9x + y.
  Landblock b;
  b.terrain[Landblock::index(3, 5)] = word(kGrass, 1);
  b.terrain[Landblock::index(4, 5)] = word(kGrass);
  b.terrain[Landblock::index(4, 6)] = word(kDirt);
  b.terrain[Landblock::index(3, 6)] = word(kDirt, 1);
  EXPECT_EQ(palette_code(b, 3, 5), 0x14108508u);
  // An LOD block with 4 cells per side: vertex step 2, so coarse cell (1, 2) has its SW corner
  // at vertex (2, 4) and its NE corner at (4, 6); the size nibble is 4.
  Landblock l;
  l.terrain[Landblock::index(2, 4)] = word(kGrass);
  l.terrain[Landblock::index(4, 4)] = word(kGrass);
  l.terrain[Landblock::index(4, 6)] = word(kDirt);
  l.terrain[Landblock::index(2, 6)] = word(kGrass);
  EXPECT_EQ(palette_code(l, 1, 2, 4), 0x40008501u);
  // One cell per side (vertex step 8): the block's four corner vertices.
  Landblock one;
  one.terrain[Landblock::index(0, 0)] = word(kGrass);
  one.terrain[Landblock::index(8, 0)] = word(kGrass);
  one.terrain[Landblock::index(8, 8)] = word(kDirt);
  one.terrain[Landblock::index(0, 8)] = word(kDirt);
  EXPECT_EQ(palette_code(one, 0, 0, 1), 0x40008508u);
  EXPECT_EQ(pcode_size_for(8), 1u);
  for (int c : {4, 2, 1}) EXPECT_EQ(pcode_size_for(c), 4u);
}

TEST(PaletteCode, SingleTextureFlag) {
  EXPECT_TRUE(single_texture(0x10000000u));  // all BarrenRock, no road
  // The grass, grass, dirt, dirt example (docs/terrain-texture.md "Worked examples"): types differ
  EXPECT_FALSE(single_texture(0x10008508u));
  // The west-road example (docs/terrain-texture.md "Worked examples"): road values differ
  EXPECT_FALSE(single_texture(0x14108508u));
  EXPECT_TRUE(single_texture(0x15508508u));   // all roads 1 with SW non-zero: types ignored
  EXPECT_FALSE(single_texture(0x10500000u));  // SW road 0, others 1: not all zero
}

TEST(AlphaHash, TestVectors) {
  // The hash vectors (docs/terrain-texture.md "Worked examples"): pcode, h, index(4),
  // index(3), index(1).
  struct Row {
    std::uint32_t pcode, h, i4, i3, i1;
  };
  const Row rows[] = {
      {0x10000000u, 0x8E3618B6u, 2, 1, 0}, {0x10000421u, 0x126C6E14u, 0, 0, 0},
      {0x100084E7u, 0x009A9E48u, 0, 0, 0}, {0x10008501u, 0x5A8FD854u, 1, 1, 0},
      {0x10008508u, 0x9A2A7BA6u, 2, 1, 0}, {0x108C6318u, 0xB5B61986u, 2, 2, 0},
      {0x14108508u, 0xAC0A7BA6u, 2, 2, 0}, {0x40008501u, 0xFA8FD854u, 3, 2, 0},
  };
  for (const Row& r : rows) {
    EXPECT_EQ(alpha_hash(r.pcode), r.h) << std::hex << r.pcode;
    EXPECT_EQ(alpha_index(r.pcode, 4), r.i4) << std::hex << r.pcode;
    EXPECT_EQ(alpha_index(r.pcode, 3), r.i3) << std::hex << r.pcode;
    EXPECT_EQ(alpha_index(r.pcode, 1), r.i1) << std::hex << r.pcode;
  }
}

TEST(AlphaHash, CornerVariantByNorthEastType) {
  // The hash vectors (docs/terrain-texture.md "Worked examples"): SW = SE = NW =
  // Grassland, NE = type X: pcode 0x10008401 + 32 X.
  const std::pair<std::uint32_t, std::uint32_t> table[] = {
      {0, 0}, {2, 2},  {3, 3},  {4, 0},  {5, 2},  {6, 3},  {7, 0}, {8, 1},
      {9, 2}, {10, 3}, {11, 0}, {12, 1}, {13, 2}, {14, 0}, {15, 1}};
  for (auto [x, index] : table) {
    EXPECT_EQ(alpha_index(0x10008401u + 32u * x, 4), index) << "X = " << x;
  }
}

TEST(CodeRotation, IsOneCornerCounterClockwise) {
  EXPECT_EQ(rotate_code(1), 2u);  // SW -> SE
  EXPECT_EQ(rotate_code(2), 4u);
  EXPECT_EQ(rotate_code(4), 8u);
  EXPECT_EQ(rotate_code(8), 1u);  // NW -> SW (16 - 15)
  // The grass, grass, dirt, dirt example (docs/terrain-texture.md "Worked examples"): 9 -> 3 -> 6
  // -> 12
  EXPECT_EQ(rotate_code(9), 3u);
  EXPECT_EQ(rotate_code(3), 6u);
  EXPECT_EQ(rotate_code(6), 12u);
  EXPECT_EQ(rotate_code(10), 5u);
}

TEST(TerrainLayers, AllFifteenPatterns) {
  // TexMerge::GetTerrain (docs/terrain-texture.md "Layers, roads and alpha maps")'s table; letters
  // A..D are types 1, 8, 15, 20 in corner order SW SE NE NW.
  const std::uint32_t A = 1, B = 8, C = 15, D = 20;
  struct Row {
    std::array<std::uint32_t, 4> t;
    std::uint32_t base;
    std::vector<TerrainOverlay> overlays;
  };
  const Row rows[] = {
      {{A, A, A, A}, A, {}},
      {{A, A, A, B}, A, {{B, 8}}},
      {{A, A, B, A}, A, {{B, 4}}},
      {{A, A, B, B}, A, {{B, 12}}},
      {{A, A, B, C}, A, {{B, 4}, {C, 8}}},
      {{A, B, A, A}, A, {{B, 2}}},
      {{A, B, A, B}, A, {{B, 2}, {B, 8}}},
      {{A, B, A, C}, A, {{B, 2}, {C, 8}}},
      {{A, B, B, A}, A, {{B, 6}}},
      {{A, B, B, B}, B, {{A, 1}}},
      {{A, B, B, C}, B, {{A, 1}, {C, 8}}},
      {{A, B, C, A}, A, {{B, 2}, {C, 4}}},
      {{A, B, C, B}, B, {{A, 1}, {C, 4}}},
      {{A, B, C, C}, C, {{A, 1}, {B, 2}}},
      {{A, B, C, D}, A, {{B, 2}, {C, 4}, {D, 8}}},
  };
  for (const Row& r : rows) {
    const std::uint32_t pcode =
        palette_code({word(r.t[0]), word(r.t[1]), word(r.t[2]), word(r.t[3])}, 1);
    const TerrainLayers l = terrain_layers(pcode);
    EXPECT_EQ(l.base, r.base) << std::hex << pcode;
    EXPECT_EQ(l.overlays, r.overlays) << std::hex << pcode;
  }
}

TEST(RoadLayers, Table) {
  // TexMerge::GetRoadCode (docs/terrain-texture.md "Layers, roads and alpha maps"): mask -> layers.
  const auto roads = [](std::uint32_t mask) {
    std::array<std::uint16_t, 4> w{};
    for (int k = 0; k < 4; ++k) w[k] = word(kGrass, (mask >> k) & 1u ? 2u : 0u);
    return road_layers(palette_code(w, 1));
  };
  EXPECT_EQ(roads(0x0), (RoadLayers{0x0, false, {}}));
  EXPECT_EQ(roads(0xF), (RoadLayers{0xF, true, {}}));
  EXPECT_EQ(roads(0xE), (RoadLayers{0xE, false, {6, 12}}));
  EXPECT_EQ(roads(0xD), (RoadLayers{0xD, false, {9, 12}}));
  EXPECT_EQ(roads(0xB), (RoadLayers{0xB, false, {9, 3}}));
  EXPECT_EQ(roads(0x7), (RoadLayers{0x7, false, {3, 6}}));
  for (std::uint32_t m : {1u, 2u, 3u, 4u, 5u, 6u, 8u, 9u, 10u, 12u}) {
    EXPECT_EQ(roads(m), (RoadLayers{m, false, {m}})) << m;
  }
}

TEST(AlphaChoice, DerethTable) {
  // With Dereth's maps (docs/terrain-texture.md "Layers, roads and alpha maps"): wanted code ->
  // list, map, rotation (pcode 0x10008508 picks corner index 2).
  const TexMerge m = test::dereth_tex_merge();
  const std::uint32_t pcode = 0x10008508u;
  for (auto [code, rotation] : {std::pair{8u, 0u}, {1u, 1u}, {2u, 2u}, {4u, 3u}}) {
    auto a = find_terrain_alpha(m, pcode, code);
    ASSERT_TRUE(a.ok()) << a.error().message;
    EXPECT_FALSE(a->side);
    EXPECT_EQ(a->index, 2u);
    EXPECT_EQ(a->texture_id, 0x0500143Fu);
    EXPECT_EQ(a->rotation, rotation) << code;
  }
  for (auto [code, rotation] : {std::pair{6u, 2u}, {12u, 3u}}) {
    auto a = find_terrain_alpha(m, pcode, code);
    ASSERT_TRUE(a.ok());
    EXPECT_TRUE(a->side);
    EXPECT_EQ(a->texture_id, 0x05001441u);
    EXPECT_EQ(a->rotation, rotation) << code;
  }
  struct Road {
    std::uint32_t code, map, rotation;
  };
  for (const Road& r : {Road{8, 0x0500168Du, 0}, Road{1, 0x0500168Du, 1}, Road{2, 0x0500168Du, 2},
                        Road{4, 0x0500168Du, 3}, Road{9, 0x0500168Eu, 0}, Road{3, 0x0500168Eu, 1},
                        Road{6, 0x0500168Eu, 2}, Road{12, 0x0500168Eu, 3}, Road{10, 0x0500168Cu, 0},
                        Road{5, 0x0500168Cu, 1}}) {
    auto a = find_road_alpha(m, pcode, r.code);
    ASSERT_TRUE(a.has_value()) << r.code;
    EXPECT_EQ(a->texture_id, r.map) << r.code;
    EXPECT_EQ(a->rotation, r.rotation) << r.code;
  }
}

TEST(AlphaChoice, WorkedExamples) {
  const TexMerge m = test::dereth_tex_merge();
  // The grass, grass, dirt, dirt example (docs/terrain-texture.md "Worked examples"): code 12 from
  // the side list, index(1) = 0, r = 3.
  CellTextureChoice c = choose_cell_texture(m, 0x10008508u);
  ASSERT_FALSE(c.error);
  EXPECT_EQ(c.base, kGrass);
  ASSERT_EQ(c.overlays.size(), 1u);
  EXPECT_EQ(c.overlays[0].layer, (TerrainOverlay{kDirt, 12}));
  EXPECT_EQ(c.overlays[0].alpha, (AlphaChoice{true, 0, 3, 0x05001441u}));
  EXPECT_TRUE(c.roads.empty());
  EXPECT_FALSE(c.full_road);
  EXPECT_FALSE(c.single_texture);
  // The NE-dirt corner example (docs/terrain-texture.md "Worked examples"): corner code 4, index(4)
  // = 1 -> 0x0500143E, r = 3; the LOD code picks index 3.
  c = choose_cell_texture(m, 0x10008501u);
  ASSERT_EQ(c.overlays.size(), 1u);
  EXPECT_EQ(c.overlays[0].layer, (TerrainOverlay{kDirt, 4}));
  EXPECT_EQ(c.overlays[0].alpha, (AlphaChoice{false, 1, 3, 0x0500143Eu}));
  c = choose_cell_texture(m, 0x40008501u);
  ASSERT_EQ(c.overlays.size(), 1u);
  EXPECT_EQ(c.overlays[0].alpha, (AlphaChoice{false, 3, 3, 0x05001440u}));
  // The west-road example (docs/terrain-texture.md "Worked examples"): the side overlay as in the
  // grass, grass, dirt, dirt example, then one road layer, rcode 9: start index(3) = 2 (the rcode-8
  // map, no match), then map 0 (rcode 9) at r = 0; CLAMP.
  c = choose_cell_texture(m, 0x14108508u);
  ASSERT_EQ(c.overlays.size(), 1u);
  EXPECT_EQ(c.overlays[0].alpha, (AlphaChoice{true, 0, 3, 0x05001441u}));
  ASSERT_EQ(c.roads.size(), 1u);
  EXPECT_EQ(c.roads[0].code, 9u);
  EXPECT_EQ(c.roads[0].alpha, (AlphaChoice{false, 0, 0, 0x0500168Eu}));
  EXPECT_FALSE(c.single_texture);
}

TEST(AlphaChoice, FullRoadHasOnlyTheRoadBase) {
  const TexMerge m = test::dereth_tex_merge();
  const std::uint32_t pcode =
      palette_code({word(kGrass, 1), word(kDirt, 1), word(3, 1), word(4, 1)}, 1);
  const CellTextureChoice c = choose_cell_texture(m, pcode);
  EXPECT_TRUE(c.full_road);
  EXPECT_EQ(c.base, kRoadTerrainType);
  EXPECT_TRUE(c.overlays.empty());
  EXPECT_TRUE(c.roads.empty());
  EXPECT_TRUE(c.single_texture);
}

TEST(AlphaChoice, ErrorsNameTheListAndTheMap) {
  TexMerge m = test::dereth_tex_merge();
  m.side_terrain_maps.clear();
  auto a = find_terrain_alpha(m, 0x10008508u, 12);
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message.find("side_terrain_maps"), std::string::npos) << a.error().message;
  m = test::dereth_tex_merge();
  m.corner_terrain_maps[2].tcode = 9;  // a side code in the corner list: no rotation gives 4
  a = find_terrain_alpha(m, 0x10008508u, 4);
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message.find("0x0500143F"), std::string::npos) << a.error().message;
  EXPECT_NE(a.error().message.find("0x10008508"), std::string::npos) << a.error().message;
  // The cell of the NE-dirt corner example (docs/terrain-texture.md "Worked examples", index(4) =
  // 1) through choose_cell_texture: the error is kept with the choice.
  m.corner_terrain_maps[1].tcode = 9;
  const CellTextureChoice c = choose_cell_texture(m, 0x10008501u);
  ASSERT_TRUE(c.error);
  EXPECT_NE(c.error->message.find("0x0500143E"), std::string::npos) << c.error->message;
  // A road class no map has is skipped, not an error.
  m = test::dereth_tex_merge();
  m.road_maps.pop_back();  // drop rcode 8
  EXPECT_FALSE(find_road_alpha(m, 0x10008508u, 1).has_value());
}

TEST(TerrainTex, FirstMatchElseDescriptorZero) {
  TexMerge m = test::dereth_tex_merge();
  m.terrain_desc.erase(m.terrain_desc.begin() + 5);  // no descriptor for type 5
  bool fallback = false;
  const TMTerrainDesc* d = terrain_tex(m, 5, &fallback);
  ASSERT_NE(d, nullptr);
  EXPECT_TRUE(fallback);
  EXPECT_EQ(d, &m.terrain_desc[0]);
  d = terrain_tex(m, 32, &fallback);
  EXPECT_FALSE(fallback);
  EXPECT_EQ(d->tex.tex_gid, 0x05001458u);
  EXPECT_EQ(terrain_tex(TexMerge{}, 1), nullptr);
}

TEST(OutputSize, DerethTable) {
  // docs/terrain-texture.md "The merge": LandscapeTextureDetail -> N for a full-resolution and an
  // LOD block.
  const std::pair<int, std::pair<std::uint32_t, std::uint32_t>> rows[] = {
      {0, {1024, 256}}, {1, {1024, 256}}, {2, {512, 128}}, {3, {256, 64}}, {4, {64, 16}}};
  for (auto [detail, n] : rows) {
    EXPECT_EQ(cell_texture_size(1024, 0x10008508u, {detail}), n.first) << detail;
    EXPECT_EQ(cell_texture_size(1024, 0x40008508u, {detail}), n.second) << detail;
  }
  // The EIGHTH switch and the floor of 8 (ImgTex::min_tex_size).
  EXPECT_EQ(cell_texture_size(1024, 0x10008508u, {4, 3}), 128u);
  EXPECT_EQ(cell_texture_size(16, 0x40008508u), 8u);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
