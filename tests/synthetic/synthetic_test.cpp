// The synthetic world is test data, not retail data, but tests, benchmarks and relight-world
// timings are built on it, so its output is pinned: a change to the height field, the terrain
// types, roads or scenery changes the golden hash below and has to be made knowingly.
#include "aclight/synthetic.hpp"

#include <gtest/gtest.h>

#include <cstdint>

#include "aclight/landblock.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

// FNV-1a, 64 bits: offset basis 0xCBF29CE484222325, prime 0x100000001B3.
std::uint64_t fnv1a(std::uint64_t h, std::span<const std::uint8_t> bytes) {
  for (const std::uint8_t b : bytes) h = (h ^ b) * 0x100000001B3ull;
  return h;
}

// The encoded records of a 16 × 16 patch at (x0, y0) with `seed`, hashed in id order.
std::uint64_t patch_hash(int x0, int y0, std::uint32_t seed) {
  std::uint64_t h = 0xCBF29CE484222325ull;
  for (int x = x0; x < x0 + 16; ++x) {
    for (int y = y0; y < y0 + 16; ++y)
      h = fnv1a(h, encode_landblock(synthetic_landblock(x, y, seed)));
  }
  return h;
}

TEST(SyntheticLandblock, OutputIsPinnedByGoldenHashes) {
  // Computed once from this implementation (the data has no other definition); the south-west
  // corner, the middle of the world and the north-east corner, with the default seed and another.
  EXPECT_EQ(patch_hash(0, 0, 1), 0x6BFAFDF3DFBBB8E1ull);
  EXPECT_EQ(patch_hash(120, 120, 1), 0x232F9B07D0F96F72ull);
  EXPECT_EQ(patch_hash(239, 239, 1), 0x3DD0DAC7EECC2C3Bull);
  EXPECT_EQ(patch_hash(0, 0, 7), 0xE9E706EA1A0AB75Dull);
}

TEST(SyntheticLandblock, DeterministicAndSeeded) {
  EXPECT_EQ(synthetic_landblock(40, 50, 3), synthetic_landblock(40, 50, 3));
  EXPECT_NE(synthetic_landblock(40, 50, 3).height, synthetic_landblock(40, 50, 4).height);
  EXPECT_EQ(synthetic_landblock(40, 50).id, 0x2832FFFFu);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
