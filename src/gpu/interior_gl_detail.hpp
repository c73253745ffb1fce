// Private GL helpers of the interior program (interior_renderer.cpp, interior_capture.cpp).
#pragma once

#include <cstdint>
#include <span>

#include "aclight/interior_gl.hpp"
#include "gpu/gl_internal.hpp"

namespace aclight::interior_gl {

// The material, baked flag, albedo and alpha uniforms of one draw.
void set_draw_uniforms(GLuint program, const D3DMaterial& m, bool baked, Vec3 albedo);
// Identity model and normal matrices, the camera's view and projection.
void set_transforms(GLuint program, const Mat4& view, const Mat4& proj);

// One draw's vertices (position, normal, baked RGBA8 normalised at locations 0, 1, 2) and
// triangle indices, deleted with the object.
struct VertexBuffers {
  GLuint vao = 0, vbo = 0, ibo = 0;
  GLsizei index_count = 0;
  VertexBuffers() = default;
  VertexBuffers(const VertexBuffers&) = delete;
  VertexBuffers& operator=(const VertexBuffers&) = delete;
  ~VertexBuffers();
  // uvs may be empty (then (0, 0) everywhere, location 3).
  void upload(std::span<const Vec3> positions, std::span<const Vec3> normals,
              std::span<const Rgba8> baked, std::span<const std::uint32_t> indices,
              std::span<const Uv> uvs = {});
};

// A 2D texture of the image with linear filters and mips, WRAP or CLAMP, deleted with the object.
struct Texture {
  GLuint id = 0;
  Texture() = default;
  Texture(const Texture&) = delete;
  Texture& operator=(const Texture&) = delete;
  ~Texture();
  void upload(const RgbaImage& image, bool wrap);
};

// The texture, alpha test, blend and depth-write state of one draw (binds `texture` to unit 0
// when not null).
void set_surface_state(GLuint program, const InteriorDraw& draw, const Texture* texture);

}  // namespace aclight::interior_gl
