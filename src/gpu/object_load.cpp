// ObjectRenderer::load: a GfxObj triangulated as ConstructMesh builds it (fan triangles per
// surface, the sides rules, the WRAP/CLAMP flag) and its Surfaces loaded and uploaded as textures
// (docs/gpu.md "Objects").
#include <cstdio>

#include "aclight/asset_cache.hpp"
#include "aclight/polygon.hpp"
#include "gpu/object_detail.hpp"

namespace aclight {

using object_detail::GpuMesh;
using object_detail::GpuSubset;

GLuint ObjectRenderer::Impl::texture_of(std::uint32_t surface_id, const LoadedSurface& s) {
  if (auto it = textures.find(surface_id); it != textures.end()) return it->second.first;
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  const RgbaImage& img = s.image;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img.width, img.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               img.rgba.data());
  // Linear min, mag and mip filters (ConstructMesh); a 1 × 1 swatch needs no mips.
  const bool mips = img.width > 1 || img.height > 1;
  if (mips) glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, mips ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  textures[surface_id] = {t, mips};
  return t;
}

Status ObjectRenderer::load(const AssetCache& assets, std::uint32_t gfx_id) {
  Impl& s = *impl_;
  if (s.meshes.count(gfx_id) != 0) return {};
  ACLIGHT_TRY_ASSIGN(const AssetPtr<GfxObj> obj, assets.gfxobj(gfx_id));
  const TriangleMesh mesh = triangulate(*obj);
  struct V {
    float p[3], n[3], uv[2];
  };
  std::vector<V> verts;
  GpuMesh g;
  double cx = 0, cy = 0, cz = 0;
  for (const SurfaceTriangles& sub : mesh.subsets) {
    const std::uint32_t surface_id = obj->surfaces[static_cast<std::size_t>(sub.surface_index)];
    auto loaded = assets.surface(surface_id);
    if (!loaded) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "GfxObj 0x%08X surface 0x%08X: ", gfx_id, surface_id);
      return Error{loaded.error().code, buf + loaded.error().message};
    }
    GpuSubset gs;
    gs.first = static_cast<GLint>(verts.size());
    gs.count = static_cast<GLsizei>(sub.positions.size());
    gs.wrap = sub.wrap;
    gs.surface = *loaded;
    gs.texture = s.texture_of(surface_id, **loaded);
    for (std::size_t i = 0; i < sub.positions.size(); ++i) {
      const Vec3 p = sub.positions[i], n = sub.normals[i];
      const Uv uv = i < sub.uvs.size() ? sub.uvs[i] : Uv{};
      verts.push_back(V{{p.x, p.y, p.z}, {n.x, n.y, n.z}, {uv.u, uv.v}});
      cx += p.x;
      cy += p.y;
      cz += p.z;
    }
    g.triangles += sub.triangle_count();
    g.subsets.push_back(gs);
  }
  if (!verts.empty()) {
    const double k = 1.0 / static_cast<double>(verts.size());
    g.center =
        Vec3{static_cast<float>(cx * k), static_cast<float>(cy * k), static_cast<float>(cz * k)};
  }
  glGenVertexArrays(1, &g.vao);
  glBindVertexArray(g.vao);
  glGenBuffers(1, &g.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(verts.size() * sizeof(V)), verts.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(V), reinterpret_cast<void*>(0));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(V),
                        reinterpret_cast<void*>(offsetof(V, n)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, sizeof(V),
                        reinterpret_cast<void*>(offsetof(V, uv)));
  glBindVertexArray(0);
  s.meshes[gfx_id] = g;
  if (glGetError() != GL_NO_ERROR) return Error{ErrorCode::kGl, "uploading an object mesh failed"};
  return {};
}

}  // namespace aclight
