// Private helpers of the synthetic asset generator (aclight/synthetic_assets.hpp): small vector
// maths, a mesh builder that orients every polygon for retail's counter-clockwise front faces
// (docs/assets.md "Polygons and triangles"), trees for it, and the record sink.
#pragma once

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "aclight/bsp.hpp"
#include "aclight/dat.hpp"
#include "aclight/gfxobj.hpp"
#include "aclight/polygon.hpp"
#include "aclight/synthetic_assets.hpp"

namespace aclight::synthetic {

inline Vec3 v3(float x, float y, float z) {
  return Vec3{x, y, z};
}
inline Vec3 add(Vec3 a, Vec3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline Vec3 sub(Vec3 a, Vec3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Vec3 scale(Vec3 a, float s) {
  return {a.x * s, a.y * s, a.z * s};
}
inline float dot(Vec3 a, Vec3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline Vec3 normalized(Vec3 a) {
  const float l = std::sqrt(dot(a, a));
  return l > 0.0f ? scale(a, 1.0f / l) : a;
}

// Which way a polygon's front (counter-clockwise) side looks.
enum class Facing : std::uint8_t { kToward, kAway };

// Vertices with one UV set each, and polygons whose vertex ids are reordered (keeping corner 0)
// when needed so that the front side faces toward or away from a reference point.
struct MeshBuilder {
  std::vector<Vertex> vertices;
  std::vector<Polygon> polygons;

  std::uint16_t vertex(Vec3 position, Vec3 normal, Uv uv);
  // Returns the polygon's index.
  std::uint16_t polygon(std::vector<std::uint16_t> ids, std::int16_t surface, Vec3 reference,
                        Facing facing, std::int32_t sides_type = kSidesSingle,
                        std::uint8_t stippling = 0);
  // A quad of four new vertices a, b, c, d (in order round the quad) with UVs (0,0), (u,0),
  // (u,v), (0,v), normal `normal` at every corner.
  std::uint16_t quad(Vec3 a, Vec3 b, Vec3 c, Vec3 d, Vec3 normal, float u, float v,
                     std::int16_t surface, Vec3 reference, Facing facing,
                     std::int32_t sides_type = kSidesSingle, std::uint8_t stippling = 0);
};

// The smallest sphere round the points' bounding box centre that holds them all.
Sphere bounding_sphere(const std::vector<Vertex>& vertices);

// A drawing tree of one BPOL node holding every polygon: plane of polygon 0, the mesh's
// bounding sphere (docs/assets.md "BSP trees").
BspTree single_node_drawing_tree(const std::vector<Vertex>& vertices,
                                 const std::vector<Polygon>& polygons);

// A drawing-only GfxObj of the mesh; sort_center is the bounding sphere's centre.
GfxObj make_gfxobj(std::uint32_t id, std::vector<std::uint32_t> surfaces, const MeshBuilder& mesh);

inline void add_record(DatWriter& writer, std::uint32_t id, std::vector<std::uint8_t> bytes,
                       const SyntheticAssetsOptions& options) {
  writer.add(id, std::move(bytes), options.compress);
}

}  // namespace aclight::synthetic
