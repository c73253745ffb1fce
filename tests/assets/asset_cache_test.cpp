// AssetCache (aclight/asset_cache.hpp, docs/assets.md "AssetCache") over the `synth assets`
// dats: hits return the same decoded record, the memory bound evicts least recently used
// records first, errors name the id and are not cached, and many threads may share one cache.
#include "aclight/asset_cache.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "aclight/load_region.hpp"
#include "aclight/record_id.hpp"
#include "aclight/synthetic_assets.hpp"
#include "support/temp_dir.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

class AssetCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(write_synthetic_assets(dir_.path().string(), builtin_region()).ok());
    portal_ = dir_.file("client_portal.dat");
    cell_ = dir_.file("client_cell_1.dat");
  }
  AssetCache open(std::size_t max_bytes = std::size_t{256} << 20, bool with_cell = true) {
    AssetCacheOptions o;
    o.max_bytes = max_bytes;
    auto c = AssetCache::open(portal_, with_cell ? cell_ : std::string{}, o);
    EXPECT_TRUE(c.ok());
    return std::move(*c);
  }
  test::TempDir dir_;
  std::string portal_, cell_;
};

TEST_F(AssetCacheTest, SecondLookupIsAHitOnTheSameRecord) {
  AssetCache cache = open();
  auto a = cache.gfxobj(kSynthSunGfxObj);
  ASSERT_TRUE(a.ok()) << a.error().message;
  auto b = cache.gfxobj(kSynthSunGfxObj);
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(a->get(), b->get());
  EXPECT_EQ((*a)->vertices.size(), 4u);
  const AssetCacheStats s = cache.stats();
  EXPECT_EQ(s.hits, 1u);
  EXPECT_EQ(s.misses, 1u);
  EXPECT_EQ(s.entries, 1u);
  EXPECT_EQ(s.bytes, asset_cache_bytes(**a));
  // A copy of the cache shares the table.
  AssetCache copy = cache;
  EXPECT_EQ(copy.gfxobj(kSynthSunGfxObj)->get(), a->get());
  EXPECT_EQ(cache.stats().hits, 2u);
}

TEST_F(AssetCacheTest, EveryRecordKindLoads) {
  AssetCache cache = open();
  EXPECT_EQ((*cache.setup(kSynthTorchSetup))->lights.size(), 1u);
  EXPECT_EQ((*cache.gfxobj_degrade(kSynthTreeTrunkDegrade))->degrades.size(), 2u);
  EXPECT_EQ((*cache.palette(kSynthPalette))->colors.size(), 256u);
  EXPECT_EQ((*cache.surface_texture(synth_surface_texture(kSynthTexSun)))->levels.size(), 1u);
  EXPECT_EQ((*cache.render_surface(synth_render_surface(kSynthTexLeaves)))->format,
            PixelFormat::kDxt1);
  EXPECT_EQ((*cache.environment(kSynthDungeonEnvironment))->cell_structs.size(), 2u);
  EXPECT_EQ((*cache.env_cell(kSynthDungeonCells[1]))->portals.size(), 2u);
  EXPECT_EQ((*cache.landblock_info(kSynthOutdoorLandBlockInfo))->objects.size(), 3u);
  // The roof's INDEX16 texel (0, 0) through the default palette: entry 16 = (128, 40, 32), opaque.
  auto roof = cache.texture(synth_render_surface(kSynthTexRoof));
  ASSERT_TRUE(roof.ok()) << roof.error().message;
  EXPECT_EQ((*roof)->width, 32);
  EXPECT_EQ(std::vector<std::uint8_t>((*roof)->rgba.begin(), (*roof)->rgba.begin() + 4),
            (std::vector<std::uint8_t>{128, 40, 32, 255}));
  // The green moon through its clipmap Surface: texel (0, 0) is index 0, transparent.
  auto moon = cache.surface(synth_surface(kSynthTexGreenMoon));
  ASSERT_TRUE(moon.ok());
  EXPECT_TRUE((*moon)->textured);
  EXPECT_FALSE((*moon)->texture_error.has_value());
  EXPECT_EQ((*moon)->image.rgba[3], 0);
  // The palette was cached by the texture lookup: the later palette() call hit.
  EXPECT_GE(cache.stats().hits, 1u);
  // A texture and its RenderSurface are kept apart under the same id.
  EXPECT_TRUE(cache.render_surface(synth_render_surface(kSynthTexRoof)).ok());
  EXPECT_TRUE(cache.texture(synth_render_surface(kSynthTexRoof)).ok());
}

TEST_F(AssetCacheTest, BoundEvictsTheLeastRecentlyUsed) {
  // Three 64 × 64 textures of 16 KiB (+ the struct) each; room for two.
  const std::uint32_t a = synth_render_surface(kSynthTexClouds);
  const std::uint32_t b = synth_render_surface(kSynthTexLeaves);
  const std::uint32_t c = synth_render_surface(kSynthTexStone);
  AssetCache cache = open(2 * (64 * 64 * 4 + sizeof(RgbaImage)) + 100);
  auto ta = cache.texture(a);
  ASSERT_TRUE(ta.ok());
  ASSERT_TRUE(cache.texture(b).ok());
  ASSERT_TRUE(cache.texture(a).ok());  // a is now the most recent
  ASSERT_TRUE(cache.texture(c).ok());  // evicts b
  AssetCacheStats s = cache.stats();
  EXPECT_EQ(s.entries, 2u);
  EXPECT_EQ(s.evictions, 1u);
  EXPECT_LE(s.bytes, cache.options().max_bytes);
  EXPECT_EQ(s.hits, 1u);
  ASSERT_TRUE(cache.texture(a).ok());  // still kept: a hit
  EXPECT_EQ(cache.stats().hits, 2u);
  ASSERT_TRUE(cache.texture(b).ok());  // evicted: a miss, which evicts c
  EXPECT_EQ(cache.stats().misses, 4u);
  EXPECT_EQ(cache.stats().evictions, 2u);
  // An evicted record stays valid for its holder.
  EXPECT_EQ((*ta)->width, 64);
}

TEST_F(AssetCacheTest, RecordLargerThanTheBoundIsReturnedButNotKept) {
  AssetCache cache = open(1000);
  auto t = cache.texture(synth_render_surface(kSynthTexClouds));
  ASSERT_TRUE(t.ok());
  EXPECT_EQ((*t)->rgba.size(), 64u * 64u * 4u);
  EXPECT_EQ(cache.stats().entries, 0u);
  EXPECT_EQ(cache.stats().bytes, 0u);
  cache.clear();
}

TEST_F(AssetCacheTest, ErrorsNameTheIdAndAreNotCached) {
  AssetCache cache = open();
  auto missing = cache.gfxobj(0x0100FFFFu);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, ErrorCode::kNotFound);
  EXPECT_NE(missing.error().message.find("0x0100FFFF"), std::string::npos)
      << missing.error().message;
  EXPECT_FALSE(cache.gfxobj(0x0100FFFFu).ok());
  EXPECT_EQ(cache.stats().misses, 2u);
  EXPECT_EQ(cache.stats().entries, 0u);
  // An id of another type.
  auto wrong = cache.setup(kSynthSunGfxObj);
  ASSERT_FALSE(wrong.ok());
  EXPECT_EQ(wrong.error().code, ErrorCode::kBadValue);
  EXPECT_NE(wrong.error().message.find("0x01001348"), std::string::npos);
  EXPECT_NE(wrong.error().message.find("gfxobj"), std::string::npos);
  // A cell record with no cell dat open.
  AssetCache portal_only = open(std::size_t{1} << 20, false);
  auto no_cell = portal_only.env_cell(kSynthDungeonCells[0]);
  ASSERT_FALSE(no_cell.ok());
  EXPECT_NE(no_cell.error().message.find("0x01010100"), std::string::npos);
  // A dat that does not open.
  auto bad = AssetCache::open(dir_.file("absent.dat"));
  EXPECT_FALSE(bad.ok());
}

TEST_F(AssetCacheTest, ManyThreadsShareOneCache) {
  AssetCache cache = open(40000);  // small: lookups keep evicting
  const std::vector<std::uint32_t> textures = {
      synth_render_surface(kSynthTexClouds), synth_render_surface(kSynthTexLeaves),
      synth_render_surface(kSynthTexStone), synth_render_surface(kSynthTexSun),
      synth_render_surface(kSynthTexBark)};  // no palette lookups inside
  std::vector<std::size_t> want;
  for (std::uint32_t id : textures) want.push_back((*cache.texture(id))->rgba.size());
  std::atomic<int> bad{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 200; ++i) {
        const std::size_t k = static_cast<std::size_t>(t + i) % textures.size();
        auto img = cache.texture(textures[k]);
        if (!img.ok() || (*img)->rgba.size() != want[k]) ++bad;
        auto g = cache.gfxobj(kSynthHouseGfxObj);
        if (!g.ok() || (*g)->polygons.size() != 9u) ++bad;
      }
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(bad.load(), 0);
  const AssetCacheStats s = cache.stats();
  EXPECT_LE(s.bytes, 40000u);
  EXPECT_EQ(s.hits + s.misses, 5u + 8u * 200u * 2u);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
