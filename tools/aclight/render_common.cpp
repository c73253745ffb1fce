// Terrain selection and small parsers shared by `render` and `demo`.
#ifdef ACLIGHT_HAVE_GL

#include "render_common.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "aclight/asset_cache.hpp"
#include "aclight/dat.hpp"
#include "aclight/scene_lod.hpp"
#include "command.hpp"

namespace aclight::cli {

void add_terrain_options(CLI::App& app, TerrainArgs& args) {
  app.add_option(
         "--terrain", args.terrain,
         "builtin (procedural, data/builtin_terrain.json), flat, or a client_cell_1.dat path")
      ->capture_default_str();
  app.add_option("--block", args.block,
                 "south-west landblock 0xXXYY (default: the builtin area's)");
  // The one range check of --blocks, at parse time (a usage error, exit 2): validate_terrain_area's
  // 1..64 (docs/gpu.md "Command line").
  app.add_option("--blocks", args.blocks,
                 "landblocks per side, 1..64 (default 4 for builtin, 2 for a dat)")
      ->check(CLI::Range(1, 64));
  app.add_option("--lod", args.lod,
                 "retail (LOD rings around the viewer's block: the --eye block, the "
                 "perspective view's eye block, or the area's centre for the top view) or full "
                 "(every block at full resolution)")
      ->capture_default_str();
}

void add_camera_options(CLI::App& app, CameraArgs& args) {
  app.add_option("--eye", args.eye, "camera position X,Y,Z (AC world units, z up)");
  app.add_option("--target", args.target, "point looked at X,Y,Z (AC world units)");
  app.add_option("--fov", args.fov, "vertical field of view in degrees")->capture_default_str();
}

inline namespace ACLIGHT_FILE_LOCAL {

Result<Vec3> parse_vec3(const std::string& flag, const std::string& text) {
  Vec3 v;
  float* out[3] = {&v.x, &v.y, &v.z};
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t comma = text.find(',', start);
    if ((i < 2) != (comma != std::string::npos)) break;
    const std::string part = text.substr(start, i < 2 ? comma - start : std::string::npos);
    char* end = nullptr;
    const float f = std::strtof(part.c_str(), &end);
    if (part.empty() || end != part.c_str() + part.size() || !std::isfinite(f)) break;
    *out[i] = f;
    if (i == 2) return v;
    start = comma + 1;
  }
  return Error{ErrorCode::kParse,
               flag + ": expected X,Y,Z (three finite numbers), got \"" + text + "\""};
}

Result<TerrainArea> area_from(const TerrainArgs& args, int default_blocks) {
  TerrainArea area = builtin_terrain_area();
  area.blocks = args.blocks > 0 ? args.blocks : default_blocks;
  if (!args.block.empty()) {
    char* end = nullptr;
    const unsigned long v = std::strtoul(args.block.c_str(), &end, 16);
    if (end == args.block.c_str() || *end != '\0' || v > 0xFFFF) {
      return Error{ErrorCode::kParse, "--block: expected 0xXXYY, got \"" + args.block + "\""};
    }
    area.block_x = static_cast<int>(v >> 8);
    area.block_y = static_cast<int>(v & 0xFF);
  }
  if (Status st = validate_terrain_area(area); !st) {
    return Error{st.error().code, "--block/--blocks: " + st.error().message};
  }
  return area;
}

}  // namespace ACLIGHT_FILE_LOCAL

Status check_terrain_args(const TerrainArgs& args) {
  ACLIGHT_TRY(area_from(args, args.terrain == "builtin" ? builtin_terrain_area().blocks : 2));
  if (args.lod != "retail" && args.lod != "full")
    return Error{ErrorCode::kParse, "--lod: retail or full, got \"" + args.lod + "\""};
  return {};
}

std::optional<std::pair<int, int>> block_of(float x, float y) {
  const double bx = std::floor(static_cast<double>(x) / 192.0);
  const double by = std::floor(static_cast<double>(y) / 192.0);
  if (!(bx >= 0.0 && by >= 0.0 && bx < 255.0 && by < 255.0)) return std::nullopt;
  return std::make_pair(static_cast<int>(bx), static_cast<int>(by));
}

inline namespace ACLIGHT_FILE_LOCAL {

Result<TerrainScene> scene_of(const std::vector<Landblock>& blocks,
                              std::span<const float, 256> table, const TerrainArgs& args,
                              const TerrainArea& area, std::optional<std::pair<int, int>> viewer) {
  if (args.lod == "full") return make_terrain_scene(blocks, table);
  if (args.lod != "retail")
    return Error{ErrorCode::kParse, "--lod: retail or full, got \"" + args.lod + "\""};
  const auto v =
      viewer ? *viewer
             : std::make_pair(area.block_x + area.blocks / 2, area.block_y + area.blocks / 2);
  TerrainScene s = make_terrain_scene(blocks, table, LodMode::kRetail, v.first, v.second);
  if (s.blocks.empty()) {
    char buf[120];
    std::snprintf(buf, sizeof buf,
                  "--lod retail: no block of the area lies within 5 blocks of the viewer's block "
                  "0x%02X%02X",
                  v.first, v.second);
    return Error{ErrorCode::kBadValue, buf};
  }
  return s;
}

}  // namespace ACLIGHT_FILE_LOCAL

Result<TerrainScene> load_terrain_scene(const Region& region, const TerrainArgs& args,
                                        std::optional<std::pair<int, int>> viewer) {
  if (args.terrain == "builtin" || args.terrain == "flat") {
    auto area = area_from(args, args.terrain == "flat" ? 2 : builtin_terrain_area().blocks);
    if (!area) return area.error();
    // flat is level ground at z = 0 (docs/gpu.md "Command line"): every height index
    // is 0 and reads a table whose entries are all 0, whatever the region's table[0] is.
    const auto table =
        args.terrain == "flat" ? std::array<float, 256>{} : terrain_height_table(region);
    auto blocks = args.terrain == "flat" ? flat_terrain(*area) : builtin_terrain(*area, table);
    if (!blocks) return blocks.error();
    return scene_of(*blocks, table, args, *area, viewer);
  }
  auto area = area_from(args, 2);
  if (!area) return area.error();
  if (args.lod != "retail" && args.lod != "full")
    return Error{ErrorCode::kParse, "--lod: retail or full, got \"" + args.lod + "\""};
  auto dat = DatFile::open(args.terrain);
  if (!dat) return dat.error();
  std::vector<Landblock> blocks;
  for (int bx = 0; bx < area->blocks; ++bx) {
    for (int by = 0; by < area->blocks; ++by) {
      const std::uint32_t id = landblock_id(area->block_x + bx, area->block_y + by);
      auto bytes = dat->read(id);
      if (!bytes) return bytes.error();
      auto lb = decode_landblock(*bytes);
      if (!lb) return lb.error();
      blocks.push_back(*lb);
    }
  }
  return scene_of(blocks, region.land_defs.land_height_table, args, *area, viewer);
}

std::optional<Vec3> eye_point(const CameraArgs& args) {
  if (args.eye.empty()) return std::nullopt;
  auto v = parse_vec3("--eye", args.eye);
  if (!v) return std::nullopt;
  return *v;
}

Result<std::optional<Camera>> make_camera(const CameraArgs& args, const TerrainScene& scene,
                                          float aspect) {
  if (args.eye.empty() && args.target.empty()) return std::optional<Camera>{};
  if (args.eye.empty() || args.target.empty())
    return Error{ErrorCode::kBadValue, "--eye and --target go together"};
  ACLIGHT_TRY_ASSIGN(Vec3 eye, parse_vec3("--eye", args.eye));
  ACLIGHT_TRY_ASSIGN(Vec3 target, parse_vec3("--target", args.target));
  if (eye == target) return Error{ErrorCode::kBadValue, "--eye and --target are the same point"};
  if (!(args.fov > 0.0 && args.fov < 180.0))
    return Error{ErrorCode::kBadValue, "--fov: expected degrees in (0, 180)"};
  // Scene coordinates: world x, y less the scene origin (exact for block corners), z as is.
  eye.x -= scene.origin_x;
  eye.y -= scene.origin_y;
  target.x -= scene.origin_x;
  target.y -= scene.origin_y;
  return std::optional<Camera>{Camera::look_at(eye, target, static_cast<float>(args.fov), aspect)};
}

Result<std::pair<int, int>> parse_size(const std::string& text) {
  const auto x = text.find('x');
  if (x == std::string::npos)
    return Error{ErrorCode::kParse, "--size: expected WxH, got \"" + text + "\""};
  char* e1 = nullptr;
  char* e2 = nullptr;
  const long w = std::strtol(text.c_str(), &e1, 10);
  const long h = std::strtol(text.c_str() + x + 1, &e2, 10);
  if (e1 != text.c_str() + x || *e2 != '\0' || w < 16 || h < 16 || w > 8192 || h > 8192) {
    return Error{ErrorCode::kParse,
                 "--size: expected WxH with 16 <= W, H <= 8192, got \"" + text + "\""};
  }
  return std::make_pair(static_cast<int>(w), static_cast<int>(h));
}

Result<LightingModel> model_by_name(const std::string& name) {
  if (auto m = LightingModel::from_name(name)) return *m;
  std::string names;
  for (std::string_view n : lighting_model_names())
    names += (names.empty() ? "" : ", ") + std::string(n);
  return Error{ErrorCode::kParse, "unknown model \"" + name + "\" (one of " + names + ")"};
}

void add_scene_options(CLI::App& app, SceneArgs& args) {
  app.add_option("--portal", args.portal,
                 "client_portal.dat with the sky and object meshes (e.g. from `aclight synth "
                 "assets`)");
  app.add_option("--sky", args.sky,
                 "retail (the sky pass: the day group's sky objects from --portal; the default "
                 "with --portal), none (retail's black clear, no sky objects; the default "
                 "without), gradient (NON-RETAIL background)");
  app.add_flag("--objects", args.objects,
               "draw the landblocks' static objects and buildings (LandBlockInfo records of the "
               "cell dat: --terrain's, or client_cell_1.dat beside --portal)");
}

Result<SkyMode> sky_mode(const SceneArgs& args) {
  const std::string sky = args.sky.empty() ? (args.portal.empty() ? "none" : "retail") : args.sky;
  if (sky == "none") return SkyMode::kNone;
  if (sky == "gradient") return SkyMode::kGradient;
  if (sky == "retail") {
    if (args.portal.empty())
      return Error{ErrorCode::kBadValue, "--sky retail draws sky objects from --portal PORTAL.dat"};
    return SkyMode::kRetail;
  }
  return Error{ErrorCode::kParse, "--sky: retail, none or gradient, got \"" + sky + "\""};
}

std::string object_cell_dat(const SceneArgs& scene, const TerrainArgs& terrain) {
  if (terrain.terrain != "builtin" && terrain.terrain != "flat") return terrain.terrain;
  if (scene.portal.empty()) return {};
  const std::filesystem::path beside =
      std::filesystem::path(scene.portal).parent_path() / "client_cell_1.dat";
  std::error_code ec;
  return std::filesystem::exists(beside, ec) ? beside.string() : std::string{};
}

Result<std::unique_ptr<RetailScene>> make_retail_scene(GlContext& context, const SceneArgs& args,
                                                       SkyMode sky, const TerrainArgs& terrain,
                                                       const TerrainScene& scene) {
  if (sky != SkyMode::kRetail && !args.objects) return std::unique_ptr<RetailScene>{};
  if (args.portal.empty())
    return Error{ErrorCode::kBadValue, "--objects draws meshes from --portal PORTAL.dat"};
  const std::string cell = args.objects ? object_cell_dat(args, terrain) : std::string{};
  if (args.objects && cell.empty()) {
    return Error{ErrorCode::kBadValue,
                 "--objects: no cell dat (give --terrain CELL.dat, or put client_cell_1.dat "
                 "beside --portal)"};
  }
  ACLIGHT_TRY_ASSIGN(AssetCache cache, AssetCache::open(args.portal, cell));
  ACLIGHT_TRY_ASSIGN(std::unique_ptr<RetailScene> rs,
                     RetailScene::create(context, std::make_shared<AssetCache>(std::move(cache))));
  if (args.objects) ACLIGHT_TRY(rs->add_landblock_objects(scene));
  return rs;
}

Status prepare_scene_frame(RetailScene* scene, SkyMode sky, const AtmosphereSnapshot& snapshot,
                           const TerrainScene& terrain, TerrainRenderSettings& settings, double now,
                           bool override_enabled) {
  settings.sky = sky;
  settings.scene = nullptr;
  if (scene == nullptr) return {};
  if (sky == SkyMode::kRetail) {
    SkyPassContext context;
    context.fog_user_disabled = !settings.fog;
    context.override_enabled = override_enabled;
    ACLIGHT_TRY(scene->update_sky(snapshot, terrain, settings.camera.eye, context, now));
  } else {
    scene->clear_sky();
  }
  settings.scene = &scene->draw_list();
  return {};
}

}  // namespace aclight::cli

#endif  // ACLIGHT_HAVE_GL
