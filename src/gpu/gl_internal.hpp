// Private GL plumbing of aclight_gl: the GL headers, the context's state and program building.
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>

#include <map>
#include <span>
#include <string>
#include <tuple>

#include "aclight/gl_context.hpp"
#include "aclight/gl_renderer.hpp"
#include "aclight/gl_shaders.hpp"
#include "aclight/gl_testing.hpp"
#include "aclight/surface.hpp"

namespace aclight {

struct GlContext::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
};

namespace gl_detail {

Error gl_error(const std::string& what);
// Compiles and links kind/variant, with optional transform-feedback varyings (interleaved).
Result<GLuint> build_program(ProgramKind kind, const ShaderVariant& variant,
                             std::span<const char* const> feedback_varyings = {});
// Binds the program's SceneLighting block to binding point 0 and HardwareLighting to 1.
void bind_lighting_block(GLuint program);

// A colour framebuffer with depth, width × height.
struct Framebuffer {
  GLuint fbo = 0, color = 0, depth = 0;
  int width = 0, height = 0;
  Status create(int w, int h);
  void destroy();
};
// The framebuffer's colour attachment as an image, rows top to bottom.
RgbaImage read_framebuffer(const Framebuffer& fb);

// A surface's D3D blend factor (docs/assets.md "Drawing a Surface") as glBlendFunc's.
inline GLenum gl_blend_factor(BlendFactor f) {
  switch (f) {
    case BlendFactor::kZero:
      return GL_ZERO;
    case BlendFactor::kOne:
      return GL_ONE;
    case BlendFactor::kSrcAlpha:
      return GL_SRC_ALPHA;
    case BlendFactor::kInvSrcAlpha:
      return GL_ONE_MINUS_SRC_ALPHA;
  }
  return GL_ONE;
}

}  // namespace gl_detail
}  // namespace aclight
