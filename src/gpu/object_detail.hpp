// Private to src/gpu: the object renderer's uploaded meshes and textures, shared by the loading
// half (object_load.cpp, which reads the asset cache) and the drawing half (object_renderer.cpp,
// which lights with d3d_lighting.hpp); the two may not meet in one file (gl_objects.hpp).
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <cstdint>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "aclight/gl_objects.hpp"
#include "aclight/surface.hpp"

namespace aclight {

namespace object_detail {

struct GpuSubset {
  GLint first = 0;
  GLsizei count = 0;
  GLuint texture = 0;
  bool wrap = false;
  std::shared_ptr<const LoadedSurface> surface;
};

struct GpuMesh {
  GLuint vao = 0, vbo = 0;
  std::vector<GpuSubset> subsets;
  std::size_t triangles = 0;
  Vec3 center;  // mean vertex, for the alpha list's distance
};

}  // namespace object_detail

struct ObjectRenderer::Impl {
  GLuint program = 0, ubo = 0;
  std::map<std::uint32_t, object_detail::GpuMesh> meshes;
  std::map<std::uint32_t, std::pair<GLuint, bool>> textures;  // surface id → (texture, mipmaps)

  ~Impl();
  // The GL texture of a loaded surface (once per surface id), with mipmaps unless 1 × 1.
  GLuint texture_of(std::uint32_t surface_id, const LoadedSurface& surface);
};

}  // namespace aclight
