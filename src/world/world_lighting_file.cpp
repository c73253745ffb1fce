// The -o file of relight-world, layout in docs/relight-world.md "Output file": a 32-byte
// little-endian header, then one record per block (u32 id, 81 × RGBA8), ids ascending. Written
// with write_file_atomic, so concurrent runs writing the same path each replace it whole.
#include <bit>

#include "aclight/file_io.hpp"
#include "aclight/world.hpp"
#include "common/bytes.hpp"

namespace aclight {

Result<std::uint64_t> write_world_lighting(const std::string& path, const WorldLighting& world) {
  const std::size_t n = world.block_ids.size();
  if (world.colors.size() != n * kWorldVerticesPerBlock) {
    return Error{ErrorCode::kBadValue, path + ": colour count does not match the block count"};
  }
  detail::ByteWriter w;
  w.bytes().reserve(32 + n * (4 + 4 * kWorldVerticesPerBlock));
  w.raw(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>("ACLW"), 4));
  w.u32(1);  // version
  w.u32(static_cast<std::uint32_t>(n));
  w.u32(kWorldVerticesPerBlock);
  w.u32(1);  // colour format 1: RGBA8, truncated as retail's vertex diffuse
  w.u32(std::bit_cast<std::uint32_t>(world.t));
  w.u32(static_cast<std::uint32_t>(world.day_group));
  w.u32(static_cast<std::uint32_t>(world.model));
  // Rgba8 is exactly the bytes r, g, b, a (lighting.hpp), so each block's colours copy whole.
  static_assert(sizeof(Rgba8) == 4);
  for (std::size_t i = 0; i < n; ++i) {
    w.u32(world.block_ids[i]);
    w.raw(std::span<const std::uint8_t>(
        reinterpret_cast<const std::uint8_t*>(&world.colors[i * kWorldVerticesPerBlock]),
        4 * kWorldVerticesPerBlock));
  }
  ACLIGHT_TRY(write_file_atomic(path, w.bytes()));
  return static_cast<std::uint64_t>(w.size());
}

}  // namespace aclight
