// Interior cells from the asset records: an EnvCell's CellStruct geometry in the cell's frame,
// the static lights of the objects it and the cells it sees hold (Setup LightInfo converted into
// the cell's frame, LIGHTINFO::convert_to_local), its vertices baked with them
// (D3DPolyRender::SetStaticLightingVertexColors), and a portal walk from one cell to the cells it
// can see. What `aclight bake` prints and `aclight render --cell` draws. docs/interior.md
// "Cells from the dats".
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "aclight/asset_cache.hpp"
#include "aclight/env_cell.hpp"
#include "aclight/export.hpp"
#include "aclight/polygon.hpp"
#include "aclight/result.hpp"
#include "aclight/setup.hpp"
#include "aclight/static_light.hpp"
#include "aclight/static_light_bake.hpp"

namespace aclight {

// One static light of a cell: where it comes from and the light in the cell's frame.
struct CellLight {
  std::uint32_t cell_id = 0;      // the EnvCell whose static object holds the light
  std::uint32_t object_id = 0;    // the static object's Setup DID
  std::uint32_t light_index = 0;  // in the Setup's light list
  StaticLight light;              // converted into the baked cell's frame
  float distance_sq = 0.0f;       // to the cell's origin (light_distance_sq in the cell frame)
};

struct InteriorCellOptions {
  // Also take the lights of the static objects of the cells in the EnvCell's visible_cells list
  // (the cells retail keeps loaded with it) [inferred: which cells' lights reach a cell's bake is
  // the renderer's choice]; false: the cell's own objects only.
  bool lights_from_visible_cells = true;
  std::size_t max_lights = 40;  // LightList::statics(): the nearest 40 to the cell origin
  LightKeyRule light_rule = LightKeyRule::kRetailType;
  BakeOptions bake;
  TriangulateOptions triangulate;
};

// A cell ready to draw: every vector is in the cell's own frame (the CellStruct's).
struct InteriorCell {
  EnvCell record;
  LocalFrame frame;  // cell → landblock (EnvCell::position)
  // The CellStruct's vertices, their normals as stored, and their baked colours.
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;
  std::vector<Rgba8> baked;
  // The lights the bake used, nearest first (LightList order).
  std::vector<CellLight> lights;
  // The drawing polygons as triangles, one subset per surface index; subset_baked[i] holds the
  // bake of subset i's triangle corners (back faces with their negated normals).
  TriangleMesh mesh;
  std::vector<std::vector<Rgba8>> subset_baked;
  // The subsets' Surface DIDs (EnvCell::surface_did of the subset's surface index).
  std::vector<std::uint32_t> subset_surfaces;
  // Per EnvCell portal, the mean of its polygon's vertices ((0, 0, 0) for a polygon id out of
  // range).
  std::vector<Vec3> portal_centres;
};

// Loads cell `cell_id` (0xXXYYNNNN, NNNN 0x0100..0xFFFD) and its Environment from `cache`, gathers
// and bakes its lights. Errors (a missing or bad record, a cell struct index out of range, a
// static object that is neither a Setup nor a GfxObj) name the record id.
ACLIGHT_API Result<InteriorCell> load_interior_cell(const AssetCache& cache, std::uint32_t cell_id,
                                                    const InteriorCellOptions& options = {});

// The static lights of a cell in its frame, nearest first, at most options.max_lights (ties keep
// the order found: the cell's own objects first, then the visible cells in list order).
ACLIGHT_API Result<std::vector<CellLight>> gather_cell_lights(
    const AssetCache& cache, const EnvCell& cell, const InteriorCellOptions& options = {});

struct PortalWalkOptions {
  std::size_t max_cells = 64;  // stop once this many cells are reached
  int max_depth = 16;          // portals crossed from the start cell
};

// A simple portal walk: breadth first from `start` through every portal whose other side is an
// interior cell of the same landblock (portals to the outside are not followed), each cell once.
// The result starts with `start`; the order is breadth first, portals in record order.
ACLIGHT_API Result<std::vector<std::uint32_t>> portal_walk(const AssetCache& cache,
                                                           std::uint32_t start,
                                                           const PortalWalkOptions& options = {});

// Whether `id` names an EnvCell (low 16 bits 0x0100..0xFFFD).
ACLIGHT_API bool is_env_cell_id(std::uint32_t id);

}  // namespace aclight
