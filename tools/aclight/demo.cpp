// aclight demo, the main job of `make demo` (issues 5, 11): renders the builtin region's Sunny
// day into out/demo/ (a contact sheet of retail-terrain and legacy-terrain at five times of day,
// a perspective view at noon, retail beside legacy at dusk, the retail scene (sky pass, objects,
// LOD window, fog) on the synthetic assets at dawn, noon and dusk, the sky pass from dawn to night,
// the LOD window from above beside full resolution, the `curves` plot, the synthetic assets of
// `synth assets` with a contact sheet of their textures, and their dungeon corridor lit by
// torches, demo_interior.cpp, and the landscape textured from them) and prints what it wrote with
// a short table of the atmosphere at those times.
#ifdef ACLIGHT_HAVE_GL

#include <cstdio>
#include <filesystem>
#include <memory>

#include "aclight/load_region.hpp"
#include "command.hpp"
#include "demo_interior.hpp"
#include "render_common.hpp"

namespace aclight::cli {
inline namespace ACLIGHT_FILE_LOCAL {

struct DemoTime {
  const char* name;
  float t;
};
// Day fractions inside the Sunny keyframes (docs/sky.md "The builtin region"): sunrise glow between
// 0.21 and 0.27, mid-morning, noon, the evening keyframe at 0.9 approached, and deep night.
constexpr DemoTime kTimes[] = {
    {"dawn", 0.23f}, {"morning", 0.35f}, {"noon", 0.5f}, {"dusk", 0.88f}, {"night", 0.02f}};

Result<AtmosphereSnapshot> at(const Region& region, float t) {
  Moment m;
  m.t = t;
  m.group = 0;
  return snapshot_at(region, m);
}

// Runs another subcommand (e.g. `curves`, owned by the sky area) through the registry, so the
// demo uses exactly its code and options. Returns its exit code, or -1 when it does not exist.
int run_subcommand(const std::string& name, std::vector<std::string> args) {
  for (const CommandSpec& spec : command_registry()) {
    if (spec.name != name) continue;
    CLI::App app{spec.help};
    Runner run = spec.setup(app);
    std::reverse(args.begin(), args.end());  // CLI11 takes the arguments reversed
    try {
      app.parse(args);
    } catch (const CLI::ParseError& e) {
      std::fprintf(stderr, "aclight demo: %s: %s\n", name.c_str(), e.what());
      return 2;
    }
    return run();
  }
  return -1;
}

// The builtin landscape with retail terrain textures (docs/terrain-texture.md), textured from the
// `synth assets` portal dat alone: at noon in perspective, by the `render` subcommand itself.
void render_textured_landscape(const std::string& portal, const std::string& out_dir,
                               std::vector<std::string>& wrote) {
  const std::string path = out_dir + "/textured_noon.png";
  if (run_subcommand("render", {"builtin", "--view", "perspective", "--portal", portal, "--t",
                                "0.5", "--group", "0", "-o", path}) == 0) {
    wrote.push_back(path);
  } else {
    std::fprintf(stderr, "aclight demo: the textured landscape failed; skipped\n");
  }
}

int run_demo(const std::string& out_dir) {
  auto region = load_region("builtin");
  if (!region) return fail(region.error());
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) return fail("cannot create " + out_dir + ": " + ec.message());
  auto ctx = GlContext::create();
  if (!ctx) return fail(ctx.error());
  std::vector<std::string> wrote;

  std::vector<AtmosphereSnapshot> snaps;
  for (const DemoTime& d : kTimes) {
    auto s = at(*region, d.t);
    if (!s) return fail(s.error());
    snaps.push_back(*s);
  }

  // 1. Contact sheet: top views, rows = models, columns = times.
  TerrainArgs small;
  small.lod = "full";  // the lighting of every block at full resolution, for comparison
  auto scene = load_terrain_scene(*region, small);
  if (!scene) return fail(scene.error());
  constexpr int kTile = 320;
  auto top = TerrainRenderer::create(**ctx, *scene, kTile, kTile);
  if (!top) return fail(top.error());
  const char* models[] = {"retail-terrain", "legacy-terrain"};
  std::vector<std::vector<RgbaImage>> rows;
  for (const char* name : models) {
    std::vector<RgbaImage> row;
    for (const AtmosphereSnapshot& s : snaps) {
      TerrainRenderSettings st;
      st.width = st.height = kTile;
      st.camera = Camera::top(*scene);
      st.model = *LightingModel::from_name(name);
      if (Status r = (*top)->draw(s, st); !r) return fail(r.error());
      row.push_back((*top)->read_image());
    }
    rows.push_back(std::move(row));
  }
  std::vector<std::string> columns;
  for (std::size_t i = 0; i < std::size(kTimes); ++i) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s  t=%.2f", kTimes[i].name, static_cast<double>(kTimes[i].t));
    columns.emplace_back(buf);
  }
  const RgbaImage sheet = compose_sheet(rows, {"retail-terrain", "legacy-terrain"}, columns,
                                        "builtin region, day group 0 \"" + snaps[0].day_group_name +
                                            "\": 4 x 4 landblocks from above");
  const std::string sheet_path = out_dir + "/contact_sheet.png";
  if (Status st = write_png_rgba(sheet_path, sheet); !st) return fail(st.error());
  wrote.push_back(sheet_path);

  // 2. Perspective at noon, and retail beside legacy at dusk, over a larger area.
  TerrainArgs big;
  big.blocks = 12;
  big.lod = "full";
  auto wide = load_terrain_scene(*region, big);
  if (!wide) return fail(wide.error());
  constexpr int kW = 1280, kH = 720;
  auto persp = TerrainRenderer::create(**ctx, *wide, kW, kH);
  if (!persp) return fail(persp.error());
  TerrainRenderSettings ps;
  ps.width = kW;
  ps.height = kH;
  ps.camera = Camera::perspective_view(*wide, float(kW) / float(kH));
  ps.model = *LightingModel::from_name("retail-terrain");
  if (Status r = (*persp)->draw(snaps[2], ps); !r) return fail(r.error());
  RgbaImage noon = (*persp)->read_image();
  draw_label(noon, 16, 16, "retail-terrain, noon (t = 0.50), perspective", 22);
  const std::string noon_path = out_dir + "/perspective_noon.png";
  if (Status st = write_png_rgba(noon_path, noon); !st) return fail(st.error());
  wrote.push_back(noon_path);

  std::vector<RgbaImage> pair;
  for (const char* name : models) {
    ps.model = *LightingModel::from_name(name);
    if (Status r = (*persp)->draw(snaps[3], ps); !r) return fail(r.error());
    pair.push_back((*persp)->read_image());
  }
  const RgbaImage cmp = compose_sheet({pair}, {}, {"retail-terrain", "legacy-terrain"},
                                      "dusk (t = 0.88): retail beside the older formula");
  const std::string cmp_path = out_dir + "/compare_dusk.png";
  if (Status st = write_png_rgba(cmp_path, cmp); !st) return fail(st.error());
  wrote.push_back(cmp_path);

  // 3. The synthetic assets (docs/assets.md "Synthetic assets") and a contact sheet of their
  // textures, by the `synth` and `extract` subcommands.
  const std::string assets_dir = out_dir + "/assets";
  const std::string textures_path = out_dir + "/asset_textures.png";
  const bool have_assets = run_subcommand("synth", {"assets", "-o", assets_dir}) == 0;
  if (have_assets && run_subcommand("extract", {assets_dir + "/client_portal.dat",
                                                "--contact-sheet", textures_path}) == 0) {
    wrote.push_back(assets_dir + "/client_portal.dat");
    wrote.push_back(assets_dir + "/client_cell_1.dat");
    wrote.push_back(textures_path);
  } else {
    std::fprintf(stderr, "aclight demo: synth assets failed; skipped\n");
  }

  // 4. The retail scene (docs/gpu.md "Draw order"): the 11 × 11 LOD window around block 0xAAB5
  // of the synthetic assets, the sky pass from their sky meshes, the LandBlockInfo's house and
  // trees, radial vertex fog and the black clear, at dawn, noon and dusk; then the sky alone,
  // looking east and up, from dawn to night.
  TerrainArgs window;
  window.block = "0xA5B0";
  window.blocks = 11;
  window.lod = "retail";  // rings around the centre block, 0xAAB5
  auto rings = load_terrain_scene(*region, window);
  if (!rings) return fail(rings.error());
  SceneArgs scene_args;
  scene_args.portal = assets_dir + "/client_portal.dat";
  scene_args.objects = true;
  const SkyMode sky = have_assets ? SkyMode::kRetail : SkyMode::kNone;
  if (!have_assets) scene_args.objects = false;
  auto retail = make_retail_scene(**ctx, scene_args, sky, window, *rings);
  if (!retail) return fail(retail.error());
  const Vec3 to_scene{rings->origin_x, rings->origin_y, 0.0f};
  auto scene_cam = [&](Vec3 eye, Vec3 target, float fov, float aspect) {
    return Camera::look_at(Vec3{eye.x - to_scene.x, eye.y - to_scene.y, eye.z},
                           Vec3{target.x - to_scene.x, target.y - to_scene.y, target.z}, fov,
                           aspect);
  };
  constexpr int kSW = 640, kSH = 360;
  auto sr = TerrainRenderer::create(**ctx, *rings, kSW, kSH);
  if (!sr) return fail(sr.error());
  TerrainRenderSettings ss;
  ss.width = kSW;
  ss.height = kSH;
  // From the south-west corner of block 0xAAB5 across the house and the trees to the north-east.
  const Vec3 eye{32655.0f, 34770.0f, 78.0f}, target{32740.0f, 34850.0f, 50.0f};
  ss.camera = scene_cam(eye, target, 67.5f, float(kSW) / float(kSH));
  ss.model = *LightingModel::from_name("retail-terrain");
  std::vector<RgbaImage> day;
  std::vector<std::string> day_names;
  for (std::size_t i : {std::size_t{0}, std::size_t{2}, std::size_t{3}}) {
    if (Status r = prepare_scene_frame(retail->get(), sky, snaps[i], *rings, ss, 0.0); !r)
      return fail(r.error());
    if (Status r = (*sr)->draw(snaps[i], ss); !r) return fail(r.error());
    day.push_back((*sr)->read_image());
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s t=%.2f, fog %g..%g", kTimes[i].name,
                  static_cast<double>(kTimes[i].t), static_cast<double>(snaps[i].fog.min),
                  static_cast<double>(snaps[i].fog.max));
    day_names.emplace_back(buf);
  }
  const RgbaImage scene_sheet = compose_sheet(
      {day}, {}, day_names,
      "retail scene on SYNTHETIC assets: sky pass, LOD rings around 0xAAB5, objects, radial fog");
  const std::string scene_path = out_dir + "/retail_scene.png";
  if (Status st = write_png_rgba(scene_path, scene_sheet); !st) return fail(st.error());
  wrote.push_back(scene_path);
  {
    // The same view at 1280 × 720 at noon (the README picture).
    auto big_r = TerrainRenderer::create(**ctx, *rings, kW, kH);
    if (!big_r) return fail(big_r.error());
    TerrainRenderSettings bs = ss;
    bs.width = kW;
    bs.height = kH;
    bs.camera = scene_cam(eye, target, 67.5f, float(kW) / float(kH));
    if (Status r = prepare_scene_frame(retail->get(), sky, snaps[2], *rings, bs, 0.0); !r)
      return fail(r.error());
    if (Status r = (*big_r)->draw(snaps[2], bs); !r) return fail(r.error());
    RgbaImage img = (*big_r)->read_image();
    draw_label(img, 16, 16,
               "retail scene, noon (t = 0.50): synthetic sky and objects (aclight synth assets)",
               22);
    const std::string path = out_dir + "/retail_scene_noon.png";
    if (Status st = write_png_rgba(path, img); !st) return fail(st.error());
    wrote.push_back(path);
  }
  if (have_assets) {
    constexpr DemoTime kSkyTimes[] = {{"dawn", 0.22f}, {"morning", 0.3f},   {"late morning", 0.4f},
                                      {"noon", 0.5f},  {"afternoon", 0.6f}, {"evening", 0.75f},
                                      {"dusk", 0.88f}, {"night", 0.97f}};
    constexpr int kTW = 400, kTH = 225;
    auto skr = TerrainRenderer::create(**ctx, *rings, kTW, kTH);
    if (!skr) return fail(skr.error());
    TerrainRenderSettings ks = ss;
    ks.width = kTW;
    ks.height = kTH;
    // From the house, east (where the bodies rise at rotation 0) and 22° up, fov 90°.
    ks.camera = scene_cam(Vec3{32712.0f, 34824.0f, 80.0f}, Vec3{33712.0f, 34824.0f, 480.0f}, 90.0f,
                          float(kTW) / float(kTH));
    std::vector<std::vector<RgbaImage>> sky_rows(2);
    std::vector<std::string> sky_cols;
    for (std::size_t i = 0; i < std::size(kSkyTimes); ++i) {
      auto snap = at(*region, kSkyTimes[i].t);
      if (!snap) return fail(snap.error());
      if (Status r = prepare_scene_frame(retail->get(), sky, *snap, *rings, ks, 0.0); !r)
        return fail(r.error());
      if (Status r = (*skr)->draw(*snap, ks); !r) return fail(r.error());
      RgbaImage img = (*skr)->read_image();
      char buf[64];
      std::snprintf(buf, sizeof buf, "%s t=%.2f", kSkyTimes[i].name,
                    static_cast<double>(kSkyTimes[i].t));
      draw_label(img, 8, 8, buf, 16);
      sky_rows[i / 4].push_back(std::move(img));
    }
    const RgbaImage sky_sheet = compose_sheet(
        sky_rows, {}, {},
        "sky pass from dawn to night, looking east, fov 90 (SYNTHETIC sky meshes, builtin region)");
    const std::string sky_path = out_dir + "/sky_pass.png";
    if (Status st = write_png_rgba(sky_path, sky_sheet); !st) return fail(st.error());
    wrote.push_back(sky_path);
  }

  // 4. The LOD window from above beside the same blocks at full resolution, at noon.
  TerrainArgs all = window;
  all.lod = "full";
  auto flat_lod = load_terrain_scene(*region, all);
  if (!flat_lod) return fail(flat_lod.error());
  std::vector<RgbaImage> tops;
  for (const TerrainScene* sc : {&*rings, &*flat_lod}) {
    TerrainRenderSettings ts;
    ts.width = ts.height = 440;
    ts.camera = Camera::top(*sc);
    ts.model = *LightingModel::from_name("retail-terrain");
    auto img = render_terrain(**ctx, *sc, snaps[2], ts);
    if (!img) return fail(img.error());
    tops.push_back(*img);
  }
  const RgbaImage lod_sheet =
      compose_sheet({tops}, {}, {"--lod retail (rings 1, 2, 4, 8)", "--lod full"},
                    "11 x 11 builtin blocks from above at noon");
  const std::string lod_path = out_dir + "/lod_top.png";
  if (Status st = write_png_rgba(lod_path, lod_sheet); !st) return fail(st.error());
  wrote.push_back(lod_path);

  // 5. The curves plot, by the `curves` subcommand itself.
  const std::string curves_path = out_dir + "/curves.png";
  const int rc = run_subcommand("curves", {"builtin", "--group", "0", "-o", curves_path});
  if (rc == 0) {
    wrote.push_back(curves_path);
  } else {
    std::fprintf(stderr, "aclight demo: curves %s\n",
                 rc < 0 ? "is not built in; skipped" : "failed; skipped");
  }

  // 4. The dungeon corridor of the synthetic assets lit by torches (demo_interior.cpp).
  if (have_assets) {
    if (Status st = demo_interior(assets_dir, out_dir, wrote); !st) {
      std::fprintf(stderr, "aclight demo: the dungeon corridor failed: %s\n",
                   st.error().message.c_str());
    }
    // 5. The landscape textured from the synthetic assets (docs/terrain-texture.md).
    render_textured_landscape(assets_dir + "/client_portal.dat", out_dir, wrote);
  }

  std::fprintf(stderr, "aclight demo: wrote\n");  // notes on stderr (docs/cli.md)
  for (const std::string& w : wrote) std::fprintf(stderr, "  %s\n", w.c_str());
  std::printf("\natmosphere, builtin region, day group 0 (%s):\n", snaps[0].day_group_name.c_str());
  std::printf("  %-8s %6s %8s %-13s %8s %-24s %-13s %s\n", "time", "t", "amb_lvl", "amb_color",
              "dir_brt", "sun (toward)", "sun_color", "fog");
  for (std::size_t i = 0; i < snaps.size(); ++i) {
    const AtmosphereSnapshot& s = snaps[i];
    char amb[24], sun[40], sc[24], fog[48];
    std::snprintf(amb, sizeof amb, "%d,%d,%d", s.amb_color_raw.r, s.amb_color_raw.g,
                  s.amb_color_raw.b);
    std::snprintf(sun, sizeof sun, "%.3f,%.3f,%.3f", double(s.sun.x), double(s.sun.y),
                  double(s.sun.z));
    std::snprintf(sc, sizeof sc, "%d,%d,%d", s.dir_color_raw.r, s.dir_color_raw.g,
                  s.dir_color_raw.b);
    std::snprintf(fog, sizeof fog, "%s %g..%g %d,%d,%d", s.fog.enabled ? "on" : "off",
                  double(s.fog.min), double(s.fog.max), s.fog.color.r, s.fog.color.g,
                  s.fog.color.b);
    std::printf("  %-8s %6.3f %8.4f %-13s %8.4f %-24s %-13s %s\n", kTimes[i].name, double(s.t),
                double(s.amb_bright), amb, double(s.dir_bright), sun, sc, fog);
  }
  return 0;
}

CommandRegistrar reg{"demo",
                     "renders and plots the embedded default into out/demo/, prints a summary",
                     [](CLI::App& app) -> Runner {
                       auto out = std::make_shared<std::string>("out/demo");
                       app.add_option("-o,--out-dir", *out, "output folder")->capture_default_str();
                       return [out] { return run_demo(*out); };
                     }};

}  // namespace ACLIGHT_FILE_LOCAL
}  // namespace aclight::cli

#endif  // ACLIGHT_HAVE_GL
