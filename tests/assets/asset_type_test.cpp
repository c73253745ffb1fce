#include "aclight/asset_type.hpp"

#include <gtest/gtest.h>

namespace aclight {

// The ranges of the record-type table in docs/assets.md, at both ends of each range.
TEST(AssetType, PortalIdsByTopByte) {
  const DatKind p = DatKind::kPortal;
  EXPECT_EQ(asset_type_of(0x01000000u, p), AssetType::kGfxObj);
  EXPECT_EQ(asset_type_of(0x0100FFFFu, p), AssetType::kGfxObj);
  EXPECT_EQ(asset_type_of(0x01010000u, p), AssetType::kUnknown);
  EXPECT_EQ(asset_type_of(0x02000010u, p), AssetType::kSetup);
  EXPECT_EQ(asset_type_of(0x03000001u, p), AssetType::kUnknown);  // animations: not supported
  EXPECT_EQ(asset_type_of(0x0400ABCDu, p), AssetType::kPalette);
  EXPECT_EQ(asset_type_of(0x05FFFFFFu, p), AssetType::kSurfaceTexture);
  EXPECT_EQ(asset_type_of(0x06007364u, p), AssetType::kRenderSurface);
  EXPECT_EQ(asset_type_of(0x07FFFFFFu, p), AssetType::kRenderSurface);
  EXPECT_EQ(asset_type_of(0x08000DCBu, p), AssetType::kSurface);
  EXPECT_EQ(asset_type_of(0x0D000001u, p), AssetType::kEnvironment);
  EXPECT_EQ(asset_type_of(0x11000001u, p), AssetType::kGfxObjDegrade);
  EXPECT_EQ(asset_type_of(0x13000000u, p), AssetType::kRegion);
}

TEST(AssetType, CellIdsByLowSixteenBits) {
  const DatKind c = DatKind::kCell;
  EXPECT_EQ(asset_type_of(0xA9B4FFFFu, c), AssetType::kLandblock);
  EXPECT_EQ(asset_type_of(0xA9B4FFFEu, c), AssetType::kLandblockInfo);
  EXPECT_EQ(asset_type_of(0xA9B40100u, c), AssetType::kEnvCell);
  EXPECT_EQ(asset_type_of(0xA9B4FFFDu, c), AssetType::kEnvCell);
  EXPECT_EQ(asset_type_of(0xA9B40040u, c), AssetType::kUnknown);  // outdoor land cell: no record
  // The same number in the portal dat is a GfxObj.
  EXPECT_EQ(asset_type_of(0x0100FFFFu, c), AssetType::kLandblock);
  EXPECT_EQ(asset_type_of(0x0100FFFFu, DatKind::kPortal), AssetType::kGfxObj);
}

TEST(AssetType, NamesRoundTrip) {
  EXPECT_STREQ(asset_type_name(AssetType::kSurfaceTexture), "surface_texture");
  EXPECT_STREQ(asset_type_name(AssetType::kEnvCell), "env_cell");
  EXPECT_STREQ(asset_type_name(AssetType::kUnknown), "unknown");
  for (const char* n :
       {"gfxobj", "setup", "palette", "surface_texture", "render_surface", "surface", "environment",
        "gfxobj_degrade", "region", "landblock", "landblock_info", "env_cell"}) {
    auto t = asset_type_from_name(n);
    ASSERT_TRUE(t.has_value()) << n;
    EXPECT_STREQ(asset_type_name(*t), n);
  }
  EXPECT_FALSE(asset_type_from_name("texture").has_value());
  EXPECT_EQ(dat_kind_of_data_set(2), DatKind::kCell);
  EXPECT_EQ(dat_kind_of_data_set(1), DatKind::kPortal);
  EXPECT_EQ(dat_kind_of_data_set(3), DatKind::kPortal);
}

}  // namespace aclight
