// The headless OpenGL context of aclight_gl (docs/gpu.md): an OpenGL 4.1 core context on EGL's
// surfaceless platform, so no display server and no GPU are needed (Mesa's llvmpipe renders on
// the CPU).
#pragma once

#include <memory>
#include <string>

#include "aclight/export.hpp"
#include "aclight/result.hpp"

namespace aclight {

class ACLIGHT_API GlContext {
 public:
  // Creates an OpenGL 4.1 core context on EGL's surfaceless platform
  // (EGL_MESA_platform_surfaceless), falling back to the default EGL display, and makes it current
  // on this thread. Errors (no EGL, no usable display or context) are kGl with the EGL error.
  static Result<std::unique_ptr<GlContext>> create();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;
  std::string renderer() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string version() const;   // GL_VERSION

  struct Impl;  // private to src/gpu

 private:
  GlContext();
  std::unique_ptr<Impl> impl_;
};

}  // namespace aclight
