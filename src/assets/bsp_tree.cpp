// BSP node tags and the structural check of a tree before it is written (BSPNODE::UnPackChild
// decides the children from the tag; docs/assets.md "BSP trees").
#include <string>
#include <utility>
#include <vector>

#include "aclight/bsp.hpp"

namespace aclight {

bool bsp_tag_has_pos_child(std::uint32_t tag) {
  return tag == kBspPort || tag == kBspBPnn || tag == kBspBPIn || tag == kBspBPIN ||
         tag == kBspBPnN;
}

bool bsp_tag_has_neg_child(std::uint32_t tag) {
  return tag == kBspPort || tag == kBspBpIN || tag == kBspBpnN || tag == kBspBPIN ||
         tag == kBspBPnN;
}

namespace {

Error bad(ErrorCode code, std::size_t node, const std::string& what) {
  return Error{code, "bsp node " + std::to_string(node) + ": " + what};
}

// Whether the node's layout in a tree of `type` holds polygon (and portal) references.
bool holds_polygons(std::uint32_t tag, BspTreeType type) {
  if (type == BspTreeType::kDrawing) return tag != kBspLeaf;
  if (type == BspTreeType::kPhysics) return tag == kBspLeaf;
  return false;
}

}  // namespace

Status validate_bsp_tree(const BspTree& tree, BspTreeType type, std::size_t num_polygons) {
  if (tree.nodes.empty()) return {};
  if (tree.nodes.size() > kMaxBspNodes) {
    return Error{ErrorCode::kBadCount, "bsp tree has " + std::to_string(tree.nodes.size()) +
                                           " nodes, more than " + std::to_string(kMaxBspNodes)};
  }
  std::vector<bool> seen(tree.nodes.size(), false);
  std::vector<std::pair<std::size_t, std::size_t>> stack{{0, 1}};  // node, depth
  std::size_t visited = 0;
  while (!stack.empty()) {
    const auto [i, depth] = stack.back();
    stack.pop_back();
    if (seen[i]) return bad(ErrorCode::kTreeLoop, i, "reached twice (a cycle or a shared node)");
    seen[i] = true;
    ++visited;
    if (depth > kMaxBspDepth) {
      return bad(ErrorCode::kTreeTooDeep, i, "deeper than " + std::to_string(kMaxBspDepth));
    }
    const BspNode& n = tree.nodes[i];
    const bool leaf = n.tag == kBspLeaf;
    const std::int32_t children[2] = {n.pos_child, n.neg_child};
    const bool wanted[2] = {!leaf && bsp_tag_has_pos_child(n.tag),
                            !leaf && bsp_tag_has_neg_child(n.tag)};
    for (int side = 0; side < 2; ++side) {
      const std::int32_t c = children[side];
      const char* name = side == 0 ? "positive child" : "negative child";
      if (!wanted[side]) {
        if (c != -1)
          return bad(ErrorCode::kBadValue, i, std::string(name) + " its tag does not have");
        continue;
      }
      if (c < 0 || static_cast<std::size_t>(c) >= tree.nodes.size()) {
        return bad(ErrorCode::kBadIndex, i,
                   std::string(name) + " index " + std::to_string(c) + " is not a node");
      }
      stack.emplace_back(static_cast<std::size_t>(c), depth + 1);
    }
    if (holds_polygons(n.tag, type)) {
      for (std::uint16_t p : n.polygons) {
        if (p >= num_polygons) {
          return bad(ErrorCode::kBadIndex, i,
                     "polygon " + std::to_string(p) + " of " + std::to_string(num_polygons));
        }
      }
      for (const BspPortalRef& ref : n.portals) {
        if (ref.poly_id >= num_polygons) {
          return bad(ErrorCode::kBadIndex, i,
                     "portal polygon " + std::to_string(ref.poly_id) + " of " +
                         std::to_string(num_polygons));
        }
      }
    }
  }
  if (visited != tree.nodes.size()) {
    return Error{ErrorCode::kBadValue, "bsp tree: " + std::to_string(tree.nodes.size() - visited) +
                                           " nodes are not reachable from the root"};
  }
  return {};
}

}  // namespace aclight
