// TerrainDesc / LandSurf / TexMerge / TerrainTex (docs/terrain-texture.md "Region parts"), built
// byte by byte from the tables, independently of the library's writer.
#include "aclight/terrain_desc.hpp"

#include <gtest/gtest.h>

#include "aclight/load_region.hpp"
#include "records/le_bytes.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

using test::LeBytes;

// Dereth's TexMerge shape (docs/terrain-texture.md "Region parts"): 4 corner maps (tcode 8), 1 side
// map (tcode 9), 3 road maps (rcode 9, 10, 8), 33 descriptors for types 0..32 with tiling 2; two
// terrain types.
struct Built {
  std::vector<std::uint8_t> bytes;
  std::size_t tex_merge_offset = 0;
};

Built dereth_shape() {
  Built out;
  LeBytes w;
  w.u32(2);
  w.pstr("BarrenRock").u32(0xFF807868u).u32(2).u32(0).u32(0xFFFFFFFFu);  // 2+10 -> 12 bytes
  w.pstr("Grassland").u32(0xFF70944Au).u32(0);                           // 2+9 -> pad 1
  w.u32(0);  // LandSurf selector: TexMerge
  out.tex_merge_offset = w.size();
  w.u32(1024);
  w.u32(4);
  for (std::uint32_t id : {0x05001371u, 0x0500143Eu, 0x0500143Fu, 0x05001440u}) w.u32(8).u32(id);
  w.u32(1).u32(9).u32(0x05001441u);
  w.u32(3).u32(9).u32(0x0500168Eu).u32(10).u32(0x0500168Cu).u32(8).u32(0x0500168Du);
  w.u32(33);
  for (std::uint32_t t = 0; t <= 32; ++t) {
    w.u32(t).u32(t == 32 ? 0x05001458u : 0x05001400u + t).u32(2);
    w.u32(0).u32(0).u32(0).u32(0).u32(0).u32(0);
    w.u32(4).u32(t == 0 ? 0x05001786u : t == 1 ? 0x05001787u : 0u);
  }
  out.bytes = w.b;
  return out;
}

TEST(TerrainDesc, DecodesDerethShape) {
  const Built b = dereth_shape();
  auto d = decode_terrain_desc(b.bytes);
  ASSERT_TRUE(d.ok()) << d.error().message;
  ASSERT_EQ(d->terrain_types.size(), 2u);
  EXPECT_EQ(d->terrain_types[0].name, "BarrenRock");
  EXPECT_EQ(d->terrain_types[0].color, 0xFF807868u);
  EXPECT_EQ(d->terrain_types[0].scene_types, (std::vector<std::uint32_t>{0, 0xFFFFFFFFu}));
  EXPECT_EQ(d->terrain_types[1].name, "Grassland");
  EXPECT_TRUE(d->terrain_types[1].scene_types.empty());
  const TexMerge& m = d->land_surf.tex_merge;
  EXPECT_EQ(m.base_tex_size, 1024u);
  ASSERT_EQ(m.corner_terrain_maps.size(), 4u);
  EXPECT_EQ(m.corner_terrain_maps[3], (TerrainAlphaMap{8, 0x05001440u}));
  ASSERT_EQ(m.side_terrain_maps.size(), 1u);
  EXPECT_EQ(m.side_terrain_maps[0], (TerrainAlphaMap{9, 0x05001441u}));
  ASSERT_EQ(m.road_maps.size(), 3u);
  EXPECT_EQ(m.road_maps[1], (RoadAlphaMap{10, 0x0500168Cu}));
  ASSERT_EQ(m.terrain_desc.size(), 33u);
  EXPECT_EQ(m.terrain_desc[32].terrain_type, kRoadTerrainType);
  EXPECT_EQ(m.terrain_desc[32].tex.tex_gid, 0x05001458u);
  EXPECT_EQ(m.terrain_desc[5].tex.tex_tiling, 2u);
  EXPECT_EQ(m.terrain_desc[1].tex.detail_tex_gid, 0x05001787u);
  EXPECT_EQ(m.terrain_desc[1].tex.detail_tex_tiling, 4u);
  EXPECT_EQ(encode_terrain_desc(*d), b.bytes);
}

TEST(TerrainDesc, TexMergePackedSize) {
  // TexMerge::pack_size: 20 + 8 * (corners + sides + roads) + 44 * descs.
  const Built b = dereth_shape();
  EXPECT_EQ(b.bytes.size() - b.tex_merge_offset, 20u + 8u * (4 + 1 + 3) + 44u * 33);
}

TEST(TerrainDesc, DefaultsMatchTheConstructors) {
  EXPECT_EQ(TexMerge{}.base_tex_size, 16u);
  EXPECT_EQ(TMTerrainDesc{}.terrain_type, 31u);
  const TerrainTex t;
  EXPECT_EQ(t.tex_gid, kInvalidDataId);
  EXPECT_EQ(t.detail_tex_gid, kInvalidDataId);
  EXPECT_EQ(t.tex_tiling, 0u);
}

TEST(TerrainDesc, EveryTruncationIsAnErrorNamingAnOffset) {
  const Built b = dereth_shape();
  for (std::size_t n = 0; n < b.bytes.size(); ++n) {
    std::vector<std::uint8_t> cut(b.bytes.begin(), b.bytes.begin() + static_cast<long>(n));
    auto d = decode_terrain_desc(cut);
    ASSERT_FALSE(d.ok()) << "prefix " << n << " decoded";
    EXPECT_NE(d.error().message.find("byte offset"), std::string::npos) << d.error().message;
  }
}

TEST(TerrainDesc, LeftoverBytesAreAnError) {
  Built b = dereth_shape();
  b.bytes.push_back(0);
  auto d = decode_terrain_desc(b.bytes);
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error().message.find("1 bytes left over"), std::string::npos) << d.error().message;
}

TEST(TerrainDesc, HugeCountIsRejectedBeforeAllocating) {
  Built b = dereth_shape();
  // The descriptor count sits right after the three road maps.
  const std::size_t at = b.tex_merge_offset + 4 + 4 + 32 + 4 + 8 + 4 + 24;
  b.bytes[at + 3] = 0x40;
  auto d = decode_terrain_desc(b.bytes);
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().code, ErrorCode::kBadCount);
  EXPECT_NE(d.error().message.find("tex_merge.terrain_desc at byte offset " + std::to_string(at)),
            std::string::npos)
      << d.error().message;
}

TEST(TerrainDesc, PalShiftSelectorIsUnsupported) {
  LeBytes w;
  w.u32(0).u32(7).u32(16);
  auto d = decode_terrain_desc(w.b);
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().code, ErrorCode::kUnsupported);
  EXPECT_NE(d.error().message.find("land_surf.selector at byte offset 4 is 7"), std::string::npos)
      << d.error().message;
}

TEST(TerrainDesc, BuiltinRegionHasDerethShapedSampleTerrain) {
  // data/make_builtin_region.py: Dereth's shape at a quarter of the size (docs/terrain-texture.md).
  const Region& r = builtin_region();
  ASSERT_TRUE(r.terrain);
  EXPECT_EQ(r.terrain->terrain_types.size(), 32u);
  EXPECT_EQ(r.terrain->terrain_types[1].name, "Grassland");
  const TexMerge& m = r.terrain->land_surf.tex_merge;
  EXPECT_EQ(r.terrain->land_surf.selector, 0u);
  EXPECT_EQ(m.base_tex_size, 256u);
  ASSERT_EQ(m.corner_terrain_maps.size(), 4u);
  for (const auto& c : m.corner_terrain_maps) EXPECT_EQ(c.tcode, 8u);
  ASSERT_EQ(m.side_terrain_maps.size(), 1u);
  EXPECT_EQ(m.side_terrain_maps[0].tcode, 9u);
  ASSERT_EQ(m.road_maps.size(), 3u);
  EXPECT_EQ(m.road_maps[0].rcode, 9u);
  EXPECT_EQ(m.road_maps[1].rcode, 10u);
  EXPECT_EQ(m.road_maps[2].rcode, 8u);
  ASSERT_EQ(m.terrain_desc.size(), 33u);
  for (std::uint32_t t = 0; t <= 32; ++t) {
    EXPECT_EQ(m.terrain_desc[t].terrain_type, t);
    EXPECT_EQ(m.terrain_desc[t].tex.tex_gid, 0x05F00000u + t);
    EXPECT_EQ(m.terrain_desc[t].tex.tex_tiling, 2u);
  }
  // It survives the binary round trip.
  auto back = decode_region(encode_region(r));
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(*back, r);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
