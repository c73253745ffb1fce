// `aclight render --cell` and the picture of `aclight bake --png`: env cells from the dats with
// their baked colours, their torches lit by the hardware lights (docs/interior.md "Drawing
// cells").
#ifdef ACLIGHT_HAVE_GL

#include "render_cell.hpp"

#include <algorithm>
#include <cstdio>

#include "aclight/record_id.hpp"
#include "command.hpp"
#include "moment.hpp"

namespace aclight::cli {

void add_cell_render_options(CLI::App& app, CellRenderArgs& args) {
  app.add_option("--cell", args.cell, "draw the interior cell 0xXXYYNNNN and what it can see");
  app.add_option("--cell-dat", args.cell_dat, "client_cell_1.dat (with --cell)");
  app.add_option("--ambient", args.ambient,
                 "with --cell: red-only (SetWorldAmbientLight as decompiled), all (every "
                 "channel) or none")
      ->capture_default_str();
  app.add_option("--player-light", args.player_light,
                 "with --cell: on or off (the player's light 2 above the eye)")
      ->capture_default_str();
  app.add_option("--cell-objects", args.objects,
                 "with --cell: on or off (the cells' static objects)")
      ->capture_default_str();
  app.add_option("--walk", args.walk,
                 "with --cell: portals (breadth first through portals), visible (the cell's "
                 "visible_cells list) or none")
      ->capture_default_str();
}

void default_cell_view(const InteriorCell& cell, Vec3& eye, Vec3& target) {
  Vec3 lo{1e30f, 1e30f, 1e30f}, hi{-1e30f, -1e30f, -1e30f};
  for (const Vec3& p : cell.positions) {
    lo = Vec3{std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = Vec3{std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  if (cell.positions.empty()) lo = hi = Vec3{};
  const Vec3 centre{(lo.x + hi.x) / 2, (lo.y + hi.y) / 2, (lo.z + hi.z) / 2};
  Vec3 look{centre.x + 1.0f, centre.y, centre.z};
  // Look at the first portal polygon's centre.
  if (!cell.portal_centres.empty()) look = cell.portal_centres[0];
  eye = cell.frame.to_parent_point(centre);
  target = cell.frame.to_parent_point(look);
  if (target == eye) target = cell.frame.to_parent_point(Vec3{centre.x + 1.0f, centre.y, centre.z});
}

void portal_cell_view(const InteriorCell& cell, Vec3& eye, Vec3& target) {
  Vec3 centre_world, look_world;
  default_cell_view(cell, centre_world, look_world);
  // 15 % of the way from the portal to the centre.
  eye = Vec3{look_world.x + 0.15f * (centre_world.x - look_world.x),
             look_world.y + 0.15f * (centre_world.y - look_world.y),
             look_world.z + 0.15f * (centre_world.z - look_world.z)};
  target = centre_world;
  if (eye == target) target.x += 1.0f;
}

Result<CellViewOptions> cell_view_options(const CellRenderArgs& args, Vec3 eye) {
  CellViewOptions o;
  if (args.ambient == "red-only") {
    o.ambient = CellViewOptions::Ambient::kRedOnly;
  } else if (args.ambient == "all") {
    o.ambient = CellViewOptions::Ambient::kAllChannels;
  } else if (args.ambient == "none") {
    o.ambient = CellViewOptions::Ambient::kNone;
  } else {
    return Error{ErrorCode::kParse,
                 "--ambient: red-only, all or none, got \"" + args.ambient + "\""};
  }
  if (args.player_light != "on" && args.player_light != "off")
    return Error{ErrorCode::kParse, "--player-light: on or off, got \"" + args.player_light + "\""};
  if (args.objects != "on" && args.objects != "off")
    return Error{ErrorCode::kParse, "--objects: on or off, got \"" + args.objects + "\""};
  o.player_light = args.player_light == "on";
  o.objects = args.objects == "on";
  o.player = eye;
  return o;
}

Result<RgbaImage> draw_cells(const AssetCache& cache, std::span<const InteriorCell> cells,
                             const CellRenderArgs& args, const CameraArgs& camera_args, int width,
                             int height, CellFrameStats* stats, bool from_portal) {
  // World units: the landblock's corner plus landblock coordinates (make_camera subtracts the
  // scene origin, here the corner).
  const std::uint32_t id = cells.front().record.id;
  TerrainScene frame;
  frame.origin_x = static_cast<float>((id >> 24) * 192u);
  frame.origin_y = static_cast<float>(((id >> 16) & 0xFFu) * 192u);
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  ACLIGHT_TRY_ASSIGN(std::optional<Camera> camera, make_camera(camera_args, frame, aspect));
  Vec3 eye, target;
  if (from_portal) {
    portal_cell_view(cells.front(), eye, target);
  } else {
    default_cell_view(cells.front(), eye, target);
  }
  if (camera) {
    eye = camera->eye;
  } else {
    camera =
        Camera::look_at(eye, target, static_cast<float>(camera_args.fov), aspect, 0.05f, 1000.0f);
  }
  ACLIGHT_TRY_ASSIGN(CellViewOptions options, cell_view_options(args, eye));
  ACLIGHT_TRY_ASSIGN(auto ctx, GlContext::create());
  return render_interior_cells(*ctx, cache, cells, *camera, width, height, options, stats);
}

int run_render_cell(const CellRenderArgs& args, const CameraArgs& camera, const std::string& size,
                    const std::string& output) {
  const auto id = parse_record_id(args.cell);
  if (!id) return fail_usage("--cell: expected 0xXXYYNNNN, got \"" + args.cell + "\"");
  if (args.portal.empty() || args.cell_dat.empty())
    return fail_usage("--cell needs --portal P.dat and --cell-dat C.dat");
  if (args.walk != "portals" && args.walk != "visible" && args.walk != "none")
    return fail_usage("--walk: portals, visible or none, got \"" + args.walk + "\"");
  std::pair<int, int> wh{1280, 720};
  if (!size.empty()) {
    auto s = parse_size(size);
    if (!s) return fail_usage(s.error());
    wh = *s;
  }
  // The option words before any file is read: a bad one is a usage error (docs/cli.md).
  if (auto o = cell_view_options(args, Vec3{}); !o) return fail_usage(o.error());
  auto cache = AssetCache::open(args.portal, args.cell_dat);
  if (!cache) return fail(cache.error());
  auto first = load_interior_cell(*cache, *id);
  if (!first) return fail(first.error());
  std::vector<std::uint32_t> ids{*id};
  if (args.walk == "portals") {
    auto walk = portal_walk(*cache, *id);
    if (!walk) return fail(walk.error());
    ids = *walk;
  } else if (args.walk == "visible") {
    for (std::uint16_t n : first->record.visible_cells) {
      const std::uint32_t other = first->record.cell_did(n);
      if (other != *id && is_env_cell_id(other)) ids.push_back(other);
    }
  }
  std::vector<InteriorCell> cells;
  cells.push_back(std::move(*first));
  for (std::size_t i = 1; i < ids.size(); ++i) {
    auto c = load_interior_cell(*cache, ids[i]);
    if (!c) return fail(c.error());
    cells.push_back(std::move(*c));
  }
  CellFrameStats stats;
  auto image = draw_cells(*cache, cells, args, camera, wh.first, wh.second, &stats);
  if (!image) return fail(image.error());
  if (Status st = write_png_rgba(output, *image); !st) return fail(st.error());
  std::string list;
  for (std::uint32_t c : ids) list += (list.empty() ? "" : " ") + format_record_id(c);
  // A note, on stderr (docs/cli.md "stdout and stderr").
  std::fprintf(stderr,
               "wrote %s (%dx%d): cells %s; %zu cell subsets (%zu untextured skipped), %zu "
               "objects, %zu static lights\n",
               output.c_str(), image->width, image->height, list.c_str(), stats.cell_subsets,
               stats.skipped_untextured, stats.objects, stats.static_lights);
  return 0;
}

}  // namespace aclight::cli

#endif  // ACLIGHT_HAVE_GL
