// `aclight shaders` (docs/gpu.md "Exporting the shaders"): each written GLSL file is the stage
// exactly as the driver gets it (shader_source) with two comment lines after #version; bad
// arguments are usage errors that write nothing. That every file compiles as written with
// glslangValidator and goes on to SPIR-V, HLSL and MSL is the `shaders.export.*` ctests
// (cmake/ShaderExportCheck.cmake).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "aclight/gl_shaders.hpp"
#include "gpu/gl_test_support.hpp"
#include "support/cli_runner.hpp"
#include "support/temp_dir.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

#ifdef ACLIGHT_CLI

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The text without its lines 2 and 3 (the banner).
std::string without_banner(const std::string& text) {
  const std::size_t l1 = text.find('\n');
  const std::size_t l2 = l1 == std::string::npos ? l1 : text.find('\n', l1 + 1);
  const std::size_t l3 = l2 == std::string::npos ? l2 : text.find('\n', l2 + 1);
  if (l3 == std::string::npos) return {};
  return text.substr(0, l1 + 1) + text.substr(l3 + 1);
}

TEST(ShadersCli, EachFileIsTheDriversSourceUnderABanner) {
  test::TempDir dir;
  const std::string out = dir.file("legacy-mesh.A");
  const test::CliRun run =
      test::run_cli("shaders --model legacy-mesh --layout A -o \"" + out + "\"");
  ASSERT_EQ(run.code, 0) << run.err;
  // legacy-mesh lights per pixel in float, no byte truncation (docs/gpu.md "Shaders"), and
  // --layout A selects the Layout A block: ACLIGHT_PER_PIXEL and ACLIGHT_UBO_LAYOUT_A.
  const ShaderVariant variant{false, true, UboLayout::kA};
  EXPECT_EQ(
      shader_variant_for(LightingModel::preset(LightingModelKind::kLegacyMesh), UboLayout::kA),
      variant);
  // Six programs (terrain, mesh, mesh_instanced, sky, interior, object), two stages each: twelve
  // files, each named on stdout.
  std::string listed;
  int files = 0;
  for (ProgramKind kind : all_program_kinds()) {
    for (bool fragment : {false, true}) {
      const std::string name = std::string(program_name(kind)) + (fragment ? ".frag" : ".vert");
      const std::filesystem::path path = std::filesystem::path(out) / name;
      ASSERT_TRUE(std::filesystem::exists(path)) << name;
      const std::string text = read_text(path);
      auto expected = shader_source(kind, fragment, variant);
      ASSERT_TRUE(expected.ok()) << expected.error().message;
      EXPECT_EQ(without_banner(text), *expected) << name;
      EXPECT_EQ(text.rfind("#version 410 core\n// The " + std::string(program_name(kind)) +
                               " program's " + (fragment ? "fragment" : "vertex") +
                               " stage, model legacy-mesh, uniform block Layout A",
                           0),
                0u)
          << name;
      listed += path.string() + "\n";
      ++files;
    }
  }
  EXPECT_EQ(files, 12);
  EXPECT_EQ(run.out, listed);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(out), {}), 12);
}

TEST(ShadersCli, BadArgumentsAreUsageErrorsThatWriteNothing) {
  test::TempDir dir;
  const std::string out = dir.file("never");
  struct Case {
    std::string args;
    std::string message;
  };
  const Case cases[] = {
      {"--model retail", "--model: unknown model 'retail' (one of: "},
      {"--model seed --layout C", "--layout: 'C' is not A or B"},
      {"--model seed --layout b", "--layout: 'b' is not A or B"},
      {"--layout A", "--model is required"},
  };
  for (const Case& c : cases) {
    const test::CliRun run = test::run_cli("shaders " + c.args + " -o \"" + out + "\"");
    EXPECT_EQ(run.code, 2) << c.args << ": " << run.err;
    EXPECT_NE(run.err.find(c.message), std::string::npos) << c.args << ": " << run.err;
    EXPECT_TRUE(run.out.empty()) << c.args;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.args;
  }
}

TEST(ShadersCli, AnOutputThatIsAFileIsAnError) {
  test::TempDir dir;
  const std::string out = dir.file("plain_file");
  { std::ofstream(out) << "keep"; }
  const test::CliRun run = test::run_cli("shaders --model seed -o \"" + out + "\"");
  EXPECT_EQ(run.code, 1) << run.err;
  EXPECT_NE(run.err.find("-o: cannot make the directory '" + out + "'"), std::string::npos)
      << run.err;
  EXPECT_TRUE(run.out.empty());
  EXPECT_EQ(read_text(out), "keep");
}

#endif  // ACLIGHT_CLI

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
