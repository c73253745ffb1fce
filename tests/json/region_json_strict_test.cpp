// RegionJsonStrict: strict reading (the default) names an unknown or a missing key by its JSON
// path; lenient reading keeps the struct defaults and ignores unknown keys (docs/dat.md "Strict
// and lenient reading", json.hpp RegionJsonOptions).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "aclight/json.hpp"
#include "aclight/synthetic.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

// A complete region as the writer emits it: 2 day groups with sky objects, keyframes and
// replaces (synthetic.hpp).
nlohmann::ordered_json complete() {
  return nlohmann::ordered_json::parse(region_to_json(synthetic_region(2, 7)));
}

Error strict_error(const nlohmann::ordered_json& js) {
  auto r = region_from_json(js.dump());
  EXPECT_FALSE(r.ok());
  return r.ok() ? Error{ErrorCode::kIo, "(no error)"} : r.error();
}

Region lenient(const nlohmann::ordered_json& js) {
  auto r = region_from_json(js.dump(), RegionJsonOptions{true});
  EXPECT_TRUE(r.ok()) << r.error().message;
  return r.ok() ? *r : Region{};
}

TEST(RegionJsonStrict, TheWritersOutputIsComplete) {
  const Region region = synthetic_region(2, 7);
  ASSERT_FALSE(region.sky->day_groups[1].sky_times.empty());
  auto r = region_from_json(region_to_json(region));
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(*r, region);
}

TEST(RegionJsonStrict, ATypoIsNamedAsItselfWithTheKeyItReplaces) {
  auto js = complete();
  auto& key = js["sky"]["day_groups"][1]["sky_times"][2];
  const std::uint32_t amb = std::stoul(key["amb_color"].get<std::string>(), nullptr, 16);
  ASSERT_NE(amb, 0xFFFFFFFFu);  // so that the lenient default below is visible
  key["amb_colour"] = key["amb_color"];
  key.erase("amb_color");
  const Error e = strict_error(js);
  EXPECT_EQ(e.code, ErrorCode::kParse);
  EXPECT_EQ(e.message,
            "region JSON: sky.day_groups[1].sky_times[2].amb_colour: unknown key (did you mean "
            "\"amb_color\"?) (--lenient ignores it)");
  // Lenient: the key is ignored and amb_color keeps SkyTimeOfDay's default, opaque white.
  EXPECT_EQ(lenient(js).sky->day_groups[1].sky_times[2].amb_color, 0xFFFFFFFFu);
}

TEST(RegionJsonStrict, AMissingKeyIsNamedByItsPath) {
  {
    auto js = complete();
    js["sky"]["day_groups"][0]["sky_times"][1].erase("begin");
    const Error e = strict_error(js);
    EXPECT_EQ(e.code, ErrorCode::kParse);
    EXPECT_EQ(e.message, "region JSON: sky.day_groups[0].sky_times[1].begin: missing required key");
    EXPECT_EQ(lenient(js).sky->day_groups[0].sky_times[1].begin, 0.0f);
  }
  {
    auto js = complete();
    js.erase("land_defs");
    EXPECT_EQ(strict_error(js).message, "region JSON: land_defs: missing required key");
    EXPECT_EQ(lenient(js).land_defs.square_length, LandDefs{}.square_length);
  }
  {
    auto js = complete();
    js["game_time"]["seasons"][0].erase("name");
    EXPECT_EQ(strict_error(js).message,
              "region JSON: game_time.seasons[0].name: missing required key");
  }
  {
    auto js = complete();
    js["sky"]["day_groups"][0]["sky_objects"][0]["properties_"] = 1;
    EXPECT_EQ(strict_error(js).message,
              "region JSON: sky.day_groups[0].sky_objects[0].properties_: unknown key (did you "
              "mean \"properties\"?) (--lenient ignores it)");
  }
  {
    auto js = complete();
    js["colour_scheme"] = "warm";  // nothing near: no suggestion
    EXPECT_EQ(strict_error(js).message,
              "region JSON: colour_scheme: unknown key (--lenient ignores it)");
  }
}

TEST(RegionJsonStrict, WhatMayBeAbsentOrIgnored) {
  auto js = complete();
  // Arrays, parts_mask (derived from the parts present), tail, and the parts themselves.
  js["sky"]["day_groups"][0]["sky_times"][0].erase("sky_obj_replace");
  js["game_time"].erase("days_of_the_week");
  js.erase("parts_mask");
  js.erase("tail");
  js.erase("sound");
  js.erase("scene");
  js.erase("terrain");
  // "aclight_sample" is a note, at any level (data/builtin_region.json).
  js["aclight_sample"] = "a note";
  js["sky"]["day_groups"][1]["aclight_sample"] = "a note";
  auto r = region_from_json(js.dump());
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_TRUE(r->sky->day_groups[0].sky_times[0].sky_obj_replace.empty());
  EXPECT_TRUE(r->game_time.days_of_the_week.empty());
  EXPECT_EQ(r->parts_mask, kRegionPartSky);
  EXPECT_TRUE(r->tail.empty());
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
