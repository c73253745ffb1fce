// BSP trees of GfxObjs and CellStructs (BSPTREE / BSPNODE / BSPLEAF / BSPPORTAL). The node body
// depends on the node's tag and on which tree it belongs to (drawing, physics or cell), which the
// data does not say; docs/assets.md "BSP trees" has the table. Nodes are kept in a flat list
// (pre-order, nodes[0] the root) with child indices, so trees of any depth copy and destroy
// without recursion, and re-encode byte for byte.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "aclight/asset_geometry.hpp"
#include "aclight/export.hpp"
#include "aclight/result.hpp"

namespace aclight {

// BSPNODE::pack_tree_type.
enum class BspTreeType : std::uint8_t { kDrawing = 0, kPhysics = 1, kCell = 2 };

// Node tags: u32 values whose big-endian ASCII spells the name (stored reversed in the file).
// The second letter P/p says whether a positive child follows, the fourth N/n a negative one.
inline constexpr std::uint32_t kBspLeaf = 0x4C454146;  // "LEAF": no children
inline constexpr std::uint32_t kBspPort = 0x504F5254;  // "PORT": both children, always
inline constexpr std::uint32_t kBspBPnn = 0x42506E6E;  // positive only
inline constexpr std::uint32_t kBspBPIn = 0x4250496E;  // positive only
inline constexpr std::uint32_t kBspBpIN = 0x4270494E;  // negative only
inline constexpr std::uint32_t kBspBpnN = 0x42706E4E;  // negative only
inline constexpr std::uint32_t kBspBPIN = 0x4250494E;  // both
inline constexpr std::uint32_t kBspBPnN = 0x42506E4E;  // both
inline constexpr std::uint32_t kBspBPOL = 0x42504F4C;  // internal, no children
inline constexpr std::uint32_t kBspBPFL = 0x4250464C;  // internal, no children
// Any other tag is an internal node without children (BSPNODE::UnPackChild).

ACLIGHT_API bool bsp_tag_has_pos_child(std::uint32_t tag);
ACLIGHT_API bool bsp_tag_has_neg_child(std::uint32_t tag);

// Limits on decoded trees: a deeper tree (or one with more nodes) is an error, not recursion.
inline constexpr std::size_t kMaxBspDepth = 4096;
inline constexpr std::size_t kMaxBspNodes = std::size_t{1} << 20;

// PORT portal reference: the portal polygon's id, then the portal index (retail and DatReaderWriter
// order; ACE names them the other way round).
struct BspPortalRef {
  std::uint16_t poly_id = 0;
  std::uint16_t portal_index = 0;
  friend bool operator==(const BspPortalRef&, const BspPortalRef&) = default;
};

// One node. Which fields the file holds depends on tag and tree type:
//   internal (BP.., BPOL, BPFL, unknown): plane, the children the tag announces, then
//       drawing: sphere + polygons; physics: sphere; cell: nothing more.
//   LEAF: leaf_index; physics trees add solid, sphere and polygons.
//   PORT: plane, both children; drawing trees add sphere, polygons and portals.
// Fields a node's layout does not hold stay at their defaults and are not written.
struct BspNode {
  std::uint32_t tag = kBspLeaf;
  Plane plane;
  std::int32_t pos_child = -1;  // index into BspTree::nodes, -1 = none
  std::int32_t neg_child = -1;
  std::int32_t leaf_index = 0;
  std::int32_t solid = 0;  // physics leaf: 0 or 1
  Sphere sphere;
  std::vector<std::uint16_t> polygons;  // ids into the tree's polygon list
  std::vector<BspPortalRef> portals;
  friend bool operator==(const BspNode&, const BspNode&) = default;
};

struct BspTree {
  std::vector<BspNode> nodes;  // nodes[0] is the root; empty = no tree
  bool empty() const { return nodes.empty(); }
  friend bool operator==(const BspTree&, const BspTree&) = default;
};

// Checks a tree built by hand before it is written: every node is reached exactly once from the
// root (no cycle, no shared or orphan node), children are present exactly as the tags announce,
// depth and size are within the limits above, and polygon ids are below num_polygons. The
// encoders require this (a violation is a programmer error and stops the program).
ACLIGHT_API Status validate_bsp_tree(const BspTree& tree, BspTreeType type,
                                     std::size_t num_polygons);

}  // namespace aclight
