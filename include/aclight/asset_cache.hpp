// AssetCache: decoded asset records by id, opened on a portal dat and optionally a cell dat, for
// the renderer and the tools (docs/assets.md "AssetCache"). Records are decoded on first use
// and kept until the cache's memory bound forces the least recently used ones out; callers get
// shared pointers, so an evicted record stays valid for whoever still holds it. Every method is
// safe to call from many threads at once (one mutex guards the table; reading and decoding run
// outside it, so a slow texture does not block other lookups). Errors (a missing record, one of
// another type, a decode error, a cell record with no cell dat) are Results naming the id; they
// are not cached.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "aclight/dat.hpp"
#include "aclight/env_cell.hpp"
#include "aclight/environment.hpp"
#include "aclight/export.hpp"
#include "aclight/gfxobj.hpp"
#include "aclight/image.hpp"
#include "aclight/landblock_info.hpp"
#include "aclight/palette.hpp"
#include "aclight/result.hpp"
#include "aclight/setup.hpp"
#include "aclight/surface.hpp"
#include "aclight/texture.hpp"

namespace aclight {

struct AssetCacheOptions {
  // Bound on the approximate bytes of the decoded records kept (see asset_cache_bytes); a record
  // larger than the bound on its own is returned but not kept.
  std::size_t max_bytes = std::size_t{256} << 20;
  // How Surfaces are loaded (surface()) and RenderSurfaces decoded (texture()).
  SurfaceLoadOptions surface;
};

struct AssetCacheStats {
  std::size_t hits = 0;
  std::size_t misses = 0;     // lookups that read and decoded (successfully or not)
  std::size_t evictions = 0;  // records dropped to stay under the bound
  std::size_t entries = 0;    // records kept now
  std::size_t bytes = 0;      // their approximate size
};

template <class T>
using AssetPtr = std::shared_ptr<const T>;

class ACLIGHT_API AssetCache {
 public:
  // Opens the dats (`cell_path` empty: portal records only).
  static Result<AssetCache> open(const std::string& portal_path, const std::string& cell_path = {},
                                 const AssetCacheOptions& options = {});
  AssetCache(DatFile portal, std::optional<DatFile> cell, const AssetCacheOptions& options = {});

  // Portal records. The id must lie in the type's range (aclight/asset_type.hpp).
  Result<AssetPtr<GfxObj>> gfxobj(std::uint32_t id) const;
  Result<AssetPtr<GfxObjDegradeInfo>> gfxobj_degrade(std::uint32_t id) const;
  Result<AssetPtr<Setup>> setup(std::uint32_t id) const;
  Result<AssetPtr<Palette>> palette(std::uint32_t id) const;
  Result<AssetPtr<SurfaceTexture>> surface_texture(std::uint32_t id) const;
  Result<AssetPtr<RenderSurface>> render_surface(std::uint32_t id) const;
  Result<AssetPtr<Environment>> environment(std::uint32_t id) const;
  // A RenderSurface decoded to RGBA (indexed formats through their default palette, not as a
  // clipmap: a clipmap's texture comes from surface()).
  Result<AssetPtr<RgbaImage>> texture(std::uint32_t render_surface_id) const;
  // A Surface as retail loads it, with its texture decoded (load_surface). A texture that fails
  // to load is not an error here: LoadedSurface::texture_error says why, as retail draws the
  // surface untextured.
  Result<AssetPtr<LoadedSurface>> surface(std::uint32_t id) const;

  // Cell records (an error when no cell dat is open).
  Result<AssetPtr<EnvCell>> env_cell(std::uint32_t id) const;
  Result<AssetPtr<LandBlockInfo>> landblock_info(std::uint32_t id) const;

  AssetCacheStats stats() const;
  const AssetCacheOptions& options() const;
  // Drops every kept record (held pointers stay valid).
  void clear() const;

  struct Impl;  // private to src/assets

 private:
  std::shared_ptr<Impl> impl_;
};

// The approximate bytes a decoded record occupies (its struct and the storage of its vectors),
// which the bound counts.
ACLIGHT_API std::size_t asset_cache_bytes(const GfxObj& v);
ACLIGHT_API std::size_t asset_cache_bytes(const GfxObjDegradeInfo& v);
ACLIGHT_API std::size_t asset_cache_bytes(const Setup& v);
ACLIGHT_API std::size_t asset_cache_bytes(const Palette& v);
ACLIGHT_API std::size_t asset_cache_bytes(const SurfaceTexture& v);
ACLIGHT_API std::size_t asset_cache_bytes(const RenderSurface& v);
ACLIGHT_API std::size_t asset_cache_bytes(const Environment& v);
ACLIGHT_API std::size_t asset_cache_bytes(const RgbaImage& v);
ACLIGHT_API std::size_t asset_cache_bytes(const LoadedSurface& v);
ACLIGHT_API std::size_t asset_cache_bytes(const EnvCell& v);
ACLIGHT_API std::size_t asset_cache_bytes(const LandBlockInfo& v);

}  // namespace aclight
