// DatTerrainImages: SurfaceTexture -> level (ImgTex::GetSurfaceDID) -> RenderSurface texels as
// stored (docs/terrain-texture.md "Source images"), from records built with the assets encoders.
#include <gtest/gtest.h>

#include <map>

#include "aclight/landtex_merge.hpp"
#include "aclight/texture.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

struct Records {
  std::map<std::uint32_t, std::vector<std::uint8_t>> by_id;
  RecordReader reader() const {
    return [this](std::uint32_t id) -> Result<std::vector<std::uint8_t>> {
      auto it = by_id.find(id);
      if (it == by_id.end()) return Error{ErrorCode::kNotFound, "no record " + std::to_string(id)};
      return it->second;
    };
  }
  void texture(std::uint32_t id, std::vector<std::uint32_t> levels) {
    SurfaceTexture t;
    t.id = id;
    t.levels = std::move(levels);
    by_id[id] = encode_surface_texture(t);
  }
  void surface(std::uint32_t id, std::uint32_t side, PixelFormat f, std::vector<std::uint8_t> d) {
    RenderSurface s;
    s.id = id;
    s.width = s.height = side;
    s.format = f;
    s.data = std::move(d);
    by_id[id] = encode_render_surface(s);
  }
};

TEST(DatTerrainImages, ReadsStoredBytesOfTheChosenLevel) {
  Records r;
  // Two levels: presets drop high detail, so level [1] is read (ImgTex::GetSurfaceDID).
  r.texture(0x05001458u, {0x06000001u, 0x06000002u});
  r.surface(0x06000001u, 2, PixelFormat::kA8R8G8B8, std::vector<std::uint8_t>(16, 0xEE));
  r.surface(0x06000002u, 1, PixelFormat::kA8R8G8B8, {10, 20, 30, 40});
  r.texture(0x05001441u, {0x06000003u});
  r.surface(0x06000003u, 2, PixelFormat::kCustomLscapeAlpha, {0, 128, 254, 255});
  DatTerrainImages images(r.reader());
  auto c = images.colour(0x05001458u);
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ((*c)->width, 1u);
  EXPECT_EQ((*c)->bgra, (std::vector<std::uint8_t>{10, 20, 30, 40}));  // B, G, R, A as stored
  auto a = images.alpha(0x05001441u);
  ASSERT_TRUE(a.ok()) << a.error().message;
  EXPECT_EQ((*a)->alpha, (std::vector<std::uint8_t>{0, 128, 254, 255}));
  DatTerrainImages high(r.reader(), {false});
  auto h = high.colour(0x05001458u);
  ASSERT_TRUE(h.ok());
  EXPECT_EQ((*h)->width, 2u);
}

TEST(DatTerrainImages, OtherColourFormatsAreDecodedToTheSameByteOrder) {
  Records r;
  r.texture(0x05000001u, {0x06000011u});
  r.surface(0x06000011u, 1, PixelFormat::kR8G8B8, {10, 20, 30});  // stored B, G, R
  DatTerrainImages images(r.reader());
  auto c = images.colour(0x05000001u);
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ((*c)->bgra, (std::vector<std::uint8_t>{10, 20, 30, 255}));
}

TEST(DatTerrainImages, ErrorsNameTheId) {
  Records r;
  r.texture(0x05000002u, {0x06000021u});
  r.surface(0x06000021u, 1, PixelFormat::kA8R8G8B8, {1, 2, 3, 4});
  DatTerrainImages images(r.reader());
  auto missing = images.colour(0x05000099u);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("0x05000099"), std::string::npos);
  auto wrong = images.alpha(0x05000002u);  // a colour surface used as an alpha map
  ASSERT_FALSE(wrong.ok());
  EXPECT_EQ(wrong.error().code, ErrorCode::kUnsupported);
  EXPECT_NE(wrong.error().message.find("0x05000002"), std::string::npos);
  EXPECT_NE(wrong.error().message.find("A8R8G8B8"), std::string::npos) << wrong.error().message;
  r.texture(0x05000003u, {0x06000031u});  // a level that does not exist
  auto dangling = images.colour(0x05000003u);
  ASSERT_FALSE(dangling.ok());
  EXPECT_NE(dangling.error().message.find("0x05000003"), std::string::npos);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
