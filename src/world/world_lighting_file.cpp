// The -o file of relight-world, layout in docs/relight-world.md "Output file": a 32-byte
// little-endian header, then one record per block (u32 id, 81 × RGBA8), ids ascending.
#include <bit>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "aclight/world.hpp"

namespace aclight {
namespace {

static_assert(std::endian::native == std::endian::little, "the writer stores native words");

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

}  // namespace

Result<std::uint64_t> write_world_lighting(const std::string& path, const WorldLighting& world) {
  const std::size_t n = world.block_ids.size();
  if (world.colors.size() != n * kWorldVerticesPerBlock) {
    return Error{ErrorCode::kBadValue, path + ": colour count does not match the block count"};
  }
  std::vector<std::uint8_t> bytes;
  bytes.reserve(32 + n * (4 + 4 * kWorldVerticesPerBlock));
  bytes.insert(bytes.end(), {'A', 'C', 'L', 'W'});
  put_u32(bytes, 1);  // version
  put_u32(bytes, static_cast<std::uint32_t>(n));
  put_u32(bytes, kWorldVerticesPerBlock);
  put_u32(bytes, 1);  // colour format 1: RGBA8, truncated as retail's vertex diffuse
  put_u32(bytes, std::bit_cast<std::uint32_t>(world.t));
  put_u32(bytes, static_cast<std::uint32_t>(world.day_group));
  put_u32(bytes, static_cast<std::uint32_t>(world.model));
  // Rgba8 is exactly the bytes r, g, b, a (lighting.hpp), so each block's colours copy whole.
  static_assert(sizeof(Rgba8) == 4);
  constexpr std::size_t kRecord = 4 + 4 * kWorldVerticesPerBlock;
  const std::size_t header = bytes.size();
  bytes.resize(header + n * kRecord);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint8_t* rec = bytes.data() + header + i * kRecord;
    const std::uint32_t id = world.block_ids[i];
    std::memcpy(rec, &id, 4);
    std::memcpy(rec + 4, &world.colors[i * kWorldVerticesPerBlock], 4 * kWorldVerticesPerBlock);
  }
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) return Error{ErrorCode::kIo, tmp + ": cannot create"};
    f.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
    f.close();
    if (!f) {
      std::remove(tmp.c_str());
      return Error{ErrorCode::kIo, tmp + ": write failed"};
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    return Error{ErrorCode::kIo, path + ": cannot rename into place: " + ec.message()};
  }
  return static_cast<std::uint64_t>(bytes.size());
}

}  // namespace aclight
