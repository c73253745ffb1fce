// The synthetic terrain textures (docs/terrain-texture.md "Synthetic textures"): the images the
// builtin region's TexMerge names, in the formats and sizes retail's merge walks expect, and every
// cell of the builtin landscape merging without a missing image.
#include "aclight/synthetic_terrain_textures.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "aclight/builtin_terrain.hpp"
#include "aclight/landtex_merge.hpp"
#include "aclight/load_region.hpp"
#include "aclight/texture.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

std::shared_ptr<DatTerrainImages> builtin_images(const Region& r) {
  auto records = std::make_shared<std::map<std::uint32_t, std::vector<std::uint8_t>>>();
  for (DatWriteRecord& rec : synthetic_terrain_texture_records(r.terrain->land_surf.tex_merge,
                                                               r.terrain->terrain_types)) {
    EXPECT_TRUE(records->emplace(rec.id, std::move(rec.bytes)).second) << rec.id;
  }
  return std::make_shared<DatTerrainImages>(
      [records](std::uint32_t id) -> Result<std::vector<std::uint8_t>> {
        auto it = records->find(id);
        if (it == records->end()) return Error{ErrorCode::kNotFound, "absent"};
        return it->second;
      });
}

TEST(SyntheticTerrainTextures, FormatsAndSizesFollowTheTexMerge) {
  const Region& r = builtin_region();
  auto images = builtin_images(r);
  const TexMerge& m = r.terrain->land_surf.tex_merge;
  for (const TMTerrainDesc& d : m.terrain_desc) {
    auto c = images->colour(d.tex.tex_gid);
    ASSERT_TRUE(c.ok()) << c.error().message;
    EXPECT_EQ((*c)->width, m.base_tex_size / d.tex.tex_tiling);  // 128: 2 x 128 = 256
  }
  for (const auto& a : m.corner_terrain_maps) {
    auto img = images->alpha(a.texture_id);
    ASSERT_TRUE(img.ok()) << img.error().message;
    ASSERT_EQ((*img)->width, m.base_tex_size / 2);
    // tcode 8: the new layer (0) in the NW corner, the old one (255) in the SE corner.
    EXPECT_EQ((*img)->alpha.front(), 0);
    EXPECT_EQ((*img)->alpha.back(), 255);
  }
  auto side = images->alpha(m.side_terrain_maps.at(0).texture_id);
  ASSERT_TRUE(side.ok());
  const std::uint32_t w = (*side)->width;
  EXPECT_EQ((*side)->alpha[w * (w / 2)], 0);            // west edge (tcode 9)
  EXPECT_EQ((*side)->alpha[w * (w / 2) + w - 1], 255);  // east edge
  EXPECT_EQ(synthetic_render_surface_id(0x05F00120u), 0x06F00120u);
}

TEST(SyntheticTerrainTextures, EveryBuiltinCellMergesStrictly) {
  const Region& r = builtin_region();
  auto blocks = builtin_terrain(builtin_terrain_area(), terrain_height_table(r));
  ASSERT_TRUE(blocks.ok()) << blocks.error().message;
  std::set<std::uint32_t> codes;
  for (const Landblock& b : *blocks) {
    for (int cells : {8, 4, 2, 1}) {
      for (int x = 0; x < cells; ++x) {
        for (int y = 0; y < cells; ++y) codes.insert(palette_code(b, x, y, cells));
      }
    }
  }
  MergeOptions o;
  o.strict = true;
  TexMerger merger(r.terrain->land_surf.tex_merge, builtin_images(r), o);
  std::size_t blended = 0;
  for (std::uint32_t pcode : codes) {
    auto t = merger.build(pcode);
    ASSERT_TRUE(t.ok()) << t.error().message;
    EXPECT_EQ(t->size, (pcode >> 28) == 1 ? 256u : 64u);
    if (!t->choice.overlays.empty()) ++blended;
  }
  EXPECT_GT(blended, 10u);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
