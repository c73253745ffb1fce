// The B-tree directory (BTree::Search, docs/dat.md "B-tree"): nodes of 62 branches, a count and 61
// entries. Leaf rule: Branches[0] == 0 (0xCDCDCDCD, DRW's filler, also counts as "no child"). An
// internal node with N entries uses exactly N+1 branches; the slots after them may hold stale
// values and are never read. Ids compare as unsigned 32-bit.
#include <algorithm>
#include <unordered_set>

#include "dat/dat_internal.hpp"

namespace aclight {
namespace dat {

Status read_node(const DatFile::Impl& f, std::uint32_t offset, std::uint64_t id, Node& node) {
  std::uint8_t buf[62 * 4 + 4 + 61 * 24];
  ACLIGHT_TRY(
      read_chain(f, offset, static_cast<std::uint32_t>(f.node_size), id, "B-tree node", buf));
  node.offset = offset;
  for (int i = 0; i < kBranches; ++i) node.branches[i] = load_u32_le(buf + 4 * i);
  node.count = load_u32_le(buf + 4 * kBranches);
  if (node.count > static_cast<std::uint32_t>(kMaxEntries)) {
    return error(
        f, ErrorCode::kBadCount, id, offset,
        "B-tree node claims " + std::to_string(node.count) + " entries (at most 61), node");
  }
  const std::uint8_t* e = buf + 4 * kBranches + 4;
  for (std::uint32_t i = 0; i < node.count; ++i, e += f.entry_size) {
    DatEntry& d = node.entries[i];
    if (f.header.pre_tod) {
      // Pre-ToD (docs/dat.md "B-tree"): 12-byte entries: id, first-block offset, length.
      d = DatEntry{load_u32_le(e), 0, load_u32_le(e + 4), load_u32_le(e + 8), 0, 0};
    } else {
      d.flags = load_u32_le(e);
      d.id = load_u32_le(e + 4);
      d.offset = load_u32_le(e + 8);
      d.size = load_u32_le(e + 12);
      d.date = static_cast<std::int32_t>(load_u32_le(e + 16));
      d.iteration = static_cast<std::int32_t>(load_u32_le(e + 20));
    }
  }
  return {};
}

namespace {

bool no_child(std::uint32_t b) {
  return b == 0 || b == kDatNoChild;
}

struct Walker {
  const DatFile::Impl& f;
  std::vector<DatEntry>* out;  // null: only count
  DatTreeStats stats;
  std::unordered_set<std::uint32_t> seen;

  Status walk(std::uint32_t offset, int depth) {
    if (depth > kDatMaxTreeDepth) {
      return error(f, ErrorCode::kTreeTooDeep, kNoId, offset,
                   "B-tree deeper than " + std::to_string(kDatMaxTreeDepth) + " levels, node");
    }
    if (!seen.insert(offset).second) {
      return error(f, ErrorCode::kTreeLoop, kNoId, offset, "B-tree reaches a node twice, node");
    }
    Node node;
    ACLIGHT_TRY(read_node(f, offset, kNoId, node));
    ++stats.nodes;
    stats.depth = std::max(stats.depth, depth);
    bool leaf = node.leaf();
    for (std::uint32_t i = 0; i <= node.count; ++i) {
      if (!leaf && !no_child(node.branches[i])) {
        ACLIGHT_TRY(walk(node.branches[i], depth + 1));
      }
      if (i < node.count) {
        ++stats.entries;
        if (out) out->push_back(node.entries[i]);
      }
    }
    return {};
  }
};

}  // namespace
}  // namespace dat

Result<DatEntry> DatFile::find(std::uint32_t id) const {
  const Impl& f = *impl_;
  std::uint32_t offset = static_cast<std::uint32_t>(f.header.root);
  std::uint32_t path[kDatMaxTreeDepth];
  dat::Node node;
  for (int depth = 0; depth < kDatMaxTreeDepth; ++depth) {
    for (int k = 0; k < depth; ++k) {
      if (path[k] == offset) {
        return dat::error(f, ErrorCode::kTreeLoop, id, offset,
                          "B-tree lookup revisits a node, node");
      }
    }
    path[depth] = offset;
    ACLIGHT_TRY(dat::read_node(f, offset, id, node));
    // Binary search on unsigned ids (BTree::Search, docs/dat.md "B-tree").
    const DatEntry* begin = node.entries;
    const DatEntry* end = node.entries + node.count;
    const DatEntry* it = std::lower_bound(
        begin, end, id, [](const DatEntry& e, std::uint32_t v) { return e.id < v; });
    if (it != end && it->id == id) return *it;
    if (node.leaf()) break;
    // Descend into Branches[i], i = number of entries whose id is less than the target.
    std::uint32_t child = node.branches[it - begin];
    if (dat::no_child(child)) break;
    offset = child;
    if (depth + 1 == kDatMaxTreeDepth) {
      return dat::error(f, ErrorCode::kTreeTooDeep, id, offset,
                        "B-tree deeper than " + std::to_string(kDatMaxTreeDepth) + " levels, node");
    }
  }
  return Error{ErrorCode::kNotFound, f.path + ": record " + format_record_id(id) + " not found"};
}

Result<std::vector<DatEntry>> DatFile::entries() const {
  std::vector<DatEntry> out;
  dat::Walker w{*impl_, &out, {}, {}};
  ACLIGHT_TRY(w.walk(static_cast<std::uint32_t>(impl_->header.root), 1));
  // A valid tree walks in order already; a damaged one is still listed sorted.
  auto by_id = [](const DatEntry& a, const DatEntry& b) { return a.id < b.id; };
  if (!std::is_sorted(out.begin(), out.end(), by_id))
    std::stable_sort(out.begin(), out.end(), by_id);
  return out;
}

Result<DatTreeStats> DatFile::tree_stats() const {
  dat::Walker w{*impl_, nullptr, {}, {}};
  ACLIGHT_TRY(w.walk(static_cast<std::uint32_t>(impl_->header.root), 1));
  return w.stats;
}

}  // namespace aclight
