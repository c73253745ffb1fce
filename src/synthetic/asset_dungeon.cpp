// The synthetic dungeon (aclight/synthetic_assets.hpp, docs/assets.md "Synthetic assets"): an
// Environment with two cell structs — a 10 × 10 × 4 room with a doorway in its x = 10 wall, and
// a 10 m corridor (y 3 … 7, 3.5 high) with doorways at both ends, every surface a grid of 1 m
// cells — and three EnvCells joined by portals: room, corridor, room turned 180°. Doorways are 2
// wide (y 4 … 6) and 3 high. Portal polygons use the EnvCell's solid black surface, which retail
// does not draw in cells (skipNoTexture, docs/assets.md "Polygons and triangles"). Each cell holds
// a torch.
#include <algorithm>
#include <cmath>
#include <iterator>
#include <optional>
#include <utility>

#include "aclight/builtin_terrain.hpp"
#include "aclight/env_cell.hpp"
#include "aclight/environment.hpp"
#include "aclight/landblock_info.hpp"
#include "synthetic/asset_builder.hpp"

namespace aclight {

namespace {

using synthetic::Facing;
using synthetic::MeshBuilder;
using synthetic::v3;

// EnvCell surface list slots (the same list for every cell).
constexpr std::int16_t kStone = 0, kFloor = 1, kCeiling = 2, kPortal = 3;

// Rectangles facing `inside`, tessellated into a grid of cells of at most kGridStep metres with
// shared vertices (a vertex-lit wall needs vertices near its lights, as retail's cell meshes
// have): wall_x in the plane x (y0 … y1, z0 … z1), wall_y in the plane y (x0 … x1, z0 … z1), flat
// in the plane z (x0 … x1, y0 … y1). UVs in metres / 4, continuous across the grid, wrapped.
constexpr float kGridStep = 1.0f;

// The grid from corner a along eu (length lu) and ev (length lv).
void grid(MeshBuilder& m, Vec3 a, Vec3 eu, float lu, Vec3 ev, float lv, Vec3 normal,
          std::int16_t surface, Vec3 inside, std::uint8_t stippling) {
  const int nu = std::max(1, static_cast<int>(std::ceil(lu / kGridStep - 1e-4f)));
  const int nv = std::max(1, static_cast<int>(std::ceil(lv / kGridStep - 1e-4f)));
  std::vector<std::uint16_t> ids;
  for (int j = 0; j <= nv; ++j) {
    for (int i = 0; i <= nu; ++i) {
      const float fu = static_cast<float>(i) / static_cast<float>(nu);
      const float fv = static_cast<float>(j) / static_cast<float>(nv);
      const Vec3 p =
          v3(a.x + eu.x * fu + ev.x * fv, a.y + eu.y * fu + ev.y * fv, a.z + eu.z * fu + ev.z * fv);
      ids.push_back(m.vertex(p, normal, Uv{fu * lu / 4, fv * lv / 4}));
    }
  }
  const auto at = [&](int i, int j) { return ids[static_cast<std::size_t>(j * (nu + 1) + i)]; };
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      m.polygon({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)}, surface, inside,
                Facing::kToward, kSidesSingle, stippling);
    }
  }
}

void wall_x(MeshBuilder& m, float x, float y0, float y1, float z0, float z1, std::int16_t surface,
            Vec3 inside) {
  const float sign = inside.x > x ? 1.0f : -1.0f;
  grid(m, v3(x, y0, z1), v3(0, y1 - y0, 0), y1 - y0, v3(0, 0, z0 - z1), z1 - z0, v3(sign, 0, 0),
       surface, inside, kStipplingPositive);
}
void wall_y(MeshBuilder& m, float y, float x0, float x1, float z0, float z1, std::int16_t surface,
            Vec3 inside) {
  const float sign = inside.y > y ? 1.0f : -1.0f;
  grid(m, v3(x0, y, z1), v3(x1 - x0, 0, 0), x1 - x0, v3(0, 0, z0 - z1), z1 - z0, v3(0, sign, 0),
       surface, inside, kStipplingPositive);
}
void flat(MeshBuilder& m, float z, float x0, float x1, float y0, float y1, std::int16_t surface,
          Vec3 inside) {
  const float sign = inside.z > z ? 1.0f : -1.0f;
  grid(m, v3(x0, y0, z), v3(x1 - x0, 0, 0), x1 - x0, v3(0, y1 - y0, 0), y1 - y0, v3(0, 0, sign),
       surface, inside, kStipplingPositive);
}

// The wall x = x with a doorway at y 4 … 6, z 0 … 3, between y0 and y1, height h; returns the
// portal polygon's id (stippling 0x04: no UVs, as in retail cell structs).
std::uint16_t doorway_wall(MeshBuilder& m, float x, float y0, float y1, float h, Vec3 inside) {
  wall_x(m, x, y0, 4.0f, 0.0f, h, kStone, inside);
  wall_x(m, x, 6.0f, y1, 0.0f, h, kStone, inside);
  wall_x(m, x, 4.0f, 6.0f, 3.0f, h, kStone, inside);
  // The portal: one quad, whose corners the neighbour's portal repeats.
  const float sign = inside.x > x ? 1.0f : -1.0f;
  m.quad(v3(x, 4.0f, 3.0f), v3(x, 6.0f, 3.0f), v3(x, 6.0f, 0.0f), v3(x, 4.0f, 0.0f), v3(sign, 0, 0),
         0.5f, 0.75f, kPortal, inside, Facing::kToward, kSidesSingle, kStipplingNoPosUvs);
  return static_cast<std::uint16_t>(m.polygons.size() - 1);
}

CellStruct cell_struct(std::uint32_t index, MeshBuilder m, std::vector<std::uint16_t> portals) {
  CellStruct cs;
  cs.id = index;
  cs.vertices = std::move(m.vertices);
  cs.polygons = std::move(m.polygons);
  cs.portals = std::move(portals);
  // Point-in-cell tree: one leaf.
  cs.cell_bsp.nodes = {BspNode{}};
  // Physics: every non-portal polygon, untextured, in one leaf.
  for (const Polygon& p : cs.polygons) {
    if (p.pos_surface == kPortal) continue;
    Polygon q;
    q.id = static_cast<std::uint16_t>(cs.physics_polygons.size());
    q.stippling = kStipplingNoPosUvs;
    q.pos_surface = -1;
    q.vertex_ids = p.vertex_ids;
    cs.physics_polygons.push_back(std::move(q));
  }
  BspNode leaf;
  leaf.tag = kBspLeaf;
  leaf.sphere = synthetic::bounding_sphere(cs.vertices);
  for (const Polygon& p : cs.physics_polygons) leaf.polygons.push_back(p.id);
  cs.physics_bsp.nodes = {leaf};
  cs.has_drawing_bsp = 1;
  cs.drawing_bsp = synthetic::single_node_drawing_tree(cs.vertices, cs.polygons);
  return cs;
}

// Cell struct 0, the room.
CellStruct room() {
  MeshBuilder m;
  const Vec3 inside = v3(5, 5, 2);
  flat(m, 0.0f, 0, 10, 0, 10, kFloor, inside);
  flat(m, 4.0f, 0, 10, 0, 10, kCeiling, inside);
  wall_x(m, 0.0f, 0, 10, 0, 4, kStone, inside);
  wall_y(m, 0.0f, 0, 10, 0, 4, kStone, inside);
  wall_y(m, 10.0f, 0, 10, 0, 4, kStone, inside);
  const std::uint16_t portal = doorway_wall(m, 10.0f, 0, 10, 4, inside);
  return cell_struct(0, std::move(m), {portal});
}

// Cell struct 1, the corridor: portal 0 at x = 0, portal 1 at x = 10.
CellStruct corridor() {
  MeshBuilder m;
  const Vec3 inside = v3(5, 5, 1.75f);
  flat(m, 0.0f, 0, 10, 3, 7, kFloor, inside);
  flat(m, 3.5f, 0, 10, 3, 7, kCeiling, inside);
  wall_y(m, 3.0f, 0, 10, 0, 3.5f, kStone, inside);
  wall_y(m, 7.0f, 0, 10, 0, 3.5f, kStone, inside);
  const std::uint16_t west = doorway_wall(m, 0.0f, 3, 7, 3.5f, inside);
  const std::uint16_t east = doorway_wall(m, 10.0f, 3, 7, 3.5f, inside);
  return cell_struct(1, std::move(m), {west, east});
}

// Where the dungeon sits in its landblock.
constexpr float kOx = 60.0f, kOy = 80.0f, kOz = 0.0f;

StaticObject torch_at(float x, float y, float z) {
  StaticObject o;
  o.id = kSynthTorchSetup;
  o.frame.origin = v3(x, y, z);
  return o;
}

StaticObject crate_at(float x, float y, float z) {
  StaticObject o;
  o.id = kSynthCrateGfxObj;
  o.frame.origin = v3(x, y, z);
  return o;
}

EnvCell env_cell(int index, std::uint16_t cell_struct_index, Frame position,
                 std::vector<CellPortal> portals, StaticObject torch,
                 std::optional<StaticObject> extra = std::nullopt) {
  EnvCell c;
  c.id = kSynthDungeonCells[static_cast<std::size_t>(index)];
  c.cell_id = c.id;
  c.surfaces = {static_cast<std::uint16_t>(synth_surface(kSynthTexStone) & 0xFFFF),
                static_cast<std::uint16_t>(synth_surface(kSynthTexFloor) & 0xFFFF),
                static_cast<std::uint16_t>(synth_surface(kSynthTexCeiling) & 0xFFFF),
                static_cast<std::uint16_t>(kSynthSurfacePortal & 0xFFFF)};
  c.environment_id = static_cast<std::uint16_t>(kSynthDungeonEnvironment & 0xFFFF);
  c.cell_struct = cell_struct_index;
  c.position = position;
  c.portals = std::move(portals);
  for (std::uint32_t other : kSynthDungeonCells) {
    if (other != c.id) c.visible_cells.push_back(static_cast<std::uint16_t>(other & 0xFFFF));
  }
  c.static_objects = {torch};
  if (extra) c.static_objects.push_back(*extra);
  return c;
}

CellPortal portal_to(std::uint16_t polygon_id, int other_index, std::uint16_t other_portal) {
  CellPortal p;
  p.flags = kPortalExactMatch;  // the cell lies on the portal polygon's front side
  p.polygon_id = polygon_id;
  p.other_cell_id = static_cast<std::uint16_t>(
      kSynthDungeonCells[static_cast<std::size_t>(other_index)] & 0xFFFF);
  p.other_portal_id = other_portal;
  return p;
}

}  // namespace

void add_synthetic_dungeon(DatWriter& portal, DatWriter& cell,
                           const SyntheticAssetsOptions& options) {
  using synthetic::add_record;
  Environment env;
  env.id = kSynthDungeonEnvironment;
  env.cell_structs = {room(), corridor()};
  add_record(portal, env.id, encode_environment(env), options);
  const std::uint16_t room_portal = env.cell_structs[0].portals[0];
  const std::uint16_t west = env.cell_structs[1].portals[0], east = env.cell_structs[1].portals[1];

  Frame a, b, c;
  a.origin = v3(kOx, kOy, kOz);
  b.origin = v3(kOx + 10, kOy, kOz);
  c.origin = v3(kOx + 30, kOy + 10, kOz);
  c.orientation = Quaternion{0.0f, 0.0f, 0.0f, 1.0f};  // 180° about z: local x = 10 → world x = 20
  const EnvCell cells[] = {
      env_cell(0, 0, a, {portal_to(room_portal, 1, 0)}, torch_at(kOx + 1, kOy + 5, kOz + 1.2f)),
      env_cell(1, 1, b, {portal_to(west, 0, 0), portal_to(east, 2, 0)},
               torch_at(kOx + 15, kOy + 6.5f, kOz + 1.2f), crate_at(kOx + 13, kOy + 4.2f, kOz)),
      env_cell(2, 0, c, {portal_to(room_portal, 1, 1)}, torch_at(kOx + 29, kOy + 5, kOz + 1.2f)),
  };
  for (const EnvCell& e : cells) add_record(cell, e.id, encode_env_cell(e), options);

  LandBlockInfo info;
  info.id = kSynthDungeonLandBlockInfo;
  info.num_cells = static_cast<std::uint32_t>(std::size(cells));
  add_record(cell, info.id, encode_landblock_info(info), options);
  auto level = flat_terrain(TerrainArea{static_cast<int>(kSynthDungeonBlock >> 8),
                                        static_cast<int>(kSynthDungeonBlock & 0xFF), 1});
  Landblock block = level->front();  // a valid 1-block area cannot fail
  block.has_objects = 1;
  add_record(cell, block.id, encode_landblock(block), options);
}

}  // namespace aclight
