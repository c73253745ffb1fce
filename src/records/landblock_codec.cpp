// Landblock record 0xXXYYFFFF (CLandBlockStruct::UnPack, docs/dat.md "Records"): id, has_objects,
// 81 u16 terrain words, 81 u8 height indices, 1 pad byte = 252 bytes.
#include "aclight/landblock.hpp"
#include "common/bytes.hpp"

namespace aclight {

Result<Landblock> decode_landblock(std::span<const std::uint8_t> bytes) {
  Landblock b;
  detail::ByteReader r(bytes, "landblock");
  if (bytes.size() < kLandblockRecordSize - 1) {
    // The final pad byte is tolerated missing (ACE reads 251 bytes); anything shorter is not.
    return Error{ErrorCode::kTruncated,
                 r.what() + ": truncated: " + std::to_string(bytes.size()) +
                     " bytes, a landblock needs 252 (data ends at byte offset " +
                     std::to_string(bytes.size()) + ")"};
  }
  b.id = r.u32("id");
  b.has_objects = r.u32("has_objects");
  for (auto& t : b.terrain) t = r.u16("terrain");
  for (auto& h : b.height) h = r.u8("height");
  if (r.failed()) return r.error();
  return b;
}

std::vector<std::uint8_t> encode_landblock(const Landblock& block) {
  detail::ByteWriter w;
  w.u32(block.id);
  w.u32(block.has_objects);
  for (auto t : block.terrain) w.u16(t);
  for (auto h : block.height) w.u8(h);
  w.align4();
  return std::move(w.bytes());
}

}  // namespace aclight
