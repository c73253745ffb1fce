// DatWriter: a fresh dat with a balanced B-tree (docs/dat.md "Writing a dat: `DatWriter`").
//
// Layout: header block(s), data starting at offset 1024 (what the retail client does for a new dat,
// docs/dat.md "Header checks"), every record's blocks in id order, then the tree nodes. No free
// blocks. All leaves sit at the same depth; every node holds at most 61 entries; unused branch and
// entry slots are 0.
#include <zlib.h>

#include <algorithm>
#include <cstring>

#include "aclight/dat.hpp"
#include "aclight/file_io.hpp"
#include "aclight/record_id.hpp"
#include "common/bytes.hpp"

namespace aclight {

namespace {

constexpr std::uint32_t kDataStart = 1024;

void put_u32(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v) {
  detail::store_u32_le(b.data() + at, v);
}

struct BuildNode {
  std::vector<std::size_t> entries;   // indexes into the sorted record list
  std::vector<std::size_t> children;  // indexes into the node list
  std::uint32_t offset = 0;
};

// Capacity of a tree of height h (h = 1 is a leaf): 61 + 62 * C(h-1) = 62^h - 1.
std::uint64_t capacity(int h) {
  std::uint64_t c = 61;
  for (int i = 1; i < h; ++i) c = 61 + 62 * c;
  return c;
}

// Builds the subtree over sorted records [lo, lo + n) with height h; returns its node index.
std::size_t build_tree(std::vector<BuildNode>& nodes, std::size_t lo, std::size_t n, int h) {
  std::size_t me = nodes.size();
  nodes.emplace_back();
  if (h == 1) {
    for (std::size_t i = 0; i < n; ++i) nodes[me].entries.push_back(lo + i);
    return me;
  }
  // k children and k-1 separators; each child holds at most capacity(h-1) entries.
  std::uint64_t child_cap = capacity(h - 1);
  std::size_t k = static_cast<std::size_t>((n + 1 + child_cap) / (child_cap + 1));
  k = std::max<std::size_t>(k, 2);
  std::size_t in_children = n - (k - 1);
  std::size_t pos = lo;
  for (std::size_t c = 0; c < k; ++c) {
    std::size_t share = in_children / k + (c < in_children % k ? 1 : 0);
    std::size_t child = build_tree(nodes, pos, share, h - 1);
    nodes[me].children.push_back(child);
    pos += share;
    if (c + 1 < k) nodes[me].entries.push_back(pos++);
  }
  return me;
}

}  // namespace

void DatWriter::add(DatWriteRecord record) {
  records_.push_back(std::move(record));
}

void DatWriter::add(std::uint32_t id, std::vector<std::uint8_t> bytes, bool compress) {
  DatWriteRecord r;
  r.id = id;
  r.bytes = std::move(bytes);
  r.compress = compress;
  records_.push_back(std::move(r));
}

Result<std::vector<std::uint8_t>> DatWriter::build() const {
  const DatWriterOptions& o = options_;
  if (o.block_size < kDatMinBlockSize || o.block_size > kDatMaxBlockSize) {
    return Error{ErrorCode::kBadBlockSize, "dat writer: block size " +
                                               std::to_string(o.block_size) + " is outside [" +
                                               std::to_string(kDatMinBlockSize) + ", " +
                                               std::to_string(kDatMaxBlockSize) + "]"};
  }
  const std::uint32_t bs = static_cast<std::uint32_t>(o.block_size);
  const std::uint32_t payload = bs - 4;
  const std::size_t entry_size = o.pre_tod ? 12 : 24;
  const std::size_t node_size = 62 * 4 + 4 + 61 * entry_size;

  // Sorted by id (unsigned), the last record added with an id wins.
  std::vector<std::size_t> order(records_.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return records_[a].id < records_[b].id; });
  std::vector<std::size_t> uniq;
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (i + 1 < order.size() && records_[order[i + 1]].id == records_[order[i]].id) continue;
    uniq.push_back(order[i]);
  }

  // Stored bytes (compressed: u32 uncompressed size + zlib stream, compress2 level 9, docs/dat.md
  // "Compression").
  std::vector<std::vector<std::uint8_t>> stored(uniq.size());
  for (std::size_t i = 0; i < uniq.size(); ++i) {
    const DatWriteRecord& r = records_[uniq[i]];
    if (!r.compress) continue;
    if (o.pre_tod) {
      return Error{ErrorCode::kUnsupported, "dat writer: record " + format_record_id(r.id) +
                                                ": the pre-ToD layout has no compression flag"};
    }
    uLongf cap = compressBound(static_cast<uLong>(r.bytes.size()));
    std::vector<std::uint8_t> z(4 + cap);
    put_u32(z, 0, static_cast<std::uint32_t>(r.bytes.size()));
    if (compress2(z.data() + 4, &cap, r.bytes.data(), static_cast<uLong>(r.bytes.size()), 9) !=
        Z_OK) {
      return Error{ErrorCode::kBadZlib, "dat writer: compress2 failed"};
    }
    z.resize(4 + cap);
    stored[i] = std::move(z);
  }
  auto stored_of = [&](std::size_t i) -> const std::vector<std::uint8_t>& {
    return records_[uniq[i]].compress ? stored[i] : records_[uniq[i]].bytes;
  };
  auto blocks_for = [&](std::size_t n) -> std::uint64_t {
    return std::max<std::uint64_t>(1, (n + payload - 1) / payload);
  };

  // Tree shape.
  int height = 1;
  while (capacity(height) < uniq.size()) ++height;
  std::vector<BuildNode> nodes;
  std::size_t root = build_tree(nodes, 0, uniq.size(), height);

  // Offsets: records, then nodes.
  std::uint64_t end = std::max<std::uint32_t>(kDataStart, bs);
  std::vector<std::uint32_t> rec_offset(uniq.size());
  for (std::size_t i = 0; i < uniq.size(); ++i) {
    rec_offset[i] = static_cast<std::uint32_t>(end);
    end += blocks_for(stored_of(i).size()) * bs;
    if (end > 0x7FFFFFFFull) break;
  }
  for (auto& n : nodes) {
    n.offset = static_cast<std::uint32_t>(end);
    end += blocks_for(node_size) * bs;
    if (end > 0x7FFFFFFFull) break;
  }
  if (end > 0x7FFFFFFFull) {
    return Error{ErrorCode::kUnsupported,
                 "dat writer: the file would exceed 2 GiB (offsets are i32)"};
  }

  std::vector<std::uint8_t> file(static_cast<std::size_t>(end), 0);
  // Writes `bytes` as a chain of consecutive blocks starting at `at`.
  auto write_chain = [&](std::uint32_t at, std::span<const std::uint8_t> bytes) {
    std::uint64_t nblocks = blocks_for(bytes.size());
    for (std::uint64_t b = 0; b < nblocks; ++b) {
      std::size_t off = at + b * bs;
      put_u32(file, off, b + 1 < nblocks ? static_cast<std::uint32_t>(off + bs) : 0u);
      std::size_t from = b * payload;
      std::size_t take =
          std::min<std::size_t>(payload, bytes.size() - std::min(from, bytes.size()));
      if (take) std::memcpy(file.data() + off + 4, bytes.data() + from, take);
    }
  };
  for (std::size_t i = 0; i < uniq.size(); ++i) write_chain(rec_offset[i], stored_of(i));

  std::vector<std::uint8_t> nb(node_size);
  for (const auto& n : nodes) {
    std::fill(nb.begin(), nb.end(), 0);
    for (std::size_t c = 0; c < n.children.size(); ++c) {
      put_u32(nb, 4 * c, nodes[n.children[c]].offset);
    }
    put_u32(nb, 62 * 4, static_cast<std::uint32_t>(n.entries.size()));
    for (std::size_t e = 0; e < n.entries.size(); ++e) {
      std::size_t i = n.entries[e];
      const DatWriteRecord& r = records_[uniq[i]];
      std::size_t at = 62 * 4 + 4 + e * entry_size;
      auto size = static_cast<std::uint32_t>(stored_of(i).size());
      if (o.pre_tod) {
        put_u32(nb, at, r.id);
        put_u32(nb, at + 4, rec_offset[i]);
        put_u32(nb, at + 8, size);
      } else {
        put_u32(nb, at, (r.compress ? 1u : 0u) | (std::uint32_t{r.version} << 16));
        put_u32(nb, at + 4, r.id);
        put_u32(nb, at + 8, rec_offset[i]);
        put_u32(nb, at + 12, size);
        put_u32(nb, at + 16, static_cast<std::uint32_t>(r.date));
        put_u32(nb, at + 20, static_cast<std::uint32_t>(r.iteration));
      }
    }
    write_chain(n.offset, nb);
  }

  // Header (decorative banner at 0, then the ToD or pre-ToD fields of docs/dat.md "Header checks").
  const char banner[] = "aclight dat writer";
  std::memcpy(file.data(), banner, sizeof banner - 1);
  auto fsize = static_cast<std::uint32_t>(end);
  if (o.pre_tod) {
    std::size_t b = kDatHeaderOffsetPreTod;
    put_u32(file, b, kDatMagic);
    put_u32(file, b + 0x04, bs);
    put_u32(file, b + 0x08, fsize);
    put_u32(file, b + 0x0C, 0);  // iteration
    put_u32(file, b + 0x1C, nodes[root].offset);
  } else {
    std::size_t b = kDatHeaderOffset;
    put_u32(file, b, kDatMagic);
    put_u32(file, b + 0x04, bs);
    put_u32(file, b + 0x08, fsize);
    put_u32(file, b + 0x0C, o.data_set);
    put_u32(file, b + 0x10, o.data_subset);
    put_u32(file, b + 0x20, nodes[root].offset);
    put_u32(file, b + 0x34, o.engine_version);
    put_u32(file, b + 0x38, o.game_version);
    put_u32(file, b + 0x4C, o.minor_version);
  }
  return file;
}

Status DatWriter::write(const std::string& path) const {
  auto bytes = build();
  if (!bytes) return Error{bytes.error().code, path + ": " + bytes.error().message};
  return write_file_atomic(path, *bytes);
}

}  // namespace aclight
