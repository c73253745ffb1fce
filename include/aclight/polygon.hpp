// Vertices and polygons shared by GfxObj and CellStruct (CVertexArray / CSWVertex, CPolygon), and
// how retail turns them into triangles for drawing (D3DPolyRender::ConstructMesh): fan order,
// sides types, UV index rules, counter-clockwise front faces in AC coordinates. docs/assets.md
// "Polygons and triangles" has the rules and the switch.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "aclight/asset_geometry.hpp"
#include "aclight/export.hpp"
#include "aclight/types.hpp"

namespace aclight {

// CSWVertex. `id` is the stored vert_id: retail ignores it and resolves polygon vertex ids as
// positions in the vertex list, so writers set it to that position (0, 1, 2, ...).
struct Vertex {
  std::uint16_t id = 0;
  Vec3 position;  // object- or cell-local
  Vec3 normal;    // per-vertex lighting normal, not necessarily unit length
  std::vector<Uv> uvs;
  friend bool operator==(const Vertex&, const Vertex&) = default;
};

// Stippling bits (retail StipplingType).
inline constexpr std::uint8_t kStipplingPositive = 0x01;
inline constexpr std::uint8_t kStipplingNegative = 0x02;
inline constexpr std::uint8_t kStipplingNoPosUvs = 0x04;  // pos_uv_indices absent
inline constexpr std::uint8_t kStipplingNoNegUvs = 0x08;  // neg_uv_indices absent

// sides_type values (retail only ever tests 1 and 2; anything else behaves like 0).
inline constexpr std::int32_t kSidesSingle = 0;  // front face only
inline constexpr std::int32_t kSidesSame = 1;    // back face with the front's surface and UVs
inline constexpr std::int32_t kSidesBoth = 2;    // back face with neg_surface and neg UVs

// CPolygon. `id` is the stored poly_id (retail uses the position in the list; writers set it so).
// pos_surface/neg_surface index the owner's surface list (GfxObj::surfaces, EnvCell::surfaces);
// -1 is none. The UV index arrays are present in the file exactly when has_pos_uvs() /
// has_neg_uvs() say so, and then hold one index per vertex; otherwise they are empty.
struct Polygon {
  std::uint16_t id = 0;
  std::uint8_t stippling = 0;
  std::int32_t sides_type = kSidesSingle;
  std::int16_t pos_surface = 0;
  std::int16_t neg_surface = -1;  // kept as stored even for sides_type 1, which ignores it
  std::vector<std::uint16_t> vertex_ids;
  std::vector<std::uint8_t> pos_uv_indices;
  std::vector<std::uint8_t> neg_uv_indices;

  bool has_pos_uvs() const { return (stippling & kStipplingNoPosUvs) == 0; }
  bool has_neg_uvs() const {
    return sides_type == kSidesBoth && (stippling & kStipplingNoNegUvs) == 0;
  }
  friend bool operator==(const Polygon&, const Polygon&) = default;
};

// CPolygon::make_plane: the normal is the normalised sum over the fan of
// (v_i − v_0) × (v_{i+1} − v_0) (so the corners run counter-clockwise seen from the positive
// side) and d = −(mean of normal·v_i). A polygon with fewer than 3 corners, a vertex id out of
// range or a zero-area fan gives the zero plane.
ACLIGHT_API Plane polygon_plane(std::span<const Vertex> vertices, const Polygon& polygon);

struct TriangulateOptions {
  // sides_type 2 back faces. The decompiled ConstructMesh emits them without reversing the
  // corners; reversing (corners 0, t+2, t+1, as sides_type 1 does) is the geometrically sensible
  // reading and the default. false reproduces the decompile literally (docs/assets.md).
  bool reverse_both_sides_back_face = true;
};

// The triangles drawn with one surface: three consecutive entries of positions/normals/uvs per
// triangle, front faces counter-clockwise seen from the viewer in AC's right-handed coordinates
// (cull clockwise ones in an OpenGL-style renderer working in AC coordinates).
struct SurfaceTriangles {
  std::int32_t surface_index = 0;  // into the owner's surface list
  // Texture addressing: WRAP when some polygon using this surface as its pos_surface has a
  // non-zero stippling byte, otherwise CLAMP (ConstructMesh's per-surface flag).
  bool wrap = false;
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;  // the vertex normal, negated on back faces
  std::vector<Uv> uvs;
  std::size_t triangle_count() const { return positions.size() / 3; }
  friend bool operator==(const SurfaceTriangles&, const SurfaceTriangles&) = default;
};

struct TriangleMesh {
  std::vector<SurfaceTriangles> subsets;  // ascending surface_index, only surfaces with triangles
  // Faces not drawn because their surface index is -1 or not below num_surfaces, or a vertex id
  // is out of range (decoded records never have the latter).
  std::size_t skipped_faces = 0;
  friend bool operator==(const TriangleMesh&, const TriangleMesh&) = default;
};

// Fan-triangulates every polygon (triangle t uses corners 0, t+1, t+2):
// - the front face uses pos_surface and the pos UV indices;
// - sides_type 1 adds a back face with the same surface and UVs, corners (0, t+2, t+1) and
//   negated normals; sides_type 2 adds one with neg_surface and the neg UV indices (corner order
//   per TriangulateOptions); other sides types have no back face;
// - an absent UV index array means UV set 0 at every corner; an index past the vertex's UV sets
//   gives UV (0, 0) (D3DPolyRender::copyVert).
ACLIGHT_API TriangleMesh triangulate(std::span<const Vertex> vertices,
                                     std::span<const Polygon> polygons, std::size_t num_surfaces,
                                     const TriangulateOptions& options = {});

}  // namespace aclight
