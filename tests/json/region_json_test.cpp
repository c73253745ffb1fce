#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "aclight/json.hpp"
#include "aclight/synthetic.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

// The example of docs/dat.md "Region JSON", with the height table filled in (i * 2).
std::string design_example() {
  std::string table;
  for (int i = 0; i < 256; ++i) table += (i ? ", " : "") + std::to_string(i * 2) + ".0";
  return R"({
  "id": 318767104, "number": 1, "version": 3, "name": "Dereth",
  "land_defs": { "num_block_length": 255, "num_block_width": 255, "square_length": 24.0,
                 "lblock_length": 8, "vertex_per_cell": 1, "max_obj_height": 200.0,
                 "sky_height": 1000.0, "road_width": 5.0, "land_height_table": [)" +
         table + R"(] },
  "game_time": { "zero_time_of_year": 3600.0, "zero_year": 10, "day_length": 7620.0,
                 "days_per_year": 360, "year_spec": "P.Y.",
                 "times_of_day": [ { "start": 0.0, "is_night": true, "name": "Darktide" } ],
                 "days_of_the_week": [ "FirstDay" ],
                 "seasons": [ { "start_date": 0, "name": "Morningthaw" } ] },
  "parts_mask": 16,
  "sky": { "tick_size": 3.0, "light_tick_size": 20.0,
           "day_groups": [ { "chance_of_occur": 5.0, "name": "Sunny",
             "sky_objects": [ { "begin_time": 0.16, "end_time": 0.94, "begin_angle": -23.0,
                                "end_angle": 203.0, "tex_velocity_x": 0.0, "tex_velocity_y": 0.0,
                                "default_gfx_object_id": 16782152, "default_pes_object_id": 0,
                                "properties": 0 } ],
             "sky_times": [ { "begin": 0.0, "dir_bright": 0.25, "dir_heading": 90.0,
                              "dir_pitch": 0.9, "dir_color": "0xFFDCDCDC", "amb_bright": 0.4,
                              "amb_color": "0xFFC864FF", "min_world_fog": 0.0,
                              "max_world_fog": 400.0, "world_fog_color": "0xFF171728",
                              "world_fog": 1,
                              "sky_obj_replace": [ { "object_index": 0, "gfx_obj_id": 0,
                                "rotate": 0.0, "transparent": -1.0, "luminosity": -1.0,
                                "max_bright": -1.0 } ] } ] } ] },
  "tail": "3q2+7w=="
})";
}

TEST(RegionJson, ReadsDesignExample) {
  auto r = region_from_json(design_example());
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->id, 0x13000000u);
  EXPECT_EQ(r->name, "Dereth");
  EXPECT_EQ(r->land_defs.land_height_table[255], 510.0f);
  EXPECT_EQ(r->game_time.times_of_day[0].is_night, 1u);
  ASSERT_TRUE(r->sky);
  const auto& g = r->sky->day_groups.at(0);
  EXPECT_EQ(g.sky_objects.at(0).begin_time, 0.16f);
  EXPECT_EQ(g.sky_objects.at(0).default_gfx_object_id, 16782152u);
  const auto& k = g.sky_times.at(0);
  EXPECT_EQ(k.dir_color, 0xFFDCDCDCu);
  EXPECT_EQ(k.amb_color, 0xFFC864FFu);
  EXPECT_EQ(k.dir_pitch, 0.9f);
  EXPECT_EQ(k.world_fog, 1);
  EXPECT_EQ(k.sky_obj_replace.at(0).luminosity, -1.0f);
  EXPECT_EQ(r->tail, (std::vector<std::uint8_t>{0xDE, 0xAD, 0xBE, 0xEF}));
}

TEST(RegionJson, WritesDesignSchema) {
  auto r = region_from_json(design_example());
  ASSERT_TRUE(r.ok());
  std::string text = region_to_json(*r);
  auto js = nlohmann::json::parse(text);
  EXPECT_EQ(js["id"], 318767104);
  EXPECT_EQ(js["land_defs"]["land_height_table"].size(), 256u);
  EXPECT_EQ(js["game_time"]["times_of_day"][0]["is_night"], true);
  EXPECT_EQ(js["sky"]["day_groups"][0]["sky_times"][0]["amb_color"], "0xFFC864FF");
  EXPECT_EQ(js["sky"]["day_groups"][0]["sky_times"][0]["world_fog"], 1);
  EXPECT_EQ(js["tail"], "3q2+7w==");
  // Float-shortest: 0.16f is written "0.16", not its double expansion 0.1599999964237213.
  EXPECT_NE(text.find("\"begin_time\": 0.16,"), std::string::npos) << text;
  EXPECT_NE(text.find("\"dir_pitch\": 0.9,"), std::string::npos);
  EXPECT_NE(text.find("\"square_length\": 24.0,"), std::string::npos);
}

TEST(RegionJson, JsonRegionJsonIsExact) {
  for (int groups : {0, 3, 40}) {
    Region region = synthetic_region(groups, 99u);
    std::string a = region_to_json(region);
    auto back = region_from_json(a);
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(*back, region);
    EXPECT_EQ(region_to_json(*back), a);
    std::string compact = region_to_json(region, -1);
    EXPECT_EQ(compact.find('\n'), std::string::npos);
    auto back2 = region_from_json(compact);
    ASSERT_TRUE(back2.ok());
    EXPECT_EQ(*back2, region);
  }
}

TEST(RegionJson, BinaryJsonBinaryIsExact) {
  Region region = synthetic_region(25, 5u);
  // Awkward values: non-finite floats, negative zero, odd bools, cp1252 bytes.
  region.land_defs.land_height_table[3] = -0.0f;
  region.land_defs.road_width = 1.0e-42f;  // subnormal
  region.sky->day_groups[0].sky_times[0].dir_pitch = std::numeric_limits<float>::infinity();
  std::uint32_t nan_bits = 0x7FC01234u;
  std::memcpy(&region.sky->day_groups[0].sky_times[0].dir_heading, &nan_bits, 4);
  region.game_time.times_of_day[2].is_night = 7;
  region.name = "D\xE9reth \x80 \x81 \"q\" \\ \n";
  std::vector<std::uint8_t> bin = encode_region(region);
  auto decoded = decode_region(bin);
  ASSERT_TRUE(decoded.ok()) << decoded.error().message;
  std::string text = region_to_json(*decoded);
  auto from_json = region_from_json(text);
  ASSERT_TRUE(from_json.ok()) << from_json.error().message;
  EXPECT_EQ(encode_region(*from_json), bin);
}

Error error_of_json(const nlohmann::json& js) {
  auto r = region_from_json(js.dump());
  EXPECT_FALSE(r.ok());
  return r.ok() ? Error{ErrorCode::kIo, ""} : r.error();
}

// docs/terrain-texture.md "Region parts": the key names of the terrain part, exactly.
std::vector<std::string> keys_of(const nlohmann::json& o) {
  std::vector<std::string> k;
  for (auto it = o.begin(); it != o.end(); ++it) k.push_back(it.key());
  std::sort(k.begin(), k.end());
  return k;
}

TEST(RegionJson, TerrainKeysFollowTheContract) {
  const Region region = synthetic_region(1, 3u);
  ASSERT_TRUE(region.terrain);
  auto js = nlohmann::json::parse(region_to_json(region));
  const auto& t = js.at("terrain");
  using V = std::vector<std::string>;
  EXPECT_EQ(keys_of(t), (V{"land_surf", "terrain_types"}));
  EXPECT_EQ(keys_of(t["terrain_types"][0]), (V{"color", "name", "scene_types"}));
  EXPECT_EQ(keys_of(t["land_surf"]), (V{"selector", "tex_merge"}));
  const auto& m = t["land_surf"]["tex_merge"];
  EXPECT_EQ(keys_of(m), (V{"base_tex_size", "corner_terrain_maps", "road_maps", "side_terrain_maps",
                           "terrain_desc"}));
  EXPECT_EQ(keys_of(m["corner_terrain_maps"][0]), (V{"tcode", "texture_id"}));
  EXPECT_EQ(keys_of(m["side_terrain_maps"][0]), (V{"tcode", "texture_id"}));
  EXPECT_EQ(keys_of(m["road_maps"][0]), (V{"rcode", "texture_id"}));
  EXPECT_EQ(keys_of(m["terrain_desc"][0]),
            (V{"detail_tex_gid", "detail_tex_tiling", "max_vert_bright", "max_vert_hue",
               "max_vert_saturate", "min_vert_bright", "min_vert_hue", "min_vert_saturate",
               "terrain_type", "tex_gid", "tex_tiling"}));
  EXPECT_EQ(m["base_tex_size"], 1024);
  EXPECT_EQ(m["corner_terrain_maps"][0]["tcode"], 8);
  EXPECT_EQ(m["terrain_desc"][32]["terrain_type"], 32);
  EXPECT_TRUE(t["terrain_types"][0]["color"].is_string());
  EXPECT_EQ(keys_of(js.at("sound")["stb_desc"][0]), (V{"ambient_sounds", "stb_id"}));
  EXPECT_EQ(keys_of(js.at("scene")["scene_types"][0]), (V{"scenes", "stb_index"}));
}

TEST(RegionJson, TerrainErrorsNameThePath) {
  auto base = nlohmann::json::parse(region_to_json(synthetic_region(1, 3u)));
  {
    auto js = base;
    js["terrain"]["land_surf"]["selector"] = 1;
    Error e = error_of_json(js);
    EXPECT_EQ(e.code, ErrorCode::kUnsupported);
    EXPECT_NE(e.message.find("terrain.land_surf.selector"), std::string::npos) << e.message;
  }
  {
    auto js = base;
    js["terrain"]["land_surf"]["tex_merge"]["terrain_desc"][3]["tex_gid"] = -5;
    Error e = error_of_json(js);
    EXPECT_NE(e.message.find("terrain.land_surf.tex_merge.terrain_desc[3].tex_gid"),
              std::string::npos)
        << e.message;
  }
  {
    auto js = base;
    js["parts_mask"] = 0x10 | 0x200;  // "sound" and "scene" present without their bits
    Error e = error_of_json(js);
    EXPECT_NE(e.message.find("parts_mask"), std::string::npos) << e.message;
  }
}

TEST(RegionJson, OlderTailFormDecodesIntoFields) {
  // A region JSON written before the terrain parts were fields: the bytes after SkyDesc in
  // "tail". Reading it gives the same Region as the binary decoder.
  const Region region = synthetic_region(2, 8u);
  const std::vector<std::uint8_t> bin = encode_region(region);
  Region old = region;
  old.sound.reset();
  old.scene.reset();
  old.terrain.reset();
  old.tail.clear();
  const std::vector<std::uint8_t> head = encode_region(old);
  old.tail.assign(bin.begin() + static_cast<long>(head.size()), bin.end());
  auto back = region_from_json(region_to_json(old));
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(*back, region);
}

TEST(RegionJson, ColoursReadFromIntegerOrString) {
  auto js = nlohmann::json::parse(design_example());
  js["sky"]["day_groups"][0]["sky_times"][0]["amb_color"] = 4291323135u;  // 0xFFC864FF
  js["sky"]["day_groups"][0]["sky_times"][0]["dir_color"] = "0xff102030";
  auto r = region_from_json(js.dump());
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->sky->day_groups[0].sky_times[0].amb_color, 0xFFC864FFu);
  EXPECT_EQ(r->sky->day_groups[0].sky_times[0].dir_color, 0xFF102030u);
}

Error error_of(const nlohmann::json& js) {
  auto r = region_from_json(js.dump());
  EXPECT_FALSE(r.ok());
  return r.ok() ? Error{ErrorCode::kIo, ""} : r.error();
}

TEST(RegionJson, Errors) {
  auto base = nlohmann::json::parse(design_example());
  {
    auto r = region_from_json("{ \"id\": ");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::kParse);
  }
  {
    auto js = base;
    js["version"] = 4;
    EXPECT_EQ(error_of(js).code, ErrorCode::kBadVersion);
  }
  {
    auto js = base;
    js["land_defs"]["land_height_table"].erase(0);
    Error e = error_of(js);
    EXPECT_EQ(e.code, ErrorCode::kBadCount);
    EXPECT_NE(e.message.find("land_defs.land_height_table"), std::string::npos) << e.message;
  }
  {
    auto js = base;
    js["sky"]["day_groups"][0]["sky_times"][0]["sky_obj_replace"][0]["object_index"] = 1;
    Error e = error_of(js);
    EXPECT_EQ(e.code, ErrorCode::kBadIndex);
    EXPECT_NE(e.message.find("sky.day_groups[0].sky_times[0].sky_obj_replace[0].object_index"),
              std::string::npos)
        << e.message;
  }
  {
    auto js = base;
    js["sky"]["day_groups"][0]["sky_times"][0]["amb_color"] = "blue";
    Error e = error_of(js);
    EXPECT_EQ(e.code, ErrorCode::kParse);
    EXPECT_NE(e.message.find("amb_color"), std::string::npos) << e.message;
  }
  {
    auto js = base;
    js["parts_mask"] = 0;
    EXPECT_EQ(error_of(js).code, ErrorCode::kBadValue);
  }
  {
    auto js = base;
    js["game_time"]["zero_year"] = 1e300;
    EXPECT_EQ(error_of(js).code, ErrorCode::kParse);
  }
  {
    auto js = base;
    js["land_defs"]["square_length"] = 1e300;
    EXPECT_EQ(error_of(js).code, ErrorCode::kBadValue);
  }
  {
    auto js = base;
    js["name"] = "\xE6\x97\xA5";
    Error e = error_of(js);
    EXPECT_NE(e.message.find("name"), std::string::npos) << e.message;
  }
  {
    auto js = base;
    js["tail"] = "###";
    EXPECT_EQ(error_of(js).code, ErrorCode::kParse);
  }
  {
    auto js = base;
    js["default_gfx_object_id"] = -1;  // an unknown key: an error, ignored when lenient
    EXPECT_EQ(error_of(js).code, ErrorCode::kParse);
    EXPECT_TRUE(region_from_json(js.dump(), RegionJsonOptions{true}).ok());
    js["id"] = -1;
    auto r = region_from_json(js.dump(), RegionJsonOptions{true});
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::kBadValue);
  }
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
