// Whole-world relight (`aclight relight-world`, issue 6, docs/relight-world.md): every landblock
// of a cell dat (or of the synthetic world) read, decoded, built into retail geometry with vertex
// normals (terrain.hpp: poly size 1, or the retail LOD rings around a viewer block), and lit
// with one FrameLighting, with the time of each stage.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "aclight/export.hpp"
#include "aclight/landblock.hpp"
#include "aclight/lighting.hpp"
#include "aclight/region.hpp"
#include "aclight/result.hpp"
#include "aclight/sky.hpp"

namespace aclight {

struct WorldSource {
  std::string cell_dat;    // a client_cell_1.dat path; ignored when synthetic
  bool synthetic = false;  // synthetic_landblock(x, y, seed) for every block of the grid
  std::uint32_t seed = 1;
  int blocks_x = 255;  // synthetic grid size
  int blocks_y = 255;
};

// Progress of a stage: called on the calling thread only, a few times a second and once at the
// end of each stage (done == total).
using WorldProgress =
    std::function<void(std::string_view stage, std::size_t done, std::size_t total)>;

struct ACLIGHT_API RelightWorldOptions {
  unsigned threads = 0;  // 0: every hardware thread
  // Relight passes after the first, over the same normals into the same colours, each timed
  // (WorldLighting::relight_passes): a client relights on every light tick, so the median of
  // these is the steady cost of one tick, the figure the lighting benchmark predicts.
  int extra_relight_passes = 0;
  LightingModel model = LightingModel::preset(LightingModelKind::kRetailTerrain);
  WorldProgress progress;  // may be empty
  // Terrain LOD (docs/relight-world.md "LOD"). false: every block at poly size 1, as the viewer
  // block. true: each block generated as LScape generates it for a viewer in block
  // (viewer_block_x, viewer_block_y): get_block_orient of its offset, TransAdjust seams, and lit
  // from its own coarse normals; blocks beyond the 11 × 11 window (unloaded in retail) as its
  // outermost ring, poly size 8.
  bool lod_retail = false;
  int viewer_block_x = 0, viewer_block_y = 0;
};

struct WorldStage {
  std::string name;  // "read" (or "generate"), "decode", "geometry", "relight"
  double seconds = 0.0;
  std::uint64_t bytes = 0;  // bytes the stage must read and write at least (its bandwidth bound)
};

inline constexpr int kWorldVerticesPerBlock = kLandblockVertices;  // 81, poly size 1

struct WorldLighting {
  std::vector<std::uint32_t> block_ids;  // ascending, 0xXXYYFFFF
  // Per block, in block_ids order: svc² colours (svc = 8 / poly size + 1; 81 at poly size 1),
  // vertex v = x·svc + y, starting at first_vertex[i] (first_vertex has one entry more).
  std::vector<Rgba8> colors;
  std::vector<std::uint8_t> poly_sizes;
  std::vector<std::size_t> first_vertex;
  bool lod_retail = false;
  int viewer_block_x = 0, viewer_block_y = 0;
  std::vector<WorldStage> stages;      // "relight" is the first pass, right after geometry
  std::vector<double> relight_passes;  // seconds of every relight pass, the first included
  float t = 0.0f;
  int day_group = 0;
  LightingModelKind model = LightingModelKind::kRetailTerrain;
};

// The relight of every block under `snapshot`'s lighting. Heights use the region's
// land_height_table. A record that does not decode is an error naming its id.
ACLIGHT_API Result<WorldLighting> relight_world(const WorldSource& source, const Region& region,
                                                const AtmosphereSnapshot& snapshot,
                                                const RelightWorldOptions& options = {});

// Writes the colours in the layout of docs/relight-world.md (version 1 with every block at poly
// size 1, version 2 with the LOD) through a temporary file renamed into place. Returns the number
// of bytes written.
ACLIGHT_API Result<std::uint64_t> write_world_lighting(const std::string& path,
                                                       const WorldLighting& world);

}  // namespace aclight
