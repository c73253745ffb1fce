// The LOD window (LScape::get_block_orient over the 11 × 11 grid, docs/gpu.md "Terrain LOD") and
// its seams, on the CPU geometry of build_terrain_block. Ring counts are worked by hand: d ≤ 1
// has 3² = 9 blocks, d = 2 has 5² − 3² = 16, d = 3..4 has 9² − 5² = 56, d = 5 has 11² − 9² = 40.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "aclight/builtin_terrain.hpp"
#include "aclight/scene_lod.hpp"
#include "aclight/synthetic.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

TEST(LodWindow, RingPolySizes) {
  const std::vector<LodBlock> w = lod_window(100, 120);
  ASSERT_EQ(w.size(), 121u);
  std::map<int, int> count;
  for (const LodBlock& b : w) {
    const int d = std::max(std::abs(b.block_x - 100), std::abs(b.block_y - 120));
    const int want = d <= 1 ? 1 : d == 2 ? 2 : d <= 4 ? 4 : 8;
    EXPECT_EQ(b.orient.poly_size, want) << b.block_x << "," << b.block_y;
    ++count[b.orient.poly_size];
  }
  EXPECT_EQ(count[1], 9);
  EXPECT_EQ(count[2], 16);
  EXPECT_EQ(count[4], 56);
  EXPECT_EQ(count[8], 40);
  // x-major order, starting at the south-west corner.
  EXPECT_EQ(w.front().block_x, 95);
  EXPECT_EQ(w.front().block_y, 115);
  EXPECT_EQ(w[1].block_y, 116);
  // Seam directions on the ring at distance v = poly size: (2, 2) NE, (2, 0) E, (−4, 3) W,
  // (0, −4) S; off the rings none; the viewer block 0.
  const auto orient = [&](int dx, int dy) {
    return *lod_orient(LodMode::kRetail, 100, 120, 100 + dx, 120 + dy);
  };
  EXPECT_EQ(orient(2, 2).trans_dir, BlockDirection::kNorthEast);
  EXPECT_EQ(orient(2, 0).trans_dir, BlockDirection::kEast);
  EXPECT_EQ(orient(-4, 3).trans_dir, BlockDirection::kWest);
  EXPECT_EQ(orient(0, -4).trans_dir, BlockDirection::kSouth);
  EXPECT_EQ(orient(3, 1).trans_dir, BlockDirection::kInViewerBlock);
  EXPECT_EQ(orient(1, 1).trans_dir, BlockDirection::kNorthEast);  // poly 1: no TransAdjust runs
  EXPECT_EQ(orient(0, 0), BlockOrient{});
  EXPECT_FALSE(lod_orient(LodMode::kRetail, 100, 120, 106, 120));  // outside the window
  EXPECT_EQ(*lod_orient(LodMode::kFull, 100, 120, 200, 3), BlockOrient{});
}

TEST(LodWindow, ClippedToTheGrid) {
  EXPECT_EQ(lod_window(0, 0).size(), 36u);      // 6 × 6
  EXPECT_EQ(lod_window(254, 100).size(), 66u);  // 6 × 11
  for (const LodBlock& b : lod_window(2, 253)) {
    EXPECT_GE(b.block_x, 0);
    EXPECT_LE(b.block_y, 254);
  }
}

// The z of block b's edge polyline at world position s along the edge (x or y = const).
struct Edge {
  std::vector<double> pos, z;  // ascending positions along the edge, world units
  double at(double s) const {
    for (std::size_t i = 0; i + 1 < pos.size(); ++i) {
      if (s >= pos[i] - 1e-9 && s <= pos[i + 1] + 1e-9) {
        const double r = (s - pos[i]) / (pos[i + 1] - pos[i]);
        return z[i] + (z[i + 1] - z[i]) * r;
      }
    }
    ADD_FAILURE() << "position " << s << " off the edge";
    return 0.0;
  }
};

// side 0: west (x = 0), 1: east, 2: south (y = 0), 3: north.
Edge edge_of(const TerrainBlock& t, int side) {
  Edge e;
  const int n = t.side_vertex_count;
  for (int k = 0; k < n; ++k) {
    const int x = side == 0 ? 0 : side == 1 ? n - 1 : k;
    const int y = side == 2 ? 0 : side == 3 ? n - 1 : k;
    const Vec3 p = t.positions[t.vertex_index(x, y)];
    e.pos.push_back(side <= 1 ? t.origin_y() + p.y : t.origin_x() + p.x);
    e.z.push_back(p.z);
  }
  return e;
}

// Every shared edge of the window: where the two blocks' polylines meet. Retail stitches the
// coarse-facing edges (TransAdjust averages), so the finer block's edge vertices lie on the
// coarser block's edge to within the float rounding of the stored average. Poly 1 against poly 2
// (the viewer's ring against the next) is not stitched: TransAdjust's second step lowers the
// coarse block's odd edge vertices so its edge passes at or below every fine vertex.
TEST(LodWindow, SeamsAreWatertightWhereRetailStitches) {
  const std::array<float, 256> table = synthetic_height_table();
  const TerrainArea area{0x50, 0x50, 11};
  auto lbs = builtin_terrain(area, table);
  ASSERT_TRUE(lbs.ok());
  const int vx = 0x55, vy = 0x55;
  std::map<std::pair<int, int>, TerrainBlock> built;
  for (const Landblock& lb : *lbs) {
    const auto o = lod_orient(LodMode::kRetail, vx, vy, lb.block_x(), lb.block_y());
    ASSERT_TRUE(o);
    built[{lb.block_x(), lb.block_y()}] =
        build_terrain_block(lb, table, o->poly_size, o->trans_dir);
  }
  int stitched = 0, lowered = 0, lowered_strictly = 0;
  double worst = 0.0;
  for (const auto& [key, a] : built) {
    for (int dir = 0; dir < 2; ++dir) {  // east neighbour, north neighbour
      const auto it = built.find({key.first + (dir == 0), key.second + (dir == 1)});
      if (it == built.end()) continue;
      const TerrainBlock& b = it->second;
      const Edge ea = edge_of(a, dir == 0 ? 1 : 3), eb = edge_of(b, dir == 0 ? 0 : 2);
      const TerrainBlock& fine = a.poly_size <= b.poly_size ? a : b;
      const Edge& ef = &fine == &a ? ea : eb;
      const Edge& ec = &fine == &a ? eb : ea;
      const bool one_two =
          std::min(a.poly_size, b.poly_size) == 1 && std::max(a.poly_size, b.poly_size) == 2;
      for (std::size_t k = 0; k < ef.pos.size(); ++k) {
        const double dz = ec.at(ef.pos[k]) - ef.z[k];
        if (one_two) {
          EXPECT_LE(dz, 1e-4) << "coarse above fine at " << key.first << "," << key.second;
          ++lowered;
          if (dz < -1e-3) ++lowered_strictly;
        } else {
          // Half an ulp of the stored average at these heights (< 1000) is below 3e-5.
          EXPECT_LE(std::fabs(dz), 3e-5) << key.first << "," << key.second << " dir " << dir;
          worst = std::max(worst, std::fabs(dz));
          ++stitched;
        }
      }
    }
  }
  // 11 × 11 blocks have 2·11·10 = 220 shared edges; 12 of them are poly 1 against poly 2 (9
  // fine vertices each), the other 208 have at least the 2 corners each.
  EXPECT_GE(stitched, 208 * 2);
  EXPECT_EQ(lowered, 12 * 9);
  EXPECT_GT(lowered_strictly, 0);  // the hills make the unstitched seams real
  std::printf("stitched edge vertices %d (worst %.3g), poly-1/2 seam vertices %d (%d lowered)\n",
              stitched, worst, lowered, lowered_strictly);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
