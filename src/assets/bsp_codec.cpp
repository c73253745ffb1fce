// BSP trees, read and written depth first, positive child before negative (BSPTREE::UnPack,
// BSPNODE::UnPack / UnPackChild, BSPLEAF::UnPackLeaf, BSPPORTAL::UnPackPortal; docs/assets.md
// "BSP trees"). The body of a node depends on its tag and on the tree type. Both directions walk
// the tree with an explicit stack, so depth is a checked limit (kMaxBspDepth), not recursion.
#include <string>
#include <vector>

#include "assets/asset_bytes.hpp"
#include "assets/geometry_codec.hpp"

namespace aclight::detail {

namespace {

bool is_port(std::uint32_t tag) {
  return tag == kBspPort;
}

void read_refs(ByteReader& r, std::uint32_t n, std::size_t num_polygons,
               std::vector<std::uint16_t>& out) {
  out.resize(n);
  for (std::uint16_t& p : out) {
    const std::size_t at = r.offset();
    p = r.u16("bsp.poly_ids");
    if (!r.failed() && p >= num_polygons) {
      r.fail(ErrorCode::kBadIndex, "bsp polygon reference " + std::to_string(p) + at_offset(at) +
                                       " is out of range (" + std::to_string(num_polygons) +
                                       " polygons)");
      return;
    }
  }
}

// The tag and what comes before the children (a leaf's whole body).
void read_head(ByteReader& r, BspTreeType type, std::size_t num_polygons, BspNode& node) {
  node.tag = r.u32("bsp.tag");
  if (node.tag != kBspLeaf) {
    node.plane = read_plane(r, "bsp.plane");
    return;
  }
  node.leaf_index = r.i32("bsp_leaf.leaf_index");
  if (type != BspTreeType::kPhysics) return;
  node.solid = r.i32("bsp_leaf.solid");
  node.sphere = read_sphere(r, "bsp_leaf.sphere");
  const std::uint32_t n = r.count("bsp_leaf.poly_ids", 2);
  read_refs(r, n, num_polygons, node.polygons);
}

// What follows the children of an internal or PORT node.
void read_tail(ByteReader& r, BspTreeType type, std::size_t num_polygons, BspNode& node) {
  if (type == BspTreeType::kCell) return;
  if (type == BspTreeType::kPhysics) {
    if (!is_port(node.tag)) node.sphere = read_sphere(r, "bsp.sphere");
    return;
  }
  node.sphere = read_sphere(r, "bsp.sphere");
  if (!is_port(node.tag)) {
    const std::uint32_t n = r.count("bsp.poly_ids", 2);
    read_refs(r, n, num_polygons, node.polygons);
    return;
  }
  const std::size_t at = r.offset();
  const std::uint32_t np = r.u32("bsp_portal.num_polys");
  const std::uint32_t nportals = r.u32("bsp_portal.num_portals");
  if (r.failed()) return;
  if (std::uint64_t{np} * 2 + std::uint64_t{nportals} * 4 > r.remaining()) {
    r.fail(ErrorCode::kBadCount, "bsp portal node" + at_offset(at) + " claims " +
                                     std::to_string(np) + " polygons and " +
                                     std::to_string(nportals) + " portals, more than the " +
                                     std::to_string(r.remaining()) + " bytes remaining allow");
    return;
  }
  read_refs(r, np, num_polygons, node.polygons);
  node.portals.resize(nportals);
  for (BspPortalRef& ref : node.portals) {
    const std::size_t ref_at = r.offset();
    ref.poly_id = r.u16("bsp_portal.poly_id");
    ref.portal_index = r.u16("bsp_portal.portal_index");
    if (!r.failed() && ref.poly_id >= num_polygons) {
      r.fail(ErrorCode::kBadIndex, "bsp portal polygon " + std::to_string(ref.poly_id) +
                                       at_offset(ref_at) + " is out of range (" +
                                       std::to_string(num_polygons) + " polygons)");
      return;
    }
  }
}

struct Pending {
  std::int32_t node;
  int phase;  // 0: before the positive child, 1: before the negative child, 2: the tail
};

}  // namespace

void read_bsp(ByteReader& r, BspTreeType type, std::size_t num_polygons, BspTree& out) {
  std::vector<BspNode>& nodes = out.nodes;
  nodes.clear();
  auto new_node = [&]() -> std::int32_t {
    if (nodes.size() >= kMaxBspNodes) {
      r.fail(ErrorCode::kBadCount, "bsp tree has more than " + std::to_string(kMaxBspNodes) +
                                       " nodes" + at_offset(r.offset()));
      return -1;
    }
    nodes.emplace_back();
    const auto i = static_cast<std::int32_t>(nodes.size() - 1);
    read_head(r, type, num_polygons, nodes.back());
    return i;
  };
  const std::int32_t root = new_node();
  if (r.failed()) return;
  std::vector<Pending> stack{{root, 0}};
  while (!stack.empty() && !r.failed()) {
    const Pending top = stack.back();
    const std::uint32_t tag = nodes[top.node].tag;
    if (tag == kBspLeaf) {
      stack.pop_back();
      continue;
    }
    if (top.phase < 2) {
      stack.back().phase = top.phase + 1;
      const bool present = top.phase == 0 ? bsp_tag_has_pos_child(tag) : bsp_tag_has_neg_child(tag);
      if (!present) continue;
      if (stack.size() >= kMaxBspDepth) {
        r.fail(ErrorCode::kTreeTooDeep, "bsp tree deeper than " + std::to_string(kMaxBspDepth) +
                                            " levels" + at_offset(r.offset()));
        return;
      }
      const std::int32_t child = new_node();
      if (child < 0) return;
      (top.phase == 0 ? nodes[top.node].pos_child : nodes[top.node].neg_child) = child;
      stack.push_back({child, 0});
      continue;
    }
    read_tail(r, type, num_polygons, nodes[top.node]);
    stack.pop_back();
  }
}

namespace {

void write_refs(ByteWriter& w, const std::vector<std::uint16_t>& refs) {
  for (std::uint16_t p : refs) w.u16(p);
}

void write_head(ByteWriter& w, BspTreeType type, const BspNode& node) {
  w.u32(node.tag);
  if (node.tag != kBspLeaf) {
    write_plane(w, node.plane);
    return;
  }
  w.i32(node.leaf_index);
  if (type != BspTreeType::kPhysics) return;
  w.i32(node.solid);
  write_sphere(w, node.sphere);
  w.u32(static_cast<std::uint32_t>(node.polygons.size()));
  write_refs(w, node.polygons);
}

void write_tail(ByteWriter& w, BspTreeType type, const BspNode& node) {
  if (type == BspTreeType::kCell) return;
  if (type == BspTreeType::kPhysics) {
    if (!is_port(node.tag)) write_sphere(w, node.sphere);
    return;
  }
  write_sphere(w, node.sphere);
  w.u32(static_cast<std::uint32_t>(node.polygons.size()));
  if (is_port(node.tag)) w.u32(static_cast<std::uint32_t>(node.portals.size()));
  write_refs(w, node.polygons);
  if (!is_port(node.tag)) return;
  for (const BspPortalRef& ref : node.portals) {
    w.u16(ref.poly_id);
    w.u16(ref.portal_index);
  }
}

}  // namespace

void write_bsp(ByteWriter& w, const BspTree& tree, BspTreeType type, std::size_t num_polygons) {
  ACLIGHT_CHECK(!tree.nodes.empty(), "a BSP tree the record must hold is empty");
  const Status valid = validate_bsp_tree(tree, type, num_polygons);
  ACLIGHT_CHECK(valid.ok(), valid.ok() ? "" : valid.error().message.c_str());
  write_head(w, type, tree.nodes[0]);
  std::vector<Pending> stack{{0, 0}};
  while (!stack.empty()) {
    const Pending top = stack.back();
    const BspNode& node = tree.nodes[static_cast<std::size_t>(top.node)];
    if (node.tag == kBspLeaf) {
      stack.pop_back();
      continue;
    }
    if (top.phase < 2) {
      stack.back().phase = top.phase + 1;
      const std::int32_t child = top.phase == 0 ? node.pos_child : node.neg_child;
      if (child < 0) continue;
      write_head(w, type, tree.nodes[static_cast<std::size_t>(child)]);
      stack.push_back({child, 0});
      continue;
    }
    write_tail(w, type, node);
    stack.pop_back();
  }
}

}  // namespace aclight::detail
