// Surface records (portal dat 0x08xxxxxx, docs/assets.md "Textures and surfaces"): what a polygon
// is painted with — a texture (SurfaceTexture → RenderSurface [+ Palette]) or a solid colour,
// with translucency, luminosity and diffuse — its load-time resolution (CSurface::InitEnd) and
// the Direct3D state the retail client sets for it (D3DPolyRender::SetSurface).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "aclight/export.hpp"
#include "aclight/image.hpp"
#include "aclight/result.hpp"
#include "aclight/texture.hpp"

namespace aclight {

// SurfaceType flags (retail enum SurfaceType). Bits without a known use are kept as read.
inline constexpr std::uint32_t kSurfaceBase1Solid = 0x00000001u;
inline constexpr std::uint32_t kSurfaceBase1Image = 0x00000002u;
inline constexpr std::uint32_t kSurfaceBase1ClipMap = 0x00000004u;
inline constexpr std::uint32_t kSurfaceTranslucent = 0x00000010u;
inline constexpr std::uint32_t kSurfaceDiffuse = 0x00000020u;
inline constexpr std::uint32_t kSurfaceLuminous = 0x00000040u;
inline constexpr std::uint32_t kSurfaceAlpha = 0x00000100u;
inline constexpr std::uint32_t kSurfaceInvAlpha = 0x00000200u;
inline constexpr std::uint32_t kSurfaceAdditive = 0x00010000u;
inline constexpr std::uint32_t kSurfaceDetail = 0x00020000u;
inline constexpr std::uint32_t kSurfaceGouraud = 0x10000000u;
inline constexpr std::uint32_t kSurfaceStippled = 0x40000000u;
inline constexpr std::uint32_t kSurfacePerspective = 0x80000000u;
// Base1Image | Base1ClipMap: the record holds a texture and palette id instead of a colour.
inline constexpr std::uint32_t kSurfaceTextured = kSurfaceBase1Image | kSurfaceBase1ClipMap;
// CSurface::InitEnd sets kSurfaceTranslucent when translucency exceeds this.
inline constexpr float kSurfaceTranslucencyThreshold = 0.0002f;

// The retail name of one flag ("BASE1_IMAGE", "ADDITIVE", ...); nullptr for other bits.
ACLIGHT_API const char* surface_flag_name(std::uint32_t flag);

// CSurface::Serialize. The record has no id field: `id` is the dat key, given to the decoder for
// its messages and never encoded.
struct Surface {
  std::uint32_t id = 0;
  std::uint32_t type = 0;        // SurfaceType flags
  std::uint32_t texture_id = 0;  // orig_texture_id (SurfaceTexture), when type & kSurfaceTextured
  std::uint32_t palette_id = 0;  // orig_palette_id, when type & kSurfaceTextured
  std::uint32_t color = 0;       // 0xAARRGGBB, when !(type & kSurfaceTextured)
  float translucency = 0.0f;     // 0 opaque … 1 invisible
  float luminosity = 0.0f;       // emissive level
  float diffuse = 0.0f;
  bool textured() const { return (type & kSurfaceTextured) != 0; }
  friend bool operator==(const Surface&, const Surface&) = default;
};

// `id` names the record in error messages (0: unknown).
ACLIGHT_API Result<Surface> decode_surface(std::span<const std::uint8_t> record,
                                           std::uint32_t id = 0);
ACLIGHT_API std::vector<std::uint8_t> encode_surface(const Surface& surface);

// trunc((1 − translucency)·255), clamped to 0…255 (NaN gives 0): the alpha of a translucent
// surface's vertices and of a solid-colour surface's swatch (D3DPolyRender::SetSurface).
ACLIGHT_API std::uint8_t translucency_alpha(float translucency);

// Where load_surface reads the records a Surface names: a record's inflated bytes by id
// (DatFile::read, a high-res fallback, a cache, a test's map); an Error when it is absent.
using RecordReader = std::function<Result<std::vector<std::uint8_t>>(std::uint32_t id)>;

struct SurfaceLoadOptions {
  bool drop_high_detail = false;  // ImgTex::GetSurfaceDID's quality option
  // Palette, byte-order and rounding switches; `clipmap` is set from the Surface.
  TextureDecodeOptions texture;
};

// A Surface after CSurface::InitEnd / ImgTex::InitLoad.
struct LoadedSurface {
  // The record as retail holds it after loading: type gains kSurfaceTranslucent when
  // translucency > kSurfaceTranslucencyThreshold, and a textured surface's palette_id becomes the
  // RenderSurface's default palette (0 for a non-indexed texture).
  Surface surface;
  std::uint32_t render_surface_id = 0;         // the SurfaceTexture level chosen, 0 when none
  PixelFormat format = PixelFormat::kUnknown;  // of that RenderSurface
  bool textured = false;                       // image is the decoded texture
  bool palette_texture = false;                // ... combined from P8/INDEX16 through a palette
  // The texture as the GPU samples it (indexed formats combined: non-clipmap opaque, clipmap
  // indices < 8 transparent), or, for a solid surface or a texture that failed to load, the 1 × 1
  // swatch (color & 0x00FFFFFF) | translucency_alpha(translucency) << 24.
  RgbaImage image;
  // Why a textured record ended up with the swatch (missing or bad SurfaceTexture, RenderSurface
  // or palette); retail draws such a surface untextured.
  std::optional<Error> texture_error;
};

ACLIGHT_API LoadedSurface load_surface(const Surface& surface, const RecordReader& read,
                                       const SurfaceLoadOptions& options = {});

// What texture stage 0 samples: the 1 × 1 swatch of a solid surface (or of one whose texture
// failed to load), a decoded texture, or one combined from P8/INDEX16 through a palette (its
// clipmap alpha reference differs).
enum class SurfaceColorSource : std::uint8_t { kSolidColor, kTexture, kPaletteTexture };

// Direct3D blend factors the retail surfaces use.
enum class BlendFactor : std::uint8_t { kZero, kOne, kSrcAlpha, kInvSrcAlpha };

// The per-surface state D3DPolyRender::SetSurface sets (docs/assets.md). Texture stage 0 is
// always MODULATE(texture, vertex colour) for colour and alpha; the texture is the loaded image
// (a solid surface's is its 1 × 1 swatch).
struct SurfaceRenderState {
  std::uint32_t type = 0;  // t = type | kSurfaceGouraud, the value every test below reads
  SurfaceColorSource color_source = SurfaceColorSource::kSolidColor;
  bool blend = false;
  BlendFactor src_blend = BlendFactor::kOne;
  BlendFactor dst_blend = BlendFactor::kZero;
  bool alpha_test = false;  // D3DCMP_GREATEREQUAL against alpha_ref
  std::uint8_t alpha_ref = 0;
  bool depth_write = true;
  bool fog_alpha = true;            // false for additive surfaces (and whenever fog is off)
  std::uint8_t vertex_alpha = 255;  // translucency_alpha when t & kSurfaceTranslucent
  bool emissive = false;            // luminosity > 0: material emissive = (lum, lum, lum)
  float luminosity = 0.0f;
};

struct SurfaceStateSwitches {
  bool clipmap_override = false;  // the caller's override that forces step (a)'s alpha blend
  bool skip_chk = false;          // the client's global that makes step (f) always apply
};

// `type` is the loaded type (LoadedSurface::surface.type); `source` also picks the clipmap
// alpha reference (100 for a palette-combined texture, else 200).
ACLIGHT_API SurfaceRenderState surface_render_state(std::uint32_t type, float translucency,
                                                    float luminosity, SurfaceColorSource source,
                                                    const SurfaceStateSwitches& switches = {});
ACLIGHT_API SurfaceRenderState surface_render_state(const LoadedSurface& loaded,
                                                    const SurfaceStateSwitches& switches = {});

}  // namespace aclight
