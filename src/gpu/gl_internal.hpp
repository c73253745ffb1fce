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
// Binds the program's SceneLighting block to binding point 0.
void bind_lighting_block(GLuint program);

// A colour framebuffer with depth, width × height.
struct Framebuffer {
  GLuint fbo = 0, color = 0, depth = 0;
  int width = 0, height = 0;
  Status create(int w, int h);
  void destroy();
};

}  // namespace gl_detail
}  // namespace aclight
