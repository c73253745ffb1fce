// Polygons to per-surface triangle lists, as retail builds a GfxObj's or EnvCell's mesh
// (D3DPolyRender::ConstructMesh, copyVert; docs/assets.md "Polygons and triangles").
#include <algorithm>

#include "aclight/environment.hpp"
#include "aclight/gfxobj.hpp"
#include "aclight/polygon.hpp"

namespace aclight {

namespace {

bool valid_surface(std::int32_t s, std::size_t num_surfaces) {
  return s >= 0 && static_cast<std::size_t>(s) < num_surfaces;
}

// copyVert: an absent index array means UV set 0; an index past the vertex's sets is (0, 0).
Uv corner_uv(const Vertex& v, const std::vector<std::uint8_t>& indices, std::size_t corner) {
  const std::size_t set = corner < indices.size() ? indices[corner] : 0;
  return set < v.uvs.size() ? v.uvs[set] : Uv{};
}

void emit_face(std::span<const Vertex> vertices, const Polygon& p,
               const std::vector<std::uint8_t>& uv_indices, bool back, bool reversed,
               SurfaceTriangles& out) {
  const std::size_t n = p.vertex_ids.size();
  const float sign = back ? -1.0f : 1.0f;
  for (std::size_t t = 0; t + 2 < n; ++t) {
    // Fan: corners (0, t+1, t+2), or (0, t+2, t+1) for a reversed face.
    const std::size_t corners[3] = {0, reversed ? t + 2 : t + 1, reversed ? t + 1 : t + 2};
    for (std::size_t c : corners) {
      const Vertex& v = vertices[p.vertex_ids[c]];
      out.positions.push_back(v.position);
      out.normals.push_back(Vec3{sign * v.normal.x, sign * v.normal.y, sign * v.normal.z});
      out.uvs.push_back(corner_uv(v, uv_indices, c));
    }
  }
}

}  // namespace

TriangleMesh triangulate(std::span<const Vertex> vertices, std::span<const Polygon> polygons,
                         std::size_t num_surfaces, const TriangulateOptions& options) {
  // Surface indices are i16 in the file, so at most 32768 subsets whatever num_surfaces says.
  const std::size_t slots = std::min<std::size_t>(num_surfaces, 32768);
  std::vector<SurfaceTriangles> by_surface(slots);
  std::vector<bool> used(slots, false);
  TriangleMesh mesh;
  // Corner counts per surface first, so each subset's arrays are allocated once.
  std::vector<std::size_t> corners(slots, 0);
  auto count = [&](std::int32_t surface, std::size_t n) {
    if (valid_surface(surface, num_surfaces)) corners[static_cast<std::size_t>(surface)] += n;
  };
  for (const Polygon& p : polygons) {
    if (p.vertex_ids.size() < 3) continue;
    const std::size_t n = 3 * (p.vertex_ids.size() - 2);
    count(p.pos_surface, p.sides_type == kSidesSame ? 2 * n : n);
    if (p.sides_type == kSidesBoth) count(p.neg_surface, n);
  }
  for (std::size_t s = 0; s < slots; ++s) {
    by_surface[s].positions.reserve(corners[s]);
    by_surface[s].normals.reserve(corners[s]);
    by_surface[s].uvs.reserve(corners[s]);
  }
  for (const Polygon& p : polygons) {
    bool vertices_ok = true;
    for (std::uint16_t id : p.vertex_ids) vertices_ok = vertices_ok && id < vertices.size();
    if (valid_surface(p.pos_surface, num_surfaces) && p.stippling != 0)
      by_surface[static_cast<std::size_t>(p.pos_surface)].wrap = true;
    if (p.vertex_ids.size() < 3) continue;
    auto face = [&](std::int32_t surface, const std::vector<std::uint8_t>& uvs, bool back,
                    bool reversed) {
      if (!vertices_ok || !valid_surface(surface, num_surfaces)) {
        ++mesh.skipped_faces;
        return;
      }
      const auto s = static_cast<std::size_t>(surface);
      used[s] = true;
      emit_face(vertices, p, uvs, back, reversed, by_surface[s]);
    };
    face(p.pos_surface, p.pos_uv_indices, false, false);
    if (p.sides_type == kSidesSame) {
      // Retail copies pos_surface and the pos UV indices to the negative side at load.
      face(p.pos_surface, p.pos_uv_indices, true, true);
    } else if (p.sides_type == kSidesBoth) {
      face(p.neg_surface, p.neg_uv_indices, true, options.reverse_both_sides_back_face);
    }
  }
  for (std::size_t s = 0; s < slots; ++s) {
    if (!used[s]) continue;
    by_surface[s].surface_index = static_cast<std::int32_t>(s);
    mesh.subsets.push_back(std::move(by_surface[s]));
  }
  return mesh;
}

TriangleMesh triangulate(const GfxObj& gfxobj, const TriangulateOptions& options) {
  return triangulate(gfxobj.vertices, gfxobj.polygons, gfxobj.surfaces.size(), options);
}

TriangleMesh triangulate(const CellStruct& cell_struct, std::size_t num_surfaces,
                         const TriangulateOptions& options) {
  return triangulate(cell_struct.vertices, cell_struct.polygons, num_surfaces, options);
}

}  // namespace aclight
