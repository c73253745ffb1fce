// capture_d3d_lighting: the interior program's per-vertex output v_d3d read back by transform
// feedback, for the parity tests against d3d_light_vertex (docs/interior.md "Tolerance").
#include <cstdio>

#include "aclight/gl_testing.hpp"
#include "aclight/interior_gl.hpp"
#include "gpu/gl_internal.hpp"
#include "gpu/interior_gl_detail.hpp"

namespace aclight {

Result<std::vector<Rgb>> capture_d3d_lighting(GlContext&, const HardwareLightingUbo& lights,
                                              const D3DMaterial& material,
                                              std::span<const Vec3> positions,
                                              std::span<const Vec3> normals,
                                              std::span<const Rgba8> baked) {
  if (normals.size() != positions.size() || (!baked.empty() && baked.size() != positions.size())) {
    return Error{ErrorCode::kBadValue, "capture_d3d_lighting: mismatched vertex arrays"};
  }
  static const char* const kVaryings[] = {"v_d3d"};
  auto program = gl_detail::build_program(ProgramKind::kInterior, ShaderVariant{}, kVaryings);
  if (!program) return program.error();
  const GLuint p = *program;
  gl_detail::Framebuffer fb;  // transform feedback still needs a complete framebuffer
  if (Status st = fb.create(4, 4); !st) {
    glDeleteProgram(p);
    return st.error();
  }
  std::vector<Rgb> out(positions.size());
  {
    interior_gl::VertexBuffers vb;
    vb.upload(positions, normals, baked, {});
    GLuint ubo = 0, tfb = 0;
    glGenBuffers(1, &ubo);
    glBindBuffer(GL_UNIFORM_BUFFER, ubo);
    glBufferData(GL_UNIFORM_BUFFER, sizeof lights, &lights, GL_STATIC_DRAW);
    glBindBufferBase(GL_UNIFORM_BUFFER, 1, ubo);
    const auto bytes = static_cast<GLsizeiptr>(positions.size() * sizeof(Rgb));
    glGenBuffers(1, &tfb);
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, tfb);
    glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, bytes, nullptr, GL_STATIC_READ);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, tfb);
    glUseProgram(p);
    const Mat4 id = Mat4::identity();
    interior_gl::set_transforms(p, id, id);
    interior_gl::set_draw_uniforms(p, material, !baked.empty(), Vec3{1, 1, 1});
    glBindFramebuffer(GL_FRAMEBUFFER, fb.fbo);
    glEnable(GL_RASTERIZER_DISCARD);
    glBeginTransformFeedback(GL_POINTS);
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(positions.size()));
    glEndTransformFeedback();
    glDisable(GL_RASTERIZER_DISCARD);
    glFinish();
    glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, bytes, out.data());
    glDeleteBuffers(1, &tfb);
    glDeleteBuffers(1, &ubo);
  }
  const GLenum err = glGetError();
  glDeleteProgram(p);
  fb.destroy();
  if (err != GL_NO_ERROR) {
    char buf[80];
    std::snprintf(buf, sizeof buf, "interior transform feedback failed (GL error 0x%04X)", err);
    return Error{ErrorCode::kGl, buf};
  }
  return out;
}

}  // namespace aclight
