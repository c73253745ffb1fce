// Readers and writers of the structures GfxObj and CellStruct share: the vertex array, polygons
// and BSP trees (docs/assets.md "Shared structures", "BSP trees").
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "aclight/bsp.hpp"
#include "aclight/polygon.hpp"
#include "common/bytes.hpp"

namespace aclight::detail {

inline constexpr std::size_t kMinPolygonSize = 12;
inline constexpr std::size_t kMinVertexSize = 28;

// CVertexArray: i32 vertex_type (must be 1), u32 count, CSWVertex[count].
void read_vertex_array(ByteReader& r, std::vector<Vertex>& out);
void write_vertex_array(ByteWriter& w, const std::vector<Vertex>& vertices);

// `count` polygons (already checked against the bytes). Vertex ids must be below num_vertices;
// when check_surfaces, pos_surface (and neg_surface of sides_type 2) must be -1 or below
// num_surfaces.
void read_polygons(ByteReader& r, std::uint32_t count, std::vector<Polygon>& out,
                   std::size_t num_vertices, bool check_surfaces, std::size_t num_surfaces);
void write_polygon(ByteWriter& w, const Polygon& polygon);

// One tree of `type`, depth first; polygon references must be below num_polygons.
void read_bsp(ByteReader& r, BspTreeType type, std::size_t num_polygons, BspTree& out);
// The tree must not be empty and must pass validate_bsp_tree.
void write_bsp(ByteWriter& w, const BspTree& tree, BspTreeType type, std::size_t num_polygons);

}  // namespace aclight::detail
