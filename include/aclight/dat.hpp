// The DAT container (docs/dat.md "Reading a dat: `DatFile`"): client_portal.dat, client_cell_1.dat,
// ...
//
// DatFile maps a dat read-only and reads records through its B-tree. Every method is const and
// touches only the immutable mapping, so one DatFile (or copies of it, which share the mapping)
// may be used from many threads at once. Every problem is a returned Error whose message names
// the file, the record id and the byte offset. See docs/dat.md for the choices made where the
// format leaves room.
//
// DatWriter builds a fresh dat from (id, bytes, compress?) records with a balanced multi-level
// B-tree and writes it with write_file_atomic (aclight/file_io.hpp).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "aclight/export.hpp"
#include "aclight/result.hpp"

namespace aclight {

inline constexpr std::uint32_t kDatMagic = 0x5442u;              // "BT"
inline constexpr std::uint32_t kDatHeaderOffset = 0x140u;        // end-of-retail ("ToD") layout
// Dark Majesty layout (docs/dat.md "Header checks")
inline constexpr std::uint32_t kDatHeaderOffsetPreTod = 0x12Cu;
inline constexpr int kDatMinBlockSize = 16;
inline constexpr int kDatMaxBlockSize = 1 << 16;
inline constexpr int kDatMaxTreeDepth = 32;  // EoR trees are 3-4 deep; see docs/dat.md
// DRW's unused-branch filler (BTree::Search, docs/dat.md "B-tree")
inline constexpr std::uint32_t kDatNoChild = 0xCDCDCDCDu;

// The header fields of docs/dat.md "Header checks" (or their pre-ToD subset).
struct DatHeader {
  bool pre_tod = false;  // header at 0x12C, 12-byte directory entries
  std::uint32_t magic = 0;
  std::int32_t block_size = 0;
  std::int32_t file_size = 0;
  std::uint32_t data_set = 0;  // 1 portal, 2 cell, 3 local (0 for pre-ToD)
  std::uint32_t data_subset = 0;
  std::uint32_t iteration = 0;  // pre-ToD only
  std::int32_t first_free = 0;
  std::int32_t last_free = 0;
  std::int32_t free_count = 0;
  std::int32_t root = 0;  // file offset of the root B-tree node
  std::int32_t new_lru = 0, old_lru = 0;
  std::uint32_t use_lru = 0;
  std::uint32_t master_map_id = 0;
  std::uint32_t engine_version = 0;
  std::uint32_t game_version = 0;
  std::uint8_t major_version[16] = {};
  std::uint32_t minor_version = 0;
};

// One directory entry (BTree::Search, docs/dat.md "B-tree").
struct DatEntry {
  std::uint32_t id = 0;
  std::uint32_t flags = 0;   // raw bitfield: bit 0 compressed, bits 16-31 version
  std::uint32_t offset = 0;  // file offset of the first block
  std::uint32_t size = 0;    // stored size (compressed size for compressed records)
  std::int32_t date = 0;
  std::int32_t iteration = 0;
  bool compressed() const { return (flags & 1u) != 0; }
  std::uint16_t version() const { return static_cast<std::uint16_t>(flags >> 16); }
};

struct DatTreeStats {
  int depth = 0;  // levels, 1 for a lone leaf
  std::size_t nodes = 0;
  std::size_t entries = 0;
};

class ACLIGHT_API DatFile {
 public:
  // Maps and validates a dat: magic (ToD at 0x140, else pre-ToD at 0x12C), block size in
  // [kDatMinBlockSize, kDatMaxBlockSize], header file size not larger than the real size, and a
  // root node offset inside the data area.
  static Result<DatFile> open(const std::string& path);
  // The same over bytes in memory (fuzzing, tests); `name` stands for the file in messages.
  static Result<DatFile> open_memory(std::vector<std::uint8_t> bytes,
                                     std::string name = "<memory>");

  const DatHeader& header() const;
  const std::string& path() const;
  std::size_t size() const;  // bytes mapped

  // Looks an id up through the B-tree (kNotFound when absent).
  Result<DatEntry> find(std::uint32_t id) const;
  // The record's bytes, inflated when the entry is compressed.
  Result<std::vector<std::uint8_t>> read(std::uint32_t id) const;
  Result<std::vector<std::uint8_t>> read(const DatEntry& entry) const;
  // Into a caller-owned buffer (reused across calls to avoid allocation).
  Status read_into(const DatEntry& entry, std::vector<std::uint8_t>& out) const;
  // The stored bytes of the block chain, not inflated.
  Result<std::vector<std::uint8_t>> read_stored(const DatEntry& entry) const;

  // Every entry of the tree, in ascending id order.
  Result<std::vector<DatEntry>> entries() const;
  Result<DatTreeStats> tree_stats() const;

  struct Impl;  // private to src/dat

 private:
  explicit DatFile(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const Impl> impl_;
};

struct DatWriteRecord {
  std::uint32_t id = 0;
  std::vector<std::uint8_t> bytes;  // the record as it reads back (uncompressed)
  bool compress = false;            // store as u32 size + zlib stream (compress2 level 9)
  std::int32_t date = 0;
  std::int32_t iteration = 0;
  std::uint16_t version = 0;  // bits 16-31 of the entry bitfield
};

struct DatWriterOptions {
  int block_size = 1024;       // 1024 portal/local/highres, 256 cell (docs/dat.md "Header checks")
  std::uint32_t data_set = 1;  // 1 portal, 2 cell, 3 local
  std::uint32_t data_subset = 0;
  std::uint32_t engine_version = 0;
  std::uint32_t game_version = 0;
  std::uint32_t minor_version = 0;
  bool pre_tod = false;  // write the pre-ToD layout (docs/dat.md "Header checks"; no compression)
};

class ACLIGHT_API DatWriter {
 public:
  explicit DatWriter(DatWriterOptions options = {}) : options_(options) {}
  // Adds or replaces a record (the last one added with an id wins).
  void add(DatWriteRecord record);
  void add(std::uint32_t id, std::vector<std::uint8_t> bytes, bool compress = false);
  std::size_t size() const { return records_.size(); }

  // The whole file in memory.
  Result<std::vector<std::uint8_t>> build() const;
  // Builds and writes to `path` through a temporary file renamed into place.
  Status write(const std::string& path) const;

 private:
  DatWriterOptions options_;
  std::vector<DatWriteRecord> records_;
};

}  // namespace aclight
