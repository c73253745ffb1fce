// render_interior: the interior program (shaders/interior.vert, d3d_lighting.glsl) drawing
// baked env-cell meshes and hardware-lit objects into an offscreen framebuffer (part of
// aclight_gl; docs/interior.md "GLSL").
#include <string>

#include "aclight/interior_gl.hpp"
#include "gpu/gl_internal.hpp"
#include "gpu/interior_gl_detail.hpp"

namespace aclight {

namespace interior_gl {

void set_draw_uniforms(GLuint p, const D3DMaterial& m, bool baked, Vec3 albedo) {
  glUniform1i(glGetUniformLocation(p, "u_baked"), baked ? 1 : 0);
  glUniform3f(glGetUniformLocation(p, "u_material_diffuse"), m.diffuse.x, m.diffuse.y, m.diffuse.z);
  glUniform3f(glGetUniformLocation(p, "u_material_ambient"), m.ambient.x, m.ambient.y, m.ambient.z);
  glUniform3f(glGetUniformLocation(p, "u_material_emissive"), m.emissive.x, m.emissive.y,
              m.emissive.z);
  glUniform3f(glGetUniformLocation(p, "u_albedo"), albedo.x, albedo.y, albedo.z);
  glUniform1f(glGetUniformLocation(p, "u_alpha"), m.alpha);
}

void set_transforms(GLuint p, const Mat4& view, const Mat4& proj) {
  const Mat4 id = Mat4::identity();
  glUniformMatrix4fv(glGetUniformLocation(p, "u_model"), 1, GL_FALSE, id.m.data());
  glUniformMatrix4fv(glGetUniformLocation(p, "u_view"), 1, GL_FALSE, view.m.data());
  glUniformMatrix4fv(glGetUniformLocation(p, "u_proj"), 1, GL_FALSE, proj.m.data());
  const float id3[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  glUniformMatrix3fv(glGetUniformLocation(p, "u_normal_matrix"), 1, GL_FALSE, id3);
  glUniform1i(glGetUniformLocation(p, "u_transform_normals"), 0);
}

VertexBuffers::~VertexBuffers() {
  if (vbo != 0) glDeleteBuffers(1, &vbo);
  if (ibo != 0) glDeleteBuffers(1, &ibo);
  if (vao != 0) glDeleteVertexArrays(1, &vao);
}

void VertexBuffers::upload(std::span<const Vec3> positions, std::span<const Vec3> normals,
                           std::span<const Rgba8> baked, std::span<const std::uint32_t> indices,
                           std::span<const Uv> uvs) {
  struct Vertex {
    float position[3];
    float normal[3];
    std::uint8_t baked[4];
    float uv[2];
  };
  std::vector<Vertex> v(positions.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec3 p = positions[i], n = i < normals.size() ? normals[i] : Vec3{};
    const Rgba8 b = i < baked.size() ? baked[i] : Rgba8{0, 0, 0, 255};
    const Uv t = i < uvs.size() ? uvs[i] : Uv{};
    v[i] = Vertex{{p.x, p.y, p.z}, {n.x, n.y, n.z}, {b.r, b.g, b.b, b.a}, {t.u, t.v}};
  }
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(Vertex)), v.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<void*>(offsetof(Vertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<void*>(offsetof(Vertex, normal)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(Vertex),
                        reinterpret_cast<void*>(offsetof(Vertex, baked)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<void*>(offsetof(Vertex, uv)));
  if (!indices.empty()) {
    glGenBuffers(1, &ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size_bytes()),
                 indices.data(), GL_STATIC_DRAW);
  }
  index_count = static_cast<GLsizei>(indices.size());
}

Texture::~Texture() {
  if (id != 0) glDeleteTextures(1, &id);
}

void Texture::upload(const RgbaImage& image, bool wrap) {
  glGenTextures(1, &id);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               image.rgba.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  const GLint address = wrap ? GL_REPEAT : GL_CLAMP_TO_EDGE;
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, address);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, address);
}

void set_surface_state(GLuint p, const InteriorDraw& d, const Texture* texture) {
  glUniform1i(glGetUniformLocation(p, "u_textured"), texture != nullptr ? 1 : 0);
  glUniform1i(glGetUniformLocation(p, "u_texture"), 0);
  if (texture != nullptr) {
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture->id);
  }
  const SurfaceRenderState& s = d.surface;
  glUniform1i(glGetUniformLocation(p, "u_alpha_test"), s.alpha_test ? 1 : 0);
  glUniform1f(glGetUniformLocation(p, "u_alpha_ref"), static_cast<float>(s.alpha_ref) / 255.0f);
  if (s.blend) {
    glEnable(GL_BLEND);
    glBlendFunc(gl_detail::gl_blend_factor(s.src_blend), gl_detail::gl_blend_factor(s.dst_blend));
  } else {
    glDisable(GL_BLEND);
  }
  glDepthMask(s.depth_write ? GL_TRUE : GL_FALSE);
  if (d.cull_back_faces) {
    glEnable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
    glCullFace(GL_BACK);
  } else {
    glDisable(GL_CULL_FACE);
  }
}

}  // namespace interior_gl

Result<RgbaImage> render_interior(GlContext&, std::span<const InteriorDraw> draws,
                                  const Camera& camera, int width, int height, Color8 clear) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) {
    return Error{ErrorCode::kBadValue, "image size " + std::to_string(width) + "x" +
                                           std::to_string(height) + " out of range (1..16384)"};
  }
  for (const InteriorDraw& d : draws) {
    if (d.normals.size() != d.positions.size() ||
        (!d.baked.empty() && d.baked.size() != d.positions.size()) ||
        (d.texture != nullptr && d.uvs.size() != d.positions.size())) {
      return Error{ErrorCode::kBadValue, "an interior draw has mismatched vertex arrays"};
    }
    for (std::uint32_t i : d.indices) {
      if (i >= d.positions.size()) {
        return Error{ErrorCode::kBadValue, "an interior draw indexes vertex " + std::to_string(i) +
                                               " of " + std::to_string(d.positions.size())};
      }
    }
  }
  auto program = gl_detail::build_program(ProgramKind::kInterior, ShaderVariant{});
  if (!program) return program.error();
  const GLuint p = *program;
  gl_detail::Framebuffer fb;
  if (Status st = fb.create(width, height); !st) {
    glDeleteProgram(p);
    return st.error();
  }
  GLuint ubo = 0;
  glGenBuffers(1, &ubo);
  glBindBuffer(GL_UNIFORM_BUFFER, ubo);
  glBufferData(GL_UNIFORM_BUFFER, sizeof(HardwareLightingUbo), nullptr, GL_DYNAMIC_DRAW);
  glBindBufferBase(GL_UNIFORM_BUFFER, 1, ubo);

  glBindFramebuffer(GL_FRAMEBUFFER, fb.fbo);
  glViewport(0, 0, width, height);
  glClearColor(clear.r / 255.0f, clear.g / 255.0f, clear.b / 255.0f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glUseProgram(p);
  interior_gl::set_transforms(p, camera.view, camera.proj);
  for (const InteriorDraw& d : draws) {
    interior_gl::VertexBuffers vb;
    vb.upload(d.positions, d.normals, d.baked, d.indices, d.uvs);
    interior_gl::Texture texture;
    if (d.texture != nullptr) texture.upload(*d.texture, d.wrap);
    glBindBuffer(GL_UNIFORM_BUFFER, ubo);
    glBufferSubData(GL_UNIFORM_BUFFER, 0, sizeof d.lights, &d.lights);
    interior_gl::set_draw_uniforms(p, d.material, !d.baked.empty(), d.albedo);
    interior_gl::set_surface_state(p, d, d.texture != nullptr ? &texture : nullptr);
    glDrawElements(GL_TRIANGLES, vb.index_count, GL_UNSIGNED_INT, nullptr);
  }
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDepthMask(GL_TRUE);
  glFinish();
  const GLenum err = glGetError();
  RgbaImage img = gl_detail::read_framebuffer(fb);
  glDeleteBuffers(1, &ubo);
  glDeleteProgram(p);
  fb.destroy();
  if (err != GL_NO_ERROR) return gl_detail::gl_error("drawing the interior");
  return img;
}

}  // namespace aclight
