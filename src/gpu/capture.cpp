// Transform-feedback capture of the per-vertex outputs (v_lit, v_bytes; v_fog), for the parity
// tests against light_vertices and fog_factor.
#include <cstring>

#include "gpu/gl_internal.hpp"

namespace aclight {

namespace {

void set_identity(GLuint program, const char* name) {
  const GLint loc = glGetUniformLocation(program, name);
  if (loc < 0) return;
  const Mat4 id = Mat4::identity();
  glUniformMatrix4fv(loc, 1, GL_FALSE, id.m.data());
}

}  // namespace

Result<CapturedLighting> capture_vertex_lighting(GlContext&, ProgramKind kind,
                                                 const ShaderVariant& variant,
                                                 const SceneLightingUbo& ubo,
                                                 std::span<const Vec3> normals) {
  if (kind == ProgramKind::kSky)
    return Error{ErrorCode::kUnsupported, "the sky program lights no vertices"};
  if (kind == ProgramKind::kInterior || kind == ProgramKind::kObject)
    return Error{ErrorCode::kUnsupported,
                 "the interior and object programs read HardwareLighting: use "
                 "capture_d3d_lighting"};
  static const char* const kVaryings[] = {"v_lit", "v_bytes"};
  ACLIGHT_TRY_ASSIGN(const GLuint p, gl_detail::build_program(kind, variant, kVaryings));
  const auto n = static_cast<GLsizei>(normals.size());

  // Transform feedback still needs a complete draw framebuffer.
  gl_detail::Framebuffer fb;
  ACLIGHT_TRY(fb.create(4, 4));

  GLuint vao = 0, vbo = 0, tfb = 0, ubuf = 0;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(normals.size_bytes()), normals.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vec3), nullptr);
  // Position at the origin, white albedo, identity instance matrix: constant attributes.
  glVertexAttrib4f(0, 0.0f, 0.0f, 0.0f, 1.0f);
  glVertexAttrib4f(2, 1.0f, 1.0f, 1.0f, 1.0f);
  for (int c = 0; c < 4; ++c) {
    glVertexAttrib4f(static_cast<GLuint>(3 + c), c == 0 ? 1.0f : 0.0f, c == 1 ? 1.0f : 0.0f,
                     c == 2 ? 1.0f : 0.0f, c == 3 ? 1.0f : 0.0f);
  }
  glGenBuffers(1, &ubuf);
  glBindBuffer(GL_UNIFORM_BUFFER, ubuf);
  glBufferData(GL_UNIFORM_BUFFER, sizeof(SceneLightingUbo), &ubo, GL_STATIC_DRAW);
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, ubuf);
  glGenBuffers(1, &tfb);
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, tfb);
  const GLsizeiptr out_bytes = static_cast<GLsizeiptr>(normals.size()) * 6 * sizeof(float);
  glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, out_bytes, nullptr, GL_STATIC_READ);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, tfb);

  glUseProgram(p);
  set_identity(p, "u_view");
  set_identity(p, "u_proj");
  set_identity(p, "u_model");
  if (GLint loc = glGetUniformLocation(p, "u_normal_matrix"); loc >= 0) {
    const float id3[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    glUniformMatrix3fv(loc, 1, GL_FALSE, id3);
  }
  if (GLint loc = glGetUniformLocation(p, "u_transform_normals"); loc >= 0) glUniform1i(loc, 0);
  glEnable(GL_RASTERIZER_DISCARD);
  glBeginTransformFeedback(GL_POINTS);
  if (kind == ProgramKind::kMeshInstanced) {
    glDrawArraysInstanced(GL_POINTS, 0, n, 1);
  } else {
    glDrawArrays(GL_POINTS, 0, n);
  }
  glEndTransformFeedback();
  glDisable(GL_RASTERIZER_DISCARD);
  glFinish();

  std::vector<float> raw(static_cast<std::size_t>(normals.size()) * 6);
  glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, out_bytes, raw.data());
  const GLenum err = glGetError();

  glDeleteBuffers(1, &tfb);
  glDeleteBuffers(1, &ubuf);
  glDeleteBuffers(1, &vbo);
  glDeleteVertexArrays(1, &vao);
  glDeleteProgram(p);
  fb.destroy();
  if (err != GL_NO_ERROR) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "transform feedback capture failed (GL error 0x%04X)", err);
    return Error{ErrorCode::kGl, buf};
  }

  CapturedLighting out;
  out.lit.resize(normals.size());
  out.bytes.resize(normals.size());
  for (std::size_t i = 0; i < normals.size(); ++i) {
    const float* v = &raw[6 * i];
    out.lit[i] = Rgb{v[0], v[1], v[2]};
    out.bytes[i] = Rgba8{static_cast<std::uint8_t>(v[3]), static_cast<std::uint8_t>(v[4]),
                         static_cast<std::uint8_t>(v[5]), 255};
  }
  return out;
}

Result<std::vector<float>> capture_vertex_fog(GlContext&, ProgramKind kind,
                                              const SceneLightingUbo& ubo, Vec3 eye,
                                              std::span<const Vec3> positions) {
  if (kind != ProgramKind::kTerrain && kind != ProgramKind::kMesh)
    return Error{ErrorCode::kUnsupported, "fog capture runs the terrain or mesh program"};
  static const char* const kVaryings[] = {"v_fog"};
  ACLIGHT_TRY_ASSIGN(const GLuint p, gl_detail::build_program(kind, ShaderVariant{}, kVaryings));
  const auto n = static_cast<GLsizei>(positions.size());
  gl_detail::Framebuffer fb;
  ACLIGHT_TRY(fb.create(4, 4));

  GLuint vao = 0, vbo = 0, tfb = 0, ubuf = 0;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(positions.size_bytes()), positions.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vec3), nullptr);
  glVertexAttrib4f(1, 0.0f, 0.0f, 1.0f, 0.0f);
  glVertexAttrib4f(2, 1.0f, 1.0f, 1.0f, 1.0f);
  glGenBuffers(1, &ubuf);
  glBindBuffer(GL_UNIFORM_BUFFER, ubuf);
  glBufferData(GL_UNIFORM_BUFFER, sizeof(SceneLightingUbo), &ubo, GL_STATIC_DRAW);
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, ubuf);
  glGenBuffers(1, &tfb);
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, tfb);
  const GLsizeiptr out_bytes = static_cast<GLsizeiptr>(positions.size()) * sizeof(float);
  glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, out_bytes, nullptr, GL_STATIC_READ);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, tfb);

  glUseProgram(p);
  set_identity(p, "u_view");
  set_identity(p, "u_proj");
  set_identity(p, "u_model");
  if (GLint loc = glGetUniformLocation(p, "u_normal_matrix"); loc >= 0) {
    const float id3[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    glUniformMatrix3fv(loc, 1, GL_FALSE, id3);
  }
  if (GLint loc = glGetUniformLocation(p, "u_transform_normals"); loc >= 0) glUniform1i(loc, 0);
  glUniform1i(glGetUniformLocation(p, "u_fog"), 1);
  glUniform3f(glGetUniformLocation(p, "u_eye"), eye.x, eye.y, eye.z);
  glEnable(GL_RASTERIZER_DISCARD);
  glBeginTransformFeedback(GL_POINTS);
  glDrawArrays(GL_POINTS, 0, n);
  glEndTransformFeedback();
  glDisable(GL_RASTERIZER_DISCARD);
  glFinish();
  std::vector<float> out(positions.size());
  glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, out_bytes, out.data());
  const GLenum err = glGetError();
  glDeleteBuffers(1, &tfb);
  glDeleteBuffers(1, &ubuf);
  glDeleteBuffers(1, &vbo);
  glDeleteVertexArrays(1, &vao);
  glDeleteProgram(p);
  fb.destroy();
  if (err != GL_NO_ERROR) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "fog capture failed (GL error 0x%04X)", err);
    return Error{ErrorCode::kGl, buf};
  }
  return out;
}

}  // namespace aclight
