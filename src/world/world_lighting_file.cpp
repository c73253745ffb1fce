// The -o file of relight-world, layout in docs/relight-world.md "Output file": a 32-byte
// little-endian header, then one record per block (u32 id, 81 × RGBA8), ids ascending; with the
// LOD (version 2) the header grows a u32 viewer block and each record a u32 poly size before its
// svc² colours. Written with write_file_atomic, so concurrent runs writing the same path each
// replace it whole.
#include <bit>

#include "aclight/file_io.hpp"
#include "aclight/world.hpp"
#include "common/bytes.hpp"

namespace aclight {

Result<std::uint64_t> write_world_lighting(const std::string& path, const WorldLighting& world) {
  const std::size_t n = world.block_ids.size();
  if (world.poly_sizes.size() != n || world.first_vertex.size() != n + 1 ||
      world.first_vertex[n] != world.colors.size()) {
    return Error{ErrorCode::kBadValue, path + ": colour count does not match the block count"};
  }
  bool all_full = true;
  for (std::size_t i = 0; i < n; ++i) {
    const int ps = world.poly_sizes[i];
    const std::size_t svc = 8 / static_cast<std::size_t>(ps == 0 ? 1 : ps) + 1;
    if ((ps != 1 && ps != 2 && ps != 4 && ps != 8) ||
        world.first_vertex[i + 1] - world.first_vertex[i] != svc * svc) {
      return Error{ErrorCode::kBadValue,
                   path + ": block " + std::to_string(i) + " has a bad poly size or colour count"};
    }
    all_full = all_full && ps == 1;
  }
  const bool v2 = world.lod_retail || !all_full;
  detail::ByteWriter w;
  w.bytes().reserve(36 + n * 8 + world.colors.size() * 4);
  w.raw(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>("ACLW"), 4));
  w.u32(v2 ? 2 : 1);  // version
  w.u32(static_cast<std::uint32_t>(n));
  w.u32(v2 ? 0 : kWorldVerticesPerBlock);  // 0: per block (version 2)
  w.u32(1);  // colour format 1: RGBA8, truncated as retail's vertex diffuse
  w.u32(std::bit_cast<std::uint32_t>(world.t));
  w.u32(static_cast<std::uint32_t>(world.day_group));
  w.u32(static_cast<std::uint32_t>(world.model));
  if (v2) {
    w.u32(static_cast<std::uint32_t>((world.viewer_block_x & 0xFF) << 8 |
                                     (world.viewer_block_y & 0xFF)));
  }
  // Rgba8 is exactly the bytes r, g, b, a (lighting.hpp), so each block's colours copy whole.
  static_assert(sizeof(Rgba8) == 4);
  for (std::size_t i = 0; i < n; ++i) {
    w.u32(world.block_ids[i]);
    if (v2) w.u32(world.poly_sizes[i]);
    const std::size_t count = world.first_vertex[i + 1] - world.first_vertex[i];
    w.raw(std::span<const std::uint8_t>(
        reinterpret_cast<const std::uint8_t*>(&world.colors[world.first_vertex[i]]), 4 * count));
  }
  ACLIGHT_TRY(write_file_atomic(path, w.bytes()));
  return static_cast<std::uint64_t>(w.size());
}

}  // namespace aclight
