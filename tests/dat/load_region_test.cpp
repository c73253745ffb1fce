#include "aclight/load_region.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "aclight/dat.hpp"
#include "aclight/json.hpp"
#include "aclight/region.hpp"
#include "aclight/synthetic.hpp"
#include "support/temp_dir.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

TEST(LoadRegion, EveryKindOfArgument) {
  test::TempDir dir;
  Region region = synthetic_region(3, 21);
  auto bin = encode_region(region);
  std::string text = region_to_json(region);
  test::write_bytes(dir.file("r.json"), std::vector<std::uint8_t>(text.begin(), text.end()));
  test::write_bytes(dir.file("r.bin"), bin);
  for (bool pre_tod : {false, true}) {
    DatWriterOptions o;
    o.pre_tod = pre_tod;
    DatWriter w(o);
    w.add(1, {1, 2});
    w.add(kRegionRecordId, bin, !pre_tod);
    ASSERT_TRUE(w.write(dir.file("portal.dat")).ok());
    auto from_dat = load_region(dir.file("portal.dat"));
    ASSERT_TRUE(from_dat.ok()) << from_dat.error().message;
    EXPECT_EQ(*from_dat, region);
  }
  auto from_json = load_region(dir.file("r.json"));
  ASSERT_TRUE(from_json.ok()) << from_json.error().message;
  EXPECT_EQ(*from_json, region);
  auto from_bin = load_region(dir.file("r.bin"));
  ASSERT_TRUE(from_bin.ok()) << from_bin.error().message;
  EXPECT_EQ(*from_bin, region);
  auto builtin = load_region("builtin");
  ASSERT_TRUE(builtin.ok());
  EXPECT_EQ(*builtin, builtin_region());
}

TEST(LoadRegion, ErrorsNameTheFile) {
  test::TempDir dir;
  auto missing = load_region(dir.file("none.json"));
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, ErrorCode::kIo);
  test::write_bytes(dir.file("bad.json"), {'{', '"', 'v'});
  auto bad = load_region(dir.file("bad.json"));
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, ErrorCode::kParse);
  EXPECT_NE(bad.error().message.find("bad.json"), std::string::npos);
  DatWriter w;
  w.add(1, {1});
  ASSERT_TRUE(w.write(dir.file("noregion.dat")).ok());
  auto none = load_region(dir.file("noregion.dat"));
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().code, ErrorCode::kNotFound);
  EXPECT_NE(none.error().message.find("0x13000000"), std::string::npos);
}

// The kind of a REGION path is decided before any parse (issue 15: a directory was "out of
// memory", an empty file or a PNG a JSON parse error); each message names the path, what it is,
// and what was expected.
TEST(LoadRegion, KindsThatAreNotRegions) {
  test::TempDir dir;
  const std::string expected =
      "(expected a client_portal.dat, a region JSON file, a raw Region record (region --encode) "
      "or the word builtin)";
  std::filesystem::create_directory(dir.file("sub"));
  auto d = load_region(dir.file("sub"));
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().code, ErrorCode::kIo);
  EXPECT_EQ(d.error().message, dir.file("sub") + ": is a directory, not a region " + expected);
  auto missing = load_region(dir.file("none.json"));
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message, dir.file("none.json") + ": no such file " + expected);
  test::write_bytes(dir.file("empty.dat"), {});
  auto empty = load_region(dir.file("empty.dat"));
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.error().code, ErrorCode::kTruncated);
  EXPECT_EQ(empty.error().message, dir.file("empty.dat") + ": empty file " + expected);
  // The PNG signature (89 50 4E 47 0D 0A 1A 0A) and other bytes: kBadMagic, the kind named.
  test::write_bytes(dir.file("a.png"), {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n', 0, 0, 0, 13});
  auto png = load_region(dir.file("a.png"));
  ASSERT_FALSE(png.ok());
  EXPECT_EQ(png.error().code, ErrorCode::kBadMagic);
  EXPECT_NE(png.error().message.find(dir.file("a.png") + ": a PNG image, not a region"),
            std::string::npos)
      << png.error().message;
  test::write_bytes(dir.file("junk.dat"), {0x07, 1, 2, 3});
  auto junk = load_region(dir.file("junk.dat"));
  ASSERT_FALSE(junk.ok());
  EXPECT_NE(junk.error().message.find("a file starting with the byte 0x07, not a region"),
            std::string::npos)
      << junk.error().message;
  EXPECT_NE(junk.error().message.find("magic 0x5442 at byte 0x140 or 0x12C"), std::string::npos);
  // JSON after white space and a byte order mark is still JSON (and read strictly).
  const std::string text = "\xEF\xBB\xBF \n" + region_to_json(synthetic_region(1, 3));
  test::write_bytes(dir.file("bom.json"), std::vector<std::uint8_t>(text.begin(), text.end()));
  auto bom = load_region(dir.file("bom.json"));
  ASSERT_TRUE(bom.ok()) << bom.error().message;
  EXPECT_EQ(*bom, synthetic_region(1, 3));
}

TEST(LoadRegion, StrictUnlessLenient) {
  test::TempDir dir;
  std::string text = region_to_json(synthetic_region(1, 3));
  const std::size_t at = text.find("\"amb_color\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 11, "\"amb_colour\"");
  test::write_bytes(dir.file("typo.json"), std::vector<std::uint8_t>(text.begin(), text.end()));
  auto strict = load_region(dir.file("typo.json"));
  ASSERT_FALSE(strict.ok());
  EXPECT_NE(strict.error().message.find(dir.file("typo.json") +
                                        ": region JSON: sky.day_groups[0].sky_times[0].amb_colour: "
                                        "unknown key"),
            std::string::npos)
      << strict.error().message;
  auto lenient = load_region(dir.file("typo.json"), RegionJsonOptions{true});
  ASSERT_TRUE(lenient.ok()) << lenient.error().message;
  EXPECT_EQ(lenient->sky->day_groups[0].sky_times[0].amb_color, 0xFFFFFFFFu);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
