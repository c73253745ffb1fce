// Mesh building for the synthetic assets (asset_builder.hpp).
#include "synthetic/asset_builder.hpp"

#include <algorithm>
#include <utility>

#include "common/check.hpp"

namespace aclight::synthetic {

std::uint16_t MeshBuilder::vertex(Vec3 position, Vec3 normal, Uv uv) {
  ACLIGHT_CHECK(vertices.size() < 0xFFFF, "too many vertices");
  Vertex v;
  v.id = static_cast<std::uint16_t>(vertices.size());
  v.position = position;
  v.normal = normal;
  v.uvs = {uv};
  vertices.push_back(std::move(v));
  return static_cast<std::uint16_t>(vertices.size() - 1);
}

std::uint16_t MeshBuilder::polygon(std::vector<std::uint16_t> ids, std::int16_t surface,
                                   Vec3 reference, Facing facing, std::int32_t sides_type,
                                   std::uint8_t stippling) {
  ACLIGHT_CHECK(ids.size() >= 3 && ids.size() <= 255 && polygons.size() < 0xFFFF, "bad polygon");
  Polygon p;
  p.id = static_cast<std::uint16_t>(polygons.size());
  p.stippling = stippling;
  p.sides_type = sides_type;
  p.pos_surface = surface;
  p.neg_surface = sides_type == kSidesBoth ? surface : std::int16_t{-1};
  p.vertex_ids = std::move(ids);
  // CPolygon::make_plane's normal is the counter-clockwise side: flip the corner order (keeping
  // corner 0) when it looks the wrong way.
  const Plane plane = polygon_plane(vertices, p);
  const Vec3 to_ref = sub(reference, vertices[p.vertex_ids[0]].position);
  const bool toward = dot(plane.n, to_ref) > 0.0f;
  if (toward != (facing == Facing::kToward)) {
    std::reverse(p.vertex_ids.begin() + 1, p.vertex_ids.end());
  }
  if (p.has_pos_uvs()) p.pos_uv_indices.assign(p.vertex_ids.size(), 0);
  if (p.has_neg_uvs()) p.neg_uv_indices.assign(p.vertex_ids.size(), 0);
  polygons.push_back(std::move(p));
  return static_cast<std::uint16_t>(polygons.size() - 1);
}

std::uint16_t MeshBuilder::quad(Vec3 a, Vec3 b, Vec3 c, Vec3 d, Vec3 normal, float u, float v,
                                std::int16_t surface, Vec3 reference, Facing facing,
                                std::int32_t sides_type, std::uint8_t stippling) {
  const std::uint16_t i0 = vertex(a, normal, Uv{0.0f, 0.0f});
  const std::uint16_t i1 = vertex(b, normal, Uv{u, 0.0f});
  const std::uint16_t i2 = vertex(c, normal, Uv{u, v});
  const std::uint16_t i3 = vertex(d, normal, Uv{0.0f, v});
  return polygon({i0, i1, i2, i3}, surface, reference, facing, sides_type, stippling);
}

Sphere bounding_sphere(const std::vector<Vertex>& vertices) {
  Sphere s;
  if (vertices.empty()) return s;
  Vec3 lo = vertices[0].position, hi = lo;
  for (const Vertex& v : vertices) {
    lo = {std::min(lo.x, v.position.x), std::min(lo.y, v.position.y), std::min(lo.z, v.position.z)};
    hi = {std::max(hi.x, v.position.x), std::max(hi.y, v.position.y), std::max(hi.z, v.position.z)};
  }
  s.center = scale(add(lo, hi), 0.5f);
  for (const Vertex& v : vertices) {
    const Vec3 d = sub(v.position, s.center);
    s.radius = std::max(s.radius, std::sqrt(dot(d, d)));
  }
  return s;
}

BspTree single_node_drawing_tree(const std::vector<Vertex>& vertices,
                                 const std::vector<Polygon>& polygons) {
  BspTree tree;
  BspNode node;
  node.tag = kBspBPOL;
  if (!polygons.empty()) node.plane = polygon_plane(vertices, polygons[0]);
  node.sphere = bounding_sphere(vertices);
  for (const Polygon& p : polygons) node.polygons.push_back(p.id);
  tree.nodes.push_back(std::move(node));
  return tree;
}

GfxObj make_gfxobj(std::uint32_t id, std::vector<std::uint32_t> surfaces, const MeshBuilder& mesh) {
  GfxObj g;
  g.id = id;
  g.surfaces = std::move(surfaces);
  g.vertices = mesh.vertices;
  g.polygons = mesh.polygons;
  g.drawing_bsp = single_node_drawing_tree(g.vertices, g.polygons);
  g.sort_center = g.drawing_bsp.nodes[0].sphere.center;
  return g;
}

}  // namespace aclight::synthetic
