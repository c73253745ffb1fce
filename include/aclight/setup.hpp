// Setup (portal dat 0x02000000-0x0200FFFF): a multi-part object, its parts' GfxObjs, placement
// frames, collision shapes and lights (CSetup::UnPack), and where its parts go when it is placed
// (CPartArray::SetPlacementFrame, UpdateParts). docs/assets.md "Setup" has the layout, the two
// animation-hook rules and the light key/type choice.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "aclight/asset_geometry.hpp"
#include "aclight/export.hpp"
#include "aclight/result.hpp"
#include "aclight/types.hpp"

namespace aclight {

inline constexpr std::uint32_t kSetupHasParent = 0x1;
inline constexpr std::uint32_t kSetupHasDefaultScale = 0x2;
inline constexpr std::uint32_t kSetupAllowFreeHeading = 0x4;
inline constexpr std::uint32_t kSetupHasPhysicsBsp = 0x8;

// Placement keys.
inline constexpr std::uint32_t kPlacementDefault = 0x0;
inline constexpr std::uint32_t kPlacementResting = 0x65;

// Hook types this library names (the rest are kept by number).
inline constexpr std::uint32_t kHookReplaceObject = 5;
inline constexpr std::uint32_t kHookCreateBlockingParticle = 26;
inline constexpr std::uint32_t kMaxHookType = 26;

// How ReplaceObject hooks are laid out, and whether hooks are aligned (an open disagreement):
// - kDatReaderWriter (default; the reader that round-trips end-of-retail data): u16 part index +
//   packed GfxObj DID, no alignment anywhere (4 or 6 payload bytes);
// - kRetail (AnimPartChange::UnPack + CAnimHook::UnPackHook): u8 part index + packed DID, then
//   zero bytes to the next multiple of 4 after every hook, and at the end of the record.
enum class AnimHookRule : std::uint8_t { kDatReaderWriter, kRetail };

struct SetupCodecOptions {
  AnimHookRule hook_rule = AnimHookRule::kDatReaderWriter;
};

// An animation hook, kept so the record re-encodes: its type, direction (0 both, 1 forward,
// 0xFFFFFFFF backward) and payload bytes as stored (without any alignment pad).
struct AnimHook {
  std::uint32_t type = 0;
  std::uint32_t direction = 0;
  std::vector<std::uint8_t> payload;
  friend bool operator==(const AnimHook&, const AnimHook&) = default;
};

// AnimFrame: one frame per part (relative to the object root) and its hooks.
struct AnimFrame {
  std::vector<Frame> frames;  // exactly Setup::parts.size() entries
  std::vector<AnimHook> hooks;
  friend bool operator==(const AnimFrame&, const AnimFrame&) = default;
};

struct PlacementFrame {
  std::uint32_t key = kPlacementDefault;
  AnimFrame frame;
  friend bool operator==(const PlacementFrame&, const PlacementFrame&) = default;
};

// Holding locations and connection points (36 bytes each).
struct LocationFrame {
  std::int32_t key = 0;
  std::int32_t part_id = 0;
  Frame frame;
  friend bool operator==(const LocationFrame&, const LocationFrame&) = default;
};

enum class LightType : std::uint8_t { kPoint = 0, kDirectional = 1, kSpot = 2 };

// How to read a light's first dword: retail stores it in LIGHTINFO.type; DatReaderWriter and ACE
// read it as a dictionary key. The raw value is always kept (LightInfo::key).
enum class LightKeyRule : std::uint8_t { kRetailType, kDictionaryKey };

// LIGHTINFO (48 bytes).
struct LightInfo {
  std::uint32_t key = 0;    // raw first dword: the type (retail) or a key (DRW/ACE)
  Frame offset;             // in the object (Setup root) frame; direction = local +Y
  std::uint32_t color = 0;  // 0xAARRGGBB; retail drops the alpha
  float intensity = 0.0f;
  float falloff = 0.0f;     // distance
  float cone_angle = 0.0f;  // spot lights only; point lights may hold garbage, kept as stored
  friend bool operator==(const LightInfo&, const LightInfo&) = default;
};

// The light's type: under kRetailType 1 is directional, 2 spot and anything else a point light;
// under kDictionaryKey every light is a point light.
ACLIGHT_API LightType light_type(const LightInfo& light,
                                 LightKeyRule rule = LightKeyRule::kRetailType);

// The encoder writes parent_index when flags has 0x1 or the list is not empty, and default_scale
// when flags has 0x2 or that list is not empty (setting the bit); each then holds one entry per
// part. Other flag bits are kept.
struct Setup {
  std::uint32_t id = 0;
  std::uint32_t flags = 0;
  std::vector<std::uint32_t> parts;         // GfxObj DIDs
  std::vector<std::uint32_t> parent_index;  // 0xFFFFFFFF = none; not used to place parts
  std::vector<Vec3> default_scale;          // per-part mesh scale
  std::vector<LocationFrame> holding_locations;
  std::vector<LocationFrame> connection_points;
  std::vector<PlacementFrame> placement_frames;
  std::vector<CylSphere> cylspheres;
  std::vector<Sphere> spheres;
  float height = 0.0f;
  float radius = 0.0f;
  float step_up_height = 0.0f;
  float step_down_height = 0.0f;
  Sphere sorting_sphere;
  Sphere selection_sphere;
  std::vector<LightInfo> lights;
  std::uint32_t default_animation = 0;
  std::uint32_t default_script = 0;
  std::uint32_t default_motion_table = 0;
  std::uint32_t default_sound_table = 0;
  std::uint32_t default_script_table = 0;
  friend bool operator==(const Setup&, const Setup&) = default;
};

// Errors (truncation, counts the bytes cannot hold, an unknown hook type, a non-zero pad byte,
// bytes after the record) name the record id and the byte offset.
ACLIGHT_API Result<Setup> decode_setup(std::span<const std::uint8_t> record);
ACLIGHT_API Result<Setup> decode_setup(std::span<const std::uint8_t> record,
                                       const SetupCodecOptions& options);
// encode_setup(decode_setup(x, o), o) == x. Every placement frame must hold one frame per part
// and every hook a payload of its type's size under the rule (else the program stops).
ACLIGHT_API std::vector<std::uint8_t> encode_setup(const Setup& setup);
ACLIGHT_API std::vector<std::uint8_t> encode_setup(const Setup& setup,
                                                   const SetupCodecOptions& options);

// The payload size of a hook of `type` whose payload starts with `payload` (only ReplaceObject
// needs to look at its bytes: the packed DID's first u16), or -1 when the type is unknown or the
// bytes are too short to tell.
ACLIGHT_API int anim_hook_payload_size(std::uint32_t type, std::span<const std::uint8_t> payload,
                                       AnimHookRule rule);

// A ReplaceObject hook's meaning: swap part `part_index`'s GfxObj for `gfxobj_id`. The id is a
// packed DID of known type (Pack_AsDataIDOfKnownType, base 0x01000000): a u16 offset up to
// 0x3FFF, else u16 (offset >> 16) | 0x8000 and u16 offset & 0xFFFF.
struct ReplaceObject {
  std::uint32_t part_index = 0;
  std::uint32_t gfxobj_id = 0;
  friend bool operator==(const ReplaceObject&, const ReplaceObject&) = default;
};
// std::nullopt unless the hook is a ReplaceObject whose payload has the size `rule` gives it.
ACLIGHT_API std::optional<ReplaceObject> replace_object_of(const AnimHook& hook, AnimHookRule rule);
// The hook for `change` under `rule` (a part index above the rule's u8/u16 is a programmer
// error; an id of 0 is written as the base, as retail does).
ACLIGHT_API AnimHook make_replace_object_hook(const ReplaceObject& change, std::uint32_t direction,
                                              AnimHookRule rule);

// The placement a newly made static object uses: key 0x65 (Resting), else key 0 (Default), else
// none (nullptr).
ACLIGHT_API const AnimFrame* default_placement(const Setup& setup);
ACLIGHT_API const AnimFrame* find_placement(const Setup& setup, std::uint32_t key);

// Where one part goes.
struct PartPlacement {
  std::uint32_t gfxobj_id = 0;
  Frame local;  // the placement frame: relative to the object root
  Frame world;  // object frame combined with `local`, its origin scaled by the object scale
  Vec3 scale;   // mesh scale in part space: default_scale ⊙ object scale, or the object scale
  friend bool operator==(const PartPlacement&, const PartPlacement&) = default;
};

// One entry per part. The placement's frames are relative to the object root (parent_index is
// not used, as in CPartArray::UpdateParts); a part without a placement frame (no placement, or a
// hand-built frame list that is too short) sits at the object root.
ACLIGHT_API std::vector<PartPlacement> place_parts(const Setup& setup, const AnimFrame* placement,
                                                   const Frame& object_frame,
                                                   Vec3 object_scale = Vec3{1.0f, 1.0f, 1.0f});
// place_parts with default_placement(setup).
ACLIGHT_API std::vector<PartPlacement> place_parts(const Setup& setup, const Frame& object_frame,
                                                   Vec3 object_scale = Vec3{1.0f, 1.0f, 1.0f});

// A light's frame in the world: object frame ∘ LightInfo::offset (not scaled).
ACLIGHT_API Frame light_world_frame(const LightInfo& light, const Frame& object_frame);

// CSetup::makeSimpleSetup: a bare GfxObj used where a Setup is expected (sky objects, stabs) is a
// one-part Setup with an identity Default placement.
ACLIGHT_API Setup make_simple_setup(std::uint32_t gfxobj_id);

}  // namespace aclight
