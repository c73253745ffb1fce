// relight_world (docs/relight-world.md): four timed passes over every landblock, each split over
// the worker threads:
//   read      the 252-byte records from the cell dat (or "generate": synthetic_landblock, encoded
//             as the dat would hold it, so both sources decode the same bytes)
//   decode    decode_landblock (CLandBlockStruct::UnPack, docs/dat.md "Records")
//   geometry  build_terrain_block at poly size 1, or at the LOD of the block's ring around the
//             viewer block (CLandBlockStruct::generate and the normal pass of calc_lighting,
//             docs/terrain.md); only the vertex normals are kept, in one array (81 per block at
//             poly size 1)
//   relight   one make_frame_lighting, then light_vertices over every normal into bytes
//             (CLandBlockStruct::calc_lighting, truncated as ACRender::landPolyDraw does;
//             docs/lighting.md "retail-terrain")
#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "aclight/dat.hpp"
#include "aclight/landblock.hpp"
#include "aclight/record_id.hpp"
#include "aclight/synthetic.hpp"
#include "aclight/terrain.hpp"
#include "aclight/world.hpp"
#include "common/parallel.hpp"

namespace aclight {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string hex_id(std::uint32_t id) {
  return format_record_id(id);
}

constexpr std::size_t kChunk = 64;  // blocks per work item

}  // namespace

Result<WorldLighting> relight_world(const WorldSource& source, const Region& region,
                                    const AtmosphereSnapshot& snapshot,
                                    const RelightWorldOptions& options) {
  WorldLighting world;
  world.t = snapshot.t;
  world.day_group = snapshot.day_group;
  world.model = options.model.kind;
  const unsigned threads = detail::resolve_threads(options.threads);
  auto report = [&](const char* stage, std::size_t total) {
    return [&options, stage, total](std::size_t done) {
      if (options.progress) options.progress(stage, done, total);
    };
  };

  // ---- read / generate ----
  std::vector<std::vector<std::uint8_t>> records;
  auto start = Clock::now();
  std::uint64_t read_bytes = 0;
  if (source.synthetic) {
    if (source.blocks_x < 1 || source.blocks_x > 255 || source.blocks_y < 1 ||
        source.blocks_y > 255) {
      return Error{ErrorCode::kBadValue, "synthetic world size must be 1..255 blocks a side"};
    }
    const std::size_t n = static_cast<std::size_t>(source.blocks_x) * source.blocks_y;
    records.resize(n);
    world.block_ids.resize(n);
    // Ascending id order: x major, then y (id = 0xXXYYFFFF).
    for (std::size_t i = 0; i < n; ++i) {
      world.block_ids[i] = landblock_id(static_cast<int>(i / source.blocks_y),
                                        static_cast<int>(i % source.blocks_y));
    }
    detail::parallel_chunks(
        n, threads, kChunk,
        [&](std::size_t b, std::size_t e) {
          for (std::size_t i = b; i < e; ++i) {
            const std::uint32_t id = world.block_ids[i];
            Landblock lb = synthetic_landblock(static_cast<int>(id >> 24),
                                               static_cast<int>((id >> 16) & 0xFF), source.seed);
            records[i] = encode_landblock(lb);
          }
        },
        report("generate", n));
    read_bytes = n * (kLandblockRecordSize + sizeof(Landblock));
    world.stages.push_back({"generate", seconds_since(start), read_bytes});
  } else {
    ACLIGHT_TRY_ASSIGN(const DatFile dat, DatFile::open(source.cell_dat));
    ACLIGHT_TRY_ASSIGN(const std::vector<DatEntry> entries, dat.entries());
    std::vector<DatEntry> blocks;
    for (const DatEntry& e : entries) {
      if ((e.id & 0xFFFFu) == 0xFFFFu) blocks.push_back(e);
    }
    if (blocks.empty()) {
      return Error{ErrorCode::kNotFound, source.cell_dat + ": no landblock records (0xXXYYFFFF)"};
    }
    const std::size_t n = blocks.size();
    records.resize(n);
    world.block_ids.resize(n);
    std::vector<std::optional<Error>> errors(n);
    detail::parallel_chunks(
        n, threads, kChunk,
        [&](std::size_t b, std::size_t e) {
          for (std::size_t i = b; i < e; ++i) {
            world.block_ids[i] = blocks[i].id;
            if (auto st = dat.read_into(blocks[i], records[i]); !st) errors[i] = st.error();
          }
        },
        report("read", n));
    for (std::size_t i = 0; i < n; ++i) {
      if (errors[i]) return *errors[i];
      read_bytes += blocks[i].size + records[i].size();
    }
    world.stages.push_back({"read", seconds_since(start), read_bytes});
  }
  const std::size_t n = records.size();

  // ---- decode ----
  std::vector<Landblock> landblocks(n);
  std::vector<std::optional<Error>> errors(n);
  start = Clock::now();
  detail::parallel_chunks(
      n, threads, kChunk,
      [&](std::size_t b, std::size_t e) {
        for (std::size_t i = b; i < e; ++i) {
          auto lb = decode_landblock(records[i]);
          if (!lb) {
            errors[i] = Error{lb.error().code, "landblock " + hex_id(world.block_ids[i]) + ": " +
                                                   lb.error().message};
          } else {
            landblocks[i] = *lb;
          }
        }
      },
      report("decode", n));
  world.stages.push_back(
      {"decode", seconds_since(start), n * (kLandblockRecordSize + sizeof(Landblock))});
  for (std::size_t i = 0; i < n; ++i) {
    if (errors[i]) return *errors[i];
  }
  records.clear();
  records.shrink_to_fit();

  // ---- geometry ----
  // LScape::get_block_orient of each block's offset from the viewer (beyond the window: the
  // outermost ring's poly size 8, which block_orient gives every d > 4).
  std::vector<BlockOrient> orient(n);
  world.poly_sizes.resize(n);
  world.first_vertex.resize(n + 1);
  world.lod_retail = options.lod_retail;
  world.viewer_block_x = options.viewer_block_x;
  world.viewer_block_y = options.viewer_block_y;
  for (std::size_t i = 0; i < n; ++i) {
    if (options.lod_retail) {
      const int bx = static_cast<int>(world.block_ids[i] >> 24);
      const int by = static_cast<int>((world.block_ids[i] >> 16) & 0xFF);
      orient[i] = block_orient(bx - options.viewer_block_x, by - options.viewer_block_y);
    }
    const int svc = 8 / orient[i].poly_size + 1;
    world.poly_sizes[i] = static_cast<std::uint8_t>(orient[i].poly_size);
    world.first_vertex[i + 1] = world.first_vertex[i] + static_cast<std::size_t>(svc * svc);
  }
  const std::size_t vertex_count = world.first_vertex[n];
  std::vector<Vec3> normals(vertex_count);
  const std::span<const float, 256> heights{region.land_defs.land_height_table};
  start = Clock::now();
  detail::parallel_chunks(
      n, threads, kChunk,
      [&](std::size_t b, std::size_t e) {
        TerrainBlock tb;  // reused: after the first block the chunk allocates nothing
        for (std::size_t i = b; i < e; ++i) {
          build_terrain_block(tb, landblocks[i], heights, orient[i].poly_size, orient[i].trans_dir);
          std::copy(tb.vertex_normals.begin(), tb.vertex_normals.end(),
                    normals.begin() + static_cast<std::ptrdiff_t>(world.first_vertex[i]));
        }
      },
      report("geometry", n));
  // At least: the landblock in, the 81 normals out (positions, planes and triangles are
  // temporaries that stay in cache).
  world.stages.push_back(
      {"geometry", seconds_since(start), n * sizeof(Landblock) + vertex_count * sizeof(Vec3)});

  // ---- relight ----
  world.colors.resize(vertex_count);
  if (options.progress) options.progress("relight", 0, n);
  for (int pass = 0; pass <= std::max(0, options.extra_relight_passes); ++pass) {
    start = Clock::now();
    const FrameLighting frame = make_frame_lighting(snapshot.lighting(), options.model);
    light_vertices(frame, std::span<const Vec3>{normals}, std::span<Rgba8>{world.colors},
                   BatchOptions{threads});
    world.relight_passes.push_back(seconds_since(start));
  }
  world.stages.push_back(
      {"relight", world.relight_passes.front(), vertex_count * (sizeof(Vec3) + sizeof(Rgba8))});
  if (options.progress) options.progress("relight", n, n);
  return world;
}

}  // namespace aclight
