// Synthetic data for tests, benchmarks and the CLI: a Dereth-like region with any number of day
// groups, and a whole-world cell dat (255 x 255 = 65,025 landblocks with smooth height fields).
// Everything is deterministic in the seed. Nothing here is retail data.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "aclight/export.hpp"
#include "aclight/landblock.hpp"
#include "aclight/region.hpp"
#include "aclight/result.hpp"

namespace aclight {

// A monotonic 256-entry height table in [0, 800] (retail's accepted range, LandDefs, docs/dat.md
// "Records").
ACLIGHT_API std::array<float, 256> synthetic_height_table();

// A region with the Dereth calendar shape (16 hours, 6 week days, 12 months) and `day_groups`
// groups, each with 1..4 sky objects and 4..13 keyframes sorted by begin, replaces pointing at
// valid objects, and a small opaque tail. parts_mask = 0x10 | 0x200.
ACLIGHT_API Region synthetic_region(int day_groups, std::uint32_t seed = 1);

// The landblock at (block_x, block_y) of the synthetic world: heights come from one smooth
// function of the global vertex position, so neighbouring blocks agree on their shared edges;
// terrain types follow height (water low, rock high), with a few roads and scenery indices.
ACLIGHT_API Landblock synthetic_landblock(int block_x, int block_y, std::uint32_t seed = 1);

struct SyntheticWorldOptions {
  int blocks_x = 255;  // blocks east
  int blocks_y = 255;  // blocks north
  std::uint32_t seed = 1;
  bool compress = false;
  int block_size = 256;  // end-of-retail cell dat block size
};

// Writes a cell dat holding synthetic_landblock(x, y) for every block (ids 0xXXYYFFFF).
ACLIGHT_API Status write_synthetic_world(const std::string& path,
                                         const SyntheticWorldOptions& options = {});

}  // namespace aclight
