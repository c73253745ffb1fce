// LandSurf's surface cache (docs/terrain-texture.md "The cache"): LandSurf::SelectTerrain looks
// the pcode up and raises its count, or has TexMerge::MakeNewSurface build it into the first
// empty slot of an array that starts at 40 and grows by 40; LandSurf::RemoveSurface lowers the
// count and frees the surface at zero. A failed build is cached too, without a texture.
#include "aclight/land_surf_cache.hpp"

#include <string>

#include "aclight/record_id.hpp"
#include "common/check.hpp"

namespace aclight {

namespace {
constexpr std::size_t kSlotStep = 40;
}

LandSurfCache::LandSurfCache(TexMerger merger, LandSurfCacheOptions options)
    : merger_(std::move(merger)), options_(options), slots_(kSlotStep, false) {}

void LandSurfCache::drop(std::map<std::uint32_t, Entry>::iterator it) {
  slots_[it->second.surface->slot] = false;
  stats_.bytes -= it->second.surface->bytes;
  entries_.erase(it);
}

Result<const LandSurface*> LandSurfCache::acquire(std::uint32_t pcode) {
  if (auto it = entries_.find(pcode); it != entries_.end()) {
    Entry& e = it->second;
    if (e.count == 0) released_.erase(e.lru);
    ++e.count;
    ++stats_.hits;
    return e.surface.get();
  }
  auto surface = std::make_shared<LandSurface>();
  surface->pcode = pcode;
  surface->single_texture = single_texture(pcode);
  Result<MergedTexture> built = merger_.build(pcode);
  ++stats_.builds;
  if (built) {
    surface->mips = mip_chain(built->image, options_.mip_levels);
    for (const RgbaImage& m : surface->mips) surface->bytes += m.rgba.size();
    surface->skipped = std::move(built->skipped);
  } else {
    surface->error = built.error();
    ++stats_.failed;
  }
  // The bound: retained surfaces go first, least recently released first.
  while (stats_.bytes + surface->bytes > options_.max_bytes && !released_.empty()) {
    drop(entries_.find(released_.front()));
    released_.pop_front();
    ++stats_.evicted;
  }
  if (stats_.bytes + surface->bytes > options_.max_bytes) {
    return Error{ErrorCode::kBadValue,
                 "land surface cache: the texture of pcode " + format_record_id(pcode) + " (" +
                     std::to_string(surface->bytes) + " bytes) does not fit beside the " +
                     std::to_string(stats_.bytes) + " bytes in use (bound " +
                     std::to_string(options_.max_bytes) + ")"};
  }
  std::size_t slot = 0;
  while (slot < slots_.size() && slots_[slot]) ++slot;
  if (slot == slots_.size()) slots_.resize(slots_.size() + kSlotStep, false);
  slots_[slot] = true;
  surface->slot = static_cast<std::uint32_t>(slot);
  stats_.bytes += surface->bytes;
  Entry& e = entries_[pcode];
  e.surface = std::move(surface);
  e.count = 1;
  return e.surface.get();
}

void LandSurfCache::release(std::uint32_t pcode) {
  auto it = entries_.find(pcode);
  ACLIGHT_CHECK(it != entries_.end() && it->second.count > 0,
                "release of a pcode the cache does not hold in use");
  Entry& e = it->second;
  if (--e.count > 0) return;
  if (options_.retain_released) {
    e.lru = released_.insert(released_.end(), pcode);
  } else {
    drop(it);
  }
}

const LandSurface* LandSurfCache::find(std::uint32_t pcode) const {
  auto it = entries_.find(pcode);
  return it == entries_.end() ? nullptr : it->second.surface.get();
}

std::uint32_t LandSurfCache::count(std::uint32_t pcode) const {
  auto it = entries_.find(pcode);
  return it == entries_.end() ? 0 : it->second.count;
}

LandSurfCacheStats LandSurfCache::stats() const {
  LandSurfCacheStats s = stats_;
  s.entries = entries_.size();
  s.in_use = entries_.size() - released_.size();
  s.slots = slots_.size();
  return s;
}

}  // namespace aclight
