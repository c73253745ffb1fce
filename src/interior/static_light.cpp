// LIGHTINFO::convert_to_local, the record colour and the player light (docs/interior.md "Lights
// and frames").
#include "aclight/static_light.hpp"

namespace aclight {

Vec3 light_color_from_argb(std::uint32_t argb) {
  // RGBColor::SetColor32: float(byte · f255); the product is exact in double, one rounding.
  const auto f = [](std::uint32_t byte) {
    return static_cast<float>(static_cast<double>(byte & 0xFFu) *
                              static_cast<double>(kByteToFloat));
  };
  return Vec3{f(argb >> 16), f(argb >> 8), f(argb)};
}

LocalFrame local_frame(const Frame& frame) {
  const Quaternion& q = frame.orientation;
  return LocalFrame{frame.origin, q.w, q.x, q.y, q.z};
}

PlacedLight placed_light(const LightInfo& record, LightKeyRule rule) {
  PlacedLight out;
  out.type = light_type(record, rule);
  out.offset = local_frame(record.offset);
  out.color = light_color_from_argb(record.color);
  out.intensity = record.intensity;
  out.falloff = record.falloff;
  out.cone_angle = record.cone_angle;
  return out;
}

StaticLight convert_to_local(const PlacedLight& light, const LocalFrame& owner,
                             const LocalFrame& mesh) {
  StaticLight out;
  out.type = light.type;
  // Owner → world (or cell) → mesh, one stored float per step.
  out.position = mesh.from_parent_point(owner.to_parent_point(light.offset.origin));
  out.direction = mesh.from_parent_vector(owner.to_parent_vector(light.offset.heading()));
  out.color = light.color;
  out.intensity = light.intensity;
  out.falloff = light.falloff;
  out.cone_angle = light.cone_angle;
  return out;
}

StaticLight player_light(Vec3 player_position) {
  StaticLight l;
  l.type = LightType::kPoint;
  l.position = Vec3{player_position.x, player_position.y, player_position.z + kPlayerLightHeight};
  l.color = Vec3{1.0f, 1.0f, 1.0f};
  l.intensity = kPlayerLightIntensity;
  l.falloff = kPlayerLightFalloff;
  l.cone_angle = 360.0f;
  return l;
}

}  // namespace aclight
