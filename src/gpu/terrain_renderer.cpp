// TerrainRenderer: uploads a TerrainScene once, then draws frames into an offscreen framebuffer:
// cleared to black as retail clears (or the non-retail gradient sky), then every block with its
// own vertex normals, lit by the shaders from a SceneLightingUbo built for this frame, with
// retail's radial vertex fog (docs/gpu.md "Fog").
#include <cstring>
#include <map>

#include "aclight/fog.hpp"
#include "aclight/gl_object_lighting.hpp"
#include "gpu/gl_internal.hpp"

namespace aclight {

struct TerrainRenderer::Impl {
  gl_detail::Framebuffer fb;
  GLuint vao = 0, vbo = 0, ibo = 0, ubo = 0, sky_vao = 0;
  GLsizei index_count = 0;
  std::map<std::tuple<bool, bool, int>, GLuint> programs;
  GLuint sky_program = 0;

  ~Impl() {
    for (auto& [k, p] : programs) glDeleteProgram(p);
    if (sky_program != 0) glDeleteProgram(sky_program);
    if (ubo != 0) glDeleteBuffers(1, &ubo);
    if (ibo != 0) glDeleteBuffers(1, &ibo);
    if (vbo != 0) glDeleteBuffers(1, &vbo);
    if (vao != 0) glDeleteVertexArrays(1, &vao);
    if (sky_vao != 0) glDeleteVertexArrays(1, &sky_vao);
    fb.destroy();
  }

  Result<GLuint> program(const ShaderVariant& v) {
    const auto key = std::make_tuple(v.truncate_bytes, v.per_pixel, static_cast<int>(v.layout));
    if (auto it = programs.find(key); it != programs.end()) return it->second;
    ACLIGHT_TRY_ASSIGN(const GLuint p, gl_detail::build_program(ProgramKind::kTerrain, v));
    programs[key] = p;
    return p;
  }
};

namespace {

struct Vertex {
  float position[3];
  float normal[3];
  std::uint8_t albedo[4];
};
static_assert(sizeof(Vertex) == 28);

void set_mat4(GLuint p, const char* name, const Mat4& m) {
  const GLint loc = glGetUniformLocation(p, name);
  if (loc >= 0) glUniformMatrix4fv(loc, 1, GL_FALSE, m.m.data());
}

}  // namespace

TerrainRenderer::TerrainRenderer() : impl_(std::make_unique<Impl>()) {}
TerrainRenderer::~TerrainRenderer() = default;

Result<std::unique_ptr<TerrainRenderer>> TerrainRenderer::create(GlContext&,
                                                                 const TerrainScene& scene,
                                                                 int width, int height) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) {
    return Error{ErrorCode::kBadValue, "image size " + std::to_string(width) + "x" +
                                           std::to_string(height) + " out of range (1..16384)"};
  }
  std::unique_ptr<TerrainRenderer> r(new TerrainRenderer());
  Impl& s = *r->impl_;
  ACLIGHT_TRY(s.fb.create(width, height));

  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;
  for (const TerrainBlock& b : scene.blocks) {
    const auto base = static_cast<std::uint32_t>(vertices.size());
    const float ox = b.origin_x() - scene.origin_x, oy = b.origin_y() - scene.origin_y;
    for (std::size_t v = 0; v < b.positions.size(); ++v) {
      const Vec3 p = b.positions[v], n = b.vertex_normals[v];
      const Color8 a = terrain_albedo(b.terrain_type[v]);
      vertices.push_back(Vertex{{ox + p.x, oy + p.y, p.z}, {n.x, n.y, n.z}, {a.r, a.g, a.b, 255}});
    }
    for (const auto& t : b.triangles) {
      for (std::uint16_t i : t) indices.push_back(base + i);
    }
  }
  s.index_count = static_cast<GLsizei>(indices.size());
  glGenVertexArrays(1, &s.vao);
  glBindVertexArray(s.vao);
  glGenBuffers(1, &s.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, s.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
               vertices.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &s.ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, s.ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * 4), indices.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<void*>(offsetof(Vertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<void*>(offsetof(Vertex, normal)));
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(Vertex),
                        reinterpret_cast<void*>(offsetof(Vertex, albedo)));
  glGenVertexArrays(1, &s.sky_vao);
  glGenBuffers(1, &s.ubo);
  glBindBuffer(GL_UNIFORM_BUFFER, s.ubo);
  glBufferData(GL_UNIFORM_BUFFER, sizeof(SceneLightingUbo), nullptr, GL_DYNAMIC_DRAW);
  ACLIGHT_TRY_ASSIGN(s.sky_program, gl_detail::build_program(ProgramKind::kSky, ShaderVariant{}));
  if (glGetError() != GL_NO_ERROR) return gl_detail::gl_error("uploading the terrain");
  return r;
}

Status TerrainRenderer::draw(const AtmosphereSnapshot& snapshot,
                             const TerrainRenderSettings& settings) {
  Impl& s = *impl_;
  const ShaderVariant variant = shader_variant_for(settings.model, settings.layout);
  ACLIGHT_TRY_ASSIGN(const GLuint prog, s.program(variant));

  // The uniform block, built for this frame (the ambient is multiplied here, never at load).
  const SceneLightingUbo ubo = SceneLightingUbo::build(snapshot, settings.model, settings.layout);
  glBindBuffer(GL_UNIFORM_BUFFER, s.ubo);
  glBufferSubData(GL_UNIFORM_BUFFER, 0, sizeof ubo, &ubo);
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, s.ubo);

  glBindFramebuffer(GL_FRAMEBUFFER, s.fb.fbo);
  glViewport(0, 0, s.fb.width, s.fb.height);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);  // retail clears the back buffer to black
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);

  const Mat4 view_proj = settings.camera.proj * settings.camera.view;
  if (settings.sky == SkyMode::kGradient) {
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glUseProgram(s.sky_program);
    set_mat4(s.sky_program, "u_inv_view_proj", inverse(view_proj));
    const Vec3 sun = snapshot.sun;
    const Color8 sc = snapshot.dir_color_raw;
    glUniform3f(glGetUniformLocation(s.sky_program, "u_sun_dir"), sun.x, sun.y, sun.z);
    glUniform3f(glGetUniformLocation(s.sky_program, "u_sun_color"), sc.r / 255.0f, sc.g / 255.0f,
                sc.b / 255.0f);
    glBindVertexArray(s.sky_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDepthMask(GL_TRUE);
  }

  // The sky pass and the objects (SceneDrawList): D3D-lit with the outdoor light set.
  const SceneDrawList* scene = settings.scene;
  if (scene != nullptr && scene->renderer == nullptr)
    return Error{ErrorCode::kBadValue, "a scene draw list needs its ObjectRenderer"};
  ObjectRenderer::Pass object_pass;
  object_pass.camera = settings.camera;
  HardwareLightingUbo object_lights{};
  if (scene != nullptr) {
    object_lights =
        HardwareLightingUbo::build(outdoor_object_lighting(snapshot, scene->red_only_ambient));
  }
  object_pass.lights = &object_lights;
  const bool top_view = !settings.camera.perspective;
  auto draw_sky = [&](const std::vector<ObjectDraw>& draws, const SkyPassState& st) -> Status {
    object_pass.sky = true;
    object_pass.far_scale = st.far_scale;
    // Fog on the sky only as the pass sets it (m_override_enabled).
    object_pass.fog = fog_applies(snapshot.fog_on && settings.fog && st.fog_enable, top_view,
                                  /*additive_surface=*/false);
    return scene->renderer->draw(draws, object_pass);
  };
  // The before pass comes first in retail (GameSky::Draw(0) before the landblocks). The terrain is
  // opaque and overwrites it, so it is drawn right after the terrain, only where the terrain left
  // the clear depth: the same pixels, without shading the sky under the ground.
  const bool sky_before =
      scene != nullptr && settings.sky == SkyMode::kRetail && !scene->sky_before.empty();

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, s.ubo);
  glUseProgram(prog);
  set_mat4(prog, "u_view", settings.camera.view);
  set_mat4(prog, "u_proj", settings.camera.proj);
  const bool fog = fog_applies(snapshot.fog_on && settings.fog, top_view,
                               /*additive_surface=*/false);
  glUniform1i(glGetUniformLocation(prog, "u_fog"), fog ? 1 : 0);
  const Vec3 eye = settings.camera.eye;
  glUniform3f(glGetUniformLocation(prog, "u_eye"), eye.x, eye.y, eye.z);
  glBindVertexArray(s.vao);
  if (settings.albedo == AlbedoMode::kPalette) {
    glEnableVertexAttribArray(2);
  } else {
    glDisableVertexAttribArray(2);
    glVertexAttrib4f(2, 1.0f, 1.0f, 1.0f, 1.0f);
  }
  glDrawElements(GL_TRIANGLES, s.index_count, GL_UNSIGNED_INT, nullptr);
  if (sky_before) {
    object_pass.only_uncovered = true;
    ACLIGHT_TRY(draw_sky(scene->sky_before, scene->before_state));
    object_pass.only_uncovered = false;
  }
  if (scene != nullptr) {
    if (!scene->objects.empty()) {
      object_pass.sky = false;
      object_pass.fog = fog;
      ACLIGHT_TRY(scene->renderer->draw(scene->objects, object_pass));
    }
    if (settings.sky == SkyMode::kRetail && scene->after_drawn && !scene->sky_after.empty()) {
      ACLIGHT_TRY(draw_sky(scene->sky_after, scene->after_state));
    }
  }
  glFinish();
  if (glGetError() != GL_NO_ERROR) return gl_detail::gl_error("drawing the terrain");
  return {};
}

RgbaImage TerrainRenderer::read_image() const {
  const Impl& s = *impl_;
  RgbaImage img;
  img.width = s.fb.width;
  img.height = s.fb.height;
  img.rgba.resize(static_cast<std::size_t>(img.width) * img.height * 4);
  std::vector<std::uint8_t> raw(img.rgba.size());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, s.fb.fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, img.width, img.height, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
  // GL rows go bottom to top; images go top to bottom.
  const std::size_t row = static_cast<std::size_t>(img.width) * 4;
  for (int y = 0; y < img.height; ++y) {
    std::memcpy(&img.rgba[static_cast<std::size_t>(y) * row],
                &raw[static_cast<std::size_t>(img.height - 1 - y) * row], row);
  }
  return img;
}

Result<RgbaImage> render_terrain(GlContext& context, const TerrainScene& scene,
                                 const AtmosphereSnapshot& snapshot,
                                 const TerrainRenderSettings& settings) {
  ACLIGHT_TRY_ASSIGN(const std::unique_ptr<TerrainRenderer> renderer,
                     TerrainRenderer::create(context, scene, settings.width, settings.height));
  ACLIGHT_TRY(renderer->draw(snapshot, settings));
  return renderer->read_image();
}

}  // namespace aclight
