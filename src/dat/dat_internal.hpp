// Private pieces of the DAT reader shared by its source files (docs/dat.md "Reading a dat:
// `DatFile`").
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "aclight/dat.hpp"
#include "aclight/record_id.hpp"
#include "common/bytes.hpp"

namespace aclight {

struct DatFile::Impl {
  std::string path;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;             // bytes available
  std::vector<std::uint8_t> owned;  // open_memory keeps the bytes here
  void* map = nullptr;              // open keeps the mapping here
  std::size_t map_len = 0;
  DatHeader header;
  std::uint32_t limit = 0;       // offsets must lie below this: the header's file size
  std::uint32_t data_start = 0;  // first byte after the header
  std::uint32_t payload = 0;     // block size - 4
  std::size_t node_size = 0;     // 1716 (ToD) or 984 (pre-ToD)
  std::size_t entry_size = 0;    // 24 or 12

  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl();
};

namespace dat {

inline constexpr int kBranches = 62;
inline constexpr int kMaxEntries = 61;

using detail::load_u32_le;

// "<file>: record 0x...: <what> at byte offset N (0x...)". With id == kNoId (a directory walk
// not looking for one record) the record part reads "directory".
inline constexpr std::uint64_t kNoId = ~std::uint64_t{0};
Error error(const DatFile::Impl& f, ErrorCode code, std::uint64_t id, std::uint64_t offset,
            const std::string& what);

// Reads `size` bytes of the block chain starting at `first` into `out` (docs/dat.md "Block
// chains"). `id` and `what` only label errors.
Status read_chain(const DatFile::Impl& f, std::uint32_t first, std::uint32_t size, std::uint64_t id,
                  const char* what, std::uint8_t* out);

// Inflates a compressed record: u32 uncompressed size, then a zlib stream (docs/dat.md
// "Compression").
Status inflate_record(const DatFile::Impl& f, const DatEntry& entry,
                      const std::vector<std::uint8_t>& stored, std::vector<std::uint8_t>& out);

struct Node {
  std::uint32_t offset = 0;
  std::uint32_t branches[kBranches] = {};
  std::uint32_t count = 0;
  DatEntry entries[kMaxEntries];
  bool leaf() const { return branches[0] == 0 || branches[0] == kDatNoChild; }
};

// Reads and checks one B-tree node (BTree::Search, docs/dat.md "B-tree"). `id` labels errors.
Status read_node(const DatFile::Impl& f, std::uint32_t offset, std::uint64_t id, Node& node);

}  // namespace dat
}  // namespace aclight
