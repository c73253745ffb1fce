// aclight bake CELL.dat 0xXXYYNNNN --portal P.dat [--json] [--png FILE]: the baked vertex
// colours of one interior cell (its CellStruct's vertices in the cell's frame, lit by the static
// lights of the objects in it and in the cells it sees, through bake_static_lights), and with
// --png a picture of the cell drawn with them (docs/interior.md "aclight bake").
#include <cstdio>
#include <iostream>
#include <memory>

#include "aclight/asset_cache.hpp"
#include "aclight/interior_cell.hpp"
#include "aclight/record_id.hpp"
#include "command.hpp"
#include "moment.hpp"
#include "render_cell.hpp"
#include "sky_json.hpp"

namespace aclight::cli {
inline namespace ACLIGHT_FILE_LOCAL {

using Json = nlohmann::ordered_json;

struct BakeArgs {
  std::string cell_dat;
  std::string cell;
  std::string portal;
  bool json = false;
  bool own_lights = false;
  std::string png;
  std::string size = "640x480";
};

const char* type_name(LightType t) {
  switch (t) {
    case LightType::kPoint:
      return "point";
    case LightType::kDirectional:
      return "directional";
    case LightType::kSpot:
      return "spot";
  }
  return "point";
}

Json rgba_json(Rgba8 c) {
  return Json::array({c.r, c.g, c.b, c.a});
}

void print_json(const InteriorCell& cell) {
  Json j;
  j["cell"] = format_record_id(cell.record.id);
  j["environment"] = format_record_id(cell.record.environment_did());
  j["cell_struct"] = cell.record.cell_struct;
  j["vertex_count"] = cell.positions.size();
  Json lights = Json::array();
  for (const CellLight& l : cell.lights) {
    lights.push_back(Json{{"cell", format_record_id(l.cell_id)},
                          {"object", format_record_id(l.object_id)},
                          {"index", l.light_index},
                          {"type", type_name(l.light.type)},
                          {"position", json_vec3(l.light.position)},
                          {"direction", json_vec3(l.light.direction)},
                          {"color", json_vec3(l.light.color)},
                          {"intensity", json_float(l.light.intensity)},
                          {"falloff", json_float(l.light.falloff)},
                          {"distance_sq", json_float(l.distance_sq)}});
  }
  j["lights"] = lights;
  Json vertices = Json::array();
  for (std::size_t i = 0; i < cell.positions.size(); ++i) {
    vertices.push_back(Json{{"index", i},
                            {"position", json_vec3(cell.positions[i])},
                            {"normal", json_vec3(cell.normals[i])},
                            {"rgba", rgba_json(cell.baked[i])}});
  }
  j["vertices"] = vertices;
  std::cout << j.dump(2) << "\n";
}

void print_text(const InteriorCell& cell) {
  std::printf("cell %s  environment %s  cell struct %u  %zu vertices  %zu static lights\n",
              format_record_id(cell.record.id).c_str(),
              format_record_id(cell.record.environment_did()).c_str(), cell.record.cell_struct,
              cell.positions.size(), cell.lights.size());
  for (const CellLight& l : cell.lights) {
    std::printf(
        "  light %s #%u (in %s) %s at (%g, %g, %g) colour (%g, %g, %g) intensity %g "
        "falloff %g\n",
        format_record_id(l.object_id).c_str(), l.light_index, format_record_id(l.cell_id).c_str(),
        type_name(l.light.type), double(l.light.position.x), double(l.light.position.y),
        double(l.light.position.z), double(l.light.color.x), double(l.light.color.y),
        double(l.light.color.z), double(l.light.intensity), double(l.light.falloff));
  }
  for (std::size_t i = 0; i < cell.positions.size(); ++i) {
    const Vec3 p = cell.positions[i], n = cell.normals[i];
    const Rgba8 c = cell.baked[i];
    std::printf("%5zu  (%g, %g, %g)  n (%g, %g, %g)  rgba %u %u %u %u\n", i, double(p.x),
                double(p.y), double(p.z), double(n.x), double(n.y), double(n.z), c.r, c.g, c.b,
                c.a);
  }
}

int run(const BakeArgs& a) {
  const auto id = parse_record_id(a.cell);
  if (!id) return fail_usage("CELL: expected 0xXXYYNNNN, got \"" + a.cell + "\"");
  auto cache = AssetCache::open(a.portal, a.cell_dat);
  if (!cache) return fail(cache.error());
  InteriorCellOptions options;
  options.lights_from_visible_cells = !a.own_lights;
  auto cell = load_interior_cell(*cache, *id, options);
  if (!cell) return fail(cell.error());
  if (!a.png.empty()) {
#ifdef ACLIGHT_HAVE_GL
    auto size = parse_size(a.size);
    if (!size) return fail(size.error());
    CellRenderArgs r;
    r.ambient = "none";
    r.player_light = "off";
    r.objects = "off";
    auto image = draw_cells(*cache, std::span<const InteriorCell>(&*cell, 1), r, CameraArgs{},
                            size->first, size->second, nullptr, /*from_portal=*/true);
    if (!image) return fail(image.error());
    if (Status st = write_png_rgba(a.png, *image); !st) return fail(st.error());
    if (!a.json)
      std::fprintf(stderr, "wrote %s (%dx%d)\n", a.png.c_str(), image->width, image->height);
#else
    return fail("--png: this build has no GL renderer");
#endif
  }
  if (a.json) {
    print_json(*cell);
  } else {
    print_text(*cell);
  }
  return 0;
}

CommandRegistrar reg{
    "bake", "the baked static-light vertex colours of one interior cell",
    [](CLI::App& app) -> Runner {
      auto a = std::make_shared<BakeArgs>();
      app.add_option("CELL_DAT", a->cell_dat, "client_cell_1.dat")->required();
      app.add_option("CELL", a->cell, "the EnvCell id, 0xXXYYNNNN")->required();
      app.add_option("--portal", a->portal, "client_portal.dat")->required();
      app.add_flag("--json", a->json,
                   "one JSON object: cell, vertex count, lights, per-vertex rgba");
      app.add_flag("--own-lights", a->own_lights,
                   "only the lights of the cell's own objects (not of the cells it sees)");
      app.add_option("--png", a->png,
                     "also draw the cell lit by its bake alone (no ambient, no hardware lights, "
                     "no objects) to this PNG");
      app.add_option("--size", a->size, "WxH of --png")->capture_default_str();
      return [a] { return run(*a); };
    }};

}  // namespace ACLIGHT_FILE_LOCAL
}  // namespace aclight::cli
