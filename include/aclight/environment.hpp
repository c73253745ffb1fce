// Environment (portal dat 0x0D000000-0x0D00FFFF): the cell structs, i.e. the geometry of interior
// cells, that EnvCells pick by index (CEnvironment::UnPack, CCellStruct::UnPack;
// docs/assets.md "Environment").
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "aclight/bsp.hpp"
#include "aclight/export.hpp"
#include "aclight/polygon.hpp"
#include "aclight/result.hpp"

namespace aclight {

// CCellStruct. Polygon surfaces index the EnvCell's surface list, which the cell struct does not
// know. The cell and physics trees are always present; the drawing tree only when
// has_drawing_bsp (a bool32, kept as stored) is non-zero: the encoder writes the tree when it is
// not empty, with has_drawing_bsp as stored or 1 if it was 0, and writes 0 for an empty tree.
struct CellStruct {
  std::uint32_t id = 0;  // retail selects by position; writers set it to that position
  std::vector<Vertex> vertices;
  std::vector<Polygon> polygons;       // drawing polygons
  std::vector<std::uint16_t> portals;  // poly_ids of the portal polygons
  BspTree cell_bsp;                    // point-in-cell tests; no spheres, no polygon refs
  std::vector<Polygon> physics_polygons;
  BspTree physics_bsp;
  std::uint32_t has_drawing_bsp = 0;
  BspTree drawing_bsp;  // refs index `polygons`
  friend bool operator==(const CellStruct&, const CellStruct&) = default;
};

struct Environment {
  std::uint32_t id = 0;
  std::vector<CellStruct> cell_structs;  // an EnvCell's cell_struct indexes this list
  friend bool operator==(const Environment&, const Environment&) = default;
};

// Errors (truncation, counts the bytes cannot hold, vertex ids or portal polygon ids out of
// range, BSP refs out of range or too deep, non-zero pad bytes, bytes after the record) name the
// record id and the byte offset.
ACLIGHT_API Result<Environment> decode_environment(std::span<const std::uint8_t> record);
// encode_environment(decode_environment(x)) == x; the cell and physics trees must be present and
// valid (else the program stops).
ACLIGHT_API std::vector<std::uint8_t> encode_environment(const Environment& environment);

// A cell struct's drawing polygons as triangles; num_surfaces is the EnvCell's surface count.
ACLIGHT_API TriangleMesh triangulate(const CellStruct& cell_struct, std::size_t num_surfaces,
                                     const TriangulateOptions& options = {});

}  // namespace aclight
