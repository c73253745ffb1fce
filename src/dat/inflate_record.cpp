// Compressed records (docs/dat.md "Compression"): the stored bytes are a u32 uncompressed size and
// a zlib stream (retail uses zlib uncompress; the writer compress2 at level 9).
#include <zlib.h>

#include "dat/dat_internal.hpp"

namespace aclight::dat {

namespace {
// One zlib inflate state per thread, reset per record: inflateInit allocates ~40 KB, which would
// otherwise dominate decoding a cell dat's small records. thread_local keeps readers independent.
struct Inflater {
  z_stream zs{};
  bool ok = false;
  Inflater() { ok = inflateInit(&zs) == Z_OK; }
  ~Inflater() {
    if (ok) inflateEnd(&zs);
  }
  Inflater(const Inflater&) = delete;
  Inflater& operator=(const Inflater&) = delete;
};
}  // namespace

Status inflate_record(const DatFile::Impl& f, const DatEntry& entry,
                      const std::vector<std::uint8_t>& stored, std::vector<std::uint8_t>& out) {
  if (stored.size() < 4) {
    return error(f, ErrorCode::kTruncated, entry.id, entry.offset,
                 "compressed record of " + std::to_string(stored.size()) +
                     " bytes has no room for its u32 uncompressed size, first block");
  }
  std::uint32_t want = load_u32_le(stored.data());
  // zlib cannot expand by more than about 1032:1, so a larger claim is a lie; checked before
  // the output buffer is allocated.
  std::uint64_t bound = static_cast<std::uint64_t>(stored.size() - 4) * 1032u + 1024u;
  if (want > bound) {
    return error(f, ErrorCode::kBadInflatedSize, entry.id, entry.offset,
                 "compressed record claims " + std::to_string(want) + " bytes from " +
                     std::to_string(stored.size() - 4) + " compressed bytes, first block");
  }
  out.resize(want);
  thread_local Inflater inflater;
  if (!inflater.ok || inflateReset(&inflater.zs) != Z_OK) {
    return error(f, ErrorCode::kBadZlib, entry.id, entry.offset, "zlib inflateInit failed for");
  }
  z_stream& zs = inflater.zs;
  zs.next_in = const_cast<Bytef*>(stored.data() + 4);
  zs.avail_in = static_cast<uInt>(stored.size() - 4);
  std::uint8_t extra = 0;
  // zlib refuses a null next_out even with avail_out == 0 (an empty record).
  zs.next_out = want ? out.data() : &extra;
  zs.avail_out = want;
  int ret = inflate(&zs, Z_FINISH);
  if (ret == Z_BUF_ERROR && zs.avail_out == 0 && zs.avail_in > 0) {
    // Output is full but the stream goes on: see whether it really has more bytes.
    zs.next_out = &extra;
    zs.avail_out = 1;
    ret = inflate(&zs, Z_FINISH);
    if (ret == Z_OK || ret == Z_BUF_ERROR || (ret == Z_STREAM_END && zs.avail_out == 0)) {
      return error(f, ErrorCode::kBadInflatedSize, entry.id, entry.offset,
                   "zlib stream inflates to more than the stated " + std::to_string(want) +
                       " bytes, first block");
    }
  }
  std::uint64_t produced = zs.total_out;
  std::uint64_t consumed = zs.total_in;
  const char* msg = zs.msg;
  if (ret == Z_STREAM_END) {
    if (produced != want) {
      return error(f, ErrorCode::kBadInflatedSize, entry.id, entry.offset,
                   "zlib stream inflates to " + std::to_string(produced) +
                       " bytes, not the stated " + std::to_string(want) + ", first block");
    }
    return {};
  }
  // Offset of the failure: the record's first block plus the 4-byte link and 4-byte size.
  return error(f, ErrorCode::kBadZlib, entry.id, entry.offset,
               std::string("bad zlib stream (") + (msg ? msg : "truncated stream") + ") after " +
                   std::to_string(consumed) + " compressed bytes, record starting");
}

}  // namespace aclight::dat
