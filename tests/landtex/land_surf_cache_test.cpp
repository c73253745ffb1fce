// LandSurfCache against LandSurf (docs/terrain-texture.md "The cache"): one surface per pcode,
// counted by its cells, slots from an array of 40 growing by 40 (first empty slot), freed at zero;
// failed builds cached without a texture; aclight's memory bound.
#include "aclight/land_surf_cache.hpp"

#include <gtest/gtest.h>

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

constexpr std::uint32_t kTex = 0x05000D00u;

TexMerger uniform_merger(std::uint32_t base_tex_size, bool with_textures = true) {
  TexMerge m;
  m.base_tex_size = base_tex_size;
  for (std::uint32_t t = 0; t <= 32; ++t) {
    TMTerrainDesc d;
    d.terrain_type = t;
    d.tex.tex_gid = kTex + t;
    d.tex.tex_tiling = 1;
    m.terrain_desc.push_back(d);
  }
  auto images = std::make_shared<MemoryTerrainImages>();
  if (with_textures) {
    for (std::uint32_t t = 0; t < 32; ++t) {
      TerrainColourImage img{kTex + t, base_tex_size, base_tex_size, {}};
      img.bgra.assign(std::size_t{base_tex_size} * base_tex_size * 4, static_cast<std::uint8_t>(t));
      EXPECT_TRUE(images->add_colour(std::move(img)).ok());
    }
  }
  return TexMerger(m, images);
}

// A uniform cell of type t (no overlays, so no alpha maps are needed).
std::uint32_t uniform(std::uint32_t t) {
  return (1u << 28) | (t << 15) | (t << 10) | (t << 5) | t;
}

TEST(LandSurfCache, SharesOneSurfacePerPcodeAndCountsCells) {
  LandSurfCache cache(uniform_merger(16));
  auto a = cache.acquire(uniform(1));
  ASSERT_TRUE(a.ok()) << a.error().message;
  auto b = cache.acquire(uniform(1));
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(*a, *b);
  EXPECT_EQ(cache.count(uniform(1)), 2u);
  EXPECT_EQ((*a)->slot, 0u);
  EXPECT_TRUE((*a)->single_texture);
  ASSERT_EQ((*a)->mips.size(), 4u);  // 16, 8, 4, 2
  EXPECT_EQ((*a)->bytes, mip_chain_bytes(16));
  const LandSurfCacheStats s = cache.stats();
  EXPECT_EQ(s.builds, 1u);
  EXPECT_EQ(s.hits, 1u);
  EXPECT_EQ(s.bytes, mip_chain_bytes(16));
  cache.release(uniform(1));
  EXPECT_NE(cache.find(uniform(1)), nullptr);
  cache.release(uniform(1));
  EXPECT_EQ(cache.find(uniform(1)), nullptr);  // freed at zero
  EXPECT_EQ(cache.stats().bytes, 0u);
}

TEST(LandSurfCache, FirstEmptySlotAndGrowthBy40) {
  LandSurfCache cache(uniform_merger(8));
  // 41 distinct codes: types 0..31 with road values on the SW corner to make more codes.
  std::vector<std::uint32_t> codes;
  for (std::uint32_t i = 0; i < 41; ++i) codes.push_back(uniform(i % 32) | ((i / 32) << 26));
  for (std::uint32_t i = 0; i < 40; ++i) {
    auto s = cache.acquire(codes[i]);
    ASSERT_TRUE(s.ok()) << s.error().message;
    EXPECT_EQ((*s)->slot, i);
  }
  EXPECT_EQ(cache.stats().slots, 40u);
  auto s40 = cache.acquire(codes[40]);
  ASSERT_TRUE(s40.ok());
  EXPECT_EQ((*s40)->slot, 40u);
  EXPECT_EQ(cache.stats().slots, 80u);
  cache.release(codes[7]);  // frees slot 7: the next new surface takes it
  auto again = cache.acquire(uniform(5) | (3u << 26));
  ASSERT_TRUE(again.ok());
  EXPECT_EQ((*again)->slot, 7u);
}

TEST(LandSurfCache, FailedBuildIsCachedWithoutATexture) {
  LandSurfCache cache(uniform_merger(16, false));
  auto s = cache.acquire(uniform(2));
  ASSERT_TRUE(s.ok());
  EXPECT_TRUE((*s)->mips.empty());
  ASSERT_TRUE((*s)->error);
  EXPECT_NE((*s)->error->message.find("0x05000D02"), std::string::npos) << (*s)->error->message;
  auto t = cache.acquire(uniform(2));
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(cache.stats().builds, 1u);
  EXPECT_EQ(cache.stats().failed, 1u);
}

TEST(LandSurfCache, MemoryBound) {
  LandSurfCacheOptions o;
  o.max_bytes = 2 * mip_chain_bytes(16);
  LandSurfCache cache(uniform_merger(16), o);
  ASSERT_TRUE(cache.acquire(uniform(1)).ok());
  ASSERT_TRUE(cache.acquire(uniform(2)).ok());
  auto over = cache.acquire(uniform(3));
  ASSERT_FALSE(over.ok());
  EXPECT_NE(over.error().message.find("0x10018C63"), std::string::npos) << over.error().message;
  cache.release(uniform(1));
  EXPECT_TRUE(cache.acquire(uniform(3)).ok());
}

TEST(LandSurfCache, RetainedSurfacesAreReusedThenEvicted) {
  LandSurfCacheOptions o;
  o.max_bytes = 2 * mip_chain_bytes(16);
  o.retain_released = true;
  LandSurfCache cache(uniform_merger(16), o);
  ASSERT_TRUE(cache.acquire(uniform(1)).ok());
  cache.release(uniform(1));
  ASSERT_NE(cache.find(uniform(1)), nullptr);  // retained
  ASSERT_TRUE(cache.acquire(uniform(1)).ok());
  EXPECT_EQ(cache.stats().builds, 1u);  // no rebuild
  cache.release(uniform(1));
  ASSERT_TRUE(cache.acquire(uniform(2)).ok());
  ASSERT_TRUE(cache.acquire(uniform(3)).ok());  // evicts the retained uniform(1)
  EXPECT_EQ(cache.find(uniform(1)), nullptr);
  EXPECT_EQ(cache.stats().evicted, 1u);
  EXPECT_EQ(cache.stats().in_use, 2u);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
