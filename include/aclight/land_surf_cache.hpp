// LandSurf's surface cache (docs/terrain-texture.md "The cache"; LandSurf::SelectTerrain,
// AddNewSurface, RemoveSurface): one merged texture per palette code, shared by every cell with
// that code, reference-counted by the cells using it, in a slot array that starts at 40 entries
// and grows by 40 (the slot is the surface index). aclight adds a memory bound.
#pragma once

#include <cstdint>
#include <list>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "aclight/export.hpp"
#include "aclight/image.hpp"
#include "aclight/landtex_merge.hpp"
#include "aclight/result.hpp"

namespace aclight {

// One cached surface: the texture's mip chain, or none when its build failed (retail caches the
// surface anyway and draws it with a white swatch, so the cell shows the bare vertex colour).
struct LandSurface {
  std::uint32_t pcode = 0;
  std::uint32_t slot = 0;
  bool single_texture = false;  // WRAP when true, CLAMP otherwise
  std::vector<RgbaImage> mips;  // empty when the build failed
  std::optional<Error> error;   // why the build failed
  std::vector<std::string> skipped;
  std::size_t bytes = 0;  // of the mip chain
};

struct LandSurfCacheOptions {
  // The most bytes of mip chains held at once (a Dereth full-detail entry is about 5.3 MiB).
  std::size_t max_bytes = std::size_t{1} << 30;
  // Retail frees a surface when its last cell releases it. true keeps released surfaces (least
  // recently released evicted first) while they fit in max_bytes, so a block that comes back
  // does not rebuild them.
  bool retain_released = false;
  int mip_levels = 4;
};

struct LandSurfCacheStats {
  std::size_t entries = 0;  // surfaces held (in use or retained)
  std::size_t in_use = 0;   // surfaces with a count above zero
  std::size_t bytes = 0;    // of all mip chains held
  std::size_t hits = 0;     // acquires that found the surface
  std::size_t builds = 0;   // acquires that built it
  std::size_t failed = 0;   // builds that failed (cached without a texture)
  std::size_t evicted = 0;  // retained surfaces dropped for the bound
  std::size_t slots = 0;    // size of the slot array (40, 80, ...)
};

class ACLIGHT_API LandSurfCache {
 public:
  LandSurfCache(TexMerger merger, LandSurfCacheOptions options = {});
  // LandSurf::SelectTerrain for one cell: the surface of `pcode`, its count raised by one; built
  // on a miss. An Error only when the bound cannot hold the new surface beside those in use.
  Result<const LandSurface*> acquire(std::uint32_t pcode);
  // LandSurf::RemoveSurface's count: one cell stops using `pcode`. At zero the surface is freed
  // (or retained, see the options). Releasing a code not in use is a programmer error.
  void release(std::uint32_t pcode);
  const LandSurface* find(std::uint32_t pcode) const;
  std::uint32_t count(std::uint32_t pcode) const;
  LandSurfCacheStats stats() const;

 private:
  struct Entry {
    std::shared_ptr<LandSurface> surface;
    std::uint32_t count = 0;
    std::list<std::uint32_t>::iterator lru;  // valid while count == 0 and retained
  };
  void drop(std::map<std::uint32_t, Entry>::iterator it);
  TexMerger merger_;
  LandSurfCacheOptions options_;
  std::map<std::uint32_t, Entry> entries_;
  std::vector<bool> slots_;
  std::list<std::uint32_t> released_;  // retained, least recently released first
  LandSurfCacheStats stats_;
};

}  // namespace aclight
