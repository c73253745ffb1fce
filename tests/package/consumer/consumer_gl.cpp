// Links aclight::aclight_gl from the installed tree and opens a headless context, so its EGL,
// OpenGL and cairo dependencies must all resolve.
#include <aclight/gl.hpp>
#include <cstdio>

int main() {
  auto ctx = aclight::GlContext::create();
  if (!ctx) {
    std::fprintf(stderr, "GlContext::create: %s\n", ctx.error().message.c_str());
    return 1;
  }
  std::printf("aclight_gl: %s, %zu embedded shaders\n", (*ctx)->renderer().c_str(),
              aclight::embedded_shader_names().size());
  return 0;
}
