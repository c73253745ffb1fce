// The per-cell terrain texture merge (docs/terrain-texture.md; TexMerge::FillTempTexBuffer,
// ImgTex::CopyCSI / TileCSI / MergeTexture, ImgTex::CreateLScapeTexture): the base layer tiled
// into a persistent scratch, each overlay and road layer merged through its rotated alpha map
// with retail's per-byte arithmetic, the N x N result as an X8R8G8B8 texture, and its box-filtered
// mip chain. Source images come from a TerrainImageSource: the portal dat (through the assets
// decoders) or memory (tests, synthetic data).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aclight/export.hpp"
#include "aclight/image.hpp"
#include "aclight/landtex.hpp"
#include "aclight/result.hpp"
#include "aclight/surface.hpp"
#include "aclight/terrain_desc.hpp"

namespace aclight {

// A terrain colour image as the merge reads it: width x height texels, 4 bytes each in memory
// order B, G, R, A (the A8R8G8B8 RenderSurface bytes as stored), rows top to bottom.
struct TerrainColourImage {
  std::uint32_t id = 0;  // the SurfaceTexture it came from
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::uint8_t> bgra;
};

// An alpha map: width x height bytes (CUSTOM_LSCAPE_ALPHA), rows top to bottom. A byte is the
// weight of what is already there: 255 keeps the layer below, 0 shows the new layer.
struct TerrainAlphaImage {
  std::uint32_t id = 0;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::uint8_t> alpha;
};

// Where the merge finds its images, by SurfaceTexture id (TerrainTex::InitEnd and the lazy loads
// of FindTerrainAlpha / FindRoadAlpha). Errors name the id.
class ACLIGHT_API TerrainImageSource {
 public:
  virtual ~TerrainImageSource();
  virtual Result<std::shared_ptr<const TerrainColourImage>> colour(std::uint32_t texture_id) = 0;
  virtual Result<std::shared_ptr<const TerrainAlphaImage>> alpha(std::uint32_t texture_id) = 0;
};

// Images held in memory (tests, synthetic data). Checks that the buffer sizes match.
class ACLIGHT_API MemoryTerrainImages : public TerrainImageSource {
 public:
  Status add_colour(TerrainColourImage image);
  Status add_alpha(TerrainAlphaImage image);
  Result<std::shared_ptr<const TerrainColourImage>> colour(std::uint32_t texture_id) override;
  Result<std::shared_ptr<const TerrainAlphaImage>> alpha(std::uint32_t texture_id) override;

 private:
  std::map<std::uint32_t, std::shared_ptr<const TerrainColourImage>> colour_;
  std::map<std::uint32_t, std::shared_ptr<const TerrainAlphaImage>> alpha_;
};

struct DatTerrainImageOptions {
  // ImgTex::GetSurfaceDID: with two levels, level [1] when "drop high detail" holds, which every
  // quality preset makes true; false picks level [0] (the high-res dat's).
  bool drop_high_detail = true;
};

// Images read from dat records (a portal dat, optionally with a high-res fallback, behind a
// RecordReader): SurfaceTexture -> its level -> RenderSurface. Colour images are taken as stored
// when A8R8G8B8 or X8R8G8B8 (the merge's 4-byte walk); any other format decode_texture accepts is
// decoded and stored as B, G, R, A. Alpha maps must be CUSTOM_LSCAPE_ALPHA (or A8 / L8, also one
// byte per texel). Each image is loaded once and kept.
class ACLIGHT_API DatTerrainImages : public TerrainImageSource {
 public:
  explicit DatTerrainImages(RecordReader read, DatTerrainImageOptions options = {});
  Result<std::shared_ptr<const TerrainColourImage>> colour(std::uint32_t texture_id) override;
  Result<std::shared_ptr<const TerrainAlphaImage>> alpha(std::uint32_t texture_id) override;

 private:
  RecordReader read_;
  DatTerrainImageOptions options_;
  std::map<std::uint32_t, std::shared_ptr<const TerrainColourImage>> colour_;
  std::map<std::uint32_t, std::shared_ptr<const TerrainAlphaImage>> alpha_;
};

struct MergeOptions {
  TextureDetail detail;
  // Retail skips a layer whose alpha or terrain image cannot be loaded and still succeeds; with
  // strict the build fails instead, naming the id.
  bool strict = false;
  // Below full detail (LOD cells, lower LandscapeTextureDetail) the literal retail walks show a
  // top-left crop of each texture with the base shifted down (docs/terrain-texture.md, an
  // unconfirmed reading). false builds the full-detail composite and box-filters it down instead.
  bool literal_reduced_detail = true;
  // Called with the composite after the base layer and after each merged layer (docs pictures,
  // `aclight terrain-texture --layers`): a name ("base", "overlay 0", "road 0") and the image.
  std::function<void(const std::string& layer, const RgbaImage& image)> on_layer;
};

// One cell's finished texture.
struct MergedTexture {
  std::uint32_t pcode = 0;
  std::uint32_t size = 0;  // N
  // The N x N composite as the X8R8G8B8 surface holds it: bytes B, G, R, X per texel (X is
  // whatever the scratch held; the texture samples alpha 1).
  std::vector<std::uint8_t> x8r8g8b8;
  RgbaImage image;  // the same texels as R, G, B, 255
  CellTextureChoice choice;
  std::vector<std::string> skipped;  // layers skipped because an image could not be loaded
};

// The merge with retail's persistent scratch (one static buffer of 4 * base_tex_size^2 bytes,
// never cleared: texels a build does not write keep what an earlier build left). A fresh merger
// starts with a zeroed scratch.
class ACLIGHT_API TexMerger {
 public:
  TexMerger(TexMerge merge, std::shared_ptr<TerrainImageSource> images, MergeOptions options = {});
  // TexMerge::FillTempTexBuffer then ImgTex::CreateLScapeTexture's copy. A failed build (the
  // base image missing, an overlay without a usable alpha map, a walk outside an image) is an
  // Error naming the pcode and the id; retail then caches the surface with no texture.
  Result<MergedTexture> build(std::uint32_t pcode);
  // The same into `out`, reusing its buffers (nothing is allocated when they already hold N x N
  // texels: a renderer's staging texture, the benchmark). On error `out` holds partial results.
  Status build_into(std::uint32_t pcode, MergedTexture& out);
  const TexMerge& tex_merge() const { return merge_; }
  const MergeOptions& options() const { return options_; }

 private:
  Status build_at(std::uint32_t pcode, std::uint32_t n, MergedTexture& out);
  TexMerge merge_;
  std::shared_ptr<TerrainImageSource> images_;
  MergeOptions options_;
  std::vector<std::uint8_t> scratch_;
};

// One build with a fresh (zeroed) scratch.
ACLIGHT_API Result<MergedTexture> merge_cell_texture(const TexMerge& merge,
                                                     std::shared_ptr<TerrainImageSource> images,
                                                     std::uint32_t pcode,
                                                     const MergeOptions& options = {});

// The per-byte merge of one texel channel: d <- floor((a'd + (256 - a')s) / 256) with a' = a + 1
// above 128; a = 255 leaves d (ImgTex::MergeTexture).
ACLIGHT_API std::uint8_t merge_byte(std::uint8_t d, std::uint8_t s, std::uint8_t a);

// ImgTex::CreateD3DTexture's chain: min(4, 1 + floor(log2 N)) levels, each lower level's byte
// floor((p00 + p01 + p10 + p11 + 2) / 4) (D3DXFilterTexture BOX). An odd edge mirrors its last
// texel. Level 0 is the image itself.
ACLIGHT_API std::vector<RgbaImage> mip_chain(const RgbaImage& level0, int max_levels = 4);
// The lower levels only, into `levels` (levels[0] is level 1), reusing its buffers.
ACLIGHT_API void mip_levels_into(const RgbaImage& level0, std::vector<RgbaImage>& levels,
                                 int max_levels = 4);
// The bytes of a chain (what a cache entry costs).
ACLIGHT_API std::size_t mip_chain_bytes(std::uint32_t n, int max_levels = 4);

}  // namespace aclight
