#include "aclight/region.hpp"

#include <gtest/gtest.h>

#include "aclight/synthetic.hpp"
#include "records/le_bytes.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

using test::LeBytes;

// A small region record built field by field from the table in CRegionDesc::UnPack (docs/dat.md
// "Records"): header, LandDefs (8 scalars + 256 floats), GameTime (2 hours, 1 week day, 1 season),
// parts_mask 0x10 | 0x200, SkyDesc with one day group (2 objects, 2 keyframes, 1 replace), a
// TerrainDesc (docs/terrain-texture.md "Region parts": one terrain type, a TexMerge with one map of
// each kind and one descriptor) and an 8-byte tail.
struct Built {
  std::vector<std::uint8_t> bytes;
  std::size_t version_offset = 0;
  std::size_t times_count_offset = 0;
  std::size_t replace_index_offset = 0;
  std::size_t terrain_offset = 0;
  std::size_t selector_offset = 0;
  std::size_t tail_offset = 0;
};

Built build_record(std::uint32_t version = 3, std::uint32_t replace_index = 1) {
  Built out;
  LeBytes w;
  w.u32(0x13000000).u32(1);
  out.version_offset = w.size();
  w.u32(version).pstr("Dereth");  // 2 + 6 = 8 bytes: no pad
  w.u32(255).u32(255).f32(24.0f).u32(8).u32(1).f32(200.0f).f32(1000.0f).f32(5.0f);
  for (int i = 0; i < 256; ++i) w.f32(static_cast<float>(i) * 2.0f);
  w.f64(3600.0).u32(10).f32(7620.0f).u32(360).pstr("P.Y.");  // "P.Y." 2 + 4 -> pad 2
  out.times_count_offset = w.size();
  w.u32(2).f32(0.0f).u32(1).pstr("Darktide").f32(0.5f).u32(0).pstr("Midsong");
  w.u32(1).pstr("FirstDay");
  w.u32(1).u32(0).pstr("Morningthaw");
  w.u32(0x210);
  w.f64(3.0).f64(20.0);  // tick sizes
  w.u32(1);              // one day group
  w.f32(5.0f).pstr("Sunny");
  w.u32(2);  // sky objects
  for (int o = 0; o < 2; ++o) {
    w.f32(0.25f).f32(0.75f).f32(-23.0f).f32(203.0f).f32(0.0f).f32(0.5f);
    w.u32(0x01000A48u + o).u32(0).u32(o);
  }
  w.u32(2);  // sky times
  // keyframe 0, no replaces
  w.f32(0.0f).f32(0.25f).f32(90.0f).f32(0.9f).u32(0xFFDCDCDCu).f32(0.4f).u32(0xFFC864FFu);
  w.f32(0.0f).f32(400.0f).u32(0xFF171728u).u32(1).u32(0);
  // keyframe 1, one replace
  w.f32(0.5f).f32(1.0f).f32(180.0f).f32(60.0f).u32(0xFFFFFFFFu).f32(0.6f).u32(0xFF808080u);
  w.f32(10.0f).f32(900.0f).u32(0xFF000000u).u32(0).u32(1);
  out.replace_index_offset = w.size();
  w.u32(replace_index).u32(0x01002222u).f32(45.0f).f32(50.0f).f32(-1.0f).f32(80.0f);
  out.terrain_offset = w.size();
  w.u32(1).pstr("Grassland").u32(0xFF4A944Au).u32(2).u32(0).u32(0xFFFFFFFFu);
  out.selector_offset = w.size();
  w.u32(0).u32(1024);                        // LandSurf selector 0 = TexMerge; base_tex_size
  w.u32(1).u32(8).u32(0x05001371u);          // one corner map
  w.u32(1).u32(9).u32(0x05001441u);          // one side map
  w.u32(1).u32(10).u32(0x0500168Cu);         // one road map
  w.u32(1).u32(32).u32(0x05001458u).u32(2);  // one TMTerrainDesc: road, tiling 2
  w.u32(11).u32(12).u32(13).u32(14).u32(15).u32(16).u32(4).u32(0x05001786u);
  out.tail_offset = w.size();
  w.u32(0xDEADBEEFu).u32(0x00000001u);
  out.bytes = w.b;
  return out;
}

TEST(RegionDecode, HandBuiltRecordFields) {
  Built b = build_record();
  auto r = decode_region(b.bytes);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->id, 0x13000000u);
  EXPECT_EQ(r->number, 1u);
  EXPECT_EQ(r->version, 3u);
  EXPECT_EQ(r->name, "Dereth");
  EXPECT_EQ(r->land_defs.num_block_length, 255);
  EXPECT_EQ(r->land_defs.square_length, 24.0f);
  EXPECT_EQ(r->land_defs.road_width, 5.0f);
  EXPECT_EQ(r->land_defs.land_height_table[0], 0.0f);
  EXPECT_EQ(r->land_defs.land_height_table[255], 510.0f);
  EXPECT_EQ(r->game_time.zero_time_of_year, 3600.0);
  EXPECT_EQ(r->game_time.zero_year, 10);
  EXPECT_EQ(r->game_time.day_length, 7620.0f);
  EXPECT_EQ(r->game_time.days_per_year, 360);
  EXPECT_EQ(r->game_time.year_spec, "P.Y.");
  ASSERT_EQ(r->game_time.times_of_day.size(), 2u);
  EXPECT_EQ(r->game_time.times_of_day[1].start, 0.5f);
  EXPECT_EQ(r->game_time.times_of_day[0].is_night, 1u);
  EXPECT_EQ(r->game_time.times_of_day[1].name, "Midsong");
  ASSERT_EQ(r->game_time.days_of_the_week.size(), 1u);
  EXPECT_EQ(r->game_time.days_of_the_week[0], "FirstDay");
  ASSERT_EQ(r->game_time.seasons.size(), 1u);
  EXPECT_EQ(r->game_time.seasons[0].name, "Morningthaw");
  EXPECT_EQ(r->parts_mask, 0x210u);
  ASSERT_TRUE(r->sky.has_value());
  EXPECT_EQ(r->sky->tick_size, 3.0);
  EXPECT_EQ(r->sky->light_tick_size, 20.0);
  ASSERT_EQ(r->sky->day_groups.size(), 1u);
  const DayGroup& g = r->sky->day_groups[0];
  EXPECT_EQ(g.chance_of_occur, 5.0f);
  EXPECT_EQ(g.name, "Sunny");
  ASSERT_EQ(g.sky_objects.size(), 2u);
  EXPECT_EQ(g.sky_objects[1].default_gfx_object_id, 0x01000A49u);
  EXPECT_EQ(g.sky_objects[1].begin_angle, -23.0f);
  EXPECT_EQ(g.sky_objects[1].tex_velocity_y, 0.5f);
  EXPECT_EQ(g.sky_objects[1].properties, 1u);
  ASSERT_EQ(g.sky_times.size(), 2u);
  // On-disk order (SkyTimeOfDay::UnPack, docs/dat.md "Records"): min/max fog come before the fog
  // colour and flag.
  EXPECT_EQ(g.sky_times[0].dir_heading, 90.0f);
  EXPECT_EQ(g.sky_times[0].dir_color, 0xFFDCDCDCu);
  EXPECT_EQ(g.sky_times[0].amb_bright, 0.4f);
  EXPECT_EQ(g.sky_times[0].amb_color, 0xFFC864FFu);
  EXPECT_EQ(g.sky_times[0].max_world_fog, 400.0f);
  EXPECT_EQ(g.sky_times[0].world_fog_color, 0xFF171728u);
  EXPECT_EQ(g.sky_times[0].world_fog, 1);
  EXPECT_EQ(g.sky_times[1].min_world_fog, 10.0f);
  ASSERT_EQ(g.sky_times[1].sky_obj_replace.size(), 1u);
  const SkyObjectReplace& rep = g.sky_times[1].sky_obj_replace[0];
  EXPECT_EQ(rep.object_index, 1u);
  EXPECT_EQ(rep.gfx_obj_id, 0x01002222u);
  EXPECT_EQ(rep.rotate, 45.0f);
  EXPECT_EQ(rep.transparent, 50.0f);
  EXPECT_EQ(rep.luminosity, -1.0f);
  EXPECT_EQ(rep.max_bright, 80.0f);
  EXPECT_FALSE(r->sound.has_value());
  EXPECT_FALSE(r->scene.has_value());
  ASSERT_TRUE(r->terrain.has_value());
  ASSERT_EQ(r->terrain->terrain_types.size(), 1u);
  EXPECT_EQ(r->terrain->terrain_types[0].name, "Grassland");
  EXPECT_EQ(r->terrain->terrain_types[0].color, 0xFF4A944Au);
  EXPECT_EQ(r->terrain->terrain_types[0].scene_types, (std::vector<std::uint32_t>{0, 0xFFFFFFFFu}));
  const TexMerge& m = r->terrain->land_surf.tex_merge;
  EXPECT_EQ(r->terrain->land_surf.selector, 0u);
  EXPECT_EQ(m.base_tex_size, 1024u);
  ASSERT_EQ(m.corner_terrain_maps.size(), 1u);
  EXPECT_EQ(m.corner_terrain_maps[0], (TerrainAlphaMap{8, 0x05001371u}));
  ASSERT_EQ(m.side_terrain_maps.size(), 1u);
  EXPECT_EQ(m.side_terrain_maps[0], (TerrainAlphaMap{9, 0x05001441u}));
  ASSERT_EQ(m.road_maps.size(), 1u);
  EXPECT_EQ(m.road_maps[0], (RoadAlphaMap{10, 0x0500168Cu}));
  ASSERT_EQ(m.terrain_desc.size(), 1u);
  EXPECT_EQ(m.terrain_desc[0].terrain_type, 32u);
  EXPECT_EQ(m.terrain_desc[0].tex,
            (TerrainTex{0x05001458u, 2, 11, 12, 13, 14, 15, 16, 4, 0x05001786u}));
  EXPECT_EQ(r->tail, (std::vector<std::uint8_t>{0xEF, 0xBE, 0xAD, 0xDE, 1, 0, 0, 0}));
}

TEST(RegionDecode, EncodeOfDecodeIsExact) {
  Built b = build_record();
  auto r = decode_region(b.bytes);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(encode_region(*r), b.bytes);
}

TEST(RegionDecode, SyntheticRoundTripsExactly) {
  for (int groups : {0, 1, 20, 200}) {
    Region region = synthetic_region(groups, 7u + static_cast<std::uint32_t>(groups));
    std::vector<std::uint8_t> bytes = encode_region(region);
    auto back = decode_region(bytes);
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(*back, region);
    EXPECT_EQ(encode_region(*back), bytes);
  }
}

std::size_t mask_offset(const Built& b) {
  // The only u32 0x210 after the calendar is parts_mask.
  for (std::size_t i = b.times_count_offset; i + 4 <= b.bytes.size(); ++i) {
    if (b.bytes[i] == 0x10 && b.bytes[i + 1] == 0x02 && b.bytes[i + 2] == 0 &&
        b.bytes[i + 3] == 0) {
      return i;
    }
  }
  return 0;
}

TEST(RegionDecode, NoSkyBitReadsTerrainRightAfterTheMask) {
  Built b = build_record();
  const std::size_t mask_at = mask_offset(b);
  ASSERT_NE(mask_at, 0u);
  b.bytes[mask_at] = 0x00;  // keep 0x200, drop the sky bit and the sky bytes
  b.bytes.erase(b.bytes.begin() + static_cast<long>(mask_at + 4),
                b.bytes.begin() + static_cast<long>(b.terrain_offset));
  auto r = decode_region(b.bytes);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_FALSE(r->sky.has_value());
  ASSERT_TRUE(r->terrain.has_value());
  EXPECT_EQ(r->terrain->land_surf.tex_merge.base_tex_size, 1024u);
  EXPECT_EQ(r->tail.size(), 8u);
  EXPECT_EQ(encode_region(*r), b.bytes);
}

TEST(RegionDecode, SoundAndSceneComeBeforeTerrain) {
  // CSoundDesc::UnPack, CSceneType::unpack (docs/terrain-texture.md "Region parts"): SoundDesc
  // (mask 0x01) then SceneDesc (0x02), then TerrainDesc.
  Built b = build_record();
  const std::size_t mask_at = mask_offset(b);
  b.bytes[mask_at] = 0x13;
  LeBytes parts;
  parts.u32(1).u32(0x20000051u).u32(1);                  // one STB with one ambient sound
  parts.u32(7).f32(0.5f).f32(0.0f).f32(2.0f).f32(9.0f);  // stype, volume, chance, rates
  parts.u32(2).u32(0).u32(2).u32(0x12000001u).u32(0x12000002u).u32(0xFFFFFFFFu).u32(0);
  b.bytes.insert(b.bytes.begin() + static_cast<long>(b.terrain_offset), parts.b.begin(),
                 parts.b.end());
  auto r = decode_region(b.bytes);
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_TRUE(r->sound.has_value());
  ASSERT_EQ(r->sound->stb_desc.size(), 1u);
  EXPECT_EQ(r->sound->stb_desc[0].stb_id, 0x20000051u);
  ASSERT_EQ(r->sound->stb_desc[0].ambient_sounds.size(), 1u);
  EXPECT_EQ(r->sound->stb_desc[0].ambient_sounds[0], (AmbientSoundDesc{7, 0.5f, 0.0f, 2.0f, 9.0f}));
  ASSERT_TRUE(r->scene.has_value());
  ASSERT_EQ(r->scene->scene_types.size(), 2u);
  EXPECT_EQ(r->scene->scene_types[0].stb_index, 0u);
  EXPECT_EQ(r->scene->scene_types[0].scenes,
            (std::vector<std::uint32_t>{0x12000001u, 0x12000002u}));
  EXPECT_EQ(r->scene->scene_types[1].stb_index, 0xFFFFFFFFu);
  EXPECT_TRUE(r->scene->scene_types[1].scenes.empty());
  ASSERT_TRUE(r->terrain.has_value());
  EXPECT_EQ(r->terrain->terrain_types[0].name, "Grassland");
  EXPECT_EQ(encode_region(*r), b.bytes);
}

TEST(RegionDecode, PalShiftSelectorIsRejectedWithItsOffset) {
  Built b = build_record();
  b.bytes[b.selector_offset] = 1;
  auto r = decode_region(b.bytes);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kUnsupported);
  EXPECT_NE(r.error().message.find("byte offset " + std::to_string(b.selector_offset)),
            std::string::npos)
      << r.error().message;
  EXPECT_NE(r.error().message.find("0x13000000"), std::string::npos) << r.error().message;
}

TEST(RegionDecode, RecordEndingAfterSkyHasNoTerrain) {
  Built b = build_record();
  b.bytes.resize(b.terrain_offset);
  auto r = decode_region(b.bytes);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_FALSE(r->terrain.has_value());
  EXPECT_TRUE(r->tail.empty());
  EXPECT_EQ(encode_region(*r), b.bytes);
}

TEST(RegionDecode, VersionOtherThanThreeIsRejected) {
  for (std::uint32_t v : {0u, 2u, 4u, 0xFFFFFFFFu}) {
    Built b = build_record(v);
    auto r = decode_region(b.bytes);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::kBadVersion);
    EXPECT_NE(r.error().message.find("byte offset 8"), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find("0x13000000"), std::string::npos) << r.error().message;
  }
}

TEST(RegionDecode, CountLargerThanBytesRemainingIsRejected) {
  Built b = build_record();
  // times_of_day count = 0x10000000: each entry needs >= 12 bytes, far beyond the record.
  b.bytes[b.times_count_offset + 3] = 0x10;
  auto r = decode_region(b.bytes);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kBadCount);
  EXPECT_NE(r.error().message.find("byte offset " + std::to_string(b.times_count_offset)),
            std::string::npos)
      << r.error().message;
}

TEST(RegionDecode, StringLongerThanRecordIsRejected) {
  Built b = build_record();
  b.bytes[12] = 0xF0;  // name length 0x00F0 + 6... still fits? make it huge:
  b.bytes[13] = 0xFE;  // 0xFEF0 > remaining
  auto r = decode_region(b.bytes);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kBadCount);
  EXPECT_NE(r.error().message.find("byte offset 12"), std::string::npos) << r.error().message;
}

TEST(RegionDecode, LongStringEscapeIsRead) {
  // u16 0xFFFF then a u32 length (docs/dat.md "Records"): 2 + 4 + 6 = 12 bytes, already aligned.
  LeBytes w;
  w.u32(0x13000000).u32(1).u32(3).u16(0xFFFF).u32(6);
  for (char c : std::string("Dereth")) w.u8(static_cast<std::uint8_t>(c));
  Built b = build_record();
  std::vector<std::uint8_t> bytes = w.b;
  bytes.insert(bytes.end(), b.bytes.begin() + 20, b.bytes.end());  // skip the short name
  auto r = decode_region(bytes);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->name, "Dereth");
  EXPECT_EQ(r->land_defs.lblock_length, 8);
}

TEST(RegionDecode, ReplaceObjectIndexOutOfRangeIsRejected) {
  Built b = build_record(3, 2);  // the day group has 2 objects: index 2 is out of range
  auto r = decode_region(b.bytes);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kBadIndex);
  EXPECT_NE(r.error().message.find("object_index 2"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("byte offset"), std::string::npos) << r.error().message;
}

TEST(RegionDecode, EveryTruncationIsAnError) {
  Built b = build_record();
  for (std::size_t n = 0; n < b.tail_offset; ++n) {
    if (n == b.terrain_offset) continue;  // ends right after SkyDesc: a record with no terrain
    std::vector<std::uint8_t> cut(b.bytes.begin(), b.bytes.begin() + static_cast<long>(n));
    auto r = decode_region(cut);
    ASSERT_FALSE(r.ok()) << "prefix " << n << " decoded";
    EXPECT_TRUE(r.error().code == ErrorCode::kTruncated || r.error().code == ErrorCode::kBadCount)
        << n << ": " << r.error().message;
  }
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
