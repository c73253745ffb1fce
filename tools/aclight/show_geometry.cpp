// `aclight show` for the geometry records and the terrain records (docs/assets.md "aclight show"):
// gfxobj, gfxobj_degrade, setup, environment, env_cell, landblock_info, region and landblock.
// --json prints the keys of the docs/assets.md contract (ids "0x%08X", colours "0xAARRGGBB", floats
// in shortest round-trip form, vectors as arrays) plus a few extras; without it a summary.
#include <cstdio>
#include <iostream>
#include <string>

#include "aclight/env_cell.hpp"
#include "aclight/environment.hpp"
#include "aclight/gfxobj.hpp"
#include "aclight/json.hpp"
#include "aclight/landblock.hpp"
#include "aclight/landblock_info.hpp"
#include "aclight/record_id.hpp"
#include "aclight/region.hpp"
#include "aclight/setup.hpp"
#include "command.hpp"
#include "show.hpp"
#include "sky_json.hpp"

inline namespace ACLIGHT_FILE_LOCAL {

using aclight::format_record_id;
using aclight::cli::json_float;
using aclight::cli::json_vec3;
using aclight::cli::ShowRequest;
using Json = nlohmann::ordered_json;

Json json_quaternion(const aclight::Quaternion& q) {
  return Json::array({json_float(q.w), json_float(q.x), json_float(q.y), json_float(q.z)});
}

Json json_ids(const std::vector<std::uint32_t>& ids) {
  Json a = Json::array();
  for (std::uint32_t id : ids) a.push_back(format_record_id(id));
  return a;
}

std::string bsp_tag_name(std::uint32_t tag) {
  std::string s;
  for (int shift = 24; shift >= 0; shift -= 8) {
    const char c = static_cast<char>((tag >> shift) & 0xFF);
    s += (c >= 0x20 && c < 0x7F) ? c : '?';
  }
  return s;
}

Json json_bsp(const aclight::BspTree& tree) {
  if (tree.empty()) return nullptr;
  return Json{{"nodes", tree.nodes.size()}, {"root", bsp_tag_name(tree.nodes[0].tag)}};
}

Json json_uv_indices(bool present, const std::vector<std::uint8_t>& indices) {
  if (!present) return nullptr;
  Json a = Json::array();
  for (std::uint8_t i : indices) a.push_back(i);
  return a;
}

Json json_polygons(const std::vector<aclight::Polygon>& polygons) {
  Json a = Json::array();
  for (const aclight::Polygon& p : polygons) {
    Json j;
    j["id"] = p.id;
    j["vertices"] = p.vertex_ids;
    j["stippling"] = p.stippling;
    j["sides_type"] = p.sides_type;
    j["pos_surface"] = p.pos_surface;
    j["neg_surface"] = p.neg_surface;
    j["pos_uvs"] = json_uv_indices(p.has_pos_uvs(), p.pos_uv_indices);
    j["neg_uvs"] = json_uv_indices(p.has_neg_uvs(), p.neg_uv_indices);
    a.push_back(std::move(j));
  }
  return a;
}

Json json_vertices(const std::vector<aclight::Vertex>& vertices) {
  Json a = Json::array();
  for (const aclight::Vertex& v : vertices) {
    Json uvs = Json::array();
    for (const aclight::Uv& uv : v.uvs)
      uvs.push_back(Json::array({json_float(uv.u), json_float(uv.v)}));
    a.push_back(Json{{"position", json_vec3(v.position)},
                     {"normal", json_vec3(v.normal)},
                     {"uvs", std::move(uvs)}});
  }
  return a;
}

Json json_placed(std::uint32_t id, const aclight::Frame& f) {
  return Json{{"id", format_record_id(id)},
              {"origin", json_vec3(f.origin)},
              {"orientation", json_quaternion(f.orientation)}};
}

std::string vec_text(aclight::Vec3 v) {
  return "(" + aclight::format_float_shortest(v.x) + ", " + aclight::format_float_shortest(v.y) +
         ", " + aclight::format_float_shortest(v.z) + ")";
}

// Prints the JSON or the summary; the decode error, if any, goes to stderr with exit code 1.
template <class T, class ToJson, class Summary>
int show(const ShowRequest& req, const aclight::Result<T>& decoded, ToJson to_json,
         Summary summary) {
  if (!decoded) return aclight::cli::fail(decoded.error());
  if (req.json) {
    Json j = aclight::cli::show_header(req);
    to_json(*decoded, j);
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << aclight::asset_type_name(req.type) << " " << format_record_id(req.id) << "\n";
    summary(*decoded);
  }
  return 0;
}

int show_gfxobj(const ShowRequest& req) {
  return show(
      req, aclight::decode_gfxobj(req.bytes),
      [](const aclight::GfxObj& g, Json& j) {
        j["flags"] = g.flags;
        j["surfaces"] = json_ids(g.surfaces);
        j["vertices"] = json_vertices(g.vertices);
        j["polygons"] = json_polygons(g.polygons);
        j["physics_polygons"] = json_polygons(g.physics_polygons);
        j["sort_center"] = json_vec3(g.sort_center);
        j["degrade"] = g.degrade_id ? Json(format_record_id(*g.degrade_id)) : Json(nullptr);
        j["drawing_bsp"] = json_bsp(g.drawing_bsp);
        j["physics_bsp"] = json_bsp(g.physics_bsp);
      },
      [](const aclight::GfxObj& g) {
        const aclight::TriangleMesh mesh = aclight::triangulate(g);
        std::size_t triangles = 0;
        for (const auto& s : mesh.subsets) triangles += s.triangle_count();
        std::cout << "  flags       " << format_record_id(g.flags) << "\n"
                  << "  surfaces    " << g.surfaces.size() << "\n"
                  << "  vertices    " << g.vertices.size() << "\n"
                  << "  polygons    " << g.polygons.size() << " drawing ("
                  << (g.drawing_bsp.empty()
                          ? std::string("no tree")
                          : std::to_string(g.drawing_bsp.nodes.size()) + " bsp nodes")
                  << "), " << g.physics_polygons.size() << " physics\n"
                  << "  triangles   " << triangles << " in " << mesh.subsets.size()
                  << " surface subsets\n"
                  << "  sort centre " << vec_text(g.sort_center) << "\n"
                  << "  degrade     "
                  << (g.degrade_id ? format_record_id(*g.degrade_id) : std::string("none")) << "\n";
      });
}

int show_gfxobj_degrade(const ShowRequest& req) {
  return show(
      req, aclight::decode_gfxobj_degrade(req.bytes),
      [](const aclight::GfxObjDegradeInfo& info, Json& j) {
        Json a = Json::array();
        for (const auto& d : info.degrades) {
          a.push_back(Json{{"gfxobj", format_record_id(d.gfxobj_id)},
                           {"degrade_mode", d.degrade_mode},
                           {"min_dist", json_float(d.min_dist)},
                           {"ideal_dist", json_float(d.ideal_dist)},
                           {"max_dist", json_float(d.max_dist)}});
        }
        j["degrades"] = std::move(a);
      },
      [](const aclight::GfxObjDegradeInfo& info) {
        for (std::size_t i = 0; i < info.degrades.size(); ++i) {
          const auto& d = info.degrades[i];
          std::cout << "  [" << i << "] " << format_record_id(d.gfxobj_id) << " mode "
                    << d.degrade_mode << " distance " << aclight::format_float_shortest(d.min_dist)
                    << " / " << aclight::format_float_shortest(d.ideal_dist) << " / "
                    << aclight::format_float_shortest(d.max_dist) << "\n";
        }
      });
}

const char* light_type_name(aclight::LightType t) {
  switch (t) {
    case aclight::LightType::kDirectional:
      return "directional";
    case aclight::LightType::kSpot:
      return "spot";
    default:
      return "point";
  }
}

int show_setup(const ShowRequest& req) {
  return show(
      req, aclight::decode_setup(req.bytes),
      [](const aclight::Setup& s, Json& j) {
        j["flags"] = s.flags;
        j["parts"] = json_ids(s.parts);
        j["placement_frames"] = s.placement_frames.size();
        Json lights = Json::array();
        for (const aclight::LightInfo& l : s.lights) {
          char color[16];
          std::snprintf(color, sizeof color, "0x%08X", l.color);
          lights.push_back(Json{{"key", l.key},
                                {"origin", json_vec3(l.offset.origin)},
                                {"orientation", json_quaternion(l.offset.orientation)},
                                {"color", color},
                                {"intensity", json_float(l.intensity)},
                                {"falloff", json_float(l.falloff)},
                                {"cone_angle", json_float(l.cone_angle)},
                                {"light_type", light_type_name(aclight::light_type(l))}});
        }
        j["lights"] = std::move(lights);
        j["placement_keys"] = Json::array();
        for (const auto& pf : s.placement_frames) j["placement_keys"].push_back(pf.key);
        j["parent_index"] = s.parent_index;
        Json scales = Json::array();
        for (const aclight::Vec3& v : s.default_scale) scales.push_back(json_vec3(v));
        j["default_scale"] = std::move(scales);
        j["cylspheres"] = s.cylspheres.size();
        j["spheres"] = s.spheres.size();
        j["height"] = json_float(s.height);
        j["radius"] = json_float(s.radius);
        j["default_animation"] = format_record_id(s.default_animation);
        j["default_script"] = format_record_id(s.default_script);
        j["default_motion_table"] = format_record_id(s.default_motion_table);
        j["default_sound_table"] = format_record_id(s.default_sound_table);
        j["default_script_table"] = format_record_id(s.default_script_table);
      },
      [](const aclight::Setup& s) {
        std::cout << "  flags       " << format_record_id(s.flags) << "\n"
                  << "  parts       " << s.parts.size() << "\n";
        for (std::size_t i = 0; i < s.parts.size(); ++i)
          std::cout << "    [" << i << "] " << format_record_id(s.parts[i]) << "\n";
        std::cout << "  placements  " << s.placement_frames.size() << "\n"
                  << "  shapes      " << s.cylspheres.size() << " cylinders, " << s.spheres.size()
                  << " spheres, height " << aclight::format_float_shortest(s.height) << "\n"
                  << "  lights      " << s.lights.size() << "\n";
        for (const aclight::LightInfo& l : s.lights) {
          std::cout << "    " << light_type_name(aclight::light_type(l)) << " at "
                    << vec_text(l.offset.origin) << " colour " << format_record_id(l.color)
                    << " intensity " << aclight::format_float_shortest(l.intensity) << " falloff "
                    << aclight::format_float_shortest(l.falloff) << "\n";
        }
      });
}

int show_environment(const ShowRequest& req) {
  return show(
      req, aclight::decode_environment(req.bytes),
      [](const aclight::Environment& e, Json& j) {
        Json a = Json::array();
        for (std::size_t i = 0; i < e.cell_structs.size(); ++i) {
          const aclight::CellStruct& c = e.cell_structs[i];
          a.push_back(Json{{"index", i},
                           {"vertices", c.vertices.size()},
                           {"polygons", c.polygons.size()},
                           {"portals", c.portals.size()},
                           {"physics_polygons", c.physics_polygons.size()},
                           {"portal_polygons", c.portals},
                           {"cell_bsp", json_bsp(c.cell_bsp)},
                           {"physics_bsp", json_bsp(c.physics_bsp)},
                           {"drawing_bsp", json_bsp(c.drawing_bsp)}});
        }
        j["cell_structs"] = std::move(a);
      },
      [](const aclight::Environment& e) {
        std::cout << "  cell structs " << e.cell_structs.size() << "\n";
        for (std::size_t i = 0; i < e.cell_structs.size(); ++i) {
          const aclight::CellStruct& c = e.cell_structs[i];
          std::cout << "    [" << i << "] " << c.vertices.size() << " vertices, "
                    << c.polygons.size() << " polygons, " << c.portals.size() << " portals, "
                    << c.physics_polygons.size() << " physics polygons\n";
        }
      });
}

int show_env_cell(const ShowRequest& req) {
  return show(
      req, aclight::decode_env_cell(req.bytes),
      [](const aclight::EnvCell& c, Json& j) {
        j["flags"] = c.flags;
        Json surfaces = Json::array();
        for (std::size_t i = 0; i < c.surfaces.size(); ++i)
          surfaces.push_back(format_record_id(c.surface_did(i)));
        j["surfaces"] = std::move(surfaces);
        j["environment"] = format_record_id(c.environment_did());
        j["cell_struct"] = c.cell_struct;
        j["origin"] = json_vec3(c.position.origin);
        j["orientation"] = json_quaternion(c.position.orientation);
        j["portals"] = c.portals.size();
        Json visible = Json::array();
        for (std::uint16_t v : c.visible_cells) visible.push_back(format_record_id(c.cell_did(v)));
        j["visible_cells"] = std::move(visible);
        Json objects = Json::array();
        for (const aclight::StaticObject& o : c.static_objects)
          objects.push_back(json_placed(o.id, o.frame));
        j["objects"] = std::move(objects);
        Json portals = Json::array();
        for (const aclight::CellPortal& p : c.portals) {
          portals.push_back(
              Json{{"flags", p.flags},
                   {"polygon", p.polygon_id},
                   {"other_cell", p.other_is_outside()
                                      ? Json(nullptr)
                                      : Json(format_record_id(c.cell_did(p.other_cell_id)))},
                   {"other_portal", p.other_portal_id}});
        }
        j["cell_portals"] = std::move(portals);
        j["seen_outside"] = c.seen_outside();
        j["restriction_obj"] = format_record_id(c.restriction_obj);
      },
      [](const aclight::EnvCell& c) {
        std::cout << "  flags       " << format_record_id(c.flags)
                  << (c.seen_outside() ? " (seen outside)" : "") << "\n"
                  << "  environment " << format_record_id(c.environment_did()) << " cell struct "
                  << c.cell_struct << "\n"
                  << "  origin      " << vec_text(c.position.origin) << "\n"
                  << "  surfaces    " << c.surfaces.size() << "\n"
                  << "  portals     " << c.portals.size() << "\n"
                  << "  visible     " << c.visible_cells.size() << " cells\n"
                  << "  objects     " << c.static_objects.size() << "\n";
        for (const aclight::StaticObject& o : c.static_objects)
          std::cout << "    " << format_record_id(o.id) << " at " << vec_text(o.frame.origin)
                    << "\n";
      });
}

int show_landblock_info(const ShowRequest& req) {
  return show(
      req, aclight::decode_landblock_info(req.bytes),
      [](const aclight::LandBlockInfo& info, Json& j) {
        j["num_cells"] = info.num_cells;
        Json objects = Json::array();
        for (const aclight::StaticObject& o : info.objects)
          objects.push_back(json_placed(o.id, o.frame));
        j["objects"] = std::move(objects);
        Json buildings = Json::array();
        for (const aclight::BuildInfo& b : info.buildings) {
          Json jb = json_placed(b.model_id, b.frame);
          jb["portals"] = b.portals.size();
          jb["num_leaves"] = b.num_leaves;
          buildings.push_back(std::move(jb));
        }
        j["buildings"] = std::move(buildings);
        Json restrictions = Json::array();
        for (const aclight::RestrictionEntry& e : info.restrictions)
          restrictions.push_back(
              Json{{"key", format_record_id(e.key)}, {"value", format_record_id(e.value)}});
        j["restrictions"] = std::move(restrictions);
      },
      [](const aclight::LandBlockInfo& info) {
        std::cout << "  cells       " << info.num_cells << "\n"
                  << "  objects     " << info.objects.size() << "\n";
        for (const aclight::StaticObject& o : info.objects)
          std::cout << "    " << format_record_id(o.id) << " at " << vec_text(o.frame.origin)
                    << "\n";
        std::cout << "  buildings   " << info.buildings.size() << "\n";
        for (const aclight::BuildInfo& b : info.buildings)
          std::cout << "    " << format_record_id(b.model_id) << " at " << vec_text(b.frame.origin)
                    << ", " << b.portals.size() << " portals\n";
        std::cout << "  restrictions " << info.restrictions.size() << "\n";
      });
}

int show_region(const ShowRequest& req) {
  return show(
      req, aclight::decode_region(req.bytes),
      [](const aclight::Region& r, Json& j) {
        // The region JSON of docs/dat.md "Region JSON", after the show header ("id" stays the
        // header's "0x%08X" string).
        const Json region = Json::parse(aclight::region_to_json(r, -1));
        for (const auto& [key, value] : region.items())
          if (key != "id") j[key] = value;
      },
      [](const aclight::Region& r) {
        std::cout << "  name        " << aclight::cp1252_to_utf8(r.name) << "\n"
                  << "  version     " << r.version << "\n"
                  << "  day groups  " << (r.sky ? r.sky->day_groups.size() : 0) << "\n";
      });
}

int show_landblock(const ShowRequest& req) {
  return show(
      req, aclight::decode_landblock(req.bytes),
      [](const aclight::Landblock& b, Json& j) {
        j["has_objects"] = b.has_objects;
        j["terrain"] = b.terrain;
        j["height"] = b.height;
      },
      [](const aclight::Landblock& b) {
        std::cout << "  block       " << b.block_x() << ", " << b.block_y() << " (has objects "
                  << b.has_objects << ")\n"
                  << "  terrain words and height indices, rows y = 8 .. 0, columns x = 0 .. 8:\n";
        for (int y = aclight::kLandblockSide - 1; y >= 0; --y) {
          std::cout << "   ";
          for (int x = 0; x < aclight::kLandblockSide; ++x) {
            char cell[24];
            const int i = aclight::Landblock::index(x, y);
            std::snprintf(cell, sizeof cell, " %04X/%3u", b.terrain[i], b.height[i]);
            std::cout << cell;
          }
          std::cout << "\n";
        }
      });
}

using aclight::AssetType;
using aclight::cli::ShowRegistrar;
const ShowRegistrar reg_gfxobj{AssetType::kGfxObj, show_gfxobj};
const ShowRegistrar reg_gfxobj_degrade{AssetType::kGfxObjDegrade, show_gfxobj_degrade};
const ShowRegistrar reg_setup{AssetType::kSetup, show_setup};
const ShowRegistrar reg_environment{AssetType::kEnvironment, show_environment};
const ShowRegistrar reg_env_cell{AssetType::kEnvCell, show_env_cell};
const ShowRegistrar reg_landblock_info{AssetType::kLandblockInfo, show_landblock_info};
const ShowRegistrar reg_region{AssetType::kRegion, show_region};
const ShowRegistrar reg_landblock{AssetType::kLandblock, show_landblock};

}  // namespace ACLIGHT_FILE_LOCAL
