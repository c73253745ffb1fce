// TerrainRenderer: uploads a TerrainScene once, then draws frames into an offscreen framebuffer:
// cleared to black as retail clears (or the non-retail gradient sky), then every block with its
// own vertex normals, lit by the shaders from a SceneLightingUbo built for this frame, with
// retail's radial vertex fog (docs/gpu.md "Fog"); with AlbedoMode::kRetail each cell's TexMerge
// texture from an array texture, MODULATE (docs/terrain-texture.md "Drawing").
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <map>

#include "aclight/fog.hpp"
#include "aclight/gl_object_lighting.hpp"
#include "gpu/gl_internal.hpp"

namespace aclight {

struct TerrainRenderer::Impl {
  gl_detail::Framebuffer fb;
  GLuint vao = 0, vbo = 0, ibo = 0, ubo = 0, sky_vao = 0, uv_vbo = 0;
  GLsizei index_count = 0;
  // Per cell, in vertex-buffer order (4 vertices each): its pcode, block and cell index, and the
  // six vertex indices of its two triangles.
  struct Cell {
    std::uint32_t pcode = 0;
    std::uint32_t block_id = 0;
    int cx = 0, cy = 0;
    std::array<std::uint32_t, 6> indices{};
  };
  std::vector<Cell> cells;
  std::vector<float> uvs;  // u, v, layer per vertex (the uv_vbo's contents)
  // Textured draws: one per array texture, over a contiguous range of the index buffer.
  struct Group {
    GLuint texture = 0;
    GLsizei first = 0, count = 0;  // in indices
  };
  std::vector<Group> groups;
  std::vector<GLuint> textures;

  void delete_textures() {
    if (!textures.empty()) glDeleteTextures(static_cast<GLsizei>(textures.size()), textures.data());
    textures.clear();
    groups.clear();
  }
  std::map<std::tuple<bool, bool, int>, GLuint> programs;
  GLuint sky_program = 0;

  ~Impl() {
    delete_textures();
    if (uv_vbo != 0) glDeleteBuffers(1, &uv_vbo);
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
  std::vector<float>& uvs = s.uvs;
  // Four vertices per cell (SW, SE, NE, NW), each a copy of the block vertex with the cell's UV
  // corner (CLandBlockStruct::land_uvs with TexMerge's rotation 0: u = x - cx west to east,
  // v = 1 - (y - cy) north to south), so every cell has its own UV square. The copies light
  // exactly as the shared vertex would (same position and normal).
  for (std::size_t bi = 0; bi < scene.blocks.size(); ++bi) {
    const TerrainBlock& b = scene.blocks[bi];
    const float ox = b.origin_x() - scene.origin_x, oy = b.origin_y() - scene.origin_y;
    const int spc = b.side_cell_count, svc = b.side_vertex_count;
    const std::vector<std::uint32_t>* codes =
        bi < scene.cell_pcodes.size() ? &scene.cell_pcodes[bi] : nullptr;
    for (int cx = 0; cx < spc; ++cx) {
      for (int cy = 0; cy < spc; ++cy) {
        const int c = cy + cx * spc;
        const auto base = static_cast<std::uint32_t>(vertices.size());
        const int corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};  // SW, SE, NE, NW
        for (const auto& k : corner) {
          const std::size_t v = static_cast<std::size_t>((cx + k[0]) * svc + cy + k[1]);
          const Vec3 p = b.positions[v], n = b.vertex_normals[v];
          const Color8 a = terrain_albedo(b.terrain_type[v]);
          vertices.push_back(
              Vertex{{ox + p.x, oy + p.y, p.z}, {n.x, n.y, n.z}, {a.r, a.g, a.b, 255}});
          uvs.insert(uvs.end(), {static_cast<float>(k[0]), static_cast<float>(1 - k[1]), 0.0f});
        }
        Impl::Cell cell;
        cell.pcode = codes && static_cast<std::size_t>(c) < codes->size() ? (*codes)[c] : 0;
        cell.block_id = b.block_id;
        cell.cx = cx;
        cell.cy = cy;
        for (int t = 0; t < 2; ++t) {
          for (int i = 0; i < 3; ++i) {
            const int v = b.triangles[static_cast<std::size_t>(2 * c + t)][i];
            const int dx = v / svc - cx, dy = v % svc - cy;
            const int k = dy == 0 ? dx : 3 - dx;  // (0,0) SW, (1,0) SE, (1,1) NE, (0,1) NW
            cell.indices[static_cast<std::size_t>(3 * t + i)] =
                base + static_cast<std::uint32_t>(k);
          }
        }
        for (std::uint32_t i : cell.indices) indices.push_back(i);
        s.cells.push_back(cell);
      }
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
  glGenBuffers(1, &s.uv_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, s.uv_vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(uvs.size() * sizeof(float)), uvs.data(),
               GL_STATIC_DRAW);
  glVertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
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
  const bool textured = settings.albedo == AlbedoMode::kRetail;
  glUniform1i(glGetUniformLocation(prog, "u_textured"), textured ? 1 : 0);
  glUniform1i(glGetUniformLocation(prog, "u_land"), 0);
  if (textured) {
    if (s.groups.empty() && !s.cells.empty()) {
      return Error{ErrorCode::kBadValue,
                   "terrain: --albedo retail needs the terrain textures (upload_textures)"};
    }
    glEnableVertexAttribArray(3);
    glActiveTexture(GL_TEXTURE0);
    for (const Impl::Group& g : s.groups) {
      glBindTexture(GL_TEXTURE_2D_ARRAY, g.texture);
      glDrawElements(GL_TRIANGLES, g.count, GL_UNSIGNED_INT,
                     reinterpret_cast<void*>(static_cast<std::size_t>(g.first) * 4));
    }
    glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
  } else {
    glDisableVertexAttribArray(3);
    glVertexAttrib3f(3, 0.0f, 0.0f, 0.0f);
    glDrawElements(GL_TRIANGLES, s.index_count, GL_UNSIGNED_INT, nullptr);
  }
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

Result<TerrainTextureUpload> TerrainRenderer::upload_textures(LandSurfCache& cache) {
  Impl& s = *impl_;
  s.delete_textures();
  // Acquire every cell's surface (one count per cell, as LandSurf::SelectTerrain), release them
  // all on the way out.
  std::vector<std::uint32_t> acquired;
  struct Releaser {
    LandSurfCache& cache;
    std::vector<std::uint32_t>& codes;
    ~Releaser() {
      for (std::uint32_t c : codes) cache.release(c);
    }
  } releaser{cache, acquired};
  std::map<std::uint32_t, const LandSurface*> surface;
  acquired.reserve(s.cells.size());
  for (const Impl::Cell& c : s.cells) {
    auto got = cache.acquire(c.pcode);
    char where[64];
    std::snprintf(where, sizeof where, "landblock 0x%04X cell %d,%d", c.block_id >> 16, c.cx, c.cy);
    if (!got) return Error{got.error().code, std::string(where) + ": " + got.error().message};
    acquired.push_back(c.pcode);
    const LandSurface* l = *got;
    if (l->error || l->mips.empty()) {
      return Error{l->error ? l->error->code : ErrorCode::kBadValue,
                   std::string(where) + ": " + (l->error ? l->error->message : "no texture")};
    }
    surface[c.pcode] = l;
  }
  // Groups: (edge N, level count, WRAP) -> the codes in it, each one array layer.
  GLint max_layers = 256;
  glGetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &max_layers);
  max_layers = std::max(1, max_layers);
  using Key = std::tuple<int, std::size_t, bool>;
  std::map<Key, std::vector<std::uint32_t>> by_key;
  for (const auto& [code, l] : surface) {
    by_key[{l->mips[0].width, l->mips.size(), l->single_texture}].push_back(code);
  }
  TerrainTextureUpload up;
  up.cells = s.cells.size();
  up.surfaces = surface.size();
  std::map<std::uint32_t, std::pair<std::size_t, int>> slot_of;  // pcode -> (group, layer)
  for (const auto& [key, codes] : by_key) {
    const auto [n, levels, wrap] = key;
    for (std::size_t at = 0; at < codes.size(); at += static_cast<std::size_t>(max_layers)) {
      const auto layers = static_cast<GLsizei>(
          std::min<std::size_t>(codes.size() - at, static_cast<std::size_t>(max_layers)));
      GLuint tex = 0;
      glGenTextures(1, &tex);
      s.textures.push_back(tex);
      glBindTexture(GL_TEXTURE_2D_ARRAY, tex);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      for (std::size_t lv = 0; lv < levels; ++lv) {
        const int w = surface.at(codes[at])->mips[lv].width;
        const int h = surface.at(codes[at])->mips[lv].height;
        glTexImage3D(GL_TEXTURE_2D_ARRAY, static_cast<GLint>(lv), GL_RGBA8, w, h, layers, 0,
                     GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        for (GLsizei layer = 0; layer < layers; ++layer) {
          const RgbaImage& img = surface.at(codes[at + static_cast<std::size_t>(layer)])->mips[lv];
          glTexSubImage3D(GL_TEXTURE_2D_ARRAY, static_cast<GLint>(lv), 0, 0, layer, w, h, 1,
                          GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
          up.bytes += img.rgba.size();
        }
      }
      // RenderDeviceD3D::SetSamplerFilterMode at the top preset: linear min, mag and mip;
      // D3DPolyRender::SetSurface: WRAP for single-texture cells, CLAMP for blended ones.
      const GLint address = wrap ? GL_REPEAT : GL_CLAMP_TO_EDGE;
      glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, address);
      glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, address);
      glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER,
                      levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_BASE_LEVEL, 0);
      glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAX_LEVEL, static_cast<GLint>(levels) - 1);
      for (GLsizei layer = 0; layer < layers; ++layer) {
        slot_of[codes[at + static_cast<std::size_t>(layer)]] = {s.groups.size(), layer};
      }
      s.groups.push_back(Impl::Group{tex, 0, 0});
    }
  }
  glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
  up.arrays = s.groups.size();
  // The layer of every cell's four vertices, and the index buffer ordered by group.
  std::vector<float> layer_of(s.cells.size());
  std::vector<std::vector<std::uint32_t>> group_indices(s.groups.size());
  for (std::size_t i = 0; i < s.cells.size(); ++i) {
    const auto [g, layer] = slot_of.at(s.cells[i].pcode);
    layer_of[i] = static_cast<float>(layer);
    for (std::uint32_t v : s.cells[i].indices) group_indices[g].push_back(v);
  }
  for (std::size_t i = 0; i < s.cells.size(); ++i) {
    for (std::size_t k = 0; k < 4; ++k) s.uvs[(4 * i + k) * 3 + 2] = layer_of[i];
  }
  glBindBuffer(GL_ARRAY_BUFFER, s.uv_vbo);
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(s.uvs.size() * sizeof(float)),
                  s.uvs.data());
  std::vector<std::uint32_t> indices;
  indices.reserve(static_cast<std::size_t>(s.index_count));
  for (std::size_t g = 0; g < s.groups.size(); ++g) {
    s.groups[g].first = static_cast<GLsizei>(indices.size());
    s.groups[g].count = static_cast<GLsizei>(group_indices[g].size());
    indices.insert(indices.end(), group_indices[g].begin(), group_indices[g].end());
  }
  glBindVertexArray(s.vao);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, s.ibo);
  glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(indices.size() * 4),
                  indices.data());
  if (glGetError() != GL_NO_ERROR) {
    s.delete_textures();
    return gl_detail::gl_error("uploading the terrain textures");
  }
  return up;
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
