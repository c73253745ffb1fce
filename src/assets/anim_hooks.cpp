// Animation hook payload sizes, enough to step over the hooks of a Setup's placement frames and
// keep their bytes (CAnimHook::UnPackHook; docs/assets.md "Setup", the hook table and the two
// ReplaceObject rules).
#include <array>

#include "aclight/setup.hpp"
#include "assets/asset_bytes.hpp"

namespace aclight {

namespace {

constexpr std::uint32_t kGfxObjDidBase = 0x01000000;

// Payload bytes by hook type, in DatReaderWriter's layout; ReplaceObject (5) depends on its bytes.
// CreateBlockingParticle (26) is CreateParticle-shaped in retail and ACE: 40 bytes.
constexpr std::array<int, kMaxHookType + 1> kPayloadSize = {
    0,   // 0 NoOp
    4,   // 1 Sound
    4,   // 2 SoundTable
    28,  // 3 Attack
    0,   // 4 AnimationDone
    -1,  // 5 ReplaceObject
    4,   // 6 Ethereal
    16,  // 7 TransparentPart
    12,  // 8 Luminous
    16,  // 9 LuminousPart
    12,  // 10 Diffuse
    16,  // 11 DiffusePart
    8,   // 12 Scale
    40,  // 13 CreateParticle
    4,   // 14 DestroyParticle
    4,   // 15 StopParticle
    4,   // 16 NoDraw
    0,   // 17 DefaultScript
    4,   // 18 DefaultScriptPart
    8,   // 19 CallPES
    12,  // 20 Transparent
    16,  // 21 SoundTweaked
    12,  // 22 SetOmega
    8,   // 23 TextureVelocity
    12,  // 24 TextureVelocityPart
    4,   // 25 SetLight
    40,  // 26 CreateBlockingParticle
};

}  // namespace

int anim_hook_payload_size(std::uint32_t type, std::span<const std::uint8_t> payload,
                           AnimHookRule rule) {
  if (type > kMaxHookType) return -1;
  if (type != kHookReplaceObject) return kPayloadSize[type];
  // The part index (u16 in DatReaderWriter, u8 in retail), then a packed DID of known type
  // (Unpack_AsDataIDOfKnownType): a u16, followed by a second u16 when its bit 15 is set.
  const std::size_t part = rule == AnimHookRule::kRetail ? 1 : 2;
  if (payload.size() < part + 2) return -1;
  const bool long_form = (payload[part + 1] & 0x80) != 0;
  return static_cast<int>(part + (long_form ? 4 : 2));
}

std::optional<ReplaceObject> replace_object_of(const AnimHook& hook, AnimHookRule rule) {
  if (hook.type != kHookReplaceObject) return std::nullopt;
  const int size = anim_hook_payload_size(hook.type, hook.payload, rule);
  if (size < 0 || static_cast<std::size_t>(size) != hook.payload.size()) return std::nullopt;
  detail::ByteReader r(hook.payload, "replace_object");
  ReplaceObject change;
  change.part_index = rule == AnimHookRule::kRetail ? r.u8("part") : r.u16("part");
  change.gfxobj_id = detail::read_packed_did(r, kGfxObjDidBase, "gfxobj");
  return change;
}

AnimHook make_replace_object_hook(const ReplaceObject& change, std::uint32_t direction,
                                  AnimHookRule rule) {
  detail::ByteWriter w;
  if (rule == AnimHookRule::kRetail) {
    ACLIGHT_CHECK(change.part_index <= 0xFF, "the retail rule stores the part index in a u8");
    w.u8(static_cast<std::uint8_t>(change.part_index));
  } else {
    ACLIGHT_CHECK(change.part_index <= 0xFFFF, "the part index is a u16");
    w.u16(static_cast<std::uint16_t>(change.part_index));
  }
  detail::write_packed_did(w, change.gfxobj_id, kGfxObjDidBase);
  return AnimHook{kHookReplaceObject, direction, std::move(w.bytes())};
}

}  // namespace aclight
