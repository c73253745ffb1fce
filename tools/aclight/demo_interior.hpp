// The interior part of `aclight demo`: the synthetic dungeon's corridor lit by its torches
// (docs/interior.md "Pictures").
#pragma once

#ifdef ACLIGHT_HAVE_GL

#include <string>
#include <vector>

#include "aclight/result.hpp"

namespace aclight::cli {

// Draws the dungeon of the synthetic assets in `assets_dir` (client_portal.dat,
// client_cell_1.dat) into OUT/interior_corridor.png and appends what it wrote to `wrote`.
Status demo_interior(const std::string& assets_dir, const std::string& out_dir,
                     std::vector<std::string>& wrote);

}  // namespace aclight::cli

#endif  // ACLIGHT_HAVE_GL
