// GLSL → SPIR-V → HLSL/MSL for `aclight shaders` (shader_cross.hpp, docs/gpu.md "Exporting the
// shaders"). Built with the GL renderer, as `shaders` is.
#ifdef ACLIGHT_HAVE_GL

#include "shader_cross.hpp"

#include <glslang/Include/glslang_c_interface.h>
#include <glslang/Public/resource_limits_c.h>
#include <spirv_cross_c.h>

#include <memory>

namespace aclight::cli {

namespace {

struct ShaderDeleter {
  void operator()(glslang_shader_t* s) const { glslang_shader_delete(s); }
};
struct ProgramDeleter {
  void operator()(glslang_program_t* p) const { glslang_program_delete(p); }
};
struct ContextDeleter {
  void operator()(spvc_context_s* c) const { spvc_context_destroy(c); }
};

Error cross_error(const std::string& name, const std::string& what, const char* log) {
  std::string message = name + ": " + what;
  if (log != nullptr && *log != '\0') message += ":\n" + std::string(log);
  return Error{ErrorCode::kUnsupported, message};
}

}  // namespace

GlslangProcess::GlslangProcess() {
  glslang_initialize_process();
}
GlslangProcess::~GlslangProcess() {
  glslang_finalize_process();
}

Result<std::vector<std::uint32_t>> glsl_to_spirv(const GlslangProcess&, const std::string& source,
                                                 bool fragment, const std::string& name) {
  glslang_input_t input{};
  input.language = GLSLANG_SOURCE_GLSL;
  input.stage = fragment ? GLSLANG_STAGE_FRAGMENT : GLSLANG_STAGE_VERTEX;
  input.client = GLSLANG_CLIENT_VULKAN;
  input.client_version = GLSLANG_TARGET_VULKAN_1_0;
  input.target_language = GLSLANG_TARGET_SPV;
  input.target_language_version = GLSLANG_TARGET_SPV_1_0;
  input.code = source.c_str();
  input.default_version = 100;
  input.default_profile = GLSLANG_NO_PROFILE;
  const auto messages =
      static_cast<glslang_messages_t>(GLSLANG_MSG_SPV_RULES_BIT | GLSLANG_MSG_VULKAN_RULES_BIT);
  input.messages = messages;
  input.resource = glslang_default_resource();
  const std::unique_ptr<glslang_shader_t, ShaderDeleter> shader(glslang_shader_create(&input));
  if (!shader) return cross_error(name, "glslang could not create a shader", nullptr);
  glslang_shader_set_options(shader.get(), GLSLANG_SHADER_AUTO_MAP_BINDINGS |
                                               GLSLANG_SHADER_AUTO_MAP_LOCATIONS |
                                               GLSLANG_SHADER_VULKAN_RULES_RELAXED);
  if (glslang_shader_preprocess(shader.get(), &input) == 0)
    return cross_error(name, "glslang preprocessing failed",
                       glslang_shader_get_info_log(shader.get()));
  if (glslang_shader_parse(shader.get(), &input) == 0)
    return cross_error(name, "glslang compilation failed",
                       glslang_shader_get_info_log(shader.get()));
  const std::unique_ptr<glslang_program_t, ProgramDeleter> program(glslang_program_create());
  glslang_program_add_shader(program.get(), shader.get());
  if (glslang_program_link(program.get(), messages) == 0)
    return cross_error(name, "glslang linking failed", glslang_program_get_info_log(program.get()));
  if (glslang_program_map_io(program.get()) == 0)
    return cross_error(name, "glslang could not map the inputs, outputs and bindings",
                       glslang_program_get_info_log(program.get()));
  glslang_program_SPIRV_generate(program.get(), input.stage);
  std::vector<std::uint32_t> words(glslang_program_SPIRV_get_size(program.get()));
  glslang_program_SPIRV_get(program.get(), words.data());
  return words;
}

Result<std::string> spirv_to_source(const std::vector<std::uint32_t>& spirv, bool fragment,
                                    CrossTarget target, const std::string& entry,
                                    const std::string& name) {
  spvc_context raw = nullptr;
  if (spvc_context_create(&raw) != SPVC_SUCCESS)
    return cross_error(name, "SPIRV-Cross could not create a context", nullptr);
  const std::unique_ptr<spvc_context_s, ContextDeleter> context(raw);
  const auto failed = [&](const std::string& what) {
    return cross_error(name, "SPIRV-Cross " + what,
                       spvc_context_get_last_error_string(context.get()));
  };
  spvc_parsed_ir ir = nullptr;
  if (spvc_context_parse_spirv(context.get(), spirv.data(), spirv.size(), &ir) != SPVC_SUCCESS)
    return failed("could not parse the SPIR-V");
  spvc_compiler compiler = nullptr;
  const spvc_backend backend = target == CrossTarget::kHlsl ? SPVC_BACKEND_HLSL : SPVC_BACKEND_MSL;
  if (spvc_context_create_compiler(context.get(), backend, ir, SPVC_CAPTURE_MODE_TAKE_OWNERSHIP,
                                   &compiler) != SPVC_SUCCESS)
    return failed("could not create the compiler");
  spvc_compiler_options options = nullptr;
  if (spvc_compiler_create_compiler_options(compiler, &options) != SPVC_SUCCESS)
    return failed("could not create the options");
  if (target == CrossTarget::kHlsl &&
      spvc_compiler_options_set_uint(options, SPVC_COMPILER_OPTION_HLSL_SHADER_MODEL, 50) !=
          SPVC_SUCCESS)
    return failed("rejected shader model 5.0");
  if (spvc_compiler_install_compiler_options(compiler, options) != SPVC_SUCCESS)
    return failed("rejected the options");
  const SpvExecutionModel model = fragment ? SpvExecutionModelFragment : SpvExecutionModelVertex;
  if (target == CrossTarget::kMsl &&
      spvc_compiler_rename_entry_point(compiler, "main", entry.c_str(), model) != SPVC_SUCCESS)
    return failed("could not rename the entry point");
  const char* out = nullptr;
  if (spvc_compiler_compile(compiler, &out) != SPVC_SUCCESS || out == nullptr)
    return failed(target == CrossTarget::kHlsl ? "could not write HLSL" : "could not write MSL");
  return std::string(out);
}

}  // namespace aclight::cli

#endif  // ACLIGHT_HAVE_GL
