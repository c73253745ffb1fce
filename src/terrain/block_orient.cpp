// LScape::get_block_orient (docs/terrain.md).
#include <algorithm>
#include <cstdlib>

#include "aclight/terrain.hpp"

namespace aclight {

BlockOrient block_orient(int dx, int dy) {
  const int d = std::max(std::abs(dx), std::abs(dy));
  BlockOrient o;
  if (d <= 1) {
    o.poly_size = 1;
  } else if (d == 2) {
    o.poly_size = 2;
  } else if (d <= 4) {
    o.poly_size = 4;
  } else {
    o.poly_size = 8;  // trans_dir stays 0 (LScape::get_block_orient, docs/terrain.md)
    return o;
  }
  // LScape::get_block_orient, CLandBlockStruct::generate (docs/terrain.md): v is the poly size;
  // only blocks on the ring at distance v get a direction.
  const int v = o.poly_size;
  using D = BlockDirection;
  if (dx == v) {
    o.trans_dir = dy == v ? D::kNorthEast : dy == -v ? D::kSouthEast : D::kEast;
  } else if (dx == -v) {
    o.trans_dir = dy == v ? D::kNorthWest : dy == -v ? D::kSouthWest : D::kWest;
  } else {
    o.trans_dir = dy == v ? D::kNorth : dy == -v ? D::kSouth : D::kInViewerBlock;
  }
  return o;
}

}  // namespace aclight
