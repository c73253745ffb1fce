// The headless OpenGL renderer (library aclight_gl, issue 5): an EGL context on Mesa's
// surfaceless platform (no display, no GPU needed; llvmpipe), the shaders of shaders/ with the
// lighting formula in one shared include, terrain meshes built by terrain.hpp, cameras, and
// readback to images. Everything is evaluated per frame from an AtmosphereSnapshot through
// SceneLightingUbo, so the GPU gives the CPU reference's numbers (docs/gpu.md).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "aclight/image.hpp"
#include "aclight/landblock.hpp"
#include "aclight/lighting.hpp"
#include "aclight/result.hpp"
#include "aclight/sky.hpp"
#include "aclight/terrain.hpp"
#include "aclight/ubo.hpp"

namespace aclight {

// Column-major 4×4 matrix (OpenGL convention: m[4·col + row]).
struct Mat4 {
  std::array<float, 16> m{};
  static Mat4 identity();
  Vec3 transform_point(Vec3 p) const;  // with the perspective divide
};
Mat4 operator*(const Mat4& a, const Mat4& b);
Mat4 inverse(const Mat4& a);

struct Bounds3 {
  Vec3 min, max;
};

// Several landblocks drawn together. Each block keeps its own vertices and vertex normals, so
// block-edge vertices have retail's one-sided normals (spec §4.9 step 1.3).
struct TerrainScene {
  std::vector<TerrainBlock> blocks;
  // World position of the scene origin: the SW corner of the south-westmost block. Vertex
  // positions are uploaded relative to it (small numbers, exact in float).
  float origin_x = 0.0f, origin_y = 0.0f;
  Bounds3 bounds;  // scene-relative, over every vertex
};
// Full-resolution blocks (poly size 1) for each landblock, with `height_table`.
TerrainScene make_terrain_scene(std::span<const Landblock> blocks,
                                std::span<const float, 256> height_table);

struct Camera {
  Mat4 view;
  Mat4 proj;
  Vec3 eye;
  bool perspective = false;
  // Orthographic, looking straight down (north up, east right), mapping [x0, x1] × [y0, y1]
  // (scene units) exactly onto the image.
  static Camera top(float x0, float x1, float y0, float y1, float z_min, float z_max);
  // `top` over the scene's x/y extent: the terrain fits the image exactly, edge to edge.
  static Camera top(const TerrainScene& scene);
  // A perspective view from the south-west, above the terrain, looking at its centre, with the
  // retail vertical field of view 67.5° (spec §5.1).
  static Camera perspective_view(const TerrainScene& scene, float aspect);
  // A perspective camera at `eye` looking at `target` (AC axes, z up) with vertical field of
  // view `fov_y_degrees` (retail: 67.5) and planes at z_near, z_far.
  static Camera look_at(Vec3 eye, Vec3 target, float fov_y_degrees, float aspect,
                        float z_near = 0.1f, float z_far = 4000.0f);
};

enum class AlbedoMode : std::uint8_t { kPalette, kWhite };
// A flat albedo per terrain type (bits 2–6 of the terrain word; ac-formats §4.3): greens for
// grass, browns for dirt, greys for rock, blues for water, white for snow. Not retail textures.
Color8 terrain_albedo(int terrain_type);

class GlContext {
 public:
  // Creates an OpenGL 3.3 core context on EGL's surfaceless platform
  // (EGL_MESA_platform_surfaceless), falling back to the default EGL display, and makes it current
  // on this thread. Errors (no EGL, no usable display or context) are kGl with the EGL error.
  static Result<std::unique_ptr<GlContext>> create();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;
  std::string renderer() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string version() const;   // GL_VERSION

  struct Impl;
  Impl& impl() { return *impl_; }

 private:
  GlContext();
  std::unique_ptr<Impl> impl_;
};

// kInterior: env cells and objects indoors, D3D hardware lights (interior.vert, issue 12).
enum class ProgramKind : std::uint8_t { kTerrain, kMesh, kMeshInstanced, kSky, kInterior };
std::span<const ProgramKind> all_program_kinds();
std::string_view program_name(ProgramKind kind);  // "terrain", "mesh", "mesh_instanced", "sky",
                                                  // "interior"

// Compile-time variants of a program (the defines of shaders/lighting.glsl).
struct ShaderVariant {
  bool truncate_bytes = false;  // ACLIGHT_TRUNCATE_BYTES
  bool per_pixel = false;       // ACLIGHT_PER_PIXEL
  UboLayout layout = UboLayout::kB;
  friend bool operator==(const ShaderVariant&, const ShaderVariant&) = default;
};
// retail-terrain truncates to bytes before interpolation (spec §4.10); legacy-mesh lights per
// pixel; the other presets light per vertex in float.
ShaderVariant shader_variant_for(const LightingModel& model, UboLayout layout = UboLayout::kB);

// A stage's source as the driver gets it: the embedded file with its `#include "x"` lines
// replaced by the embedded x (recursively, once per file) and the variant's defines after
// #version. `fragment` selects .frag, otherwise .vert.
Result<std::string> shader_source(ProgramKind kind, bool fragment, const ShaderVariant& variant);
// The names of the embedded shader files (stages and includes).
std::vector<std::string> embedded_shader_names();

// Compiles and links a program on the current context; the error carries the driver's log.
Status check_program(GlContext& context, ProgramKind kind, const ShaderVariant& variant);

// Per-vertex shader outputs captured by transform feedback (the parity tests): `lit` is the
// float colour of light_vertex, `bytes` its to_rgba8.
struct CapturedLighting {
  std::vector<Rgb> lit;
  std::vector<Rgba8> bytes;
};
// Runs the vertex stage of `kind` (kTerrain, kMesh or kMeshInstanced, with identity transforms
// and normals as given) over `normals` with `ubo` bound, and reads back its outputs.
Result<CapturedLighting> capture_vertex_lighting(GlContext& context, ProgramKind kind,
                                                 const ShaderVariant& variant,
                                                 const SceneLightingUbo& ubo,
                                                 std::span<const Vec3> normals);

struct TerrainRenderSettings {
  int width = 512;
  int height = 512;
  Camera camera;
  LightingModel model;
  AlbedoMode albedo = AlbedoMode::kPalette;
  UboLayout layout = UboLayout::kB;
  bool sky = true;  // draw the sky background (else clear to the fog colour)
  bool fog = true;  // apply the snapshot's world fog (perspective views)
};

// Uploads a scene once and renders frames of it into an offscreen framebuffer.
class TerrainRenderer {
 public:
  static Result<std::unique_ptr<TerrainRenderer>> create(GlContext& context,
                                                         const TerrainScene& scene, int width,
                                                         int height);
  ~TerrainRenderer();
  // Draws one frame (the UBO is built from the snapshot for this frame) and waits for it.
  Status draw(const AtmosphereSnapshot& snapshot, const TerrainRenderSettings& settings);
  // The last frame, rows top to bottom.
  RgbaImage read_image() const;

  struct Impl;

 private:
  TerrainRenderer();
  std::unique_ptr<Impl> impl_;
};

// One frame to an image: create + draw + read_image.
Result<RgbaImage> render_terrain(GlContext& context, const TerrainScene& scene,
                                 const AtmosphereSnapshot& snapshot,
                                 const TerrainRenderSettings& settings);

// Pictures: labels and sheets (cairo text, DejaVu Sans).
// Draws `text` at (x, y) (top-left of the text box) in `color` with a translucent backing box.
void draw_label(RgbaImage& image, int x, int y, const std::string& text, double size_px,
                Color8 color = Color8{255, 255, 255, 255});
// A grid of equally sized tiles with column titles above and row titles on the left.
RgbaImage compose_sheet(const std::vector<std::vector<RgbaImage>>& rows,
                        const std::vector<std::string>& row_titles,
                        const std::vector<std::string>& column_titles, const std::string& title);

}  // namespace aclight
