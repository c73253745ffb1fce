// ObjectRenderer: GfxObj meshes and their surface textures uploaded once, drawn with the object
// program (shaders/object.vert, object.frag) in the device state retail sets per surface
// (D3DPolyRender::SetSurface) and per pass (GameSky::Draw for the sky; the alpha list after the
// opaque geometry otherwise). docs/gpu.md "Objects", "Sky pass".
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "aclight/gl_object_lighting.hpp"
#include "gpu/gl_internal.hpp"
#include "gpu/object_detail.hpp"

namespace aclight {

using object_detail::GpuMesh;
using object_detail::GpuSubset;

namespace {

// The projection with its far plane moved to far × k (GameSky::Draw's zfar × 4), for the
// perspective and orthographic matrices camera.cpp builds.
Mat4 far_scaled(const Mat4& proj, float k) {
  Mat4 p = proj;
  const double m10 = proj.m[10], m14 = proj.m[14];
  if (proj.m[11] == -1.0f) {
    const double n = m14 / (m10 - 1.0), f = m14 / (m10 + 1.0) * k;
    p.m[10] = static_cast<float>((f + n) / (n - f));
    p.m[14] = static_cast<float>(2.0 * f * n / (n - f));
  } else if (m10 != 0.0) {
    // m10 = −2/(f − n), m14 = −(f + n)/(f − n).
    const double span = -2.0 / m10, sum = -m14 * span;
    const double n = (sum - span) / 2.0, f = (sum + span) / 2.0 * k;
    p.m[10] = static_cast<float>(-2.0 / (f - n));
    p.m[14] = static_cast<float>(-(f + n) / (f - n));
  }
  return p;
}

// T · R · S of a frame and a mesh scale (world = origin + R·(scale ⊙ p)).
Mat4 model_matrix(const Frame& f, Vec3 s, float normal[9]) {
  const std::array<float, 9> r = rotation_matrix(f.orientation);
  Mat4 m = Mat4::identity();
  const float sc[3] = {s.x, s.y, s.z};
  for (int c = 0; c < 3; ++c) {
    for (int row = 0; row < 3; ++row) {
      m.m[4 * c + row] = r[3 * c + row] * sc[c];
      normal[3 * c + row] = r[3 * c + row];
    }
  }
  m.m[12] = f.origin.x;
  m.m[13] = f.origin.y;
  m.m[14] = f.origin.z;
  return m;
}

}  // namespace

ObjectRenderer::Impl::~Impl() {
  for (auto& [id, m] : meshes) {
    if (m.vbo != 0) glDeleteBuffers(1, &m.vbo);
    if (m.vao != 0) glDeleteVertexArrays(1, &m.vao);
  }
  for (auto& [id, t] : textures) glDeleteTextures(1, &t.first);
  if (ubo != 0) glDeleteBuffers(1, &ubo);
  if (program != 0) glDeleteProgram(program);
}

ObjectRenderer::ObjectRenderer() : impl_(std::make_unique<Impl>()) {}
ObjectRenderer::~ObjectRenderer() = default;

Result<std::unique_ptr<ObjectRenderer>> ObjectRenderer::create(GlContext&) {
  std::unique_ptr<ObjectRenderer> r(new ObjectRenderer());
  ACLIGHT_TRY_ASSIGN(r->impl_->program,
                     gl_detail::build_program(ProgramKind::kObject, ShaderVariant{}));
  glGenBuffers(1, &r->impl_->ubo);
  glBindBuffer(GL_UNIFORM_BUFFER, r->impl_->ubo);
  glBufferData(GL_UNIFORM_BUFFER, sizeof(HardwareLightingUbo), nullptr, GL_DYNAMIC_DRAW);
  return r;
}

bool ObjectRenderer::loaded(std::uint32_t id) const {
  return impl_->meshes.count(id) != 0;
}

std::size_t ObjectRenderer::triangle_count(std::uint32_t id) const {
  auto it = impl_->meshes.find(id);
  return it == impl_->meshes.end() ? 0 : it->second.triangles;
}

Status ObjectRenderer::draw(std::span<const ObjectDraw> draws, const Pass& pass) {
  Impl& s = *impl_;
  if (pass.lights == nullptr) return Error{ErrorCode::kBadValue, "an object pass needs its lights"};
  for (const ObjectDraw& d : draws) {
    if (s.meshes.count(d.gfx_id) == 0) {
      char buf[80];
      std::snprintf(buf, sizeof buf, "GfxObj 0x%08X was not loaded", d.gfx_id);
      return Error{ErrorCode::kBadValue, buf};
    }
  }
  const GLuint p = s.program;
  glUseProgram(p);
  glBindBuffer(GL_UNIFORM_BUFFER, s.ubo);
  glBufferSubData(GL_UNIFORM_BUFFER, 0, sizeof(HardwareLightingUbo), pass.lights);
  glBindBufferBase(GL_UNIFORM_BUFFER, 1, s.ubo);
  const Mat4 proj = pass.sky ? far_scaled(pass.camera.proj, pass.far_scale) : pass.camera.proj;
  glUniformMatrix4fv(glGetUniformLocation(p, "u_view"), 1, GL_FALSE, pass.camera.view.m.data());
  glUniformMatrix4fv(glGetUniformLocation(p, "u_proj"), 1, GL_FALSE, proj.m.data());
  const Vec3 eye = pass.camera.eye;
  glUniform3f(glGetUniformLocation(p, "u_eye"), eye.x, eye.y, eye.z);
  glUniform1i(glGetUniformLocation(p, "u_texture"), 0);
  glActiveTexture(GL_TEXTURE0);
  const GLint loc_model = glGetUniformLocation(p, "u_model");
  const GLint loc_normal = glGetUniformLocation(p, "u_normal_matrix");
  const GLint loc_diffuse = glGetUniformLocation(p, "u_material_diffuse");
  const GLint loc_ambient = glGetUniformLocation(p, "u_material_ambient");
  const GLint loc_emissive = glGetUniformLocation(p, "u_material_emissive");
  const GLint loc_alpha = glGetUniformLocation(p, "u_alpha");
  const GLint loc_test = glGetUniformLocation(p, "u_alpha_test");
  const GLint loc_ref = glGetUniformLocation(p, "u_alpha_ref");
  const GLint loc_uv = glGetUniformLocation(p, "u_uv_offset");
  const GLint loc_fog = glGetUniformLocation(p, "u_fog");

  // Back faces culled; AC's front faces are counter-clockwise (docs/assets.md "Polygons and
  // triangles").
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(pass.sky ? GL_ALWAYS : GL_LESS);
  if (pass.sky && pass.only_uncovered) {
    glDepthRange(1.0, 1.0);
    glDepthFunc(GL_LEQUAL);
  }

  struct Deferred {
    const ObjectDraw* draw;
    const GpuSubset* subset;
    float distance;
  };
  std::vector<Deferred> alpha_list;
  const ObjectDraw* bound = nullptr;
  auto bind_draw = [&](const ObjectDraw& d, const GpuMesh& m) {
    if (bound == &d) return;
    bound = &d;
    float normal[9];
    const Mat4 model = model_matrix(d.frame, d.scale, normal);
    glUniformMatrix4fv(loc_model, 1, GL_FALSE, model.m.data());
    glUniformMatrix3fv(loc_normal, 1, GL_FALSE, normal);
    glUniform2f(loc_uv, d.uv_offset.u, d.uv_offset.v);
    glBindVertexArray(m.vao);
  };
  auto draw_subset = [&](const ObjectDraw& d, const GpuMesh& m, const GpuSubset& sub,
                         const SubsetMaterial& sm) {
    bind_draw(d, m);
    const D3DMaterial& mat = sm.material;
    glUniform3f(loc_diffuse, mat.diffuse.x, mat.diffuse.y, mat.diffuse.z);
    glUniform3f(loc_ambient, mat.ambient.x, mat.ambient.y, mat.ambient.z);
    glUniform3f(loc_emissive, mat.emissive.x, mat.emissive.y, mat.emissive.z);
    glUniform1f(loc_alpha, mat.alpha);
    const SurfaceRenderState& st = sm.state;
    glUniform1i(loc_test, st.alpha_test ? 1 : 0);
    glUniform1f(loc_ref, static_cast<float>(st.alpha_ref));
    glUniform1i(loc_fog, pass.fog && st.fog_alpha ? 1 : 0);
    if (st.blend) {
      glEnable(GL_BLEND);
      glBlendFunc(gl_detail::gl_blend_factor(st.src_blend),
                  gl_detail::gl_blend_factor(st.dst_blend));
    } else {
      glDisable(GL_BLEND);
    }
    glDepthMask(!pass.sky && st.depth_write ? GL_TRUE : GL_FALSE);
    glBindTexture(GL_TEXTURE_2D, sub.texture);
    // WRAP when a polygon of the subset is stippled, else CLAMP (ConstructMesh).
    const GLint address = sub.wrap ? GL_REPEAT : GL_CLAMP_TO_EDGE;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, address);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, address);
    glDrawArrays(GL_TRIANGLES, sub.first, sub.count);
  };

  for (const ObjectDraw& d : draws) {
    const GpuMesh& m = s.meshes.at(d.gfx_id);
    for (const GpuSubset& sub : m.subsets) {
      const SubsetMaterial sm = subset_material(d, *sub.surface);
      if (!pass.sky && sm.deferred) {
        const Vec3 c = local_to_global(d.frame, m.center);
        const float dx = c.x - eye.x, dy = c.y - eye.y, dz = c.z - eye.z;
        alpha_list.push_back(Deferred{&d, &sub, dx * dx + dy * dy + dz * dz});
        continue;
      }
      draw_subset(d, m, sub, sm);
    }
  }
  // The alpha list: after every opaque subset, far to near (stable for equal distances).
  std::stable_sort(alpha_list.begin(), alpha_list.end(),
                   [](const Deferred& a, const Deferred& b) { return a.distance > b.distance; });
  for (const Deferred& a : alpha_list) {
    const GpuMesh& m = s.meshes.at(a.draw->gfx_id);
    draw_subset(*a.draw, m, *a.subset, subset_material(*a.draw, *a.subset->surface));
  }
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDepthRange(0.0, 1.0);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  glBindVertexArray(0);
  if (glGetError() != GL_NO_ERROR) return gl_detail::gl_error("drawing objects");
  return {};
}

}  // namespace aclight
