// Shared by `render --cell` and `bake --png`: interior cells from a portal and a cell dat drawn
// with the GL interior path (docs/interior.md "Drawing cells").
#pragma once

#ifdef ACLIGHT_HAVE_GL

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "aclight/gl.hpp"
#include "aclight/interior_cell.hpp"
#include "aclight/interior_gl.hpp"
#include "render_common.hpp"

namespace aclight::cli {

struct CellRenderArgs {
  std::string cell;      // 0xXXYYNNNN
  std::string portal;    // client_portal.dat
  std::string cell_dat;  // client_cell_1.dat
  std::string ambient = "red-only";
  std::string player_light = "on";
  std::string objects = "on";
  std::string walk = "portals";
};
// --cell, --cell-dat, --ambient, --player-light, --cell-objects, --walk (--portal is the
// scene's, render_common.hpp).
void add_cell_render_options(CLI::App& app, CellRenderArgs& args);

// The default camera of a cell: at the centre of its CellStruct's vertices, looking at the
// centre of its first portal polygon (along the cell's +x when it has none), in landblock
// coordinates.
void default_cell_view(const InteriorCell& cell, Vec3& eye, Vec3& target);
// The reverse view (bake --png): from just inside the first portal back to the cell's centre.
void portal_cell_view(const InteriorCell& cell, Vec3& eye, Vec3& target);

// --ambient red-only|all|none, --player-light on|off, --cell-objects on|off into options (the
// player stands at `eye`).
Result<CellViewOptions> cell_view_options(const CellRenderArgs& args, Vec3 eye);

// Draws `cells` (the first holds the viewer) with the camera the flags place (world units:
// landblock coordinates plus the block's corner), or the first cell's default view
// (portal_cell_view when `from_portal`).
Result<RgbaImage> draw_cells(const AssetCache& cache, std::span<const InteriorCell> cells,
                             const CellRenderArgs& args, const CameraArgs& camera, int width,
                             int height, CellFrameStats* stats, bool from_portal = false);

// `render --cell`: the cell and the cells the portal walk reaches, to `output`.
int run_render_cell(const CellRenderArgs& args, const CameraArgs& camera, const std::string& size,
                    const std::string& output);

}  // namespace aclight::cli

#endif  // ACLIGHT_HAVE_GL
