// CVertexArray / CSWVertex (CVertexArray::UnPack, CSWVertex::UnPack; docs/assets.md "Shared
// structures"): vertex_type 1 is the only type that holds vertices, each with its UV sets.
#include <string>

#include "assets/asset_bytes.hpp"
#include "assets/geometry_codec.hpp"

namespace aclight::detail {

void read_vertex_array(ByteReader& r, std::vector<Vertex>& out) {
  const std::size_t type_at = r.offset();
  const std::int32_t type = r.i32("vertex_array.vertex_type");
  if (r.failed()) return;
  if (type != 1) {
    // Retail reads no vertices for any other type and ACE rejects them: nothing after it could
    // be parsed.
    r.fail(ErrorCode::kBadValue, "vertex_type" + at_offset(type_at) + " is " +
                                     std::to_string(type) + " (only 1, CSWVertex, is known)");
    return;
  }
  const std::uint32_t n = r.count("vertex_array.vertices", kMinVertexSize);
  out.resize(n);
  for (Vertex& v : out) {
    v.id = r.u16("vertex.vert_id");
    const std::size_t uv_at = r.offset();
    const std::uint16_t num_uvs = r.u16("vertex.num_uvs");
    v.position = read_vec3(r, "vertex.position");
    v.normal = read_vec3(r, "vertex.normal");
    bounded_count(r, num_uvs, 8, uv_at, "vertex.uvs");
    if (r.failed()) return;
    v.uvs.resize(num_uvs);
    for (Uv& uv : v.uvs) {
      uv.u = r.f32("vertex.uv");
      uv.v = r.f32("vertex.uv");
    }
  }
}

void write_vertex_array(ByteWriter& w, const std::vector<Vertex>& vertices) {
  ACLIGHT_CHECK(vertices.size() <= 0xFFFFFFFFu, "too many vertices");
  w.i32(1);
  w.u32(static_cast<std::uint32_t>(vertices.size()));
  for (const Vertex& v : vertices) {
    ACLIGHT_CHECK(v.uvs.size() <= 0xFFFFu, "a vertex holds at most 65535 UV sets");
    w.u16(v.id);
    w.u16(static_cast<std::uint16_t>(v.uvs.size()));
    write_vec3(w, v.position);
    write_vec3(w, v.normal);
    for (const Uv& uv : v.uvs) {
      w.f32(uv.u);
      w.f32(uv.v);
    }
  }
}

}  // namespace aclight::detail
