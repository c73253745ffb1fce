// A landblock record of client_cell_1.dat (CLandBlockStruct::UnPack, docs/dat.md "Records"):
// id, has_objects, 81 terrain words and 81 height indices, indexed i = 9·x + y (x east, y north).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "aclight/export.hpp"
#include "aclight/result.hpp"

namespace aclight {

inline constexpr int kLandblockSide = 9;  // vertices per side at full resolution
inline constexpr int kLandblockVertices = 81;
inline constexpr std::size_t kLandblockRecordSize = 252;

struct Landblock {
  std::uint32_t id = 0;           // 0xXXYYFFFF
  std::uint32_t has_objects = 0;  // u32 bool in the file, kept whole
  std::array<std::uint16_t, kLandblockVertices> terrain{};
  std::array<std::uint8_t, kLandblockVertices> height{};

  static constexpr int index(int x, int y) { return 9 * x + y; }
  int block_x() const { return static_cast<int>((id >> 24) & 0xFF); }
  int block_y() const { return static_cast<int>((id >> 16) & 0xFF); }

  // Terrain word fields (docs/terrain.md).
  static constexpr int road(std::uint16_t w) { return w & 0x3; }
  static constexpr int type(std::uint16_t w) { return (w >> 2) & 0x1F; }
  static constexpr int scenery(std::uint16_t w) { return (w >> 11) & 0x1F; }
  int road(int i) const { return road(terrain[i]); }
  int type(int i) const { return type(terrain[i]); }
  int scenery(int i) const { return scenery(terrain[i]); }

  friend bool operator==(const Landblock&, const Landblock&) = default;
};

// The landblock DID for block (x, y): 0xXXYYFFFF.
constexpr std::uint32_t landblock_id(int block_x, int block_y) {
  return (static_cast<std::uint32_t>(block_x & 0xFF) << 24) |
         (static_cast<std::uint32_t>(block_y & 0xFF) << 16) | 0xFFFFu;
}

// Decodes a 252-byte landblock record (a shorter record is an error naming the offset).
ACLIGHT_API Result<Landblock> decode_landblock(std::span<const std::uint8_t> bytes);
ACLIGHT_API std::vector<std::uint8_t> encode_landblock(const Landblock& block);

}  // namespace aclight
