// `aclight demo`'s dungeon corridor (docs/interior.md "Pictures"): the synthetic dungeon's three
// cells through the portal walk, walls with their baked torchlight, the torches and the crate lit
// by the hardware lights minimize_object_lighting picks, under the decompile's red-only
// enclosed-cell ambient, the all-channel reading, and neither.
#ifdef ACLIGHT_HAVE_GL

#include "demo_interior.hpp"

#include "aclight/asset_cache.hpp"
#include "aclight/gl.hpp"
#include "aclight/interior_cell.hpp"
#include "aclight/interior_gl.hpp"
#include "aclight/synthetic_assets.hpp"

namespace aclight::cli {

Status demo_interior(const std::string& assets_dir, const std::string& out_dir,
                     std::vector<std::string>& wrote) {
  ACLIGHT_TRY_ASSIGN(AssetCache cache, AssetCache::open(assets_dir + "/client_portal.dat",
                                                        assets_dir + "/client_cell_1.dat"));
  ACLIGHT_TRY_ASSIGN(std::vector<std::uint32_t> ids, portal_walk(cache, kSynthDungeonCells[0]));
  std::vector<InteriorCell> cells;
  for (std::uint32_t id : ids) {
    ACLIGHT_TRY_ASSIGN(InteriorCell c, load_interior_cell(cache, id));
    cells.push_back(std::move(c));
  }
  ACLIGHT_TRY_ASSIGN(auto ctx, GlContext::create());
  constexpr int kW = 480, kH = 320;
  const float aspect = float(kW) / float(kH);
  // Landblock coordinates: the first room spans (60 … 70, 80 … 90), the corridor x 70 … 80,
  // y 83 … 87, its torch at (75, 86.5), the crate at (73, 84.2).
  struct View {
    const char* name;
    Vec3 eye, target;
  };
  const View views[] = {
      {"from the room", {63.0f, 85.0f, 1.7f}, {90.0f, 85.0f, 1.4f}},
      {"in the corridor", {70.6f, 85.6f, 1.9f}, {76.0f, 84.6f, 0.9f}},
  };
  struct Reading {
    const char* label;
    CellViewOptions::Ambient ambient;
    bool player_light;
  };
  const Reading readings[] = {
      {"red-only ambient (as decompiled)", CellViewOptions::Ambient::kRedOnly, true},
      {"all channels (51, 51, 51)", CellViewOptions::Ambient::kAllChannels, true},
      {"no ambient, no player light", CellViewOptions::Ambient::kNone, false},
  };
  std::vector<std::vector<RgbaImage>> rows;
  std::vector<std::string> row_names;
  for (const View& v : views) {
    std::vector<RgbaImage> row;
    for (const Reading& r : readings) {
      CellViewOptions o;
      o.ambient = r.ambient;
      o.player_light = r.player_light;
      o.player = v.eye;
      // The viewer stands in the first cell of the list; the corridor view starts there.
      std::vector<InteriorCell> order = cells;
      if (v.eye.x > 70.0f) std::swap(order[0], order[1]);
      const Camera cam = Camera::look_at(v.eye, v.target, 67.5f, aspect, 0.05f, 500.0f);
      ACLIGHT_TRY_ASSIGN(RgbaImage img,
                         render_interior_cells(*ctx, cache, order, cam, kW, kH, o, nullptr));
      row.push_back(std::move(img));
    }
    rows.push_back(std::move(row));
    row_names.emplace_back(v.name);
  }
  std::vector<std::string> columns;
  for (const Reading& r : readings) columns.emplace_back(r.label);
  const RgbaImage sheet = compose_sheet(
      rows, row_names, columns,
      "synthetic dungeon: baked walls (static torchlight), hardware-lit torches and crate, "
      "enclosed-cell ambient 0.2");
  const std::string path = out_dir + "/interior_corridor.png";
  ACLIGHT_TRY(write_png_rgba(path, sheet));
  wrote.push_back(path);
  return {};
}

}  // namespace aclight::cli

#endif  // ACLIGHT_HAVE_GL
