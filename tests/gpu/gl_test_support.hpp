// Shared by the GL tests: one EGL context per process, or a clean skip when no EGL device can
// be created at all.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "aclight/gl.hpp"
#include "aclight/gl_testing.hpp"

namespace aclight::test {

inline GlContext* gl_context(std::string* why) {
  static std::unique_ptr<GlContext> ctx;
  static std::string error;
  static bool tried = false;
  if (!tried) {
    tried = true;
    auto r = GlContext::create();
    if (r) {
      ctx = std::move(*r);
    } else {
      error = r.error().message;
    }
  }
  if (why != nullptr) *why = error;
  return ctx.get();
}

}  // namespace aclight::test

#define ACLIGHT_REQUIRE_GL(ctx)                                         \
  std::string acl_gl_why;                                               \
  ::aclight::GlContext* ctx = ::aclight::test::gl_context(&acl_gl_why); \
  if (ctx == nullptr) GTEST_SKIP() << "no EGL device could be created: " << acl_gl_why
