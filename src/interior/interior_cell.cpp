// Interior cells from the asset records: geometry, static lights and the bake
// (aclight/interior_cell.hpp; docs/interior.md "Cells from the dats").
#include "aclight/interior_cell.hpp"

#include <string>
#include <utility>

#include "aclight/light_slots.hpp"
#include "aclight/record_id.hpp"

namespace aclight {

namespace {

constexpr std::uint32_t kSetupType = 0x02000000u;
constexpr std::uint32_t kGfxObjType = 0x01000000u;

Error cell_error(std::uint32_t id, const std::string& what) {
  return Error{ErrorCode::kBadValue, "EnvCell " + format_record_id(id) + ": " + what};
}

// The lights of `cell`'s static objects, converted into the frame `mesh`, appended to `out`.
Status add_object_lights(const AssetCache& cache, const EnvCell& cell, const LocalFrame& mesh,
                         LightKeyRule rule, std::vector<CellLight>& out) {
  for (const StaticObject& object : cell.static_objects) {
    const std::uint32_t type = object.id & 0xFF000000u;
    if (type == kGfxObjType) continue;  // a bare GfxObj carries no lights
    if (type != kSetupType) {
      return cell_error(cell.id, "static object " + format_record_id(object.id) +
                                     " is neither a Setup nor a GfxObj");
    }
    ACLIGHT_TRY_ASSIGN(AssetPtr<Setup> setup, cache.setup(object.id));
    const LocalFrame owner = local_frame(object.frame);
    for (std::size_t i = 0; i < setup->lights.size(); ++i) {
      CellLight l;
      l.cell_id = cell.id;
      l.object_id = object.id;
      l.light_index = static_cast<std::uint32_t>(i);
      // LIGHTINFO::convert_to_local: the object's frame (landblock) into the cell mesh's.
      l.light = convert_to_local(placed_light(setup->lights[i], rule), owner, mesh);
      out.push_back(l);
    }
  }
  return {};
}

}  // namespace

bool is_env_cell_id(std::uint32_t id) {
  const std::uint32_t n = id & 0xFFFFu;
  return n >= 0x0100u && n <= 0xFFFDu;
}

Result<std::vector<CellLight>> gather_cell_lights(const AssetCache& cache, const EnvCell& cell,
                                                  const InteriorCellOptions& options) {
  const LocalFrame mesh = local_frame(cell.position);
  std::vector<CellLight> found;
  ACLIGHT_TRY(add_object_lights(cache, cell, mesh, options.light_rule, found));
  if (options.lights_from_visible_cells) {
    for (std::uint16_t number : cell.visible_cells) {
      const std::uint32_t other = cell.cell_did(number);
      if (other == cell.id || !is_env_cell_id(other)) continue;
      ACLIGHT_TRY_ASSIGN(AssetPtr<EnvCell> seen, cache.env_cell(other));
      ACLIGHT_TRY(add_object_lights(cache, *seen, mesh, options.light_rule, found));
    }
  }
  // Render::insert_light into the static list: nearest to the cell origin first (the origin of
  // the cell's own frame is (0, 0, 0)), the cap dropping the farthest.
  LightList list(options.max_lights);
  for (std::size_t i = 0; i < found.size(); ++i) {
    list.insert(static_cast<std::uint32_t>(i), found[i].light, Vec3{});
  }
  std::vector<CellLight> out;
  out.reserve(list.lights().size());
  for (const ListedLight& l : list.lights()) {
    CellLight c = found[l.id];
    c.distance_sq = l.distance_sq;
    out.push_back(c);
  }
  return out;
}

Result<InteriorCell> load_interior_cell(const AssetCache& cache, std::uint32_t cell_id,
                                        const InteriorCellOptions& options) {
  if (!is_env_cell_id(cell_id)) {
    return Error{ErrorCode::kBadValue,
                 format_record_id(cell_id) + " is not an EnvCell id (0xXXYY0100..0xXXYYFFFD)"};
  }
  ACLIGHT_TRY_ASSIGN(AssetPtr<EnvCell> record, cache.env_cell(cell_id));
  ACLIGHT_TRY_ASSIGN(AssetPtr<Environment> env, cache.environment(record->environment_did()));
  if (record->cell_struct >= env->cell_structs.size()) {
    return cell_error(cell_id, "cell struct " + std::to_string(record->cell_struct) +
                                   " out of range: Environment " + format_record_id(env->id) +
                                   " has " + std::to_string(env->cell_structs.size()));
  }
  const CellStruct& cs = env->cell_structs[record->cell_struct];
  InteriorCell cell;
  cell.record = *record;
  cell.frame = local_frame(record->position);
  ACLIGHT_TRY_ASSIGN(cell.lights, gather_cell_lights(cache, *record, options));
  std::vector<StaticLight> lights;
  lights.reserve(cell.lights.size());
  for (const CellLight& l : cell.lights) lights.push_back(l.light);

  cell.positions.reserve(cs.vertices.size());
  cell.normals.reserve(cs.vertices.size());
  for (const Vertex& v : cs.vertices) {
    cell.positions.push_back(v.position);
    cell.normals.push_back(v.normal);
  }
  cell.baked.resize(cs.vertices.size());
  bake_static_lights(cell.positions, cell.normals, lights, cell.baked, options.bake);

  cell.mesh = triangulate(cs, record->surfaces.size(), options.triangulate);
  std::vector<BakeMesh> meshes;
  cell.subset_baked.resize(cell.mesh.subsets.size());
  for (std::size_t i = 0; i < cell.mesh.subsets.size(); ++i) {
    const SurfaceTriangles& s = cell.mesh.subsets[i];
    cell.subset_baked[i].resize(s.positions.size());
    meshes.push_back(BakeMesh{s.positions, s.normals, lights, cell.subset_baked[i]});
    cell.subset_surfaces.push_back(record->surface_did(static_cast<std::size_t>(s.surface_index)));
  }
  bake_static_lights(meshes, options.bake);
  for (const CellPortal& p : record->portals) {
    Vec3 c{};
    if (p.polygon_id < cs.polygons.size() && !cs.polygons[p.polygon_id].vertex_ids.empty()) {
      const Polygon& poly = cs.polygons[p.polygon_id];
      double x = 0, y = 0, z = 0;
      for (std::uint16_t v : poly.vertex_ids) {
        if (v >= cs.vertices.size()) continue;
        x += cs.vertices[v].position.x;
        y += cs.vertices[v].position.y;
        z += cs.vertices[v].position.z;
      }
      const double n = static_cast<double>(poly.vertex_ids.size());
      c = Vec3{static_cast<float>(x / n), static_cast<float>(y / n), static_cast<float>(z / n)};
    }
    cell.portal_centres.push_back(c);
  }
  return cell;
}

Result<std::vector<std::uint32_t>> portal_walk(const AssetCache& cache, std::uint32_t start,
                                               const PortalWalkOptions& options) {
  if (!is_env_cell_id(start)) {
    return Error{ErrorCode::kBadValue, format_record_id(start) + " is not an EnvCell id"};
  }
  std::vector<std::uint32_t> order{start};
  std::vector<int> depth{0};
  for (std::size_t head = 0; head < order.size() && order.size() < options.max_cells; ++head) {
    if (depth[head] >= options.max_depth) continue;
    ACLIGHT_TRY_ASSIGN(AssetPtr<EnvCell> cell, cache.env_cell(order[head]));
    for (const CellPortal& p : cell->portals) {
      if (p.other_is_outside() || p.other_cell_id == 0xFFFFu) continue;
      const std::uint32_t other = cell->cell_did(p.other_cell_id);
      if (!is_env_cell_id(other)) continue;
      bool seen = false;
      for (std::uint32_t c : order) seen = seen || c == other;
      if (seen) continue;
      order.push_back(other);
      depth.push_back(depth[head] + 1);
      if (order.size() >= options.max_cells) break;
    }
  }
  return order;
}

}  // namespace aclight
