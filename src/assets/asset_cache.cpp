// AssetCache (aclight/asset_cache.hpp, docs/assets.md "AssetCache"): one table of decoded
// records keyed by (kind, id), a least-recently-used list, and a byte count kept under the
// bound. Lookups hold the mutex only to find, touch, insert and evict; the dat read and the
// decode run unlocked, and when two threads decode the same record at once the first to insert
// wins and the other gets its copy.
#include "aclight/asset_cache.hpp"

#include <list>
#include <mutex>
#include <unordered_map>
#include <utility>

#include "aclight/asset_type.hpp"
#include "aclight/record_id.hpp"

namespace aclight {

namespace {

// What a table entry holds: the same id may be kept as a RenderSurface and as its texture.
enum class Kind : std::uint8_t {
  kGfxObj,
  kGfxObjDegrade,
  kSetup,
  kPalette,
  kSurfaceTexture,
  kRenderSurface,
  kEnvironment,
  kTexture,
  kSurface,
  kEnvCell,
  kLandblockInfo,
};

template <class T>
std::size_t vec_bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

std::size_t polygon_bytes(const std::vector<Polygon>& ps) {
  std::size_t n = vec_bytes(ps);
  for (const Polygon& p : ps) {
    n += vec_bytes(p.vertex_ids) + vec_bytes(p.pos_uv_indices) + vec_bytes(p.neg_uv_indices);
  }
  return n;
}
std::size_t vertex_bytes(const std::vector<Vertex>& vs) {
  std::size_t n = vec_bytes(vs);
  for (const Vertex& v : vs) n += vec_bytes(v.uvs);
  return n;
}
std::size_t bsp_bytes(const BspTree& t) {
  std::size_t n = vec_bytes(t.nodes);
  for (const BspNode& b : t.nodes) n += vec_bytes(b.polygons) + vec_bytes(b.portals);
  return n;
}

}  // namespace

std::size_t asset_cache_bytes(const GfxObj& v) {
  return sizeof v + vec_bytes(v.surfaces) + vertex_bytes(v.vertices) +
         polygon_bytes(v.physics_polygons) + polygon_bytes(v.polygons) + bsp_bytes(v.physics_bsp) +
         bsp_bytes(v.drawing_bsp);
}
std::size_t asset_cache_bytes(const GfxObjDegradeInfo& v) {
  return sizeof v + vec_bytes(v.degrades);
}
std::size_t asset_cache_bytes(const Setup& v) {
  std::size_t n = sizeof v + vec_bytes(v.parts) + vec_bytes(v.parent_index) +
                  vec_bytes(v.default_scale) + vec_bytes(v.holding_locations) +
                  vec_bytes(v.connection_points) + vec_bytes(v.placement_frames) +
                  vec_bytes(v.cylspheres) + vec_bytes(v.spheres) + vec_bytes(v.lights);
  for (const PlacementFrame& p : v.placement_frames) {
    n += vec_bytes(p.frame.frames) + vec_bytes(p.frame.hooks);
    for (const AnimHook& h : p.frame.hooks) n += vec_bytes(h.payload);
  }
  return n;
}
std::size_t asset_cache_bytes(const Palette& v) {
  return sizeof v + vec_bytes(v.colors);
}
std::size_t asset_cache_bytes(const SurfaceTexture& v) {
  return sizeof v + vec_bytes(v.levels);
}
std::size_t asset_cache_bytes(const RenderSurface& v) {
  return sizeof v + vec_bytes(v.data);
}
std::size_t asset_cache_bytes(const Environment& v) {
  std::size_t n = sizeof v + vec_bytes(v.cell_structs);
  for (const CellStruct& c : v.cell_structs) {
    n += vertex_bytes(c.vertices) + polygon_bytes(c.polygons) + vec_bytes(c.portals) +
         bsp_bytes(c.cell_bsp) + polygon_bytes(c.physics_polygons) + bsp_bytes(c.physics_bsp) +
         bsp_bytes(c.drawing_bsp);
  }
  return n;
}
std::size_t asset_cache_bytes(const RgbaImage& v) {
  return sizeof v + vec_bytes(v.rgba);
}
std::size_t asset_cache_bytes(const LoadedSurface& v) {
  return sizeof v + vec_bytes(v.image.rgba) +
         (v.texture_error ? v.texture_error->message.capacity() : 0);
}
std::size_t asset_cache_bytes(const EnvCell& v) {
  return sizeof v + vec_bytes(v.surfaces) + vec_bytes(v.portals) + vec_bytes(v.visible_cells) +
         vec_bytes(v.static_objects);
}
std::size_t asset_cache_bytes(const LandBlockInfo& v) {
  std::size_t n =
      sizeof v + vec_bytes(v.objects) + vec_bytes(v.buildings) + vec_bytes(v.restrictions);
  for (const BuildInfo& b : v.buildings) {
    n += vec_bytes(b.portals);
    for (const BuildingPortal& p : b.portals) n += vec_bytes(p.stab_list);
  }
  return n;
}

struct AssetCache::Impl {
  Impl(DatFile p, std::optional<DatFile> c, const AssetCacheOptions& o)
      : portal(std::move(p)), cell(std::move(c)), options(o) {}

  DatFile portal;
  std::optional<DatFile> cell;
  AssetCacheOptions options;

  struct Entry {
    std::shared_ptr<const void> value;
    std::size_t bytes = 0;
    std::list<std::uint64_t>::iterator lru;  // position in `order`
  };
  mutable std::mutex mutex;
  std::unordered_map<std::uint64_t, Entry> table;
  std::list<std::uint64_t> order;  // most recently used first
  AssetCacheStats stats;

  static std::uint64_t key(Kind kind, std::uint32_t id) {
    return (static_cast<std::uint64_t>(kind) << 32) | id;
  }

  std::shared_ptr<const void> find(std::uint64_t k) {
    std::lock_guard lock(mutex);
    auto it = table.find(k);
    if (it == table.end()) {
      ++stats.misses;
      return nullptr;
    }
    ++stats.hits;
    order.splice(order.begin(), order, it->second.lru);
    return it->second.value;
  }

  // Inserts (or returns the copy another thread inserted first), then evicts from the cold end
  // until the bound holds; a record larger than the bound alone is dropped again at once.
  std::shared_ptr<const void> insert(std::uint64_t k, std::shared_ptr<const void> value,
                                     std::size_t bytes) {
    std::lock_guard lock(mutex);
    auto [it, inserted] = table.try_emplace(k);
    if (!inserted) {
      order.splice(order.begin(), order, it->second.lru);
      return it->second.value;
    }
    order.push_front(k);
    it->second = Entry{value, bytes, order.begin()};
    stats.bytes += bytes;
    while (stats.bytes > options.max_bytes && !order.empty()) {
      const std::uint64_t victim = order.back();
      auto v = table.find(victim);
      stats.bytes -= v->second.bytes;
      table.erase(v);
      order.pop_back();
      ++stats.evictions;
    }
    stats.entries = table.size();
    return value;
  }

  // The kind's record from the right dat, checked against the id's type.
  Result<std::vector<std::uint8_t>> record(AssetType want, std::uint32_t id) const {
    const bool cell_record = want == AssetType::kEnvCell || want == AssetType::kLandblockInfo;
    if (cell_record && !cell) {
      return Error{ErrorCode::kNotFound, "asset cache: " + std::string(asset_type_name(want)) +
                                             " " + format_record_id(id) + ": no cell dat is open"};
    }
    const DatFile& dat = cell_record ? *cell : portal;
    const AssetType got = asset_type_of(id, cell_record ? DatKind::kCell : DatKind::kPortal);
    if (got != want) {
      return Error{ErrorCode::kBadValue,
                   "asset cache: record " + format_record_id(id) + " is " +
                       (got == AssetType::kUnknown ? std::string("of no asset type")
                                                   : std::string("a ") + asset_type_name(got)) +
                       ", not a " + asset_type_name(want)};
    }
    return dat.read(id);
  }

  template <class T, class Make>
  Result<AssetPtr<T>> get(Kind kind, std::uint32_t id, Make make) {
    const std::uint64_t k = key(kind, id);
    if (auto hit = find(k)) return std::static_pointer_cast<const T>(hit);
    ACLIGHT_TRY_ASSIGN(T value, make());
    const std::size_t bytes = asset_cache_bytes(value);
    auto ptr = std::make_shared<const T>(std::move(value));
    return std::static_pointer_cast<const T>(insert(k, ptr, bytes));
  }
};

Result<AssetCache> AssetCache::open(const std::string& portal_path, const std::string& cell_path,
                                    const AssetCacheOptions& options) {
  ACLIGHT_TRY_ASSIGN(DatFile portal, DatFile::open(portal_path));
  std::optional<DatFile> cell;
  if (!cell_path.empty()) {
    ACLIGHT_TRY_ASSIGN(DatFile c, DatFile::open(cell_path));
    cell = std::move(c);
  }
  return AssetCache(std::move(portal), std::move(cell), options);
}

AssetCache::AssetCache(DatFile portal, std::optional<DatFile> cell,
                       const AssetCacheOptions& options)
    : impl_(std::make_shared<Impl>(std::move(portal), std::move(cell), options)) {}

Result<AssetPtr<GfxObj>> AssetCache::gfxobj(std::uint32_t id) const {
  return impl_->get<GfxObj>(Kind::kGfxObj, id, [&]() -> Result<GfxObj> {
    ACLIGHT_TRY_ASSIGN(auto bytes, impl_->record(AssetType::kGfxObj, id));
    return decode_gfxobj(bytes);
  });
}

Result<AssetPtr<GfxObjDegradeInfo>> AssetCache::gfxobj_degrade(std::uint32_t id) const {
  return impl_->get<GfxObjDegradeInfo>(
      Kind::kGfxObjDegrade, id, [&]() -> Result<GfxObjDegradeInfo> {
        ACLIGHT_TRY_ASSIGN(auto bytes, impl_->record(AssetType::kGfxObjDegrade, id));
        return decode_gfxobj_degrade(bytes);
      });
}

Result<AssetPtr<Setup>> AssetCache::setup(std::uint32_t id) const {
  return impl_->get<Setup>(Kind::kSetup, id, [&]() -> Result<Setup> {
    ACLIGHT_TRY_ASSIGN(auto bytes, impl_->record(AssetType::kSetup, id));
    return decode_setup(bytes);
  });
}

Result<AssetPtr<Palette>> AssetCache::palette(std::uint32_t id) const {
  return impl_->get<Palette>(Kind::kPalette, id, [&]() -> Result<Palette> {
    ACLIGHT_TRY_ASSIGN(auto bytes, impl_->record(AssetType::kPalette, id));
    return decode_palette(bytes);
  });
}

Result<AssetPtr<SurfaceTexture>> AssetCache::surface_texture(std::uint32_t id) const {
  return impl_->get<SurfaceTexture>(Kind::kSurfaceTexture, id, [&]() -> Result<SurfaceTexture> {
    ACLIGHT_TRY_ASSIGN(auto bytes, impl_->record(AssetType::kSurfaceTexture, id));
    return decode_surface_texture(bytes);
  });
}

Result<AssetPtr<RenderSurface>> AssetCache::render_surface(std::uint32_t id) const {
  return impl_->get<RenderSurface>(Kind::kRenderSurface, id, [&]() -> Result<RenderSurface> {
    ACLIGHT_TRY_ASSIGN(auto bytes, impl_->record(AssetType::kRenderSurface, id));
    return decode_render_surface(bytes);
  });
}

Result<AssetPtr<Environment>> AssetCache::environment(std::uint32_t id) const {
  return impl_->get<Environment>(Kind::kEnvironment, id, [&]() -> Result<Environment> {
    ACLIGHT_TRY_ASSIGN(auto bytes, impl_->record(AssetType::kEnvironment, id));
    return decode_environment(bytes);
  });
}

Result<AssetPtr<RgbaImage>> AssetCache::texture(std::uint32_t id) const {
  return impl_->get<RgbaImage>(Kind::kTexture, id, [&]() -> Result<RgbaImage> {
    // Read directly rather than through render_surface(): the texels are needed once, and
    // keeping both the encoded and the decoded image would count the texture twice.
    ACLIGHT_TRY_ASSIGN(auto bytes, impl_->record(AssetType::kRenderSurface, id));
    ACLIGHT_TRY_ASSIGN(RenderSurface rs, decode_render_surface(bytes));
    AssetPtr<Palette> palette;
    if (pixel_format_is_indexed(rs.format)) {
      ACLIGHT_TRY_ASSIGN(palette, this->palette(rs.default_palette_id));
    }
    TextureDecodeOptions o = impl_->options.surface.texture;
    o.clipmap = false;
    return decode_texture(rs, palette.get(), o);
  });
}

Result<AssetPtr<LoadedSurface>> AssetCache::surface(std::uint32_t id) const {
  return impl_->get<LoadedSurface>(Kind::kSurface, id, [&]() -> Result<LoadedSurface> {
    ACLIGHT_TRY_ASSIGN(auto bytes, impl_->record(AssetType::kSurface, id));
    ACLIGHT_TRY_ASSIGN(Surface s, decode_surface(bytes, id));
    const DatFile& portal = impl_->portal;
    return load_surface(
        s, [&portal](std::uint32_t rid) { return portal.read(rid); }, impl_->options.surface);
  });
}

Result<AssetPtr<EnvCell>> AssetCache::env_cell(std::uint32_t id) const {
  return impl_->get<EnvCell>(Kind::kEnvCell, id, [&]() -> Result<EnvCell> {
    ACLIGHT_TRY_ASSIGN(auto bytes, impl_->record(AssetType::kEnvCell, id));
    return decode_env_cell(bytes);
  });
}

Result<AssetPtr<LandBlockInfo>> AssetCache::landblock_info(std::uint32_t id) const {
  return impl_->get<LandBlockInfo>(Kind::kLandblockInfo, id, [&]() -> Result<LandBlockInfo> {
    ACLIGHT_TRY_ASSIGN(auto bytes, impl_->record(AssetType::kLandblockInfo, id));
    return decode_landblock_info(bytes);
  });
}

AssetCacheStats AssetCache::stats() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->stats;
}

const AssetCacheOptions& AssetCache::options() const {
  return impl_->options;
}

void AssetCache::clear() const {
  std::lock_guard lock(impl_->mutex);
  impl_->table.clear();
  impl_->order.clear();
  impl_->stats.bytes = 0;
  impl_->stats.entries = 0;
}

}  // namespace aclight
