// Every program, every variant, compiles and links on the real driver (llvmpipe in CI).
#include "gpu/gl_test_support.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

TEST(GlProgramTests, ContextIsHeadlessCore41) {
  ACLIGHT_REQUIRE_GL(ctx);
  EXPECT_FALSE(ctx->renderer().empty());
  std::printf("GL_RENDERER: %s\nGL_VERSION: %s\n", ctx->renderer().c_str(), ctx->version().c_str());
  // What GlContext::create asks EGL for: a core profile of at least 4.1 (the shaders' #version
  // 410 core; a driver may give a newer compatible version), current with no window or pbuffer
  // surface bound.
  const GlContextInfo info = gl_context_info(*ctx);
  EXPECT_TRUE(info.major > 4 || (info.major == 4 && info.minor >= 1))
      << "GL " << info.major << "." << info.minor;
  EXPECT_TRUE(info.core_profile);
  EXPECT_TRUE(info.surfaceless);
  // GL_VERSION begins with the same "major.minor" the integer queries give.
  EXPECT_EQ(ctx->version().rfind(std::to_string(info.major) + "." + std::to_string(info.minor), 0),
            0u)
      << ctx->version();
}

TEST(GlProgramTests, EveryProgramCompilesAndLinks) {
  ACLIGHT_REQUIRE_GL(ctx);
  for (ProgramKind kind : all_program_kinds()) {
    for (bool truncate : {false, true}) {
      for (bool per_pixel : {false, true}) {
        for (UboLayout layout : {UboLayout::kA, UboLayout::kB}) {
          const ShaderVariant v{truncate, per_pixel, layout};
          Status st = check_program(*ctx, kind, v);
          EXPECT_TRUE(st.ok()) << program_name(kind) << " truncate=" << truncate
                               << " per_pixel=" << per_pixel << ": "
                               << (st ? "" : st.error().message);
        }
      }
    }
  }
}

TEST(GlProgramTests, SpliceInsertsIncludesAndDefines) {
  auto src = shader_source(ProgramKind::kTerrain, false, ShaderVariant{true, false, UboLayout::kA});
  ASSERT_TRUE(src.ok()) << src.error().message;
  EXPECT_EQ(
      src->rfind(
          "#version 410 core\n#define ACLIGHT_TRUNCATE_BYTES 1\n#define ACLIGHT_UBO_LAYOUT_A 1\n",
          0),
      0u);
  EXPECT_EQ(src->find("#include"), std::string::npos);
  EXPECT_NE(src->find("uniform SceneLighting"), std::string::npos);
  EXPECT_NE(src->find("vec3 acl_light(vec3 n, vec3 p)"), std::string::npos);
  // The formula is in exactly one file: lighting.glsl is spliced once per stage.
  const auto first = src->find("vec3 acl_light(vec3 n, vec3 p)");
  EXPECT_EQ(src->find("vec3 acl_light(vec3 n, vec3 p)", first + 1), std::string::npos);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
