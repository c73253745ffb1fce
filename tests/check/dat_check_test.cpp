// check_dat (docs/check.md) on dats made here: the synthetic world, a portal and a cell dat with
// records of every type, and the same with one corrupt record per corruption class. Counts are
// those of what was put in; the failures are exactly the injected ids, with the stage, code and
// byte offset the record layouts give (check_fixtures.hpp).
#include "aclight/dat_check.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "aclight/synthetic.hpp"
#include "check/check_fixtures.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

using test::Expected;
using test::Record;

const DatCheckTypeStats* find_type(const DatCheckReport& r, AssetType t) {
  for (const auto& s : r.types)
    if (s.type == t) return &s;
  return nullptr;
}

std::map<AssetType, std::size_t> counts_of(const std::vector<Record>& records, DatKind kind) {
  std::map<AssetType, std::size_t> m;
  for (const Record& r : records) ++m[asset_type_of(r.id, kind)];
  return m;
}

std::uint64_t bytes_of(const std::vector<Record>& records, DatKind kind, AssetType t) {
  std::uint64_t n = 0;
  for (const Record& r : records)
    if (asset_type_of(r.id, kind) == t) n += r.bytes.size();
  return n;
}

DatCheckReport check_bytes(std::vector<std::uint8_t> bytes, DatCheckOptions options = {}) {
  auto dat = DatFile::open_memory(std::move(bytes), "test.dat");
  EXPECT_TRUE(dat.ok());
  auto report = check_dat(dat.value(), options);
  EXPECT_TRUE(report.ok()) << (report.ok() ? "" : report.error().message);
  return std::move(report).value();
}

// Every type decodes and round-trips; `unknown` records are read and counted, never failed.
void expect_all_good(const DatCheckReport& r, const std::vector<Record>& records, DatKind kind) {
  const auto counts = counts_of(records, kind);
  ASSERT_EQ(r.types.size(), counts.size());
  EXPECT_EQ(r.records, records.size());
  EXPECT_EQ(r.checked, records.size());
  EXPECT_TRUE(r.ok());
  EXPECT_FALSE(r.stopped_early);
  EXPECT_TRUE(r.round_trips.empty());
  EXPECT_TRUE(r.missing.empty());
  for (const auto& [type, n] : counts) {
    const DatCheckTypeStats* s = find_type(r, type);
    ASSERT_NE(s, nullptr) << asset_type_name(type);
    EXPECT_EQ(s->count, n) << asset_type_name(type);
    EXPECT_EQ(s->decoded, n) << asset_type_name(type);
    EXPECT_EQ(s->round_trip, type == AssetType::kUnknown ? 0 : n) << asset_type_name(type);
    EXPECT_EQ(s->failed, 0u) << asset_type_name(type);
    EXPECT_EQ(s->bytes, bytes_of(records, kind, type)) << asset_type_name(type);
    EXPECT_GE(s->seconds, 0.0);
  }
  // kUnknown is listed last, the others in AssetType order.
  for (std::size_t i = 1; i < r.types.size(); ++i) {
    if (r.types[i].type == AssetType::kUnknown) continue;
    EXPECT_LT(static_cast<int>(r.types[i - 1].type), static_cast<int>(r.types[i].type));
  }
  if (counts.count(AssetType::kUnknown)) {
    EXPECT_EQ(r.types.back().type, AssetType::kUnknown);
  }
}

void expect_failures(const DatCheckReport& r, const std::vector<Expected>& want) {
  ASSERT_EQ(r.failures.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    const DatCheckIssue& got = r.failures[i];
    const Expected& e = want[i];
    SCOPED_TRACE(format_record_id(e.id) + ": " + got.message);
    EXPECT_EQ(got.id, e.id);
    EXPECT_EQ(got.type, e.type);
    EXPECT_EQ(got.stage, e.stage);
    EXPECT_EQ(got.code, e.code);
    ASSERT_TRUE(got.offset.has_value());
    EXPECT_EQ(*got.offset, e.offset);
    EXPECT_NE(got.message.find(format_record_id(e.id)), std::string::npos);
    EXPECT_NE(got.message.find("byte offset " + std::to_string(e.offset)), std::string::npos);
  }
}

TEST(DatCheck, SyntheticWorldEveryLandblockRoundTrips) {
  test::TempDir dir;
  for (bool compress : {false, true}) {
    SyntheticWorldOptions o;
    o.blocks_x = o.blocks_y = 4;
    o.compress = compress;
    const std::string path = dir.file(compress ? "world_z.dat" : "world.dat");
    ASSERT_TRUE(write_synthetic_world(path, o).ok());
    auto dat = DatFile::open(path).value();
    DatCheckReport r = check_dat(dat).value();
    EXPECT_EQ(r.kind, DatKind::kCell);
    ASSERT_EQ(r.types.size(), 1u);
    const DatCheckTypeStats& s = r.types[0];
    EXPECT_EQ(s.type, AssetType::kLandblock);
    EXPECT_EQ(s.count, 16u);
    EXPECT_EQ(s.decoded, 16u);
    EXPECT_EQ(s.round_trip, 16u);
    EXPECT_EQ(s.failed, 0u);
    EXPECT_EQ(s.bytes, 16u * kLandblockRecordSize);
    EXPECT_TRUE(r.ok());
  }
}

TEST(DatCheck, PortalDatOfEveryTypeDecodesAndRoundTrips) {
  const auto records = test::good_portal_records();
  for (unsigned jobs : {1u, 2u, 4u}) {
    DatCheckOptions o;
    o.jobs = jobs;
    const DatCheckReport r = check_bytes(test::build_dat(DatKind::kPortal, records), o);
    EXPECT_EQ(r.kind, DatKind::kPortal);
    EXPECT_EQ(r.jobs, jobs);
    expect_all_good(r, records, DatKind::kPortal);
    EXPECT_EQ(find_type(r, AssetType::kRenderSurface)->count, 3u);
    EXPECT_EQ(find_type(r, AssetType::kSurface)->count, 2u);
    EXPECT_EQ(find_type(r, AssetType::kUnknown)->count, 2u);
  }
}

TEST(DatCheck, CellDatOfEveryTypeDecodesAndRoundTrips) {
  const auto records = test::good_cell_records();
  const DatCheckReport r = check_bytes(test::build_dat(DatKind::kCell, records));
  EXPECT_EQ(r.kind, DatKind::kCell);
  expect_all_good(r, records, DatKind::kCell);
  EXPECT_EQ(r.types.size(), 4u);  // landblock, landblock_info, env_cell, unknown
}

TEST(DatCheck, PortalCorruptionsFailExactlyTheInjectedRecords) {
  std::vector<Expected> want;
  auto bytes = test::corrupt_portal_dat(want);
  for (unsigned jobs : {1u, 2u}) {
    DatCheckOptions o;
    o.jobs = jobs;
    const DatCheckReport r = check_bytes(bytes, o);
    expect_failures(r, want);
    EXPECT_FALSE(r.ok());
    EXPECT_FALSE(r.stopped_early);
    // The good records all still decode: per type, decoded = count - failures of that type.
    std::map<AssetType, std::size_t> failed;
    for (const Expected& e : want) ++failed[e.type];
    for (const auto& s : r.types) {
      EXPECT_EQ(s.failed, failed[s.type]) << asset_type_name(s.type);
      EXPECT_EQ(s.decoded, s.count - s.failed) << asset_type_name(s.type);
    }
    EXPECT_EQ(find_type(r, AssetType::kGfxObj)->count, 4u);
    EXPECT_EQ(find_type(r, AssetType::kGfxObj)->decoded, 1u);
    // The 3-level SurfaceTexture decodes and round-trips; only its Surface fails.
    EXPECT_EQ(find_type(r, AssetType::kSurfaceTexture)->decoded, 2u);
    // round_trip counts decoded records only (round_trip <= decoded): of the six textures the
    // three good ones; the unknown-format one re-encodes fine but its pixels fail.
    EXPECT_EQ(find_type(r, AssetType::kRenderSurface)->round_trip, 3u);
    EXPECT_EQ(r.checked, r.records);
  }
}

TEST(DatCheck, CellCorruptionsFailExactlyTheInjectedRecords) {
  std::vector<Expected> want;
  const DatCheckReport r = check_bytes(test::corrupt_cell_dat(want));
  expect_failures(r, want);
  EXPECT_EQ(find_type(r, AssetType::kLandblock)->decoded, 1u);
  EXPECT_EQ(find_type(r, AssetType::kEnvCell)->decoded, 1u);
  EXPECT_EQ(find_type(r, AssetType::kLandblockInfo)->decoded, 1u);
}

TEST(DatCheck, FailFastStopsAtTheFirstFailure) {
  std::vector<Expected> want;
  auto bytes = test::corrupt_portal_dat(want);
  DatCheckOptions o;
  o.jobs = 1;  // serial: the walk is in id order, so the first failure is the lowest id
  o.fail_fast = true;
  const DatCheckReport r = check_bytes(bytes, o);
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_EQ(r.failures[0].id, 0x01000002u);
  EXPECT_TRUE(r.stopped_early);
  EXPECT_LT(r.checked, r.records);
  // Two threads: a record in flight on the other thread may fail too, but each thread stops at
  // its own first failure, so there are at most two.
  o.jobs = 2;
  const DatCheckReport r2 = check_bytes(bytes, o);
  EXPECT_GE(r2.failures.size(), 1u);
  EXPECT_LE(r2.failures.size(), 2u);
  EXPECT_TRUE(r2.stopped_early);
}

TEST(DatCheck, TypeFilterChecksOnlyThatType) {
  std::vector<Expected> want;
  auto bytes = test::corrupt_portal_dat(want);
  DatCheckOptions o;
  o.type = AssetType::kGfxObj;
  const DatCheckReport r = check_bytes(bytes, o);
  ASSERT_EQ(r.types.size(), 1u);
  EXPECT_EQ(r.types[0].type, AssetType::kGfxObj);
  EXPECT_EQ(r.types[0].count, 4u);
  EXPECT_EQ(r.types[0].failed, 3u);
  EXPECT_EQ(r.checked, 4u);
  EXPECT_FALSE(r.stopped_early);
  ASSERT_EQ(r.failures.size(), 3u);
  // A type the dat does not hold is still listed, with zeros.
  o.type = AssetType::kLandblock;
  const DatCheckReport none = check_bytes(bytes, o);
  ASSERT_EQ(none.types.size(), 1u);
  EXPECT_EQ(none.types[0].type, AssetType::kLandblock);
  EXPECT_EQ(none.types[0].count, 0u);
  EXPECT_TRUE(none.ok());
  // kUnknown: the records of no supported type.
  o.type = AssetType::kUnknown;
  const DatCheckReport unknown = check_bytes(bytes, o);
  ASSERT_EQ(unknown.types.size(), 1u);
  EXPECT_EQ(unknown.types[0].count, 2u);
  EXPECT_EQ(unknown.types[0].decoded, 2u);
}

TEST(DatCheck, MissingReferencesAreListedButNotFailures) {
  auto records = test::good_portal_records();
  // A Surface naming an absent SurfaceTexture, and a P8 texture naming an absent palette whose
  // id sits after its 8 data bytes, at byte 24 + 8 = 32.
  records.push_back({0x08000009, test::textured_surface(0x05000099)});
  records.push_back({0x06000009, encode_render_surface(test::test_render_surface(
                                     0x06000009, PixelFormat::kP8, 4, 2, 8, 0x04000099))});
  const DatCheckReport r = check_bytes(test::build_dat(DatKind::kPortal, records));
  EXPECT_TRUE(r.ok());
  ASSERT_EQ(r.missing.size(), 2u);
  EXPECT_EQ(r.missing[0].id, 0x06000009u);
  EXPECT_EQ(r.missing[0].reference, 0x04000099u);
  EXPECT_EQ(r.missing[0].offset, 32u);
  EXPECT_EQ(r.missing[0].stage, DatCheckStage::kPixels);
  EXPECT_EQ(r.missing[1].id, 0x08000009u);
  EXPECT_EQ(r.missing[1].reference, 0x05000099u);
  EXPECT_EQ(r.missing[1].offset, 4u);
  EXPECT_EQ(r.missing[1].stage, DatCheckStage::kTexture);
  EXPECT_EQ(find_type(r, AssetType::kSurface)->missing, 1u);
  EXPECT_EQ(find_type(r, AssetType::kSurface)->decoded, 3u);
  EXPECT_EQ(find_type(r, AssetType::kRenderSurface)->missing, 1u);
}

TEST(DatCheck, BrokenReferencedRecordFailsTheRecordsThatNeedIt) {
  auto records = test::good_portal_records();
  // Palette 0x04000005 holds 3 bytes (its id needs 4); the P8 texture 0x06000007 names it at
  // byte 24 + 8 = 32. SurfaceTexture 0x05000005 is truncated the same way, and Surface 0x08000005
  // names it at byte 4.
  records.push_back({0x04000005, {0x05, 0x00, 0x00}});
  records.push_back({0x06000007, encode_render_surface(test::test_render_surface(
                                     0x06000007, PixelFormat::kP8, 4, 2, 8, 0x04000005))});
  records.push_back({0x05000005, {0x05, 0x00, 0x00}});
  records.push_back({0x08000005, test::textured_surface(0x05000005)});
  const DatCheckReport r = check_bytes(test::build_dat(DatKind::kPortal, records));
  ASSERT_EQ(r.failures.size(), 4u);
  EXPECT_EQ(r.failures[0].id, 0x04000005u);
  EXPECT_EQ(r.failures[0].stage, DatCheckStage::kDecode);
  EXPECT_EQ(r.failures[1].id, 0x05000005u);
  EXPECT_EQ(r.failures[1].stage, DatCheckStage::kDecode);
  EXPECT_EQ(r.failures[2].id, 0x06000007u);
  EXPECT_EQ(r.failures[2].stage, DatCheckStage::kPixels);
  EXPECT_EQ(r.failures[2].offset, 32u);
  EXPECT_EQ(r.failures[2].code, ErrorCode::kTruncated);
  EXPECT_NE(r.failures[2].message.find("0x04000005"), std::string::npos);
  EXPECT_EQ(r.failures[3].id, 0x08000005u);
  EXPECT_EQ(r.failures[3].stage, DatCheckStage::kTexture);
  EXPECT_EQ(r.failures[3].offset, 4u);
  EXPECT_NE(r.failures[3].message.find("0x05000005"), std::string::npos);
  EXPECT_TRUE(r.missing.empty());
}

TEST(DatCheck, HighresDatSuppliesMissingRenderSurfaces) {
  auto records = test::good_portal_records();
  // 0x05000003's only level, 0x06000010, lives in the high-res dat.
  records.push_back({0x05000003, test::surface_texture(0x05000003, {0x06000010})});
  records.push_back({0x08000010, test::textured_surface(0x05000003)});
  auto portal = DatFile::open_memory(test::build_dat(DatKind::kPortal, records)).value();
  auto highres =
      DatFile::open_memory(
          test::build_dat(DatKind::kPortal,
                          {{0x06000010, encode_render_surface(test::test_render_surface(
                                            0x06000010, PixelFormat::kR5G6B5, 2, 2, 8))}}))
          .value();
  DatCheckReport without = check_dat(portal).value();
  ASSERT_EQ(without.missing.size(), 1u);
  EXPECT_EQ(without.missing[0].reference, 0x06000010u);
  DatCheckOptions o;
  o.highres = &highres;
  DatCheckReport with = check_dat(portal, o).value();
  EXPECT_TRUE(with.missing.empty());
  EXPECT_TRUE(with.ok());
}

TEST(DatCheck, RoundTripDifferencesAreListedButNotFailures) {
  auto records = test::good_cell_records();
  // A landblock with one byte after its 252: it decodes, and re-encodes to 252 bytes, so the
  // first difference is at byte 252.
  std::vector<std::uint8_t> longer = test::landblock_bytes(0xA9B6FFFF);
  longer.push_back(0x55);
  records.push_back({0xA9B6FFFF, longer});
  // A non-zero pad byte (byte 251) re-encodes as zero.
  std::vector<std::uint8_t> pad = test::landblock_bytes(0xA9B7FFFF);
  pad[251] = 1;
  records.push_back({0xA9B7FFFF, pad});
  const DatCheckReport r = check_bytes(test::build_dat(DatKind::kCell, records));
  EXPECT_TRUE(r.ok());
  ASSERT_EQ(r.round_trips.size(), 2u);
  EXPECT_EQ(r.round_trips[0].id, 0xA9B6FFFFu);
  EXPECT_EQ(r.round_trips[0].offset, 252u);
  EXPECT_EQ(r.round_trips[0].stage, DatCheckStage::kRoundTrip);
  EXPECT_EQ(r.round_trips[1].id, 0xA9B7FFFFu);
  EXPECT_EQ(r.round_trips[1].offset, 251u);
  const DatCheckTypeStats* s = find_type(r, AssetType::kLandblock);
  EXPECT_EQ(s->count, 3u);
  EXPECT_EQ(s->decoded, 3u);
  EXPECT_EQ(s->round_trip, 1u);
}

TEST(DatCheck, BrokenDirectoryIsAnError) {
  auto bytes = test::build_dat(DatKind::kPortal, test::good_portal_records());
  auto dat = DatFile::open_memory(bytes).value();
  const auto root = static_cast<std::uint32_t>(dat.header().root);
  // The root leaf's entry count (node byte 248, after the 4-byte block link) claims 62 entries.
  test::put_u32(bytes, root + 4 + 248, 62);
  auto broken = DatFile::open_memory(bytes).value();
  auto r = check_dat(broken);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kBadCount);
}

TEST(DatCheck, ProgressRunsFromZeroToTheTotal) {
  const auto records = test::good_portal_records();
  std::vector<std::size_t> seen;
  DatCheckOptions o;
  o.progress = [&](std::size_t done, std::size_t total) {
    EXPECT_EQ(total, records.size());
    seen.push_back(done);
  };
  (void)check_bytes(test::build_dat(DatKind::kPortal, records), o);
  ASSERT_GE(seen.size(), 2u);
  EXPECT_EQ(seen.front(), 0u);
  EXPECT_EQ(seen.back(), records.size());
}

TEST(DatCheck, ErrorByteOffset) {
  EXPECT_EQ(error_byte_offset("gfxobj record 0x01000002: truncated reading flags at byte offset 4 "
                              "(need 4 bytes, 2 remain)"),
            4u);
  EXPECT_EQ(error_byte_offset("x: at byte offset 123 (0x7B), then byte offset 9"), 123u);
  EXPECT_EQ(error_byte_offset("no offset here"), std::nullopt);
  EXPECT_EQ(error_byte_offset("byte offset "), std::nullopt);
  EXPECT_EQ(error_byte_offset("byte offset x1"), std::nullopt);
  EXPECT_EQ(error_byte_offset("byte offset 99999999999999999999999"), std::nullopt);
  EXPECT_EQ(error_byte_offset("at byte offset 18446744073709551615"), UINT64_MAX);
}

TEST(DatCheck, StageNames) {
  EXPECT_STREQ(dat_check_stage_name(DatCheckStage::kRead), "read");
  EXPECT_STREQ(dat_check_stage_name(DatCheckStage::kDecode), "decode");
  EXPECT_STREQ(dat_check_stage_name(DatCheckStage::kPixels), "pixels");
  EXPECT_STREQ(dat_check_stage_name(DatCheckStage::kTexture), "texture");
  EXPECT_STREQ(dat_check_stage_name(DatCheckStage::kRoundTrip), "round_trip");
  EXPECT_STREQ(dat_check_stage_name(DatCheckStage::kInternal), "internal");
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
