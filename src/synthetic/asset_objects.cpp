// The synthetic objects (aclight/synthetic_assets.hpp, docs/assets.md "Synthetic assets"): a tree
// (trunk with a two-level LOD list, and a crown of crossed double-sided quads), a house (walls,
// gable roof, door) and a torch whose Setup carries a point light. Units are metres, z up, each
// object standing on its origin.
#include <cmath>
#include <numbers>

#include "aclight/setup.hpp"
#include "synthetic/asset_builder.hpp"

namespace aclight {

namespace {

using synthetic::Facing;
using synthetic::MeshBuilder;
using synthetic::normalized;
using synthetic::v3;

// An open prism round the z axis: `sides` wall quads of radius r from z0 to z1, facing out,
// u = 0 … 1 round it, v = 0 … v_tiles up it (wrapped: stippling 1).
void prism(MeshBuilder& m, int sides, float r, float z0, float z1, float v_tiles,
           std::int16_t surface) {
  for (int s = 0; s < sides; ++s) {
    const double a0 = 2 * std::numbers::pi * s / sides, a1 = 2 * std::numbers::pi * (s + 1) / sides;
    const Vec3 p0 =
        v3(static_cast<float>(r * std::cos(a0)), static_cast<float>(r * std::sin(a0)), 0);
    const Vec3 p1 =
        v3(static_cast<float>(r * std::cos(a1)), static_cast<float>(r * std::sin(a1)), 0);
    const float u0 = static_cast<float>(s) / sides, u1 = static_cast<float>(s + 1) / sides;
    const std::uint16_t i0 = m.vertex(v3(p0.x, p0.y, z1), normalized(p0), Uv{u0, 0});
    const std::uint16_t i1 = m.vertex(v3(p1.x, p1.y, z1), normalized(p1), Uv{u1, 0});
    const std::uint16_t i2 = m.vertex(v3(p1.x, p1.y, z0), normalized(p1), Uv{u1, v_tiles});
    const std::uint16_t i3 = m.vertex(v3(p0.x, p0.y, z0), normalized(p0), Uv{u0, v_tiles});
    m.polygon({i0, i1, i2, i3}, surface, v3(0, 0, 0.5f * (z0 + z1)), Facing::kAway, kSidesSingle,
              kStipplingPositive);
  }
}

// Two crossed vertical quads (planes x = 0 and y = 0), w wide, from z0 to z1, drawn from both
// sides (sides_type 1), texture top row at the top.
void crossed_quads(MeshBuilder& m, float w, float z0, float z1, std::int16_t surface) {
  const float h = 0.5f * w;
  m.quad(v3(-h, 0, z1), v3(h, 0, z1), v3(h, 0, z0), v3(-h, 0, z0), v3(0, -1, 0), 1, 1, surface,
         v3(0, -1, 0), Facing::kToward, kSidesSame);
  m.quad(v3(0, h, z1), v3(0, -h, z1), v3(0, -h, z0), v3(0, h, z0), v3(-1, 0, 0), 1, 1, surface,
         v3(-1, 0, 0), Facing::kToward, kSidesSame);
}

Setup one_placement_setup(std::uint32_t id, std::vector<std::uint32_t> parts, float height,
                          float radius) {
  Setup s;
  s.id = id;
  s.parts = std::move(parts);
  PlacementFrame pf;
  pf.key = kPlacementDefault;
  pf.frame.frames.assign(s.parts.size(), Frame{});
  s.placement_frames = {pf};
  s.height = height;
  s.radius = radius;
  s.cylspheres = {CylSphere{Vec3{}, radius, height}};
  s.sorting_sphere = Sphere{v3(0, 0, 0.5f * height), std::hypot(radius, 0.5f * height)};
  s.selection_sphere = s.sorting_sphere;
  return s;
}

// House: x −4 … 4, y −3 … 3, walls 3 high, ridge along x at z 5 with 0.3 of eave, door on the
// south (−y) wall just outside it.
GfxObj house() {
  MeshBuilder m;
  const Vec3 inside = v3(0, 0, 1.5f);
  const std::int16_t wall = 0, roof = 1, door = 2;
  // Walls: u tiles every 4 m, v every 3 m (wrapped).
  m.quad(v3(-4, -3, 3), v3(4, -3, 3), v3(4, -3, 0), v3(-4, -3, 0), v3(0, -1, 0), 2, 1, wall, inside,
         Facing::kAway, kSidesSingle, kStipplingPositive);
  m.quad(v3(4, 3, 3), v3(-4, 3, 3), v3(-4, 3, 0), v3(4, 3, 0), v3(0, 1, 0), 2, 1, wall, inside,
         Facing::kAway, kSidesSingle, kStipplingPositive);
  m.quad(v3(4, -3, 3), v3(4, 3, 3), v3(4, 3, 0), v3(4, -3, 0), v3(1, 0, 0), 1.5f, 1, wall, inside,
         Facing::kAway, kSidesSingle, kStipplingPositive);
  m.quad(v3(-4, 3, 3), v3(-4, -3, 3), v3(-4, -3, 0), v3(-4, 3, 0), v3(-1, 0, 0), 1.5f, 1, wall,
         inside, Facing::kAway, kSidesSingle, kStipplingPositive);
  // Gables: triangles on the east and west walls.
  for (float x : {4.0f, -4.0f}) {
    const Vec3 n = v3(x > 0 ? 1.0f : -1.0f, 0, 0);
    const std::uint16_t a = m.vertex(v3(x, -3, 3), n, Uv{0, 0.67f});
    const std::uint16_t b = m.vertex(v3(x, 3, 3), n, Uv{1.5f, 0.67f});
    const std::uint16_t c = m.vertex(v3(x, 0, 5), n, Uv{0.75f, 0});
    m.polygon({a, b, c}, wall, inside, Facing::kAway, kSidesSingle, kStipplingPositive);
  }
  // Roof slopes, with eaves.
  const Vec3 north_n = normalized(v3(0, 2.0f, 3.0f)), south_n = normalized(v3(0, -2.0f, 3.0f));
  m.quad(v3(-4.3f, 0, 5), v3(4.3f, 0, 5), v3(4.3f, 3.3f, 2.8f), v3(-4.3f, 3.3f, 2.8f), north_n, 2,
         1, roof, inside, Facing::kAway, kSidesSingle, kStipplingPositive);
  m.quad(v3(4.3f, 0, 5), v3(-4.3f, 0, 5), v3(-4.3f, -3.3f, 2.8f), v3(4.3f, -3.3f, 2.8f), south_n, 2,
         1, roof, inside, Facing::kAway, kSidesSingle, kStipplingPositive);
  // Door, 1.2 × 2.2, 2 cm in front of the south wall.
  m.quad(v3(-0.6f, -3.02f, 2.2f), v3(0.6f, -3.02f, 2.2f), v3(0.6f, -3.02f, 0), v3(-0.6f, -3.02f, 0),
         v3(0, -1, 0), 1, 1, door, inside, Facing::kAway);
  GfxObj g = make_gfxobj(
      kSynthHouseGfxObj,
      {synth_surface(kSynthTexWall), synth_surface(kSynthTexRoof), synth_surface(kSynthTexDoor)},
      m);
  // Physics: the four walls and two roof slopes (not the gables or the door), untextured, in one
  // solid leaf, so the house also exercises a GfxObj's physics block.
  for (std::uint16_t i : {0, 1, 2, 3, 6, 7}) {
    Polygon p;
    p.id = static_cast<std::uint16_t>(g.physics_polygons.size());
    p.stippling = kStipplingNoPosUvs;
    p.pos_surface = -1;
    p.vertex_ids = g.polygons[i].vertex_ids;
    g.physics_polygons.push_back(std::move(p));
  }
  BspNode leaf;
  leaf.tag = kBspLeaf;
  leaf.solid = 1;
  leaf.sphere = synthetic::bounding_sphere(g.vertices);
  for (const Polygon& p : g.physics_polygons) leaf.polygons.push_back(p.id);
  g.physics_bsp.nodes = {leaf};
  return g;
}

GfxObj torch() {
  MeshBuilder m;
  prism(m, 4, 0.04f, 0.0f, 0.9f, 1.0f, 0);  // the handle, solid colour
  crossed_quads(m, 0.2f, 0.8f, 1.2f, 1);    // the flame
  return make_gfxobj(kSynthTorchGfxObj, {kSynthSurfaceTorchHandle, synth_surface(kSynthTexFlame)},
                     m);
}

// Crate: a 4-sided prism of radius 0.5 (a 0.71 m square turned 45°), 0.8 high, with a lid,
// painted with the wall texture: an object inside the dungeon for the hardware lights.
GfxObj crate() {
  MeshBuilder m;
  prism(m, 4, 0.5f, 0.0f, 0.8f, 1.0f, 0);
  m.quad(v3(0.5f, 0, 0.8f), v3(0, 0.5f, 0.8f), v3(-0.5f, 0, 0.8f), v3(0, -0.5f, 0.8f), v3(0, 0, 1),
         1, 1, 0, v3(0, 0, 2), Facing::kToward);
  return make_gfxobj(kSynthCrateGfxObj, {synth_surface(kSynthTexWall)}, m);
}

}  // namespace

void add_synthetic_objects(DatWriter& portal, const SyntheticAssetsOptions& options) {
  using synthetic::add_record;
  // Tree: a hexagonal trunk 4 m high whose LOD list falls back to a square one beyond 60 m.
  MeshBuilder trunk_mesh, trunk_low_mesh, crown_mesh;
  prism(trunk_mesh, 6, 0.35f, 0.0f, 4.0f, 2.0f, 0);
  prism(trunk_low_mesh, 4, 0.35f, 0.0f, 4.0f, 2.0f, 0);
  crossed_quads(crown_mesh, 5.0f, 2.5f, 7.5f, 0);
  GfxObj trunk = make_gfxobj(kSynthTreeTrunkGfxObj, {synth_surface(kSynthTexBark)}, trunk_mesh);
  trunk.degrade_id = kSynthTreeTrunkDegrade;
  const GfxObj trunk_low =
      make_gfxobj(kSynthTreeTrunkLowGfxObj, {synth_surface(kSynthTexBark)}, trunk_low_mesh);
  const GfxObj crown =
      make_gfxobj(kSynthTreeCrownGfxObj, {synth_surface(kSynthTexLeaves)}, crown_mesh);
  GfxObjDegradeInfo lod;
  lod.id = kSynthTreeTrunkDegrade;
  lod.degrades = {GfxObjDegrade{kSynthTreeTrunkGfxObj, 1, 0.0f, 0.0f, 60.0f},
                  GfxObjDegrade{kSynthTreeTrunkLowGfxObj, 1, 60.0f, 100.0f, 300.0f}};
  for (const GfxObj* g : {static_cast<const GfxObj*>(&trunk), &trunk_low, &crown})
    add_record(portal, g->id, encode_gfxobj(*g), options);
  add_record(portal, lod.id, encode_gfxobj_degrade(lod), options);
  add_record(portal, kSynthTreeSetup,
             encode_setup(one_placement_setup(
                 kSynthTreeSetup, {kSynthTreeTrunkGfxObj, kSynthTreeCrownGfxObj}, 7.5f, 2.5f)),
             options);

  const GfxObj h = house();
  add_record(portal, h.id, encode_gfxobj(h), options);
  add_record(portal, kSynthHouseSetup,
             encode_setup(one_placement_setup(kSynthHouseSetup, {kSynthHouseGfxObj}, 5.0f, 5.0f)),
             options);

  // Torch: a point light (type 0) 1.05 m up, warm orange, reaching 6 m.
  const GfxObj t = torch();
  add_record(portal, t.id, encode_gfxobj(t), options);
  Setup ts = one_placement_setup(kSynthTorchSetup, {kSynthTorchGfxObj}, 1.2f, 0.1f);
  LightInfo light;
  light.key = 0;
  light.offset.origin = v3(0, 0, 1.05f);
  light.color = 0xFFFFB050u;
  light.intensity = 1.5f;
  light.falloff = 6.0f;
  light.cone_angle = 0.0f;
  ts.lights = {light};
  add_record(portal, ts.id, encode_setup(ts), options);

  const GfxObj c = crate();
  add_record(portal, c.id, encode_gfxobj(c), options);
}

}  // namespace aclight
