// `aclight shaders --model M [--layout A|B] [--spirv] [--hlsl] [--msl] -o DIR` (docs/gpu.md
// "Exporting the shaders"): every program of shaders/ as the driver gets it (shader_source:
// the #includes resolved, the model's defines set), one self-contained GLSL file per stage,
// and on request the same stages as SPIR-V, HLSL and MSL (shader_cross.hpp).
#ifdef ACLIGHT_HAVE_GL

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <system_error>
#include <vector>

#include "aclight/file_io.hpp"
#include "aclight/gl_shaders.hpp"
#include "aclight/lighting.hpp"
#include "command.hpp"
#include "moment.hpp"
#include "shader_cross.hpp"

namespace aclight::cli {
inline namespace ACLIGHT_FILE_LOCAL {

struct ShadersArgs {
  std::string model;
  std::string layout = "B";
  std::string output;
  bool spirv = false;
  bool hlsl = false;
  bool msl = false;
};

struct OutFile {
  std::string name;
  std::vector<std::uint8_t> bytes;
};

std::vector<std::uint8_t> text_bytes(const std::string& text) {
  return {text.begin(), text.end()};
}

// The stage's source with two comment lines after #version (which stays the first line) saying
// what it is and how it was made.
std::string with_banner(const std::string& source, const std::string& what, const ShadersArgs& a) {
  const std::size_t eol = source.find('\n');
  const std::string banner =
      "// " + what + ", model " + a.model + ", uniform block Layout " + a.layout +
      ": exported by `aclight shaders`\n" +
      "// with the #includes resolved and the model's defines set (docs/gpu.md "
      "\"Exporting the shaders\").\n";
  return source.substr(0, eol + 1) + banner + source.substr(eol + 1);
}

int run_shaders(const ShadersArgs& a) {
  const std::optional<LightingModel> model = LightingModel::from_name(a.model);
  if (!model) {
    std::string names;
    for (std::string_view n : lighting_model_names())
      names += (names.empty() ? "" : ", ") + std::string(n);
    return fail_usage("--model: unknown model '" + a.model + "' (one of: " + names + ")");
  }
  if (a.layout != "A" && a.layout != "B")
    return fail_usage("--layout: '" + a.layout + "' is not A or B (docs/gpu.md \"Uniform block\")");
  const ShaderVariant variant =
      shader_variant_for(*model, a.layout == "A" ? UboLayout::kA : UboLayout::kB);

  // Everything is made in memory first, so a stage that fails to compile leaves DIR untouched.
  std::vector<OutFile> files;
  const bool cross = a.spirv || a.hlsl || a.msl;
  std::optional<GlslangProcess> glslang;
  if (cross) glslang.emplace();
  for (ProgramKind kind : all_program_kinds()) {
    for (bool fragment : {false, true}) {
      const std::string program(program_name(kind));
      const std::string stage = fragment ? "frag" : "vert";
      const std::string stem = program + "." + stage;
      Result<std::string> source = shader_source(kind, fragment, variant);
      if (!source) return fail(source.error());
      const std::string glsl = with_banner(
          *source, "The " + program + " program's " + (fragment ? "fragment" : "vertex") + " stage",
          a);
      files.push_back({stem, text_bytes(glsl)});
      if (!cross) continue;
      Result<std::vector<std::uint32_t>> spirv = glsl_to_spirv(*glslang, glsl, fragment, stem);
      if (!spirv) return fail(spirv.error());
      if (a.spirv) {
        const auto* p = reinterpret_cast<const std::uint8_t*>(spirv->data());
        files.push_back({stem + ".spv", {p, p + spirv->size() * sizeof(std::uint32_t)}});
      }
      const std::string entry = program + "_" + stage;
      if (a.hlsl) {
        Result<std::string> hlsl =
            spirv_to_source(*spirv, fragment, CrossTarget::kHlsl, "main", stem);
        if (!hlsl) return fail(hlsl.error());
        files.push_back({stem + ".hlsl", text_bytes(*hlsl)});
      }
      if (a.msl) {
        Result<std::string> msl = spirv_to_source(*spirv, fragment, CrossTarget::kMsl, entry, stem);
        if (!msl) return fail(msl.error());
        files.push_back({stem + ".metal", text_bytes(*msl)});
      }
    }
  }

  const std::filesystem::path dir(a.output);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    return fail("-o: cannot make the directory '" + a.output +
                "': " + (ec ? ec.message() : std::string("a file of that name exists")));
  }
  for (const OutFile& f : files) {
    const std::string path = (dir / f.name).string();
    if (Status st = write_file_atomic(path, f.bytes); !st) return fail(st.error());
    std::cout << path << "\n";
  }
  return 0;
}

CommandRegistrar reg{
    "shaders", "the GLSL of every program for a lighting model (and SPIR-V, HLSL, MSL)",
    [](CLI::App& app) -> Runner {
      auto a = std::make_shared<ShadersArgs>();
      app.add_option("--model", a->model,
                     "lighting model: retail-terrain, retail-object, seed, legacy-terrain, "
                     "legacy-mesh, legacy-sky")
          ->required();
      app.add_option("--layout", a->layout,
                     "uniform block layout: B (ambient pre-multiplied) or A (older clients)")
          ->capture_default_str();
      app.add_flag("--spirv", a->spirv, "also write each stage as SPIR-V (Vulkan 1.0), NAME.spv");
      app.add_flag("--hlsl", a->hlsl,
                   "also write each stage as HLSL (shader model 5.0), NAME.hlsl");
      app.add_flag("--msl", a->msl, "also write each stage as Metal (MSL), NAME.metal");
      app.add_option("-o,--output", a->output, "output directory (made if missing)")->required();
      return [a] { return run_shaders(*a); };
    }};

}  // namespace ACLIGHT_FILE_LOCAL
}  // namespace aclight::cli

#endif  // ACLIGHT_HAVE_GL
