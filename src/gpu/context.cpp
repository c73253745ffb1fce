// GlContext: a headless OpenGL 4.1 core context on EGL (issue 5; 4.1 for the shaders' `precise`
// and varying locations, docs/gpu.md "Shaders"). Mesa's surfaceless platform
// needs no display server and no GPU (llvmpipe renders on the CPU); no window surface is
// created, so every draw goes to a framebuffer object.
#include <cstring>
#include <vector>

#include "gpu/gl_internal.hpp"

namespace aclight {

namespace {

std::string egl_error_name(EGLint e) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "EGL error 0x%04X", static_cast<unsigned>(e));
  return buf;
}

bool has_extension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

}  // namespace

GlContext::GlContext() : impl_(std::make_unique<Impl>()) {}

GlContext::~GlContext() {
  if (impl_->display != EGL_NO_DISPLAY) {
    eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (impl_->context != EGL_NO_CONTEXT) eglDestroyContext(impl_->display, impl_->context);
    eglTerminate(impl_->display);
  }
}

Result<std::unique_ptr<GlContext>> GlContext::create() {
  std::unique_ptr<GlContext> ctx(new GlContext());
  Impl& s = *ctx->impl_;
  const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (has_extension(client_ext, "EGL_MESA_platform_surfaceless")) {
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_platform_display != nullptr) {
      s.display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    }
  }
  if (s.display == EGL_NO_DISPLAY) s.display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (s.display == EGL_NO_DISPLAY) {
    return Error{ErrorCode::kGl,
                 "no EGL display (surfaceless or default): " + egl_error_name(eglGetError())};
  }
  EGLint major = 0, minor = 0;
  if (eglInitialize(s.display, &major, &minor) != EGL_TRUE) {
    const EGLint e = eglGetError();
    s.display = EGL_NO_DISPLAY;
    return Error{ErrorCode::kGl, "eglInitialize failed: " + egl_error_name(e)};
  }
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
    return Error{ErrorCode::kGl,
                 "eglBindAPI(EGL_OPENGL_API) failed: " + egl_error_name(eglGetError())};
  }
  const char* display_ext = eglQueryString(s.display, EGL_EXTENSIONS);
  EGLConfig config = nullptr;  // EGL_NO_CONFIG_KHR
  if (!has_extension(display_ext, "EGL_KHR_no_config_context") &&
      !has_extension(display_ext, "EGL_MESA_configless_context")) {
    const EGLint attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                              EGL_OPENGL_BIT, EGL_NONE};
    EGLint n = 0;
    if (eglChooseConfig(s.display, attribs, &config, 1, &n) != EGL_TRUE || n < 1) {
      return Error{ErrorCode::kGl,
                   "no EGL config for desktop OpenGL: " + egl_error_name(eglGetError())};
    }
  }
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                    4,
                                    EGL_CONTEXT_MINOR_VERSION,
                                    1,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                    EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                    EGL_NONE};
  s.context = eglCreateContext(s.display, config, EGL_NO_CONTEXT, context_attribs);
  if (s.context == EGL_NO_CONTEXT) {
    return Error{ErrorCode::kGl,
                 "eglCreateContext (OpenGL 4.1 core) failed: " + egl_error_name(eglGetError())};
  }
  if (eglMakeCurrent(s.display, EGL_NO_SURFACE, EGL_NO_SURFACE, s.context) != EGL_TRUE) {
    return Error{ErrorCode::kGl,
                 "eglMakeCurrent (surfaceless) failed: " + egl_error_name(eglGetError())};
  }
  return ctx;
}

std::string GlContext::renderer() const {
  const auto* s = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return s != nullptr ? s : "";
}

std::string GlContext::version() const {
  const auto* s = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return s != nullptr ? s : "";
}

GlContextInfo gl_context_info(const GlContext&) {
  GlContextInfo info;
  glGetIntegerv(GL_MAJOR_VERSION, &info.major);
  glGetIntegerv(GL_MINOR_VERSION, &info.minor);
  GLint mask = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
  info.core_profile = (mask & GL_CONTEXT_CORE_PROFILE_BIT) != 0;
  info.surfaceless = eglGetCurrentSurface(EGL_DRAW) == EGL_NO_SURFACE &&
                     eglGetCurrentSurface(EGL_READ) == EGL_NO_SURFACE;
  return info;
}

namespace gl_detail {

Error gl_error(const std::string& what) {
  char buf[32];
  std::snprintf(buf, sizeof buf, " (GL error 0x%04X)", glGetError());
  return Error{ErrorCode::kGl, what + buf};
}

Status Framebuffer::create(int w, int h) {
  width = w;
  height = h;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers(1, &color);
  glBindRenderbuffer(GL_RENDERBUFFER, color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    return gl_error("framebuffer " + std::to_string(w) + "x" + std::to_string(h) + " incomplete");
  }
  return {};
}

RgbaImage read_framebuffer(const Framebuffer& fb) {
  RgbaImage img;
  img.width = fb.width;
  img.height = fb.height;
  const std::size_t row = static_cast<std::size_t>(img.width) * 4;
  img.rgba.resize(row * static_cast<std::size_t>(img.height));
  std::vector<std::uint8_t> raw(img.rgba.size());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fb.fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, img.width, img.height, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
  // GL rows go bottom to top; images go top to bottom.
  for (int y = 0; y < img.height; ++y) {
    std::memcpy(&img.rgba[static_cast<std::size_t>(y) * row],
                &raw[static_cast<std::size_t>(img.height - 1 - y) * row], row);
  }
  return img;
}

void Framebuffer::destroy() {
  if (depth != 0) glDeleteRenderbuffers(1, &depth);
  if (color != 0) glDeleteRenderbuffers(1, &color);
  if (fbo != 0) glDeleteFramebuffers(1, &fbo);
  fbo = color = depth = 0;
}

}  // namespace gl_detail
}  // namespace aclight
