#include "aclight/load_region.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace aclight
