// Block-chain reads (docs/dat.md "Block chains"): each block is a u32 link to the next block
// followed by block_size - 4 payload bytes. A link with bit 31 set marks a free block and aborts
// the read (retail behaviour); a chain that revisits a block, leaves the file or ends early is an
// error.
#include <algorithm>
#include <cstdio>
#include <unordered_set>

#include "dat/dat_internal.hpp"

namespace aclight::dat {

Error error(const DatFile::Impl& f, ErrorCode code, std::uint64_t id, std::uint64_t offset,
            const std::string& what) {
  char where[64];
  std::snprintf(where, sizeof where, " at byte offset %llu (0x%llX)",
                static_cast<unsigned long long>(offset), static_cast<unsigned long long>(offset));
  std::string rec = id == kNoId ? std::string("directory")
                                : "record " + format_record_id(static_cast<std::uint32_t>(id));
  return Error{code, f.path + ": " + rec + ": " + what + where};
}

Status read_chain(const DatFile::Impl& f, std::uint32_t first, std::uint32_t size, std::uint64_t id,
                  const char* what, std::uint8_t* out) {
  if (size == 0) return {};
  // The most payload the file could hold; a larger size cannot be a real chain, and rejecting it
  // here means nothing downstream allocates from an unchecked size.
  std::uint64_t blocks_in_file = (f.limit - f.data_start) / f.header.block_size + 1;
  if (static_cast<std::uint64_t>(size) > blocks_in_file * f.payload) {
    return error(f, ErrorCode::kChainTooShort, id, first,
                 std::string(what) + " of " + std::to_string(size) +
                     " bytes is larger than the file can hold, starting");
  }
  std::uint32_t off = first;
  std::uint32_t remaining = size;
  std::uint32_t seen_small[32];
  std::size_t n_small = 0;
  std::unordered_set<std::uint32_t> seen_big;
  while (true) {
    std::uint32_t take = std::min(remaining, f.payload);
    if (off < f.data_start || static_cast<std::uint64_t>(off) + 4 + take > f.limit) {
      return error(f, ErrorCode::kOffsetOutOfRange, id, off,
                   std::string(what) + ": block outside the data area (file size " +
                       std::to_string(f.limit) + ")");
    }
    // Cycle detection: a short linear list for the usual 1-3 block chains, a hash set beyond.
    if (n_small < 32) {
      if (std::find(seen_small, seen_small + n_small, off) != seen_small + n_small) {
        return error(f, ErrorCode::kChainCycle, id, off,
                     std::string(what) + ": block chain revisits the block");
      }
      seen_small[n_small++] = off;
      if (n_small == 32) seen_big.insert(seen_small, seen_small + n_small);
    } else if (!seen_big.insert(off).second) {
      return error(f, ErrorCode::kChainCycle, id, off,
                   std::string(what) + ": block chain revisits the block");
    }
    std::uint32_t link = load_u32_le(f.data + off);
    std::memcpy(out, f.data + off + 4, take);
    out += take;
    remaining -= take;
    if (remaining == 0) return {};
    if (link & 0x80000000u) {
      return error(f, ErrorCode::kFreeBlockInChain, id, off,
                   std::string(what) + ": link " + format_record_id(link) +
                       " carries the free-block mark (bit 31) in the block");
    }
    if (link == 0) {
      return error(f, ErrorCode::kChainTooShort, id, off,
                   std::string(what) + ": chain ends with " + std::to_string(remaining) + " of " +
                       std::to_string(size) + " bytes unread in the block");
    }
    off = link;
  }
}

}  // namespace aclight::dat
