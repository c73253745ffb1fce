// Test data for the dat check (docs/check.md): a portal and a cell dat holding one or more
// records of every supported type (the geometry records are docs/assets.md's worked examples,
// the texture records come from their encoders), and the same dats with one corrupt record per
// corruption class added. Each injected record's expected failure (stage, code, byte offset) is
// worked out from the record layouts in docs/assets.md and docs/dat.md, in the comments.
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "aclight/bsp.hpp"
#include "aclight/dat.hpp"
#include "aclight/dat_check.hpp"
#include "aclight/landblock.hpp"
#include "aclight/load_region.hpp"
#include "aclight/palette.hpp"
#include "aclight/region.hpp"
#include "aclight/surface.hpp"
#include "aclight/texture.hpp"
#include "assets/worked_examples.hpp"
#include "support/temp_dir.hpp"

namespace aclight::test {

struct Record {
  std::uint32_t id;
  std::vector<std::uint8_t> bytes;
  bool compress = false;
};

inline std::vector<std::uint8_t> with_id(std::vector<std::uint8_t> b, std::uint32_t id) {
  put_u32(b, 0, id);
  return b;
}

inline Palette test_palette(std::uint32_t id) {
  Palette p;
  p.id = id;
  for (std::uint32_t i = 0; i < 256; ++i) p.colors.push_back(0xFF000000u | (i * 0x010101u));
  return p;
}

inline RenderSurface test_render_surface(std::uint32_t id, PixelFormat format, std::uint32_t w,
                                         std::uint32_t h, std::size_t data_length,
                                         std::uint32_t palette = 0) {
  RenderSurface rs;
  rs.id = id;
  rs.data_category = 4;
  rs.width = w;
  rs.height = h;
  rs.format = format;
  rs.data.resize(data_length);
  for (std::size_t i = 0; i < data_length; ++i) rs.data[i] = static_cast<std::uint8_t>(i * 13);
  rs.default_palette_id = palette;
  return rs;
}

inline std::vector<std::uint8_t> textured_surface(std::uint32_t texture) {
  Surface s;
  s.type = kSurfaceBase1Image;
  s.texture_id = texture;
  s.diffuse = 1.0f;
  return encode_surface(s);
}

inline std::vector<std::uint8_t> surface_texture(std::uint32_t id,
                                                 std::vector<std::uint32_t> levels) {
  SurfaceTexture st;
  st.id = id;
  st.levels = std::move(levels);
  return encode_surface_texture(st);
}

// One record (or more) of every portal type: counts per type
//   gfxobj 1, setup 1, palette 1, surface_texture 1, render_surface 3, surface 2,
//   environment 1, gfxobj_degrade 1, region 1, unknown 2.
inline std::vector<Record> good_portal_records() {
  Surface solid;
  solid.type = kSurfaceBase1Solid;
  solid.color = 0xFF804020u;
  solid.translucency = 0.5f;
  return {
      {0x01000001, gfxobj_worked_example()},
      {0x02000001, setup_worked_example(), true},
      {0x03000001, {1, 2, 3, 4}},  // an animation: no decoder
      {0x04000001, encode_palette(test_palette(0x04000001))},
      {0x05000001, surface_texture(0x05000001, {0x06000002})},
      {0x06000001,
       encode_render_surface(test_render_surface(0x06000001, PixelFormat::kA8R8G8B8, 2, 2, 16))},
      {0x06000002, encode_render_surface(
                       test_render_surface(0x06000002, PixelFormat::kP8, 4, 2, 8, 0x04000001))},
      {0x06000003,
       encode_render_surface(test_render_surface(0x06000003, PixelFormat::kDxt1, 4, 4, 8))},
      {0x08000001, textured_surface(0x05000001)},
      {0x08000002, encode_surface(solid)},
      {0x0D000001, environment_worked_example()},
      {0x0E000001, {9, 9, 9, 9, 9, 9, 9, 9}},  // a table: no decoder
      // GfxObjDegradeInfo: one level, 0x01000001, mode 1, distances 0, 10, 25.
      {0x11000001, hex("01 00 00 11 01 00 00 00 01 00 00 01 01 00 00 00 "
                       "00 00 00 00 00 00 20 41 00 00 C8 41")},
      {kRegionRecordId, encode_region(builtin_region())},
  };
}

inline std::vector<std::uint8_t> landblock_bytes(std::uint32_t id) {
  Landblock block;
  block.id = id;
  for (int i = 0; i < kLandblockVertices; ++i) {
    block.terrain[i] = static_cast<std::uint16_t>(i * 4);
    block.height[i] = static_cast<std::uint8_t>(i);
  }
  return encode_landblock(block);
}

// Cell dat: landblock 1, landblock_info 1, env_cell 1, unknown 1.
inline std::vector<Record> good_cell_records() {
  return {
      {0xA9B40001, {0, 0, 0, 0}},  // an outdoor cell number: no record type
      {0xA9B40100, env_cell_worked_example()},
      {0xA9B4FFFE, landblock_info_worked_example()},
      {0xA9B4FFFF, landblock_bytes(0xA9B4FFFF), true},
  };
}

// A failure the check must report for an injected record.
struct Expected {
  std::uint32_t id;
  AssetType type;
  DatCheckStage stage;
  ErrorCode code;
  std::uint64_t offset;  // for kRead: filled in from the dat (the block's file offset)
};

// GfxObj whose drawing BSP is a chain of BPnn nodes (a positive child only) deeper than
// kMaxBspDepth: the worked example up to its drawing tree (byte 0x0A3), then 4096 node heads
// of tag + plane (20 bytes each). The decoder stops when the 4097th level would start, at byte
// 0x0A3 + 4096 × 20 = 82083.
inline std::vector<std::uint8_t> too_deep_gfxobj(std::uint32_t id) {
  std::vector<std::uint8_t> b = gfxobj_worked_example();
  b.resize(0x0A3);
  put_u32(b, 0, id);
  for (std::size_t k = 0; k < kMaxBspDepth; ++k) {
    const std::size_t at = b.size();
    b.resize(at + 20, 0);
    put_u32(b, at, kBspBPnn);
  }
  return b;
}

struct Injected {
  std::vector<Record> records;
  std::vector<Expected> failures;
};

// The portal corruption classes, one record each (ids not named by any good record).
inline Injected portal_corruptions() {
  Injected in;
  // Truncated record: id and two bytes of flags; reading flags (byte 4) needs 4, 2 remain.
  std::vector<std::uint8_t> truncated = with_id(gfxobj_worked_example(), 0x01000002);
  truncated.resize(6);
  in.records.push_back({0x01000002, truncated});
  in.failures.push_back(
      {0x01000002, AssetType::kGfxObj, DatCheckStage::kDecode, ErrorCode::kTruncated, 4});
  // Bad vertex index: the triangle's first vertex id (byte 0x09A) is 7 of 3 vertices.
  std::vector<std::uint8_t> bad_vertex = with_id(gfxobj_worked_example(), 0x01000003);
  bad_vertex[0x09A] = 7;
  in.records.push_back({0x01000003, bad_vertex});
  in.failures.push_back(
      {0x01000003, AssetType::kGfxObj, DatCheckStage::kDecode, ErrorCode::kBadIndex, 0x09A});
  // BSP deeper than the limit.
  in.records.push_back({0x01000004, too_deep_gfxobj(0x01000004)});
  in.failures.push_back(
      {0x01000004, AssetType::kGfxObj, DatCheckStage::kDecode, ErrorCode::kTreeTooDeep, 82083});
  // Count overflow: the Setup's part count (byte 8) claims 0x10000000 parts.
  std::vector<std::uint8_t> setup = with_id(setup_worked_example(), 0x02000002);
  put_u32(setup, 8, 0x10000000u);
  in.records.push_back({0x02000002, setup});
  in.failures.push_back(
      {0x02000002, AssetType::kSetup, DatCheckStage::kDecode, ErrorCode::kBadCount, 8});
  // Broken zlib stream: a compressed palette whose deflate data is damaged (docs/dat.md: the
  // stored bytes are u32 inflated size, then the zlib stream); patched in after the build.
  in.records.push_back({0x04000002, encode_palette(test_palette(0x04000002)), true});
  in.failures.push_back(
      {0x04000002, AssetType::kPalette, DatCheckStage::kRead, ErrorCode::kBadZlib, 0});
  // A SurfaceTexture of 3 levels: it decodes, but the Surface naming it (orig_texture_id at
  // byte 4) cannot pick a level.
  in.records.push_back(
      {0x05000002, surface_texture(0x05000002, {0x06000001, 0x06000001, 0x06000001})});
  in.records.push_back({0x08000003, textured_surface(0x05000002)});
  in.failures.push_back(
      {0x08000003, AssetType::kSurface, DatCheckStage::kTexture, ErrorCode::kBadCount, 4});
  // Texture size mismatch: 4 × 4 A8R8G8B8 needs 64 bytes; data_length (byte 20) says 60.
  in.records.push_back({0x06000004, encode_render_surface(test_render_surface(
                                        0x06000004, PixelFormat::kA8R8G8B8, 4, 4, 60))});
  in.failures.push_back(
      {0x06000004, AssetType::kRenderSurface, DatCheckStage::kDecode, ErrorCode::kBadValue, 20});
  // Unknown pixel format 0x12345678 (bpp 0, so data_length 0 passes the size rule): decode_texture
  // rejects the format at byte 16.
  in.records.push_back(
      {0x06000005, encode_render_surface(test_render_surface(
                       0x06000005, static_cast<PixelFormat>(0x12345678u), 2, 2, 0))});
  in.failures.push_back(
      {0x06000005, AssetType::kRenderSurface, DatCheckStage::kPixels, ErrorCode::kUnsupported, 16});
  // Broken block chain: a 32 × 32 A8R8G8B8 texture (4120 bytes, 5 blocks of 1024) whose first
  // block link carries the free mark; patched in after the build.
  in.records.push_back({0x06000006, encode_render_surface(test_render_surface(
                                        0x06000006, PixelFormat::kA8R8G8B8, 32, 32, 4096))});
  in.failures.push_back({0x06000006, AssetType::kRenderSurface, DatCheckStage::kRead,
                         ErrorCode::kFreeBlockInChain, 0});
  // Bad region: version 2 (byte 8); the client takes only 3.
  std::vector<std::uint8_t> region = encode_region(builtin_region());
  put_u32(region, 0, 0x13000001u);
  put_u32(region, 8, 2);
  in.records.push_back({0x13000001, region});
  in.failures.push_back(
      {0x13000001, AssetType::kRegion, DatCheckStage::kDecode, ErrorCode::kBadVersion, 8});
  return in;
}

// The cell corruption classes.
inline Injected cell_corruptions() {
  Injected in;
  // EnvCell counts (byte 12): 255 surfaces cannot fit in the 70 bytes that follow.
  std::vector<std::uint8_t> cell = with_id(env_cell_worked_example(), 0xA9B40101);
  cell[0x0C] = 0xFF;
  in.records.push_back({0xA9B40101, cell});
  in.failures.push_back(
      {0xA9B40101, AssetType::kEnvCell, DatCheckStage::kDecode, ErrorCode::kBadCount, 12});
  // LandBlockInfo object count (byte 8) claims 0x7FFFFFFF objects.
  std::vector<std::uint8_t> info = with_id(landblock_info_worked_example(), 0xA9B5FFFE);
  put_u32(info, 8, 0x7FFFFFFFu);
  in.records.push_back({0xA9B5FFFE, info});
  in.failures.push_back(
      {0xA9B5FFFE, AssetType::kLandblockInfo, DatCheckStage::kDecode, ErrorCode::kBadCount, 8});
  // Bad landblock: 100 of its 252 bytes.
  std::vector<std::uint8_t> block = landblock_bytes(0xA9B5FFFF);
  block.resize(100);
  in.records.push_back({0xA9B5FFFF, block});
  in.failures.push_back(
      {0xA9B5FFFF, AssetType::kLandblock, DatCheckStage::kDecode, ErrorCode::kTruncated, 100});
  return in;
}

inline void sort_by_id(std::vector<Expected>& v) {
  std::sort(v.begin(), v.end(), [](const Expected& a, const Expected& b) { return a.id < b.id; });
}

inline DatWriter writer_for(DatKind kind) {
  DatWriterOptions o;
  if (kind == DatKind::kCell) {
    o.data_set = 2;
    o.block_size = 256;
  }
  return DatWriter(o);
}

inline std::vector<std::uint8_t> build_dat(DatKind kind, const std::vector<Record>& records) {
  DatWriter w = writer_for(kind);
  for (const Record& r : records) w.add(r.id, r.bytes, r.compress);
  return w.build().value();
}

// The portal dat with every corruption class: built, then the container damage patched into
// the file bytes; `failures` gets the read failures' file offsets.
inline std::vector<std::uint8_t> corrupt_portal_dat(std::vector<Expected>& failures) {
  std::vector<Record> records = good_portal_records();
  const Injected in = portal_corruptions();
  records.insert(records.end(), in.records.begin(), in.records.end());
  std::vector<std::uint8_t> bytes = build_dat(DatKind::kPortal, records);
  auto dat = DatFile::open_memory(bytes).value();
  const DatEntry zipped = dat.find(0x04000002).value();
  const DatEntry chained = dat.find(0x06000006).value();
  // The zlib stream starts after the block link (4) and the inflated size (4); its 2-byte header
  // is kept, the deflate data after it damaged.
  for (int k = 0; k < 16; ++k) bytes[zipped.offset + 4 + 4 + 2 + k] ^= 0xA5;
  const std::uint32_t link = get_u32(bytes, chained.offset);
  put_u32(bytes, chained.offset, link | 0x80000000u);
  failures = in.failures;
  for (Expected& e : failures) {
    if (e.id == 0x04000002) e.offset = zipped.offset;
    if (e.id == 0x06000006) e.offset = chained.offset;
  }
  sort_by_id(failures);
  return bytes;
}

inline std::vector<std::uint8_t> corrupt_cell_dat(std::vector<Expected>& failures) {
  std::vector<Record> records = good_cell_records();
  const Injected in = cell_corruptions();
  records.insert(records.end(), in.records.begin(), in.records.end());
  failures = in.failures;
  sort_by_id(failures);
  return build_dat(DatKind::kCell, records);
}

}  // namespace aclight::test
