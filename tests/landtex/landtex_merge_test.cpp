// The merge (TexMerge::FillTempTexBuffer, ImgTex::CopyCSI, ImgTex::TileCSI, TexMerge::Merge,
// ImgTex::MergeTexture; docs/terrain-texture.md "The merge") against the worked examples and the
// merge arithmetic vectors of docs/terrain-texture.md "Worked examples", with hand-made images
// whose every expected texel is worked out from the documented tables (not from the code's walk).
#include "aclight/landtex_merge.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "landtex/dereth_tex_merge.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

struct Bgr {
  std::uint8_t b, g, r;
  friend bool operator==(const Bgr&, const Bgr&) = default;
};

TerrainColourImage solid(std::uint32_t id, std::uint32_t side, Bgr c, std::uint8_t a = 0xFF) {
  TerrainColourImage img{id, side, side, {}};
  for (std::uint32_t i = 0; i < side * side; ++i)
    img.bgra.insert(img.bgra.end(), {c.b, c.g, c.r, a});
  return img;
}

// Texel (i, j) = (B, G, R) = (i, j, 7): every texel says where it came from.
TerrainColourImage gradient(std::uint32_t id, std::uint32_t side) {
  TerrainColourImage img{id, side, side, {}};
  for (std::uint32_t j = 0; j < side; ++j) {
    for (std::uint32_t i = 0; i < side; ++i) {
      img.bgra.insert(img.bgra.end(),
                      {static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(j), 7, 0xFF});
    }
  }
  return img;
}

TerrainAlphaImage alpha_fill(std::uint32_t id, std::uint32_t side, std::uint8_t v) {
  return TerrainAlphaImage{id, side, side, std::vector<std::uint8_t>(side * side, v)};
}

Bgr texel(const MergedTexture& t, std::uint32_t x, std::uint32_t y) {
  const std::uint8_t* p = t.x8r8g8b8.data() + (static_cast<std::size_t>(y) * t.size + x) * 4;
  return {p[0], p[1], p[2]};
}

std::uint16_t word(std::uint32_t type, std::uint32_t road = 0) {
  return static_cast<std::uint16_t>((type << 2) | road);
}

// A small TexMerge of Dereth's shape: one corner map (tcode 8), one side map (tcode 9), one road
// map per class, descriptors for types 0..32.
constexpr std::uint32_t kCorner = 0x05000C01u, kSide = 0x05000C02u;
constexpr std::uint32_t kRoad9 = 0x05000C03u, kRoad10 = 0x05000C04u, kRoad8 = 0x05000C05u;
constexpr std::uint32_t kTex = 0x05000D00u;  // + type
TexMerge small_merge(std::uint32_t base_tex_size, std::uint32_t tiling = 2) {
  TexMerge m;
  m.base_tex_size = base_tex_size;
  m.corner_terrain_maps = {{8, kCorner}};
  m.side_terrain_maps = {{9, kSide}};
  m.road_maps = {{9, kRoad9}, {10, kRoad10}, {8, kRoad8}};
  for (std::uint32_t t = 0; t <= 32; ++t) {
    TMTerrainDesc d;
    d.terrain_type = t;
    d.tex.tex_gid = kTex + t;
    d.tex.tex_tiling = tiling;
    m.terrain_desc.push_back(d);
  }
  return m;
}

TEST(MergeByte, TestVectors) {
  // The merge arithmetic vectors (docs/terrain-texture.md "Worked examples"): d = (46, 106, 75), s
  // = (60, 90, 125), B, G, R.
  const Bgr d{46, 106, 75}, s{60, 90, 125};
  const std::pair<std::uint8_t, Bgr> rows[] = {
      {0, {60, 90, 125}},   {64, {56, 94, 112}},  {128, {53, 98, 100}}, {129, {52, 98, 99}},
      {200, {49, 102, 85}}, {254, {46, 105, 75}}, {255, {46, 106, 75}}};
  for (auto [a, want] : rows) {
    EXPECT_EQ(merge_byte(d.b, s.b, a), want.b) << int(a);
    EXPECT_EQ(merge_byte(d.g, s.g, a), want.g) << int(a);
    EXPECT_EQ(merge_byte(d.r, s.r, a), want.r) << int(a);
  }
  // The grass, grass, dirt, dirt example (docs/terrain-texture.md "Worked examples"): a = 40 gives
  // (57, 92, 117).
  EXPECT_EQ(merge_byte(46, 60, 40), 57);
  EXPECT_EQ(merge_byte(106, 90, 40), 92);
  EXPECT_EQ(merge_byte(75, 125, 40), 117);
}

TEST(Merge, TestVectorsThroughTheWholeMerge) {
  // The merge arithmetic vectors (docs/terrain-texture.md "Worked examples"): their rows through a
  // real build: base grass d, overlay dirt s through a uniform alpha.
  for (std::uint8_t a : {0, 64, 128, 129, 200, 254, 255}) {
    auto images = std::make_shared<MemoryTerrainImages>();
    ASSERT_TRUE(images->add_colour(solid(kTex + 1, 8, {46, 106, 75})).ok());
    ASSERT_TRUE(images->add_colour(solid(kTex + 8, 8, {60, 90, 125})).ok());
    ASSERT_TRUE(images->add_alpha(alpha_fill(kSide, 8, a)).ok());
    // The corners of the grass, grass, dirt, dirt example (docs/terrain-texture.md "Worked
    // examples"): AABB, overlay code 12 through the side map.
    auto t = merge_cell_texture(small_merge(16), images, 0x10008508u);
    ASSERT_TRUE(t.ok()) << t.error().message;
    const Bgr want = Bgr{merge_byte(46, 60, a), merge_byte(106, 90, a), merge_byte(75, 125, a)};
    for (std::uint32_t y = 0; y < 16; ++y) {
      for (std::uint32_t x = 0; x < 16; ++x) ASSERT_EQ(texel(*t, x, y), want) << x << "," << y;
    }
  }
}

TEST(Merge, WorkedExampleSixOneTexelByTexel) {
  // The grass, grass, dirt, dirt example (docs/terrain-texture.md "Worked examples") at N = 1024
  // with Dereth's TexMerge: grass and dirt 512 x 512, the side map all 255 but for a = 40 at byte
  // offset 184852 (r = 3 reads it for walk (150, 20), i.e. composite texels (300..301, 40..41)).
  // Every other texel is grass; those four are (57, 92, 117).
  const TexMerge m = test::dereth_tex_merge();
  auto images = std::make_shared<MemoryTerrainImages>();
  ASSERT_TRUE(images->add_colour(solid(0x05001401u, 512, {46, 106, 75})).ok());
  ASSERT_TRUE(images->add_colour(solid(0x05001408u, 512, {60, 90, 125})).ok());
  TerrainAlphaImage side = alpha_fill(0x05001441u, 512, 255);
  side.alpha[184852] = 40;
  ASSERT_TRUE(images->add_alpha(std::move(side)).ok());
  auto t = merge_cell_texture(m, images, 0x10008508u);
  ASSERT_TRUE(t.ok()) << t.error().message;
  ASSERT_EQ(t->size, 1024u);
  ASSERT_EQ(t->image.width, 1024);
  std::size_t changed = 0;
  for (std::uint32_t y = 0; y < 1024; ++y) {
    for (std::uint32_t x = 0; x < 1024; ++x) {
      const bool hit = (x == 300 || x == 301) && (y == 40 || y == 41);
      const Bgr want = hit ? Bgr{57, 92, 117} : Bgr{46, 106, 75};
      if (texel(*t, x, y) != want) ++changed;
    }
  }
  EXPECT_EQ(changed, 0u);
  // X8R8G8B8 output: the RGBA image is R, G, B, 255.
  const std::uint8_t* p = t->image.rgba.data() + (40 * 1024 + 300) * 4;
  EXPECT_EQ(p[0], 117);
  EXPECT_EQ(p[1], 92);
  EXPECT_EQ(p[2], 57);
  EXPECT_EQ(p[3], 255);
}

TEST(Merge, RotationGeometry) {
  // docs/terrain-texture.md "The merge": with walk coordinates (ax, ay) (replicate mode, up = 2),
  // rotation r reads alpha texel r0 (ax, ay); r1 (w-1-ay, ax); r2 (w-1-ax, h-1-ay); r3 (ay,
  // h-1-ax). One zero byte in an 8 x 8 map must show the overlay exactly on the 2 x 2 composite
  // block of (ax, ay).
  const Bgr base{10, 20, 30}, over{200, 150, 100};
  // Wanted corner codes 8, 1, 2, 4 from a tcode-8 map give r = 0, 1, 2, 3.
  const std::array<std::uint16_t, 4> corners[4] = {
      {word(1), word(1), word(1), word(8)},   // AAAB: 8
      {word(8), word(1), word(1), word(1)},   // ABBB: base 1, overlay 8 at code 1
      {word(1), word(8), word(1), word(1)},   // ABAA: 2
      {word(1), word(1), word(8), word(1)}};  // AABA: 4
  const std::uint32_t w = 8, h = 8;
  for (std::uint32_t r = 0; r < 4; ++r) {
    const std::uint32_t pcode = palette_code(corners[r], 1);
    for (std::uint32_t ay = 0; ay < 8; ++ay) {
      for (std::uint32_t ax = 0; ax < 8; ++ax) {
        const std::uint32_t col[4] = {ax, w - 1 - ay, w - 1 - ax, ay};
        const std::uint32_t row[4] = {ay, ax, h - 1 - ay, h - 1 - ax};
        auto images = std::make_shared<MemoryTerrainImages>();
        ASSERT_TRUE(images->add_colour(solid(kTex + 1, 8, base)).ok());
        ASSERT_TRUE(images->add_colour(solid(kTex + 8, 8, over)).ok());
        TerrainAlphaImage a = alpha_fill(kCorner, 8, 255);
        a.alpha[row[r] * w + col[r]] = 0;
        ASSERT_TRUE(images->add_alpha(std::move(a)).ok());
        auto t = merge_cell_texture(small_merge(16), images, pcode);
        ASSERT_TRUE(t.ok()) << t.error().message;
        ASSERT_EQ(t->choice.overlays.at(0).alpha.rotation, r);
        for (std::uint32_t y = 0; y < 16; ++y) {
          for (std::uint32_t x = 0; x < 16; ++x) {
            const bool hit = x / 2 == ax && y / 2 == ay;
            ASSERT_EQ(texel(*t, x, y), hit ? over : base)
                << "r " << r << " walk (" << ax << "," << ay << ") texel " << x << "," << y;
          }
        }
      }
    }
  }
}

TEST(Merge, ReplicateColourRepeatsEveryWidth) {
  // TexMerge::Merge, ImgTex::MergeTexture (docs/terrain-texture.md "The merge") replicate mode:
  // colour = S(X AND (w-1), Y mod h); a = 0 shows the source exactly.
  auto images = std::make_shared<MemoryTerrainImages>();
  ASSERT_TRUE(images->add_colour(solid(kTex + 1, 8, {1, 2, 3})).ok());
  ASSERT_TRUE(images->add_colour(gradient(kTex + 8, 8)).ok());
  ASSERT_TRUE(images->add_alpha(alpha_fill(kSide, 8, 0)).ok());
  auto t = merge_cell_texture(small_merge(16), images, 0x10008508u);
  ASSERT_TRUE(t.ok()) << t.error().message;
  for (std::uint32_t y = 0; y < 16; ++y) {
    for (std::uint32_t x = 0; x < 16; ++x) {
      ASSERT_EQ(texel(*t, x, y),
                (Bgr{static_cast<std::uint8_t>(x % 8), static_cast<std::uint8_t>(y % 8), 7}));
    }
  }
}

TEST(Merge, BaseTileCopySemantics) {
  // ImgTex::CopyCSI, ImgTex::TileCSI (docs/terrain-texture.md "The merge"): w = h = 32, tiling 2,
  // base_tex_size 64. FULL (N = 64): (X mod 32, Y mod 32). Below full with k = 32 / N: (X, Y) if Y
  // < k, else (X, Y - k).
  for (int detail : {0, 2, 3}) {
    auto images = std::make_shared<MemoryTerrainImages>();
    ASSERT_TRUE(images->add_colour(gradient(kTex + 1, 32)).ok());
    MergeOptions o;
    o.detail.landscape_texture_detail = detail;
    auto t = merge_cell_texture(small_merge(64), images, 0x10008421u, o);  // all Grassland
    ASSERT_TRUE(t.ok()) << t.error().message;
    const std::uint32_t n = detail == 0 ? 64 : detail == 2 ? 32 : 16;
    ASSERT_EQ(t->size, n);
    const std::uint32_t k = 32 / n;
    for (std::uint32_t y = 0; y < n; ++y) {
      for (std::uint32_t x = 0; x < n; ++x) {
        const std::uint32_t sx = n == 64 ? x % 32 : x;
        const std::uint32_t sy = n == 64 ? y % 32 : (y < k ? y : y - k);
        ASSERT_EQ(texel(*t, x, y),
                  (Bgr{static_cast<std::uint8_t>(sx), static_cast<std::uint8_t>(sy), 7}))
            << "N " << n << " texel " << x << "," << y;
      }
    }
  }
}

TEST(Merge, DecimateModePointSamplesFromTheStartCorner) {
  // TexMerge::Merge, ImgTex::MergeTexture (docs/terrain-texture.md "The merge") decimate mode: N =
  // 8 (HALF of 16) over a 16 x 16 alpha map: down = 2, alpha byte alpha[start + X*2*dx + Y*2*dy],
  // colour = S(X, Y) (the top-left crop, no wrap).
  auto images = std::make_shared<MemoryTerrainImages>();
  ASSERT_TRUE(images->add_colour(solid(kTex + 1, 8, {1, 2, 3})).ok());  // tiling 2 x 8 = 16
  ASSERT_TRUE(images->add_colour(gradient(kTex + 8, 16)).ok());
  TerrainAlphaImage a = alpha_fill(kCorner, 16, 255);
  a.alpha[4 * 16 + 6] = 0;  // (col 6, row 4): read by r0 at (X, Y) = (3, 2)
  a.alpha[5 * 16 + 7] = 0;  // an odd texel: never read
  ASSERT_TRUE(images->add_alpha(std::move(a)).ok());
  MergeOptions o;
  o.detail.landscape_texture_detail = 2;
  const std::uint32_t pcode = palette_code({word(1), word(1), word(1), word(8)}, 1);  // code 8
  auto t = merge_cell_texture(small_merge(16), images, pcode, o);
  ASSERT_TRUE(t.ok()) << t.error().message;
  ASSERT_EQ(t->size, 8u);
  for (std::uint32_t y = 0; y < 8; ++y) {
    for (std::uint32_t x = 0; x < 8; ++x) {
      const bool hit = x == 3 && y == 2;
      ASSERT_EQ(texel(*t, x, y), (hit ? Bgr{3, 2, 7} : Bgr{1, 2, 3})) << x << "," << y;
    }
  }
}

TEST(Merge, LayerOrderAndRoads) {
  // The corners of the west-road example (docs/terrain-texture.md "Worked examples"; side overlay,
  // then one road layer rcode 9 at r = 0): road over dirt over grass. Side map a = 0 (all dirt),
  // road map a = 128 everywhere: each byte floor((128 dirt + 128 road) / 256).
  auto images = std::make_shared<MemoryTerrainImages>();
  ASSERT_TRUE(images->add_colour(solid(kTex + 1, 8, {46, 106, 75})).ok());
  ASSERT_TRUE(images->add_colour(solid(kTex + 8, 8, {60, 90, 125})).ok());
  ASSERT_TRUE(images->add_colour(solid(kTex + 32, 8, {101, 121, 141})).ok());
  ASSERT_TRUE(images->add_alpha(alpha_fill(kSide, 8, 0)).ok());
  ASSERT_TRUE(images->add_alpha(alpha_fill(kRoad9, 8, 128)).ok());
  auto t = merge_cell_texture(small_merge(16), images, 0x14108508u);
  ASSERT_TRUE(t.ok()) << t.error().message;
  ASSERT_EQ(t->choice.roads.size(), 1u);
  EXPECT_EQ(t->choice.roads[0].alpha.texture_id, kRoad9);
  EXPECT_EQ(texel(*t, 5, 9), (Bgr{(60 + 101) / 2, (90 + 121) / 2, (125 + 141) / 2}));
  EXPECT_TRUE(t->skipped.empty());
}

TEST(Merge, FullRoadCellIsTheRoadTextureTiled) {
  auto images = std::make_shared<MemoryTerrainImages>();
  ASSERT_TRUE(images->add_colour(gradient(kTex + 32, 8)).ok());
  const std::uint32_t pcode = palette_code({word(1, 1), word(8, 2), word(3, 3), word(4, 1)}, 1);
  auto t = merge_cell_texture(small_merge(16), images, pcode);
  ASSERT_TRUE(t.ok()) << t.error().message;
  for (std::uint32_t y = 0; y < 16; ++y) {
    for (std::uint32_t x = 0; x < 16; ++x) {
      ASSERT_EQ(texel(*t, x, y),
                (Bgr{static_cast<std::uint8_t>(x % 8), static_cast<std::uint8_t>(y % 8), 7}));
    }
  }
}

TEST(Merge, XByteIsNeverTouchedByTheMerge) {
  auto images = std::make_shared<MemoryTerrainImages>();
  ASSERT_TRUE(images->add_colour(solid(kTex + 1, 8, {46, 106, 75}, 0x5A)).ok());
  ASSERT_TRUE(images->add_colour(solid(kTex + 8, 8, {60, 90, 125}, 0x11)).ok());
  ASSERT_TRUE(images->add_alpha(alpha_fill(kSide, 8, 0)).ok());
  auto t = merge_cell_texture(small_merge(16), images, 0x10008508u);
  ASSERT_TRUE(t.ok());
  for (std::size_t i = 3; i < t->x8r8g8b8.size(); i += 4) ASSERT_EQ(t->x8r8g8b8[i], 0x5A);
  for (std::size_t i = 3; i < t->image.rgba.size(); i += 4) ASSERT_EQ(t->image.rgba[i], 255);
}

TEST(Merge, ScratchPersistsAndAFailedBaseLeavesGreen) {
  // TexMerge::FillTempTexBuffer, ImgTex::CopyCSI, ImgTex::TileCSI (docs/terrain-texture.md "The
  // merge"): a base that cannot be loaded fills the composite 0x0000FF00 and fails; texels a later
  // build does not write keep it (the scratch is never cleared).
  TexMerge m = small_merge(16);
  m.terrain_desc[3].tex.tex_tiling = 0;  // LushGrass: a base that writes nothing
  auto images = std::make_shared<MemoryTerrainImages>();
  ASSERT_TRUE(images->add_colour(solid(kTex + 3, 8, {1, 2, 3})).ok());
  TexMerger merger(m, images);
  auto bad = merger.build(0x10008421u);  // all Grassland, whose texture is missing
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("0x05000D01"), std::string::npos) << bad.error().message;
  EXPECT_NE(bad.error().message.find("0x10008421"), std::string::npos) << bad.error().message;
  auto t = merger.build(palette_code({word(3), word(3), word(3), word(3)}, 1));
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(texel(*t, 0, 0), (Bgr{0x00, 0xFF, 0x00}));
  EXPECT_EQ(texel(*t, 15, 15), (Bgr{0x00, 0xFF, 0x00}));
}

TEST(Merge, MissingLayerImagesAreSkippedOrStrictErrors) {
  auto images = std::make_shared<MemoryTerrainImages>();
  ASSERT_TRUE(images->add_colour(solid(kTex + 1, 8, {46, 106, 75})).ok());
  ASSERT_TRUE(images->add_colour(solid(kTex + 8, 8, {60, 90, 125})).ok());
  // No side map: retail skips the layer silently; aclight says which.
  auto t = merge_cell_texture(small_merge(16), images, 0x10008508u);
  ASSERT_TRUE(t.ok()) << t.error().message;
  ASSERT_EQ(t->skipped.size(), 1u);
  EXPECT_NE(t->skipped[0].find("0x05000C02"), std::string::npos) << t->skipped[0];
  EXPECT_EQ(texel(*t, 3, 3), (Bgr{46, 106, 75}));
  MergeOptions strict;
  strict.strict = true;
  auto s = merge_cell_texture(small_merge(16), images, 0x10008508u, strict);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("0x05000C02"), std::string::npos) << s.error().message;
}

TEST(Merge, WrongSizesAreErrorsNamingTheId) {
  {  // An alpha map smaller than the colour image the walk uses as its dimensions.
    auto images = std::make_shared<MemoryTerrainImages>();
    ASSERT_TRUE(images->add_colour(solid(kTex + 1, 8, {1, 1, 1})).ok());
    ASSERT_TRUE(images->add_colour(solid(kTex + 8, 8, {2, 2, 2})).ok());
    ASSERT_TRUE(images->add_alpha(alpha_fill(kSide, 4, 0)).ok());
    auto t = merge_cell_texture(small_merge(16), images, 0x10008508u);
    ASSERT_FALSE(t.ok());
    EXPECT_NE(t.error().message.find("0x05000C02"), std::string::npos) << t.error().message;
  }
  {  // Decimate mode reads an N x N crop: a 4 x 4 overlay cannot give 8 x 8.
    auto images = std::make_shared<MemoryTerrainImages>();
    ASSERT_TRUE(images->add_colour(solid(kTex + 1, 8, {1, 1, 1})).ok());
    ASSERT_TRUE(images->add_colour(solid(kTex + 8, 4, {2, 2, 2})).ok());
    ASSERT_TRUE(images->add_alpha(alpha_fill(kSide, 16, 0)).ok());
    MergeOptions o;
    o.detail.landscape_texture_detail = 2;
    auto t = merge_cell_texture(small_merge(16), images, 0x10008508u, o);
    ASSERT_FALSE(t.ok());
    EXPECT_NE(t.error().message.find("0x05000D08"), std::string::npos) << t.error().message;
  }
  {  // A base whose tiling would write past the scratch.
    auto images = std::make_shared<MemoryTerrainImages>();
    ASSERT_TRUE(images->add_colour(solid(kTex + 1, 16, {1, 1, 1})).ok());
    auto t = merge_cell_texture(small_merge(16, 3), images, 0x10008421u);
    ASSERT_FALSE(t.ok());
    EXPECT_NE(t.error().message.find("0x05000D01"), std::string::npos) << t.error().message;
  }
  {  // Buffers that do not match their size.
    MemoryTerrainImages images;
    TerrainColourImage c = solid(0x05000001u, 4, {0, 0, 0});
    c.bgra.pop_back();
    EXPECT_NE(images.add_colour(c).error().message.find("0x05000001"), std::string::npos);
    TerrainAlphaImage a = alpha_fill(0x05000002u, 4, 0);
    a.alpha.push_back(0);
    EXPECT_NE(images.add_alpha(a).error().message.find("0x05000002"), std::string::npos);
  }
  {  // An overlay code no map can be rotated to fails the whole build.
    TexMerge m = small_merge(16);
    m.side_terrain_maps[0].tcode = 5;  // a diagonal: never 12
    auto images = std::make_shared<MemoryTerrainImages>();
    ASSERT_TRUE(images->add_colour(solid(kTex + 1, 8, {1, 1, 1})).ok());
    auto t = merge_cell_texture(m, images, 0x10008508u);
    ASSERT_FALSE(t.ok());
    EXPECT_NE(t.error().message.find("0x05000C02"), std::string::npos) << t.error().message;
  }
}

TEST(Merge, LodCellUsesTheLiteralWalksOrTheSwitch) {
  // docs/terrain-texture.md "Reduced detail and LOD": an LOD pcode (size 4) at FULL: N =
  // base_tex_size / 4. With 32 x 32 sources and base_tex_size 64, N = 16: the base is the top-left
  // crop pushed down k = 2 rows.
  auto images = std::make_shared<MemoryTerrainImages>();
  ASSERT_TRUE(images->add_colour(gradient(kTex + 1, 32)).ok());
  auto t = merge_cell_texture(small_merge(64), images, 0x40008421u);
  ASSERT_TRUE(t.ok()) << t.error().message;
  ASSERT_EQ(t->size, 16u);
  EXPECT_EQ(texel(*t, 5, 1), (Bgr{5, 1, 7}));
  EXPECT_EQ(texel(*t, 5, 9), (Bgr{5, 7, 7}));
  // The switch: the full-detail 64 x 64 composite (texel (X, Y) = source (X mod 32, Y mod 32))
  // box-filtered twice, round half up. First step: B bytes a, a+1 (twice each) with a = 2x mod 32
  // give (4a + 2 + 2) / 4 = a + 1. Second step: b+1 and b+3 with b = 4x mod 32 give
  // (4b + 8 + 2) / 4 = b + 2. Likewise G; R stays 7.
  MergeOptions o;
  o.literal_reduced_detail = false;
  auto f = merge_cell_texture(small_merge(64), images, 0x40008421u, o);
  ASSERT_TRUE(f.ok()) << f.error().message;
  ASSERT_EQ(f->size, 16u);
  for (std::uint32_t y = 0; y < 16; ++y) {
    for (std::uint32_t x = 0; x < 16; ++x) {
      ASSERT_EQ(texel(*f, x, y), (Bgr{static_cast<std::uint8_t>((4 * x) % 32 + 2),
                                      static_cast<std::uint8_t>((4 * y) % 32 + 2), 7}));
    }
  }
}

TEST(MipChain, FourLevelsBoxFilteredRoundHalfUp) {
  RgbaImage img;
  img.width = img.height = 8;
  img.rgba.assign(8 * 8 * 4, 0);
  // The top-left 2 x 2 block: R bytes 1, 1, 2, 2 -> (6 + 2) / 4 = 2 (half rounds up); G bytes
  // 1, 1, 1, 2 -> (5 + 2) / 4 = 1; B bytes 2, 2, 2, 3 -> (9 + 2) / 4 = 2.
  const auto set = [&](int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    std::uint8_t* p = img.rgba.data() + (y * 8 + x) * 4;
    p[0] = r;
    p[1] = g;
    p[2] = b;
    p[3] = 255;
  };
  set(0, 0, 1, 1, 2);
  set(1, 0, 1, 1, 2);
  set(0, 1, 2, 1, 2);
  set(1, 1, 2, 2, 3);
  const std::vector<RgbaImage> chain = mip_chain(img);
  ASSERT_EQ(chain.size(), 4u);
  EXPECT_EQ(chain[1].width, 4);
  EXPECT_EQ(chain[3].width, 1);
  EXPECT_EQ(chain[1].rgba[0], 2);
  EXPECT_EQ(chain[1].rgba[1], 1);
  EXPECT_EQ(chain[1].rgba[2], 2);
  // Level 2's first texel averages (2, 0, 0, 0) -> (2 + 2) / 4 = 1.
  EXPECT_EQ(chain[2].rgba[0], 1);
  // ImgTex::CreateD3DTexture: min(4, 1 + floor(log2 N)) levels; 1024 -> 1024, 512, 256, 128,
  // about 5.3 MiB.
  EXPECT_EQ(mip_chain_bytes(1024), 4u * (1024 * 1024 + 512 * 512 + 256 * 256 + 128 * 128));
  EXPECT_EQ(mip_chain_bytes(2), 4u * (4 + 1));
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
