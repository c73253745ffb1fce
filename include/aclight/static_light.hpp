// Lights as the retail client keeps them (LIGHTINFO): a light placed in its owner's frame (a
// Setup's LightInfo, a static object in an env cell), and the same light converted into a mesh's
// local frame (LIGHTINFO::convert_to_local), which is what the static-light bake and the
// hardware lights take. The frame is a minimal origin + quaternion of this header's own, so that
// the asset records can be mapped onto it. docs/interior.md "Lights and frames".
#pragma once

#include <cstdint>

#include "aclight/export.hpp"
#include "aclight/setup.hpp"
#include "aclight/types.hpp"

namespace aclight {

// LIGHTINFO::type is aclight::LightType of the Setup record (aclight/setup.hpp): kPoint 0,
// kDirectional 1, kSpot 2 (ignored by the bake; a D3D spot light on objects).

// A rigid frame: a rotation (unit quaternion w, x, y, z) followed by a translation, in AC axes
// (x east, y north, z up). A point p in the frame is at R·p + origin in the parent.
struct LocalFrame {
  Vec3 origin;
  float qw = 1.0f, qx = 0.0f, qy = 0.0f, qz = 0.0f;

  // Frame::cache: the 3×3 rotation, column-major m[3c + r] = R[r][c], each element formed in
  // double and stored to float (docs/interior.md "Lights and frames").
  struct Rotation {
    float m[9];
  };
  ACLIGHT_API Rotation rotation() const;
  // Frame::localtoglobal / globaltolocal for points and vectors: products and sums in double,
  // each component stored to float.
  ACLIGHT_API Vec3 to_parent_point(Vec3 p) const;
  ACLIGHT_API Vec3 to_parent_vector(Vec3 v) const;
  ACLIGHT_API Vec3 from_parent_point(Vec3 p) const;
  ACLIGHT_API Vec3 from_parent_vector(Vec3 v) const;
  // The image of local +Y: the frame's heading vector (m3, m4, m5) (Frame::get_vector_heading).
  ACLIGHT_API Vec3 heading() const;
  friend bool operator==(const LocalFrame&, const LocalFrame&) = default;
};

// A light in its owner's frame, as a Setup's LightInfo or a LIGHTINFO holds it, with its colour
// as floats and its frame as a LocalFrame (placed_light makes one from the record): `offset.origin`
// is the position and the heading of `offset` (image of +Y) the direction.
struct PlacedLight {
  LightType type = LightType::kPoint;
  LocalFrame offset;
  Vec3 color{1.0f, 1.0f, 1.0f};  // RGB floats 0..1 (light_color_from_argb for a record's colour)
  float intensity = 1.0f;
  float falloff = 1.0f;
  float cone_angle = 0.0f;
  friend bool operator==(const PlacedLight&, const PlacedLight&) = default;
};

// A light in the frame of the mesh it lights: what the bake, the light lists and the hardware
// lights take (the C API's aclight_static_light).
struct StaticLight {
  LightType type = LightType::kPoint;
  Vec3 position;   // point and spot: the light's position in the mesh's frame
  Vec3 direction;  // directional and spot: the light frame's heading in the mesh's frame; the
                   // bake adds light where direction·N > 0 (docs/interior.md "Directional")
  Vec3 color{1.0f, 1.0f, 1.0f};
  float intensity = 1.0f;
  float falloff = 1.0f;
  float cone_angle = 0.0f;
  friend bool operator==(const StaticLight&, const StaticLight&) = default;
};

// RGBColor::SetColor32 of a record colour 0xAARRGGBB: float(byte·f255) per channel, alpha
// ignored (retail-exact, lossless for every byte).
ACLIGHT_API Vec3 light_color_from_argb(std::uint32_t argb);

// A record Frame as a LocalFrame, field for field (origin; w, x, y, z).
ACLIGHT_API LocalFrame local_frame(const Frame& frame);

// A Setup record's light (aclight/setup.hpp) as a PlacedLight: the type by `rule`, the offset
// frame field for field, the colour through light_color_from_argb, the rest copied.
ACLIGHT_API PlacedLight placed_light(const LightInfo& record,
                                     LightKeyRule rule = LightKeyRule::kRetailType);

// LIGHTINFO::convert_to_local: `light` sits in an owner placed at `owner` in the world (or cell)
// frame; the result is expressed in the frame of a mesh placed at `mesh` in that same frame.
// Position: mesh⁻¹(owner(offset.origin)); direction: mesh⁻¹·owner·heading(offset). Colour,
// intensity, falloff and cone angle are copied. Pass an identity `mesh` to get world lights
// (what the hardware-light path takes).
ACLIGHT_API StaticLight convert_to_local(const PlacedLight& light, const LocalFrame& owner,
                                         const LocalFrame& mesh);

// The player's own light (SmartBox::set_viewer): a white point light of intensity 2.25
// (0.5·4.5) and falloff 10 (registry SmartBox.ViewerLightIntensity / ViewerLightFalloff), cone
// 360, 2 units above the player (or the viewer when there is no player). It is dynamic light 0
// (kPlayerLightId); outdoors it lights nothing (docs/interior.md "Slots").
inline constexpr std::uint32_t kPlayerLightId = 0;
inline constexpr float kPlayerLightIntensity = 2.25f;
inline constexpr float kPlayerLightFalloff = 10.0f;
inline constexpr float kPlayerLightHeight = 2.0f;
ACLIGHT_API StaticLight player_light(Vec3 player_position);

}  // namespace aclight
