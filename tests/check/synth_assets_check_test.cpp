// check_dat and `aclight check` on the dats `aclight synth assets` writes (write_synthetic_assets,
// docs/assets.md "Synthetic assets"): every record of both dats decodes and round-trips, every
// texture resolves, and the counts and bytes per type are those of the dats' own directories.
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "aclight/dat_check.hpp"
#include "aclight/load_region.hpp"
#include "aclight/synthetic_assets.hpp"
#include "support/cli_runner.hpp"
#include "support/temp_dir.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

struct Expect {
  std::size_t count = 0;
  std::uint64_t bytes = 0;
};

// What the dat holds per type, from its directory and DatFile::read (not from the check).
std::map<AssetType, Expect> directory_counts(const DatFile& dat) {
  const DatKind kind = dat_kind_of_data_set(dat.header().data_set);
  std::map<AssetType, Expect> m;
  const std::vector<DatEntry> entries = dat.entries().value();
  for (const DatEntry& e : entries) {
    Expect& x = m[asset_type_of(e.id, kind)];
    ++x.count;
    x.bytes += dat.read(e).value().size();
  }
  return m;
}

void expect_clean(const DatFile& dat, const std::set<AssetType>& types) {
  const auto want = directory_counts(dat);
  std::set<AssetType> present;
  for (const auto& [t, x] : want) present.insert(t);
  EXPECT_EQ(present, types);
  for (unsigned jobs : {1u, 2u}) {
    DatCheckOptions o;
    o.jobs = jobs;
    const DatCheckReport r = check_dat(dat, o).value();
    EXPECT_TRUE(r.ok());
    EXPECT_TRUE(r.failures.empty());
    EXPECT_TRUE(r.round_trips.empty());
    EXPECT_TRUE(r.missing.empty());  // every Surface's texture and every palette is in the dat
    ASSERT_EQ(r.types.size(), want.size());
    for (const DatCheckTypeStats& s : r.types) {
      SCOPED_TRACE(asset_type_name(s.type));
      const Expect& x = want.at(s.type);
      EXPECT_EQ(s.count, x.count);
      EXPECT_EQ(s.decoded, x.count);
      EXPECT_EQ(s.round_trip, s.type == AssetType::kUnknown ? 0 : x.count);
      EXPECT_EQ(s.failed, 0u);
      EXPECT_EQ(s.bytes, x.bytes);
    }
  }
}

TEST(SynthAssetsCheck, EveryRecordOfBothDatsDecodesAndRoundTrips) {
  test::TempDir dir;
  for (bool compress : {false, true}) {
    const std::string out = dir.file(compress ? "z" : "plain");
    SyntheticAssetsOptions o;
    o.compress = compress;
    ASSERT_TRUE(write_synthetic_assets(out, builtin_region(), o).ok());
    expect_clean(DatFile::open(out + "/client_portal.dat").value(),
                 {AssetType::kGfxObj, AssetType::kSetup, AssetType::kPalette,
                  AssetType::kSurfaceTexture, AssetType::kRenderSurface, AssetType::kSurface,
                  AssetType::kEnvironment, AssetType::kGfxObjDegrade, AssetType::kRegion});
    expect_clean(DatFile::open(out + "/client_cell_1.dat").value(),
                 {AssetType::kLandblock, AssetType::kLandblockInfo, AssetType::kEnvCell});
  }
}

TEST(SynthAssetsCheck, CliOnSynthAssetsExitsZero) {
  if (!test::cli_built()) GTEST_SKIP() << "aclight CLI not built";
  test::TempDir dir;
  const std::string assets = dir.file("assets");
  ASSERT_EQ(test::run_cli("synth assets -o " + assets).code, 0);
  for (const char* name : {"client_portal.dat", "client_cell_1.dat"}) {
    SCOPED_TRACE(name);
    const test::CliRun r = test::run_cli("check " + assets + "/" + name + " --json");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(j["failures"].empty());
    EXPECT_TRUE(j["missing"].empty());
    for (const auto& t : j["types"]) {
      EXPECT_EQ(t["decoded"], t["count"]);
      EXPECT_EQ(t["round_trip"], t["count"]);
    }
  }
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
