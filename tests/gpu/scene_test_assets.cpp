// square_assets: the GfxObj and Surface records through their encoders, in a DatWriter, opened
// from memory.
#include "gpu/scene_test_assets.hpp"

#include <stdexcept>

#include "aclight/asset_cache.hpp"
#include "aclight/bsp.hpp"
#include "aclight/dat.hpp"
#include "aclight/gfxobj.hpp"
#include "aclight/surface.hpp"

namespace aclight::test {

// `g` and a solid-colour kSquareSurface in a dat of their own, opened from memory.
static std::shared_ptr<const AssetCache> solid_mesh_assets(const GfxObj& g, std::uint32_t color,
                                                           float luminosity, float translucency) {
  Surface surf;
  surf.id = kSquareSurface;
  surf.type = kSurfaceBase1Solid;
  surf.color = color;
  surf.luminosity = luminosity;
  surf.translucency = translucency;
  surf.diffuse = 1.0f;
  DatWriter w;
  w.add(g.id, encode_gfxobj(g));
  w.add(kSquareSurface, encode_surface(surf));
  auto bytes = w.build();
  if (!bytes) throw std::runtime_error(bytes.error().message);
  auto dat = DatFile::open_memory(std::move(*bytes));
  if (!dat) throw std::runtime_error(dat.error().message);
  return std::make_shared<const AssetCache>(std::move(*dat), std::nullopt);
}

std::shared_ptr<const AssetCache> square_assets(const SquareSpec& s) {
  GfxObj g;
  g.id = kSquareGfxObj;
  g.surfaces = {kSquareSurface};
  const float h = s.half;
  // Counter-clockwise seen from below: (−,−), (−,+), (+,+), (+,−); reversed seen from above.
  const float xy[4][2] = {{-h, -h}, {-h, h}, {h, h}, {h, -h}};
  for (int i = 0; i < 4; ++i) {
    const int k = s.facing_down ? i : 3 - i;
    Vertex v;
    v.id = static_cast<std::uint16_t>(i);
    v.position = Vec3{xy[k][0], xy[k][1], s.z};
    v.normal = s.normal;
    v.uvs = {Uv{0.0f, 0.0f}};
    g.vertices.push_back(v);
  }
  Polygon p;
  p.stippling = 0;
  p.sides_type = kSidesSingle;
  p.pos_surface = 0;
  p.vertex_ids = {0, 1, 2, 3};
  p.pos_uv_indices = {0, 0, 0, 0};
  g.polygons = {p};
  // A one-node drawing BSP (BPOL) holding the polygon.
  BspNode node;
  node.tag = kBspBPOL;
  node.plane = polygon_plane(g.vertices, p);
  node.sphere = Sphere{Vec3{0.0f, 0.0f, s.z}, h * 1.5f};
  node.polygons = {0};
  g.drawing_bsp.nodes.push_back(node);
  return solid_mesh_assets(g, s.color, s.luminosity, s.translucency);
}

std::shared_ptr<const AssetCache> grid_assets(const GridSpec& s) {
  GfxObj g;
  g.id = kGridGfxObj;
  g.surfaces = {kSquareSurface};
  for (int j = 0; j < 5; ++j) {
    for (int i = 0; i < 5; ++i) {
      Vertex v;
      v.id = static_cast<std::uint16_t>(5 * j + i);
      v.position =
          Vec3{s.x0 + s.step * static_cast<float>(i), s.y0 + s.step * static_cast<float>(j), 0.0f};
      v.normal = s.normals[5 * j + i];
      v.uvs = {Uv{0.0f, 0.0f}};
      g.vertices.push_back(v);
    }
  }
  BspNode node;
  node.tag = kBspBPOL;
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) {
      Polygon p;
      p.id = static_cast<std::uint16_t>(g.polygons.size());
      p.sides_type = kSidesSingle;
      p.pos_surface = 0;
      const auto at = [](int a, int b) { return static_cast<std::uint16_t>(5 * b + a); };
      p.vertex_ids = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
      p.pos_uv_indices = {0, 0, 0, 0};
      node.polygons.push_back(p.id);
      g.polygons.push_back(p);
    }
  }
  node.plane = polygon_plane(g.vertices, g.polygons[0]);
  node.sphere = Sphere{Vec3{s.x0 + 2.0f * s.step, s.y0 + 2.0f * s.step, 0.0f}, 4.0f * s.step};
  g.drawing_bsp.nodes.push_back(node);
  return solid_mesh_assets(g, s.color, s.luminosity, 0.0f);
}

}  // namespace aclight::test
