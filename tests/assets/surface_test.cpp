// Surface records, their load-time resolution (CSurface::InitEnd) and the Direct3D state
// table of D3DPolyRender::SetSurface (docs/assets.md "Surface", "Loading a Surface",
// "Drawing a Surface").
#include "aclight/surface.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "aclight/record_id.hpp"
#include "assets/hex_bytes.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

constexpr SurfaceColorSource kTex = SurfaceColorSource::kTexture;
constexpr SurfaceColorSource kPal = SurfaceColorSource::kPaletteTexture;

// docs/assets.md worked examples.
const char* kTextured =
    "02 00 00 00  01 00 00 05  00 00 00 00  00 00 00 00  00 00 00 00  00 00 80 3F";
const char* kSolid = "01 00 00 00  16 39 6F FF  00 00 00 00  00 00 00 00  00 00 80 3F";

TEST(Surface, TexturedWorkedExample) {
  const auto bytes = test::hex_bytes(kTextured);
  ASSERT_EQ(bytes.size(), 24u);
  auto s = decode_surface(bytes, 0x08000001u);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(s->id, 0x08000001u);
  EXPECT_EQ(s->type, kSurfaceBase1Image);
  EXPECT_TRUE(s->textured());
  EXPECT_EQ(s->texture_id, 0x05000001u);
  EXPECT_EQ(s->palette_id, 0u);
  EXPECT_EQ(s->translucency, 0.0f);
  EXPECT_EQ(s->luminosity, 0.0f);
  EXPECT_EQ(s->diffuse, 1.0f);  // 00 00 80 3F
  Surface built;
  built.type = 2;
  built.texture_id = 0x05000001u;
  built.diffuse = 1.0f;
  EXPECT_EQ(encode_surface(built), bytes);
}

TEST(Surface, SolidWorkedExample) {
  const auto bytes = test::hex_bytes(kSolid);
  ASSERT_EQ(bytes.size(), 20u);
  auto s = decode_surface(bytes, 0x08000002u);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(s->type, kSurfaceBase1Solid);
  EXPECT_FALSE(s->textured());
  EXPECT_EQ(s->color, 0xFF6F3916u);  // bytes B 16, G 39, R 6F, A FF: R 111, G 57, B 22
  EXPECT_EQ(s->diffuse, 1.0f);
  Surface built;
  built.type = 1;
  built.color = 0xFF6F3916u;
  built.diffuse = 1.0f;
  EXPECT_EQ(encode_surface(built), bytes);
}

TEST(Surface, EndOfRetailVectors) {
  // 0x08000DCB: Base1Image, texture 0x05001A9A, palette 0, translucency 0, luminosity 0,
  // diffuse 0.800781 (quoted to six digits; 0.80078125 = 205/256 = 0x3F4D0000 rounds to it).
  Surface a;
  a.type = kSurfaceBase1Image;
  a.texture_id = 0x05001A9Au;
  a.diffuse = 0.80078125f;
  const auto a_bytes = encode_surface(a);
  EXPECT_EQ(a_bytes, test::hex_bytes("02 00 00 00 9A 1A 00 05 00 00 00 00 00 00 00 00 "
                                     "00 00 00 00 00 00 4D 3F"));
  auto da = decode_surface(a_bytes, 0x08000DCBu);
  ASSERT_TRUE(da.ok()) << da.error().message;
  EXPECT_EQ(da->texture_id, 0x05001A9Au);
  EXPECT_NEAR(da->diffuse, 0.800781, 5e-7);
  EXPECT_EQ(encode_surface(*da), a_bytes);
  // 0x08000219: Base1Solid, colour A 255 R 111 G 57 B 22, diffuse 1: the solid worked example.
  auto db = decode_surface(test::hex_bytes(kSolid), 0x08000219u);
  ASSERT_TRUE(db.ok());
  EXPECT_EQ((db->color >> 24) & 0xFF, 255u);
  EXPECT_EQ((db->color >> 16) & 0xFF, 111u);
  EXPECT_EQ((db->color >> 8) & 0xFF, 57u);
  EXPECT_EQ(db->color & 0xFF, 22u);
}

TEST(Surface, UnknownBitsAreKeptAndClipmapAloneIsTextured) {
  // Base1ClipMap (0x4) alone selects the texture layout; 0x20, 0x40, 0x20000 and 0x80000000
  // have no known test and must survive the round trip.
  const std::uint32_t type = 0x80020064u;
  Surface s;
  s.type = type;
  s.texture_id = 0x05000009u;
  s.palette_id = 0x04000009u;
  s.translucency = 0.25f;
  s.luminosity = 0.5f;
  const auto bytes = encode_surface(s);
  ASSERT_EQ(bytes.size(), 24u);
  auto d = decode_surface(bytes);
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->type, type);
  EXPECT_EQ(d->palette_id, 0x04000009u);
  EXPECT_EQ(encode_surface(*d), bytes);
}

TEST(Surface, BadInputNamesTheDatKeyAndOffset) {
  auto cut = decode_surface(test::hex_bytes("02 00 00 00 01 00 00 05 00 00"), 0x08000ABCu);
  ASSERT_FALSE(cut.ok());
  EXPECT_EQ(cut.error().code, ErrorCode::kTruncated);
  // The id in the message is the dat key, not the type flags the record starts with.
  EXPECT_NE(cut.error().message.find("0x08000ABC"), std::string::npos) << cut.error().message;
  EXPECT_EQ(cut.error().message.find("0x00000002"), std::string::npos) << cut.error().message;
  EXPECT_NE(cut.error().message.find("orig_palette_id at byte offset 8"), std::string::npos)
      << cut.error().message;
  auto trailing = decode_surface(test::hex_bytes(std::string(kSolid) + " 00"), 0x08000ABCu);
  ASSERT_FALSE(trailing.ok());
  EXPECT_NE(trailing.error().message.find("byte offset 20"), std::string::npos);
}

TEST(Surface, FlagNames) {
  EXPECT_STREQ(surface_flag_name(kSurfaceBase1Image), "BASE1_IMAGE");
  EXPECT_STREQ(surface_flag_name(kSurfaceAdditive), "ADDITIVE");
  EXPECT_STREQ(surface_flag_name(kSurfacePerspective), "PERSPECTIVE");
  EXPECT_EQ(surface_flag_name(0x8), nullptr);
}

TEST(Surface, TranslucencyAlpha) {
  // trunc((1 − t)·255): t = 0 → 255; 0.5 → 127.5 → 127; 1 → 0; 0.2 → 0.8·255 = 204 (in float
  // (1 − 0.2f) = 0.8000000119, × 255 = 204.0000031 → 204); out of range clamps.
  EXPECT_EQ(translucency_alpha(0.0f), 255);
  EXPECT_EQ(translucency_alpha(0.5f), 127);
  EXPECT_EQ(translucency_alpha(1.0f), 0);
  EXPECT_EQ(translucency_alpha(0.2f), 204);
  EXPECT_EQ(translucency_alpha(-1.0f), 255);
  EXPECT_EQ(translucency_alpha(2.0f), 0);
  EXPECT_EQ(translucency_alpha(std::nanf("")), 0);
}

// A dat stand-in: records by id.
struct Records {
  std::map<std::uint32_t, std::vector<std::uint8_t>> by_id;
  RecordReader reader() const {
    return [this](std::uint32_t id) -> Result<std::vector<std::uint8_t>> {
      auto it = by_id.find(id);
      if (it == by_id.end()) {
        return Error{ErrorCode::kNotFound, "no record " + format_record_id(id)};
      }
      return it->second;
    };
  }
};

Records palette_scene() {
  // SurfaceTexture 0x05000001 → RenderSurface 0x06000002 (the 2 × 1 INDEX16 worked example) →
  // Palette 0x04000001 (black, orange).
  Records r;
  r.by_id[0x05000001u] = test::hex_bytes("01 00 00 05 00 00 00 00 02 01 00 00 00 02 00 00 06");
  r.by_id[0x06000002u] = test::hex_bytes(
      "02 00 00 06 00 00 00 00 02 00 00 00 01 00 00 00 65 00 00 00 04 00 00 00 00 00 01 00 "
      "01 00 00 04");
  r.by_id[0x04000001u] = test::hex_bytes("01 00 00 04 02 00 00 00 00 00 00 FF 00 80 FF FF");
  return r;
}

TEST(SurfaceLoad, TexturedIndexedSurfaceCombinesThroughTheDefaultPalette) {
  const Records r = palette_scene();
  Surface s;
  s.id = 0x08000001u;
  s.type = kSurfaceBase1Image;
  s.texture_id = 0x05000001u;
  s.palette_id = 0x04000099u;  // the stored id is replaced by the RenderSurface's
  const LoadedSurface l = load_surface(s, r.reader());
  ASSERT_FALSE(l.texture_error.has_value()) << l.texture_error->message;
  EXPECT_TRUE(l.textured);
  EXPECT_TRUE(l.palette_texture);
  EXPECT_EQ(l.render_surface_id, 0x06000002u);
  EXPECT_EQ(l.format, PixelFormat::kIndex16);
  EXPECT_EQ(l.surface.palette_id, 0x04000001u);
  EXPECT_EQ(l.surface.type, kSurfaceBase1Image);  // translucency 0: no 0x10
  // Non-clipmap: (0, 0, 0, 255), (255, 128, 0, 255).
  EXPECT_EQ(l.image.rgba, (std::vector<std::uint8_t>{0, 0, 0, 255, 255, 128, 0, 255}));

  s.type = kSurfaceBase1ClipMap;  // indices 0 and 1 < 8: both transparent
  const LoadedSurface c = load_surface(s, r.reader());
  ASSERT_TRUE(c.textured);
  EXPECT_EQ(c.image.rgba, std::vector<std::uint8_t>(8, 0));
}

TEST(SurfaceLoad, MissingPaletteLeavesTheSurfaceUntexturedWithAnError) {
  Records r = palette_scene();
  r.by_id.erase(0x04000001u);
  Surface s;
  s.id = 0x08000001u;
  s.type = kSurfaceBase1Image;
  s.texture_id = 0x05000001u;
  s.translucency = 0.5f;
  const LoadedSurface l = load_surface(s, r.reader());
  EXPECT_FALSE(l.textured);
  ASSERT_TRUE(l.texture_error.has_value());
  const std::string& m = l.texture_error->message;
  EXPECT_NE(m.find("0x08000001"), std::string::npos) << m;
  EXPECT_NE(m.find("0x04000001"), std::string::npos) << m;
  // The swatch: colour 0 (a textured record has none), alpha trunc(0.5·255) = 127.
  EXPECT_EQ(l.image.width, 1);
  EXPECT_EQ(l.image.rgba, (std::vector<std::uint8_t>{0, 0, 0, 127}));
  // translucency 0.5 > 0.0002: the translucent bit is set at load.
  EXPECT_EQ(l.surface.type, kSurfaceBase1Image | kSurfaceTranslucent);
}

TEST(SurfaceLoad, MissingTextureAndBadLevelCountAreReported) {
  Records r = palette_scene();
  Surface s;
  s.id = 0x08000003u;
  s.type = kSurfaceBase1Image;
  s.texture_id = 0x05000077u;
  const LoadedSurface missing = load_surface(s, r.reader());
  ASSERT_TRUE(missing.texture_error.has_value());
  EXPECT_NE(missing.texture_error->message.find("0x05000077"), std::string::npos);
  r.by_id[0x05000001u] = test::hex_bytes("01 00 00 05 00 00 00 00 02 00 00 00 00");  // 0 levels
  s.texture_id = 0x05000001u;
  const LoadedSurface none = load_surface(s, r.reader());
  ASSERT_TRUE(none.texture_error.has_value());
  EXPECT_NE(none.texture_error->message.find("0 levels"), std::string::npos);
}

TEST(SurfaceLoad, DropHighDetailPicksTheSecondLevel) {
  Records r = palette_scene();
  // Two levels: 0x06000009 (absent) first, the INDEX16 texture second.
  r.by_id[0x05000001u] =
      test::hex_bytes("01 00 00 05 00 00 00 00 02 02 00 00 00 09 00 00 06 02 00 00 06");
  Surface s;
  s.type = kSurfaceBase1Image;
  s.texture_id = 0x05000001u;
  EXPECT_TRUE(load_surface(s, r.reader()).texture_error.has_value());
  SurfaceLoadOptions o;
  o.drop_high_detail = true;
  const LoadedSurface l = load_surface(s, r.reader(), o);
  EXPECT_TRUE(l.textured);
  EXPECT_EQ(l.render_surface_id, 0x06000002u);
}

TEST(SurfaceLoad, SolidSwatchIgnoresTheColoursAlpha) {
  // (color & 0x00FFFFFF) | trunc((1 − t)·255) << 24: colour 0x206F3916 (alpha 0x20), t = 0 →
  // (111, 57, 22, 255); t = 0.75 → 0.25·255 = 63.75 → 63.
  Surface s;
  s.type = kSurfaceBase1Solid;
  s.color = 0x206F3916u;
  const LoadedSurface a = load_surface(s, Records{}.reader());
  EXPECT_FALSE(a.textured);
  EXPECT_FALSE(a.texture_error.has_value());
  EXPECT_EQ(a.image.rgba, (std::vector<std::uint8_t>{111, 57, 22, 255}));
  s.translucency = 0.75f;
  const LoadedSurface b = load_surface(s, Records{}.reader());
  EXPECT_EQ(b.image.rgba, (std::vector<std::uint8_t>{111, 57, 22, 63}));
  EXPECT_EQ(b.surface.type, kSurfaceBase1Solid | kSurfaceTranslucent);
  // At the threshold itself the bit stays clear (strictly greater than 0.0002).
  s.translucency = 0.0002f;
  EXPECT_EQ(load_surface(s, Records{}.reader()).surface.type, kSurfaceBase1Solid);
}

// The table of docs/assets.md "Drawing a Surface", row by row.
TEST(SurfaceState, OpaqueSurfaceDrawsWithoutBlending) {
  const SurfaceRenderState s = surface_render_state(kSurfaceBase1Image, 0, 0, kTex);
  EXPECT_EQ(s.type, kSurfaceBase1Image | kSurfaceGouraud);
  EXPECT_FALSE(s.blend);
  EXPECT_EQ(s.src_blend, BlendFactor::kOne);
  EXPECT_EQ(s.dst_blend, BlendFactor::kZero);
  EXPECT_FALSE(s.alpha_test);
  EXPECT_TRUE(s.depth_write);
  EXPECT_TRUE(s.fog_alpha);
  EXPECT_EQ(s.vertex_alpha, 255);
  EXPECT_FALSE(s.emissive);
}

TEST(SurfaceState, AlphaInvAlphaAndAdditive) {
  // (a) ALPHA: SRCALPHA, INVSRCALPHA; with ADDITIVE: SRCALPHA, ONE. Blended, no alpha test →
  // no depth writes.
  auto a = surface_render_state(kSurfaceAlpha, 0, 0, kTex);
  EXPECT_TRUE(a.blend);
  EXPECT_EQ(a.src_blend, BlendFactor::kSrcAlpha);
  EXPECT_EQ(a.dst_blend, BlendFactor::kInvSrcAlpha);
  EXPECT_FALSE(a.depth_write);
  auto aa = surface_render_state(kSurfaceAlpha | kSurfaceAdditive, 0, 0, kTex);
  EXPECT_EQ(aa.dst_blend, BlendFactor::kOne);
  EXPECT_FALSE(aa.fog_alpha);
  // (b) INVALPHA: INVSRCALPHA, SRCALPHA; with ADDITIVE: INVSRCALPHA, ONE.
  auto b = surface_render_state(kSurfaceInvAlpha, 0, 0, kTex);
  EXPECT_EQ(b.src_blend, BlendFactor::kInvSrcAlpha);
  EXPECT_EQ(b.dst_blend, BlendFactor::kSrcAlpha);
  auto ba = surface_render_state(kSurfaceInvAlpha | kSurfaceAdditive, 0, 0, kTex);
  EXPECT_EQ(ba.dst_blend, BlendFactor::kOne);
  // (c) ADDITIVE alone: ONE, ONE, and fog alpha off.
  auto c = surface_render_state(kSurfaceAdditive, 0, 0, kTex);
  EXPECT_TRUE(c.blend);
  EXPECT_EQ(c.src_blend, BlendFactor::kOne);
  EXPECT_EQ(c.dst_blend, BlendFactor::kOne);
  EXPECT_FALSE(c.fog_alpha);
  // The override forces (a) on a surface without the ALPHA bit.
  SurfaceStateSwitches over;
  over.clipmap_override = true;
  auto o = surface_render_state(kSurfaceBase1Image, 0, 0, kTex, over);
  EXPECT_EQ(o.src_blend, BlendFactor::kSrcAlpha);
  EXPECT_EQ(o.dst_blend, BlendFactor::kInvSrcAlpha);
}

TEST(SurfaceState, ClipmapAlphaTest) {
  // (e) alone: ONE, INVSRCALPHA, alpha test GREATEREQUAL 100 for a palette texture, 200 else;
  // alpha-tested → depth writes stay on.
  auto p = surface_render_state(kSurfaceBase1ClipMap, 0, 0, kPal);
  EXPECT_TRUE(p.blend);
  EXPECT_EQ(p.src_blend, BlendFactor::kOne);
  EXPECT_EQ(p.dst_blend, BlendFactor::kInvSrcAlpha);
  EXPECT_TRUE(p.alpha_test);
  EXPECT_EQ(p.alpha_ref, 100);
  EXPECT_TRUE(p.depth_write);
  EXPECT_EQ(surface_render_state(kSurfaceBase1ClipMap, 0, 0, kTex).alpha_ref, 200);
  // With ALPHA first, (e) keeps (a)'s factors and adds the test.
  auto a = surface_render_state(kSurfaceBase1ClipMap | kSurfaceAlpha, 0, 0, kPal);
  EXPECT_EQ(a.src_blend, BlendFactor::kSrcAlpha);
  EXPECT_EQ(a.dst_blend, BlendFactor::kInvSrcAlpha);
  EXPECT_TRUE(a.alpha_test);
}

TEST(SurfaceState, Translucent) {
  // (f) alone: SRCALPHA, INVSRCALPHA, vertex alpha trunc(0.75·255) = 191, no depth writes.
  auto t = surface_render_state(kSurfaceTranslucent, 0.25f, 0, kTex);
  EXPECT_TRUE(t.blend);
  EXPECT_EQ(t.src_blend, BlendFactor::kSrcAlpha);
  EXPECT_EQ(t.dst_blend, BlendFactor::kInvSrcAlpha);
  EXPECT_EQ(t.vertex_alpha, 191);
  EXPECT_FALSE(t.depth_write);
  // Translucent clipmap: (f) turns the alpha test off again.
  auto tc = surface_render_state(kSurfaceTranslucent | kSurfaceBase1ClipMap, 0.5f, 0, kPal);
  EXPECT_FALSE(tc.alpha_test);
  EXPECT_EQ(tc.src_blend, BlendFactor::kSrcAlpha);
  EXPECT_EQ(tc.dst_blend, BlendFactor::kInvSrcAlpha);
  EXPECT_EQ(tc.vertex_alpha, 127);
  // Translucent additive: (c) chose ONE, ONE and there is no alpha test, so (f) keeps them...
  auto ta = surface_render_state(kSurfaceTranslucent | kSurfaceAdditive, 0.5f, 0, kTex);
  EXPECT_EQ(ta.src_blend, BlendFactor::kOne);
  EXPECT_EQ(ta.dst_blend, BlendFactor::kOne);
  // ... unless skipChk is set.
  SurfaceStateSwitches skip;
  skip.skip_chk = true;
  auto tas = surface_render_state(kSurfaceTranslucent | kSurfaceAdditive, 0.5f, 0, kTex, skip);
  EXPECT_EQ(tas.src_blend, BlendFactor::kSrcAlpha);
  EXPECT_EQ(tas.dst_blend, BlendFactor::kInvSrcAlpha);
  // Vertex alpha needs the bit: translucency without it keeps 255.
  EXPECT_EQ(surface_render_state(kSurfaceBase1Image, 0.5f, 0, kTex).vertex_alpha, 255);
}

TEST(SurfaceState, LuminosityBecomesEmissive) {
  auto l = surface_render_state(kSurfaceBase1Image, 0, 0.75f, kTex);
  EXPECT_TRUE(l.emissive);
  EXPECT_EQ(l.luminosity, 0.75f);
}

TEST(SurfaceState, FromALoadedSurface) {
  // A clipmap INDEX16 surface: palette texture → ref 100; translucency 0.5 sets the bit at
  // load, so (f) applies and the test is off.
  const Records r = palette_scene();
  Surface s;
  s.type = kSurfaceBase1ClipMap;
  s.texture_id = 0x05000001u;
  const LoadedSurface l = load_surface(s, r.reader());
  EXPECT_EQ(surface_render_state(l).alpha_ref, 100);
  EXPECT_EQ(surface_render_state(l).color_source, SurfaceColorSource::kPaletteTexture);
  s.translucency = 0.5f;
  const LoadedSurface t = load_surface(s, r.reader());
  EXPECT_FALSE(surface_render_state(t).alpha_test);
  EXPECT_EQ(surface_render_state(t).vertex_alpha, 127);
  // A solid surface, and a textured one whose texture is missing, sample their swatch.
  Surface solid;
  solid.type = kSurfaceBase1Solid;
  EXPECT_EQ(surface_render_state(load_surface(solid, r.reader())).color_source,
            SurfaceColorSource::kSolidColor);
  s.texture_id = 0x05000042u;
  const LoadedSurface broken = load_surface(s, r.reader());
  EXPECT_EQ(surface_render_state(broken).color_source, SurfaceColorSource::kSolidColor);
  EXPECT_EQ(surface_render_state(broken).alpha_ref, 0);  // translucent: the test is off
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
