// The embedded shaders (shaders/, compiled into the library by cmake/Embed.cmake), the
// `#include "x"` splice, the variant defines, and program building.
#include <cstddef>
#include <set>
#include <sstream>

#include "gpu/gl_internal.hpp"

namespace aclight::embedded {
#define ACLIGHT_SHADER(sym)         \
  extern const unsigned char sym[]; \
  extern const std::size_t sym##_size;
ACLIGHT_SHADER(shader_lighting_glsl)
ACLIGHT_SHADER(shader_vertex_common_glsl)
ACLIGHT_SHADER(shader_surface_glsl)
ACLIGHT_SHADER(shader_vertex_color_frag)
ACLIGHT_SHADER(shader_terrain_vert)
ACLIGHT_SHADER(shader_terrain_frag)
ACLIGHT_SHADER(shader_mesh_vert)
ACLIGHT_SHADER(shader_mesh_instanced_vert)
ACLIGHT_SHADER(shader_sky_vert)
ACLIGHT_SHADER(shader_sky_frag)
ACLIGHT_SHADER(shader_d3d_lighting_glsl)
ACLIGHT_SHADER(shader_interior_vert)
ACLIGHT_SHADER(shader_interior_frag)
ACLIGHT_SHADER(shader_object_vert)
ACLIGHT_SHADER(shader_object_frag)
#undef ACLIGHT_SHADER
}  // namespace aclight::embedded

namespace aclight {

namespace {

struct EmbeddedFile {
  const char* name;
  const unsigned char* data;
  const std::size_t* size;
};

#define ACLIGHT_FILE(name, sym)                \
  EmbeddedFile {                               \
    name, embedded::sym, &embedded::sym##_size \
  }
const EmbeddedFile kFiles[] = {
    ACLIGHT_FILE("lighting.glsl", shader_lighting_glsl),
    ACLIGHT_FILE("vertex_common.glsl", shader_vertex_common_glsl),
    ACLIGHT_FILE("surface.glsl", shader_surface_glsl),
    ACLIGHT_FILE("vertex_color.frag", shader_vertex_color_frag),
    ACLIGHT_FILE("terrain.vert", shader_terrain_vert),
    ACLIGHT_FILE("terrain.frag", shader_terrain_frag),
    ACLIGHT_FILE("mesh.vert", shader_mesh_vert),
    ACLIGHT_FILE("mesh_instanced.vert", shader_mesh_instanced_vert),
    ACLIGHT_FILE("sky.vert", shader_sky_vert),
    ACLIGHT_FILE("sky.frag", shader_sky_frag),
    ACLIGHT_FILE("d3d_lighting.glsl", shader_d3d_lighting_glsl),
    ACLIGHT_FILE("interior.vert", shader_interior_vert),
    ACLIGHT_FILE("interior.frag", shader_interior_frag),
    ACLIGHT_FILE("object.vert", shader_object_vert),
    ACLIGHT_FILE("object.frag", shader_object_frag),
};
#undef ACLIGHT_FILE

const EmbeddedFile* find_file(std::string_view name) {
  for (const auto& f : kFiles) {
    if (name == f.name) return &f;
  }
  return nullptr;
}

// Replaces each line `#include "x"` with the embedded file x, recursively; a file already
// spliced is skipped (a pragma-once rule), an unknown one is an error.
Status splice(std::string_view name, std::set<std::string>& seen, std::string& out) {
  const EmbeddedFile* f = find_file(name);
  if (f == nullptr)
    return Error{ErrorCode::kNotFound,
                 "shader include \"" + std::string(name) + "\" is not embedded"};
  if (!seen.insert(std::string(name)).second) return {};
  std::istringstream in(std::string(reinterpret_cast<const char*>(f->data), *f->size));
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto first = line.find_first_not_of(" \t");
    if (first != std::string::npos && line.compare(first, 8, "#include") == 0) {
      const auto q1 = line.find('"', first);
      const auto q2 = q1 == std::string::npos ? q1 : line.find('"', q1 + 1);
      if (q2 == std::string::npos) {
        return Error{ErrorCode::kParse,
                     std::string(name) + ":" + std::to_string(number) + ": malformed #include"};
      }
      ACLIGHT_TRY(splice(line.substr(q1 + 1, q2 - q1 - 1), seen, out));
      continue;
    }
    out += line;
    out += '\n';
  }
  return {};
}

}  // namespace

std::span<const ProgramKind> all_program_kinds() {
  static constexpr ProgramKind kAll[] = {ProgramKind::kTerrain,       ProgramKind::kMesh,
                                         ProgramKind::kMeshInstanced, ProgramKind::kSky,
                                         ProgramKind::kInterior,      ProgramKind::kObject};
  return kAll;
}

std::string_view program_name(ProgramKind kind) {
  switch (kind) {
    case ProgramKind::kTerrain:
      return "terrain";
    case ProgramKind::kMesh:
      return "mesh";
    case ProgramKind::kMeshInstanced:
      return "mesh_instanced";
    case ProgramKind::kSky:
      return "sky";
    case ProgramKind::kInterior:
      return "interior";
    case ProgramKind::kObject:
      return "object";
  }
  return "terrain";
}

namespace {

// The file a stage of `kind` is built from: mesh and mesh_instanced share one fragment shader
// (the interpolated vertex colour, surface.glsl); terrain has its own (the cell's texture,
// docs/terrain-texture.md "Drawing"), as do the others.
std::string stage_file(ProgramKind kind, bool fragment) {
  if (!fragment) return std::string(program_name(kind)) + ".vert";
  switch (kind) {
    case ProgramKind::kTerrain:
      return "terrain.frag";
    case ProgramKind::kMesh:
    case ProgramKind::kMeshInstanced:
      return "vertex_color.frag";
    case ProgramKind::kSky:
    case ProgramKind::kInterior:
    case ProgramKind::kObject:
      break;
  }
  return std::string(program_name(kind)) + ".frag";
}

}  // namespace

std::vector<std::string> embedded_shader_names() {
  std::vector<std::string> names;
  for (const auto& f : kFiles) names.emplace_back(f.name);
  return names;
}

ShaderVariant shader_variant_for(const LightingModel& model, UboLayout layout) {
  ShaderVariant v;
  v.truncate_bytes = model.kind == LightingModelKind::kRetailTerrain;
  v.per_pixel = model.kind == LightingModelKind::kLegacyMesh;
  v.layout = layout;
  return v;
}

Result<std::string> shader_source(ProgramKind kind, bool fragment, const ShaderVariant& variant) {
  const std::string name = stage_file(kind, fragment);
  std::set<std::string> seen;
  std::string body;
  ACLIGHT_TRY(splice(name, seen, body));
  // The defines go right after the #version line (which must stay first).
  std::string defines;
  if (variant.truncate_bytes) defines += "#define ACLIGHT_TRUNCATE_BYTES 1\n";
  if (variant.per_pixel) defines += "#define ACLIGHT_PER_PIXEL 1\n";
  if (variant.layout == UboLayout::kA) defines += "#define ACLIGHT_UBO_LAYOUT_A 1\n";
  const auto eol = body.find('\n');
  if (body.compare(0, 8, "#version") != 0 || eol == std::string::npos) {
    return Error{ErrorCode::kParse, name + ": the first line must be #version"};
  }
  body.insert(eol + 1, defines);
  return body;
}

namespace gl_detail {

namespace {

// The info log of a shader or a program (glGetShaderiv/glGetShaderInfoLog or the Program pair).
template <class GetIv, class GetLog>
std::string info_log(GLuint object, GetIv get_iv, GetLog get_log) {
  GLint len = 0;
  get_iv(object, GL_INFO_LOG_LENGTH, &len);
  std::string log(static_cast<std::size_t>(len > 0 ? len : 1), '\0');
  get_log(object, len, nullptr, log.data());
  return log;
}

Result<GLuint> compile(GLenum stage, const std::string& source, const std::string& name) {
  GLuint s = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = info_log(s, glGetShaderiv, glGetShaderInfoLog);
    glDeleteShader(s);
    return Error{ErrorCode::kGl, "compiling " + name + ": " + log};
  }
  return s;
}

}  // namespace

Result<GLuint> build_program(ProgramKind kind, const ShaderVariant& variant,
                             std::span<const char* const> feedback_varyings) {
  const std::string base(program_name(kind));
  ACLIGHT_TRY_ASSIGN(const std::string vs_src, shader_source(kind, false, variant));
  ACLIGHT_TRY_ASSIGN(const std::string fs_src, shader_source(kind, true, variant));
  ACLIGHT_TRY_ASSIGN(const GLuint vs, compile(GL_VERTEX_SHADER, vs_src, stage_file(kind, false)));
  auto fs = compile(GL_FRAGMENT_SHADER, fs_src, stage_file(kind, true));
  if (!fs) {
    glDeleteShader(vs);
    return fs.error();
  }
  GLuint p = glCreateProgram();
  glAttachShader(p, vs);
  glAttachShader(p, *fs);
  if (!feedback_varyings.empty()) {
    glTransformFeedbackVaryings(p, static_cast<GLsizei>(feedback_varyings.size()),
                                feedback_varyings.data(), GL_INTERLEAVED_ATTRIBS);
  }
  glLinkProgram(p);
  glDeleteShader(vs);
  glDeleteShader(*fs);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = info_log(p, glGetProgramiv, glGetProgramInfoLog);
    glDeleteProgram(p);
    return Error{ErrorCode::kGl, "linking " + base + ": " + log};
  }
  bind_lighting_block(p);
  return p;
}

void bind_lighting_block(GLuint program) {
  const GLuint index = glGetUniformBlockIndex(program, "SceneLighting");
  if (index != GL_INVALID_INDEX) glUniformBlockBinding(program, index, 0);
  // The hardware lights of interior.vert (d3d_lighting.glsl) at binding point 1.
  const GLuint hw = glGetUniformBlockIndex(program, "HardwareLighting");
  if (hw != GL_INVALID_INDEX) glUniformBlockBinding(program, hw, 1);
}

}  // namespace gl_detail

Status check_program(GlContext&, ProgramKind kind, const ShaderVariant& variant) {
  ACLIGHT_TRY_ASSIGN(const GLuint p, gl_detail::build_program(kind, variant));
  glDeleteProgram(p);
  return {};
}

}  // namespace aclight
