// A hand-built portal dat and cell dat for the interior-cell tests (docs/interior.md "Cells from
// the dats"), every number chosen so the bake can be worked out by hand:
//
// - cell 0x12340100 at landblock (20, 30, 5), turned 90° about z (local (x, y) → landblock
//   (20 − y, 30 + x)); its cell struct is a 10 × 10 floor at z = 0 (vertices 0..3: (0,0), (10,0),
//   (10,10), (0,10), normal +z, textured surface 0) and a wall in the plane x = 10 (vertices
//   4..7, normal −x, the untextured surface 1, the portal polygon);
// - its static object: Setup 0x02000001 at landblock (20, 30, 6.5), whose one point light sits
//   0.5 above the object's origin: cell-local (0, 0, 2), 2 above vertex 0. Colour 0xFFFF994C
//   (1, 0.6, 76/255), intensity 1, falloff 5;
// - cell 0x12340101, same cell struct, at landblock (40, 30, 5) unturned, holding the same Setup
//   at landblock (20, 40, 6.5): cell-0-local (10, 0, 2), 2 above vertex 1. Cell 0 lists it as
//   visible and the two are joined by their wall portals;
// - the texture 0x06000001, 4 × 4 A8R8G8B8 of one colour (255, 128, 255).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "aclight/dat.hpp"
#include "aclight/env_cell.hpp"
#include "aclight/environment.hpp"
#include "aclight/setup.hpp"
#include "aclight/surface.hpp"
#include "aclight/texture.hpp"

namespace aclight::test {

inline constexpr std::uint32_t kHandCell0 = 0x12340100u, kHandCell1 = 0x12340101u;
inline constexpr std::uint32_t kHandSetup = 0x02000001u;
inline constexpr std::uint32_t kHandTexturedSurface = 0x08000001u;
inline constexpr std::uint32_t kHandSolidSurface = 0x08000002u;
inline constexpr std::uint32_t kHandEnvironment = 0x0D000001u;
inline constexpr std::uint8_t kHandTexel[3] = {255, 128, 255};  // R, G, B

inline Vertex hand_vertex(std::uint16_t id, Vec3 p, Vec3 n, Uv uv) {
  Vertex v;
  v.id = id;
  v.position = p;
  v.normal = n;
  v.uvs = {uv};
  return v;
}

inline Polygon hand_quad(std::uint16_t id, std::uint16_t first, std::int16_t surface) {
  Polygon p;
  p.id = id;
  p.stippling = 0;
  p.sides_type = kSidesSingle;
  p.pos_surface = surface;
  p.vertex_ids = {first, static_cast<std::uint16_t>(first + 1),
                  static_cast<std::uint16_t>(first + 2), static_cast<std::uint16_t>(first + 3)};
  p.pos_uv_indices = {0, 0, 0, 0};
  return p;
}

inline EnvCell hand_cell(std::uint32_t id, Frame position, std::uint32_t other, Frame object) {
  EnvCell c;
  c.id = id;
  c.cell_id = id;
  c.surfaces = {static_cast<std::uint16_t>(kHandTexturedSurface & 0xFFFF),
                static_cast<std::uint16_t>(kHandSolidSurface & 0xFFFF)};
  c.environment_id = static_cast<std::uint16_t>(kHandEnvironment & 0xFFFF);
  c.cell_struct = 0;
  c.position = position;
  CellPortal p;
  p.flags = kPortalExactMatch;
  p.polygon_id = 1;
  p.other_cell_id = static_cast<std::uint16_t>(other & 0xFFFF);
  p.other_portal_id = 0;
  c.portals = {p};
  c.visible_cells = {static_cast<std::uint16_t>(other & 0xFFFF)};
  c.static_objects = {StaticObject{kHandSetup, object}};
  return c;
}

// Writes DIR/portal.dat and DIR/cell.dat.
inline void write_hand_built_cells(const std::string& dir) {
  DatWriter portal, cell;
  RenderSurface rs;
  rs.id = 0x06000001u;
  rs.data_category = 4;
  rs.width = rs.height = 4;
  rs.format = PixelFormat::kA8R8G8B8;
  for (int i = 0; i < 16; ++i) {  // B, G, R, A in memory
    rs.data.insert(rs.data.end(), {kHandTexel[2], kHandTexel[1], kHandTexel[0], 255});
  }
  portal.add(rs.id, encode_render_surface(rs));
  SurfaceTexture st;
  st.id = 0x05000001u;
  st.levels = {rs.id};
  portal.add(st.id, encode_surface_texture(st));
  Surface textured;
  textured.type = kSurfaceBase1Image;
  textured.texture_id = st.id;
  textured.diffuse = 1.0f;
  portal.add(kHandTexturedSurface, encode_surface(textured));
  Surface solid;
  solid.type = kSurfaceBase1Solid;
  solid.color = 0xFF00FF00u;
  solid.diffuse = 1.0f;
  portal.add(kHandSolidSurface, encode_surface(solid));

  CellStruct cs;
  cs.id = 0;
  const Vec3 up{0, 0, 1}, west{-1, 0, 0};
  cs.vertices = {
      hand_vertex(0, {0, 0, 0}, up, {0, 0}),     hand_vertex(1, {10, 0, 0}, up, {1, 0}),
      hand_vertex(2, {10, 10, 0}, up, {1, 1}),   hand_vertex(3, {0, 10, 0}, up, {0, 1}),
      hand_vertex(4, {10, 0, 0}, west, {0, 0}),  hand_vertex(5, {10, 0, 4}, west, {1, 0}),
      hand_vertex(6, {10, 10, 4}, west, {1, 1}), hand_vertex(7, {10, 10, 0}, west, {0, 1})};
  // Counter-clockwise seen from inside (from +z for the floor, from −x for the wall).
  cs.polygons = {hand_quad(0, 0, 0), hand_quad(1, 4, 1)};
  cs.portals = {1};
  cs.cell_bsp.nodes = {BspNode{}};
  BspNode leaf;
  leaf.sphere = Sphere{{5, 5, 2}, 8};
  cs.physics_bsp.nodes = {leaf};
  Environment env;
  env.id = kHandEnvironment;
  env.cell_structs = {cs};
  portal.add(env.id, encode_environment(env));

  Setup setup;
  setup.id = kHandSetup;
  LightInfo light;
  light.key = 0;  // a point light
  light.offset.origin = Vec3{0, 0, 0.5f};
  light.color = 0xFFFF994Cu;
  light.intensity = 1.0f;
  light.falloff = 5.0f;
  setup.lights = {light};
  portal.add(setup.id, encode_setup(setup));

  const float h = static_cast<float>(std::sqrt(0.5));  // cos 45° = sin 45°
  Frame p0;
  p0.origin = Vec3{20, 30, 5};
  p0.orientation = Quaternion{h, 0, 0, h};
  Frame p1;
  p1.origin = Vec3{40, 30, 5};
  Frame o0, o1;
  o0.origin = Vec3{20, 30, 6.5f};
  o1.origin = Vec3{20, 40, 6.5f};
  cell.add(kHandCell0, encode_env_cell(hand_cell(kHandCell0, p0, kHandCell1, o0)));
  cell.add(kHandCell1, encode_env_cell(hand_cell(kHandCell1, p1, kHandCell0, o1)));
  ASSERT_TRUE(portal.write(dir + "/portal.dat").ok());
  ASSERT_TRUE(cell.write(dir + "/cell.dat").ok());
}

}  // namespace aclight::test
