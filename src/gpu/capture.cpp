// Transform-feedback capture of the per-vertex outputs (v_lit, v_bytes; v_fog), for the parity
// tests against light_vertices and fog_factor.
#include <cstring>
#include <functional>

#include "gpu/gl_internal.hpp"

namespace aclight {

namespace {

void set_identity(GLuint program, const char* name) {
  const GLint loc = glGetUniformLocation(program, name);
  if (loc < 0) return;
  const Mat4 id = Mat4::identity();
  glUniformMatrix4fv(loc, 1, GL_FALSE, id.m.data());
}

// One transform-feedback pass of `program` (which it deletes) over `points` as GL_POINTS: the
// points in attribute `point_attrib`, the scene block at binding 0, identity view, projection,
// model and normal matrices, untransformed normals; `set_constants` (program in use) sets the
// other attributes and uniforms. Returns `floats` captured outputs per point. A framebuffer is
// bound although nothing is rasterised: transform feedback still needs a complete one.
Result<std::vector<float>> run_point_feedback(GLuint program, bool instanced,
                                              const SceneLightingUbo& ubo,
                                              std::span<const Vec3> points, GLuint point_attrib,
                                              std::size_t floats,
                                              const std::function<void()>& set_constants,
                                              const char* what) {
  const auto n = static_cast<GLsizei>(points.size());
  gl_detail::Framebuffer fb;
  if (auto made = fb.create(4, 4); !made.ok()) {
    glDeleteProgram(program);
    return made.error();
  }
  GLuint vao = 0, vbo = 0, tfb = 0, ubuf = 0;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(points.size_bytes()), points.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(point_attrib);
  glVertexAttribPointer(point_attrib, 3, GL_FLOAT, GL_FALSE, sizeof(Vec3), nullptr);
  glGenBuffers(1, &ubuf);
  glBindBuffer(GL_UNIFORM_BUFFER, ubuf);
  glBufferData(GL_UNIFORM_BUFFER, sizeof(SceneLightingUbo), &ubo, GL_STATIC_DRAW);
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, ubuf);
  glGenBuffers(1, &tfb);
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, tfb);
  const auto out_bytes = static_cast<GLsizeiptr>(points.size() * floats * sizeof(float));
  glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, out_bytes, nullptr, GL_STATIC_READ);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, tfb);

  glUseProgram(program);
  set_identity(program, "u_view");
  set_identity(program, "u_proj");
  set_identity(program, "u_model");
  if (GLint loc = glGetUniformLocation(program, "u_normal_matrix"); loc >= 0) {
    const float id3[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    glUniformMatrix3fv(loc, 1, GL_FALSE, id3);
  }
  if (GLint loc = glGetUniformLocation(program, "u_transform_normals"); loc >= 0)
    glUniform1i(loc, 0);
  set_constants();
  glEnable(GL_RASTERIZER_DISCARD);
  glBeginTransformFeedback(GL_POINTS);
  if (instanced) {
    glDrawArraysInstanced(GL_POINTS, 0, n, 1);
  } else {
    glDrawArrays(GL_POINTS, 0, n);
  }
  glEndTransformFeedback();
  glDisable(GL_RASTERIZER_DISCARD);
  glFinish();

  std::vector<float> raw(points.size() * floats);
  glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, out_bytes, raw.data());
  const GLenum err = glGetError();
  glDeleteBuffers(1, &tfb);
  glDeleteBuffers(1, &ubuf);
  glDeleteBuffers(1, &vbo);
  glDeleteVertexArrays(1, &vao);
  glDeleteProgram(program);
  fb.destroy();
  if (err != GL_NO_ERROR) {
    char buf[80];
    std::snprintf(buf, sizeof buf, "%s capture failed (GL error 0x%04X)", what, err);
    return Error{ErrorCode::kGl, buf};
  }
  return raw;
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
  // Position at the origin, white albedo, identity instance matrix: constant attributes.
  ACLIGHT_TRY_ASSIGN(const std::vector<float> raw,
                     run_point_feedback(
                         p, kind == ProgramKind::kMeshInstanced, ubo, normals, 1, 6,
                         [] {
                           glVertexAttrib4f(0, 0.0f, 0.0f, 0.0f, 1.0f);
                           glVertexAttrib4f(2, 1.0f, 1.0f, 1.0f, 1.0f);
                           for (int c = 0; c < 4; ++c) {
                             glVertexAttrib4f(static_cast<GLuint>(3 + c), c == 0 ? 1.0f : 0.0f,
                                              c == 1 ? 1.0f : 0.0f, c == 2 ? 1.0f : 0.0f,
                                              c == 3 ? 1.0f : 0.0f);
                           }
                         },
                         "transform feedback"));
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
  // An up normal and white albedo as constant attributes; fog on, seen from `eye`.
  return run_point_feedback(
      p, false, ubo, positions, 0, 1,
      [p, eye] {
        glVertexAttrib4f(1, 0.0f, 0.0f, 1.0f, 0.0f);
        glVertexAttrib4f(2, 1.0f, 1.0f, 1.0f, 1.0f);
        glUniform1i(glGetUniformLocation(p, "u_fog"), 1);
        glUniform3f(glGetUniformLocation(p, "u_eye"), eye.x, eye.y, eye.z);
      },
      "fog");
}

}  // namespace aclight
