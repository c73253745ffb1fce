// Setup records (docs/assets.md "Setup"): the worked example byte for byte, the end-of-retail
// light vector, animation hooks under both ReplaceObject rules, malformed records, and where
// parts and lights go when the object is placed.
#include "aclight/setup.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "assets/spec_bytes.hpp"
#include "assets/worked_examples.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

using test::hex;
using namespace test;

Setup worked_example_struct() {
  aclight::Setup s;
  s.id = 0x02000001;
  s.parts = {0x01000001};
  PlacementFrame pf;
  pf.frame.frames = {Frame{}};
  s.placement_frames = {pf};
  s.height = 1;
  s.radius = 0.5f;
  s.sorting_sphere = s.selection_sphere = Sphere{{0, 0, 0.5f}, 0.5f};
  LightInfo light;
  light.offset.origin = {0, 0, 1};
  light.color = 0xFFFAC800;
  light.intensity = 100;
  light.falloff = 5;
  s.lights = {light};
  return s;
}

TEST(Setup, WorkedExampleBothDirections) {
  const auto bytes = setup_worked_example();
  ASSERT_EQ(bytes.size(), 192u);
  auto s = decode_setup(bytes);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(*s, worked_example_struct());
  EXPECT_EQ(encode_setup(worked_example_struct()), bytes);
  // The record ends 4-aligned, so the retail rule's final pad adds nothing.
  SetupCodecOptions retail{AnimHookRule::kRetail};
  auto r = decode_setup(bytes, retail);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(encode_setup(*r, retail), bytes);
}

// EoR 0x02000229 (DatReaderWriter SetupTests): flags HasParent | AllowFreeHeading, 1 part
// 0x010009BF, 1 light: key 0, origin (-0.0325001, 0.0525, 0.4975), quaternion
// (0.88112, -0.277816, 0.115075, -0.364972), intensity 100, falloff 5, colour A 255 R 250 G 200
// B 0, cone_angle bits 0xCDCDCDCD. The parent index (not quoted) is 0xFFFFFFFF, no parent.
TEST(Setup, EndOfRetail02000229Light) {
  aclight::Setup s;
  s.id = 0x02000229;
  s.flags = kSetupHasParent | kSetupAllowFreeHeading;
  s.parts = {0x010009BF};
  s.parent_index = {0xFFFFFFFF};
  LightInfo l;
  l.key = 0;
  l.offset = Frame{{-0.0325001f, 0.0525f, 0.4975f}, {0.88112f, -0.277816f, 0.115075f, -0.364972f}};
  l.color = 0xFFFAC800;
  l.intensity = 100;
  l.falloff = 5;
  l.cone_angle = test::bits_to_float(0xCDCDCDCD);
  s.lights = {l};
  // 0xCDCDCDCD is the float -431602080: sign 1, exponent 0x9B - 127 = 28, mantissa
  // 1.60784316 (0x4DCDCD / 2^23 + 1), and 1.60784316 · 2^28 = 431602080.
  EXPECT_EQ(l.cone_angle, -431602080.0f);

  const auto bytes = encode_setup(s);
  // By hand: id, flags, count, part, parent = 20; five empty counts (holding, connection,
  // placement, cylinder, sphere) to 40; four floats to 56; two spheres to 88; the light count at
  // 88, the light at 92, its colour at 92 + 4 + 28 = 124 and its cone angle at 136; five DIDs
  // from 140 to 160.
  ASSERT_EQ(bytes.size(), 160u);
  EXPECT_EQ(bytes[4], 0x05);
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + 16, bytes.begin() + 20), hex("FF FF FF FF"));
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + 124, bytes.begin() + 128),
            hex("00 C8 FA FF"));
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin() + 136, bytes.begin() + 140),
            hex("CD CD CD CD"));
  auto back = decode_setup(bytes);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(test::float_bits(back->lights[0].cone_angle), 0xCDCDCDCDu);
  EXPECT_EQ(back->lights[0].offset, l.offset);
  EXPECT_EQ(light_type(back->lights[0]), LightType::kPoint);
  EXPECT_EQ(encode_setup(*back), bytes);
}

TEST(Setup, LightKeyOrType) {
  LightInfo l;
  l.key = 2;
  EXPECT_EQ(light_type(l), LightType::kSpot);
  EXPECT_EQ(light_type(l, LightKeyRule::kDictionaryKey), LightType::kPoint);
  l.key = 1;
  EXPECT_EQ(light_type(l, LightKeyRule::kRetailType), LightType::kDirectional);
  l.key = 7;
  EXPECT_EQ(light_type(l), LightType::kPoint);
}

// One part, one placement (key 0) with four hooks: Sound (4 bytes), ReplaceObject with a short
// packed DID, ReplaceObject with a long one, NoOp; then the empty tail of the record.
const char* kHead =
    "03 00 00 02 00 00 00 00 01 00 00 00 01 00 00 01 "  // Id, flags, 1 part
    "00 00 00 00 00 00 00 00 01 00 00 00 00 00 00 00 "  // no locations, 1 placement key 0
    "00*12 00 00 80 3F 00*12 "                          // identity frame
    "04 00 00 00 "                                      // 4 hooks
    "01 00 00 00 00 00 00 00 2A 00 00 0A ";             // Sound, both, Wave 0x0A00002A
const char* kTail =
    "00 00 00 00 00 00 00 00 "  // NoOp hook
    "00 00 00 00 00 00 00 00 00*16 00*32 00 00 00 00 00*20";

// DatReaderWriter layout: u16 part index + packed DID, no alignment. 0x01000123 packs as the
// u16 0x0123; 0x01004000 (offset 0x4000 > 0x3FFF) as u16 0x8000 (0x4000 >> 16 | 0x8000), then
// u16 0x4000.
const char* kDrwReplace =
    "05 00 00 00 01 00 00 00 01 00 23 01 "         // part 1 -> 0x01000123, forward
    "05 00 00 00 FF FF FF FF 02 00 00 80 00 40 ";  // part 2 -> 0x01004000, backward
// Retail layout: u8 part index + packed DID, zero pad to 4 after each hook.
const char* kRetailReplace =
    "05 00 00 00 01 00 00 00 01 23 01 00 "
    "05 00 00 00 FF FF FF FF 02 00 80 00 40 00 00 00 ";

TEST(Setup, HooksDatReaderWriterRule) {
  const auto bytes = hex(std::string(kHead) + kDrwReplace + kTail);
  ASSERT_EQ(bytes.size(), 190u);  // 6-byte payload: the record ends 2 past a multiple of 4
  auto s = decode_setup(bytes);
  ASSERT_TRUE(s.ok()) << s.error().message;
  const auto& hooks = s->placement_frames[0].frame.hooks;
  ASSERT_EQ(hooks.size(), 4u);
  EXPECT_EQ(hooks[0].payload, hex("2A 00 00 0A"));
  EXPECT_EQ(hooks[1].payload, hex("01 00 23 01"));
  EXPECT_EQ(hooks[2].direction, 0xFFFFFFFFu);
  EXPECT_EQ(hooks[2].payload, hex("02 00 00 80 00 40"));
  EXPECT_TRUE(hooks[3].payload.empty());
  EXPECT_EQ(encode_setup(*s), bytes);
  // Under the retail rule the first ReplaceObject's "pad" byte is 0x01: an error.
  auto retail = decode_setup(bytes, {AnimHookRule::kRetail});
  ASSERT_FALSE(retail.ok());
  EXPECT_EQ(retail.error().code, ErrorCode::kBadValue);
  EXPECT_NE(retail.error().message.find("pad byte"), std::string::npos) << retail.error().message;
}

TEST(Setup, HooksRetailRule) {
  const auto bytes = hex(std::string(kHead) + kRetailReplace + kTail);
  ASSERT_EQ(bytes.size(), 192u);
  const SetupCodecOptions retail{AnimHookRule::kRetail};
  auto s = decode_setup(bytes, retail);
  ASSERT_TRUE(s.ok()) << s.error().message;
  const auto& hooks = s->placement_frames[0].frame.hooks;
  EXPECT_EQ(hooks[1].payload, hex("01 23 01"));
  EXPECT_EQ(hooks[2].payload, hex("02 00 80 00 40"));
  EXPECT_EQ(encode_setup(*s, retail), bytes);
  // DatReaderWriter's reading of the same bytes stays in step through the short form but reads
  // the long one as 4 bytes; the next hook type is then 0x40, which has no known size. Hooks
  // start at 64; Sound and the first ReplaceObject take 12 bytes each, the second 8 + 4 in this
  // reading, so the misread fourth hook starts at 64 + 12 + 12 + 12 = 100.
  auto drw = decode_setup(bytes);
  ASSERT_FALSE(drw.ok());
  EXPECT_EQ(drw.error().code, ErrorCode::kBadValue);
  EXPECT_NE(drw.error().message.find("type 64"), std::string::npos) << drw.error().message;
  EXPECT_NE(drw.error().message.find("byte offset 100"), std::string::npos);
}

// Packed DIDs of known type, base 0x01000000: 0x01000123 -> u16 0x0123; 0x01004000 (offset
// 0x4000) -> u16 0x8000 then u16 0x4000; 0x013FFFFF (offset 0x3FFFFF) -> u16 0x803F, u16 0xFFFF;
// id 0 is written as the base, offset 0, and reads back as 0x01000000.
TEST(Setup, ReplaceObjectHooks) {
  const struct {
    ReplaceObject change;
    AnimHookRule rule;
    const char* payload;
  } cases[] = {
      {{1, 0x01000123}, AnimHookRule::kDatReaderWriter, "01 00 23 01"},
      {{2, 0x01004000}, AnimHookRule::kDatReaderWriter, "02 00 00 80 00 40"},
      {{1, 0x01000123}, AnimHookRule::kRetail, "01 23 01"},
      {{2, 0x01004000}, AnimHookRule::kRetail, "02 00 80 00 40"},
      {{3, 0x013FFFFF}, AnimHookRule::kRetail, "03 3F 80 FF FF"},
  };
  for (const auto& c : cases) {
    const AnimHook hook = make_replace_object_hook(c.change, 1, c.rule);
    EXPECT_EQ(hook.type, kHookReplaceObject);
    EXPECT_EQ(hook.payload, hex(c.payload)) << c.payload;
    EXPECT_EQ(replace_object_of(hook, c.rule), c.change) << c.payload;
  }
  const AnimHook zero = make_replace_object_hook({0, 0}, 0, AnimHookRule::kDatReaderWriter);
  EXPECT_EQ(zero.payload, hex("00 00 00 00"));
  EXPECT_EQ(replace_object_of(zero, AnimHookRule::kDatReaderWriter)->gfxobj_id, 0x01000000u);
  // Not a ReplaceObject, or a payload of the other rule's size.
  EXPECT_FALSE(replace_object_of(AnimHook{1, 0, hex("01 00 23 01")}, AnimHookRule::kRetail));
  EXPECT_FALSE(replace_object_of(AnimHook{5, 0, hex("01 00 23 01")}, AnimHookRule::kRetail));
  // The hooks of the hand-typed records above.
  auto s = decode_setup(hex(std::string(kHead) + kDrwReplace + kTail));
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(
      replace_object_of(s->placement_frames[0].frame.hooks[2], AnimHookRule::kDatReaderWriter),
      (ReplaceObject{2, 0x01004000}));
}

TEST(Setup, HookPayloadSizes) {
  EXPECT_EQ(anim_hook_payload_size(3, {}, AnimHookRule::kDatReaderWriter), 28);
  EXPECT_EQ(anim_hook_payload_size(13, {}, AnimHookRule::kRetail), 40);
  EXPECT_EQ(anim_hook_payload_size(26, {}, AnimHookRule::kDatReaderWriter), 40);
  EXPECT_EQ(anim_hook_payload_size(27, {}, AnimHookRule::kDatReaderWriter), -1);
  const auto short_drw = hex("01 00 23 01");
  EXPECT_EQ(anim_hook_payload_size(5, short_drw, AnimHookRule::kDatReaderWriter), 4);
  EXPECT_EQ(
      anim_hook_payload_size(5, std::span(short_drw).first(3), AnimHookRule::kDatReaderWriter), -1);
}

TEST(Setup, MalformedRecords) {
  auto bytes = setup_worked_example();
  test::put(bytes, 0x08, hex("00 00 00 40"));  // 2^30 parts
  auto s = decode_setup(bytes);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::kBadCount);
  EXPECT_NE(s.error().message.find("setup record 0x02000001"), std::string::npos);
  EXPECT_NE(s.error().message.find("byte offset 8"), std::string::npos);

  bytes = setup_worked_example();
  test::put(bytes, 0x3C, hex("01 00 00 00"));  // one hook: its type reads the cylsphere count 0
  bytes.insert(bytes.begin() + 0x40, {0x63, 0, 0, 0});  // type 99 in place of that
  s = decode_setup(bytes);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("byte offset 64"), std::string::npos) << s.error().message;

  bytes = setup_worked_example();
  for (std::size_t n = 4; n < bytes.size(); ++n) {
    auto t = decode_setup(std::span(bytes).first(n));
    ASSERT_FALSE(t.ok()) << n;
    EXPECT_NE(t.error().message.find("byte offset"), std::string::npos);
  }
  bytes.push_back(0);
  s = decode_setup(bytes);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("byte offset 192"), std::string::npos);
}

TEST(Setup, ParentAndScaleListsFollowFlagsOrContent) {
  aclight::Setup s = worked_example_struct();
  s.default_scale = {{1, 2, 3}};
  auto bytes = encode_setup(s);
  EXPECT_EQ(bytes[4], kSetupHasDefaultScale);
  EXPECT_EQ(bytes.size(), 192u + 12);
  auto back = decode_setup(bytes);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->default_scale, s.default_scale);
  // A flag with no parts writes an empty list and reads back the same.
  aclight::Setup empty;
  empty.flags = kSetupHasParent;
  auto eb = encode_setup(empty);
  auto eback = decode_setup(eb);
  ASSERT_TRUE(eback.ok());
  EXPECT_EQ(eback->flags, kSetupHasParent);
  EXPECT_EQ(encode_setup(*eback), eb);
}

// A two-part Setup placed with an object frame turned 90° about +z (w = z = cos 45° =
// 0.70710677) at (10, 20, 0) and object scale 2.
// R maps local +x to (m0, m1, m2) = (1 − 2z², 2wz, 0) = (0, 1, 0): +x goes to +y, +y to −x.
// Resting part 0 at local (1, 0, 0): scaled (2, 0, 0), rotated (0, 2, 0), world (10, 22, 0).
// Resting part 1 at local (0, 3, 0): scaled (0, 6, 0), rotated (−6, 0, 0), world (4, 20, 0).
TEST(Setup, PartPlacement) {
  aclight::Setup s;
  s.parts = {0x01000010, 0x01000011};
  s.default_scale = {{1, 2, 3}, {1, 1, 1}};
  PlacementFrame def{kPlacementDefault, {{Frame{{5, 5, 5}, {}}, Frame{}}, {}}};
  PlacementFrame resting{kPlacementResting, {{Frame{{1, 0, 0}, {}}, Frame{{0, 3, 0}, {}}}, {}}};
  s.placement_frames = {def, resting};
  ASSERT_EQ(default_placement(s), &s.placement_frames[1].frame);

  const float c = 0.70710677f;
  const Frame object{{10, 20, 0}, {c, 0, 0, c}};
  const auto parts = place_parts(s, object, {2, 2, 2});
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].gfxobj_id, 0x01000010u);
  EXPECT_EQ(parts[0].local.origin, (Vec3{1, 0, 0}));
  EXPECT_NEAR(parts[0].world.origin.x, 10, 1e-5);
  EXPECT_NEAR(parts[0].world.origin.y, 22, 1e-5);
  EXPECT_NEAR(parts[0].world.origin.z, 0, 1e-5);
  EXPECT_NEAR(parts[1].world.origin.x, 4, 1e-5);
  EXPECT_NEAR(parts[1].world.origin.y, 20, 1e-5);
  // The child's rotation is the identity, so the world orientation is the object's.
  EXPECT_EQ(parts[1].world.orientation, object.orientation);
  // Mesh scale: default_scale ⊙ object scale.
  EXPECT_EQ(parts[0].scale, (Vec3{2, 4, 6}));
  EXPECT_EQ(parts[1].scale, (Vec3{2, 2, 2}));

  // Without a Resting placement the Default one is used; without either, the object root.
  s.placement_frames = {def};
  EXPECT_EQ(place_parts(s, Frame{})[0].world.origin, (Vec3{5, 5, 5}));
  s.placement_frames.clear();
  EXPECT_EQ(default_placement(s), nullptr);
  EXPECT_EQ(place_parts(s, object)[1].world.origin, (Vec3{10, 20, 0}));
}

TEST(Setup, LightWorldFrameAndSimpleSetup) {
  LightInfo l;
  l.offset.origin = {0, 1, 0};
  // Object turned 180° about +z (w = 0, z = 1): local +y goes to −y.
  const auto f = light_world_frame(l, Frame{{5, 5, 0}, {0, 0, 0, 1}});
  EXPECT_NEAR(f.origin.x, 5, 1e-6);
  EXPECT_NEAR(f.origin.y, 4, 1e-6);

  const aclight::Setup simple = make_simple_setup(0x01000042);
  EXPECT_EQ(simple.parts, (std::vector<std::uint32_t>{0x01000042}));
  ASSERT_NE(default_placement(simple), nullptr);
  EXPECT_EQ(place_parts(simple, Frame{{1, 2, 3}, {}})[0].world.origin, (Vec3{1, 2, 3}));
  auto back = decode_setup(encode_setup(simple));
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(*back, simple);
}

TEST(FrameMath, RetailRules) {
  EXPECT_TRUE(frame_is_valid(Frame{}));
  // |w²| − 1 = 0.0008 passes, 0.0012 does not.
  EXPECT_TRUE(frame_is_valid(Frame{{}, {std::sqrt(1.0008f), 0, 0, 0}}));
  EXPECT_FALSE(frame_is_valid(Frame{{}, {std::sqrt(1.0012f), 0, 0, 0}}));
  EXPECT_FALSE(frame_is_valid(Frame{{NAN, 0, 0}, {}}));
  // Hamilton product: i ⊗ j = k, j ⊗ i = −k.
  EXPECT_EQ(quaternion_multiply({0, 1, 0, 0}, {0, 0, 1, 0}), (Quaternion{0, 0, 0, 1}));
  EXPECT_EQ(quaternion_multiply({0, 0, 1, 0}, {0, 1, 0, 0}), (Quaternion{0, 0, 0, -1}));
  // Rotation by 180° about +x (w = 0, x = 1): m = diag(1, −1, −1).
  const auto m = rotation_matrix({0, 1, 0, 0});
  EXPECT_EQ(m, (std::array<float, 9>{1, 0, 0, 0, -1, 0, 0, 0, -1}));
  EXPECT_EQ(rotate_vector({0, 1, 0, 0}, {1, 2, 3}), (Vec3{1, -2, -3}));
  // combine: the child's origin is scaled, rotated by the parent, offset by its origin.
  const Frame parent{{1, 1, 1}, {0, 1, 0, 0}};
  const Frame child{{0, 1, 0}, {0, 0, 1, 0}};
  const Frame f = combine_frames(parent, child, {1, 3, 1});
  EXPECT_EQ(f.origin, (Vec3{1, -2, 1}));
  EXPECT_EQ(f.orientation, (Quaternion{0, 0, 0, 1}));
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
