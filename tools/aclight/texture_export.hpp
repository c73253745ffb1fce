// Texture pictures for `aclight extract` (docs/assets.md "extract --png and the contact
// sheet"): one record (a RenderSurface, a SurfaceTexture's chosen level, or a Surface with its
// clipmap and alpha rules) as an RGBA image, and a labelled sheet of every texture of a dat.
#pragma once

#include <cstdint>
#include <string>

#include "aclight/dat.hpp"
#include "aclight/image.hpp"
#include "aclight/result.hpp"
#include "aclight/surface.hpp"

namespace aclight::cli {

struct TextureSources {
  const DatFile& dat;
  const DatFile* highres = nullptr;  // tried for RenderSurfaces the dat does not hold
};

// Reads a record from the dat, falling back to the high-res dat for RenderSurface ids.
RecordReader texture_reader(const TextureSources& sources);

struct RecordImageOptions {
  bool clipmap = false;  // decode a RenderSurface/SurfaceTexture as a clipmap surface would
  int swatch_size = 16;  // side of the image a solid-colour Surface gives
};

// The picture of a RenderSurface, SurfaceTexture or Surface; other ids are an error.
Result<RgbaImage> record_image(const TextureSources& sources, std::uint32_t id,
                               const RecordImageOptions& options = {});

struct ContactSheetOptions {
  int tile = 128;         // each texture is scaled to fit tile × tile
  std::size_t limit = 0;  // 0: every RenderSurface; else the first `limit` by id
};

// Every RenderSurface of the dat, scaled into tiles over a checkerboard (so alpha shows), with
// its id, format and size below it; a texture that does not decode gets a tile saying why.
// `count` receives the number of textures drawn.
Result<RgbaImage> contact_sheet(const TextureSources& sources, const ContactSheetOptions& options,
                                std::size_t& count);

}  // namespace aclight::cli
