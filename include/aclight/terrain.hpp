// Terrain geometry exactly as the retail client builds it (CLandBlockStruct::generate,
// CLandBlockStruct::calc_lighting, docs/terrain.md): vertex positions from the height table, two
// triangles per cell split by the retail hash on global cell coordinates, plane normals as
// make_plane computes them, and vertex normals accumulated from the block's own triangles only.
// Coarse LOD blocks (2, 4 and 8 cells per polygon) sample the landblock as ConstructVertices does
// and stitch seams as TransAdjust does.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "aclight/export.hpp"
#include "aclight/landblock.hpp"
#include "aclight/types.hpp"

namespace aclight {

inline constexpr float kCellLength = 24.0f;    // LandDefs (docs/terrain.md)
inline constexpr float kBlockLength = 192.0f;  // 8 cells of 24
// zFightTerrainAdjust: drawn terrain sits 0.01 below its geometry (ACRender::landPolyDraw,
// docs/lighting.md "retail-terrain").
inline constexpr float kTerrainDrawZOffset = 0.01f;

// LandDefs::Direction (LScape::get_block_orient, CLandBlockStruct::generate, docs/terrain.md):
// which side of the viewer block a block lies on.
enum class BlockDirection : std::uint8_t {
  kInViewerBlock = 0,
  kNorth = 1,
  kSouth = 2,
  kEast = 3,
  kWest = 4,
  kNorthWest = 5,
  kSouthWest = 6,
  kNorthEast = 7,
  kSouthEast = 8,
};

// LScape::get_block_orient (docs/terrain.md): the LOD of the block at offset (dx, dy) from
// the centre of the view window.
struct BlockOrient {
  int poly_size = 1;  // cells per polygon side: 1, 2, 4 or 8
  BlockDirection trans_dir = BlockDirection::kInViewerBlock;
  friend bool operator==(const BlockOrient&, const BlockOrient&) = default;
};
ACLIGHT_API BlockOrient block_orient(int dx, int dy);

// The retail split-diagonal hash of global cell (gx, gy) (CLandBlockStruct::ConstructPolygons,
// docs/terrain.md) and its cut bit: true = the SW–NE diagonal.
ACLIGHT_API std::uint32_t split_hash(std::uint32_t gx, std::uint32_t gy);
ACLIGHT_API bool sw_to_ne_cut(std::uint32_t gx, std::uint32_t gy);

// make_plane for a triangle, with the double/float storage points of CPolygon::make_plane
// (docs/terrain.md)
ACLIGHT_API Plane make_plane(Vec3 v0, Vec3 v1, Vec3 v2);

// One generated CLandBlockStruct. Vertex index v = x·side_vertex_count + y (x east, y north);
// cell index c = j + i·side_cell_count; triangles 2c and 2c+1 belong to cell c.
struct TerrainBlock {
  std::uint32_t block_id = 0;
  int poly_size = 1;  // cells per polygon side (1, 2, 4, 8)
  int side_cell_count = 8;
  int side_vertex_count = 9;
  std::vector<Vec3> positions;             // landblock-relative, origin at the block's SW corner
  std::vector<std::uint8_t> terrain_type;  // Landblock::type of the sampled vertex
  std::vector<std::uint8_t> sw_to_ne_cut;  // per cell, 1 = SW–NE diagonal
  std::vector<std::array<std::uint16_t, 3>> triangles;  // vertex indices, CCW from above
  std::vector<Plane> planes;                            // per triangle
  // per vertex, CLandBlockStruct::calc_lighting (docs/lighting.md "retail-terrain")
  std::vector<Vec3> vertex_normals;

  int vertex_index(int x, int y) const { return x * side_vertex_count + y; }
  // The block's SW corner in world units of the landblock grid: (block_x·192, block_y·192).
  float origin_x() const { return static_cast<float>((block_id >> 24) & 0xFF) * kBlockLength; }
  float origin_y() const { return static_cast<float>((block_id >> 16) & 0xFF) * kBlockLength; }
};

// CLandBlockStruct::generate + calc_lighting's normal pass. poly_size must be 1, 2, 4 or 8 (checked
// in every build: any other value stops the program); trans_dir applies
// CLandBlockStruct::TransAdjust (docs/terrain.md) where retail does (poly size 2 or 4). The block
// id used for the split hash is `block.id`.
ACLIGHT_API TerrainBlock
build_terrain_block(const Landblock& block, std::span<const float, 256> height_table,
                    int poly_size = 1, BlockDirection trans_dir = BlockDirection::kInViewerBlock);
// The same into `out`, reusing its storage: a loop over many blocks allocates nothing after the
// first (every field of `out` is overwritten).
ACLIGHT_API void build_terrain_block(TerrainBlock& out, const Landblock& block,
                                     std::span<const float, 256> height_table, int poly_size = 1,
                                     BlockDirection trans_dir = BlockDirection::kInViewerBlock);

// Recomputes planes and vertex normals from the current positions (AdjPlanes + the normal
// pass of calc_lighting); build_terrain_block calls it.
ACLIGHT_API void compute_planes_and_normals(TerrainBlock& block);

// The cell id of land cell (i, j) at full resolution (CLandBlockStruct::ConstructPolygons,
// docs/terrain.md).
ACLIGHT_API std::uint32_t land_cell_id(std::uint32_t block_id, int i, int j);

}  // namespace aclight
