// Small value types shared by every area.
#pragma once

#include <cstdint>

namespace aclight {

struct Vec3 {
  float x = 0.0f, y = 0.0f, z = 0.0f;
  friend bool operator==(const Vec3&, const Vec3&) = default;
};

// CPolygon's plane: unit normal N and offset d with N·p + d = 0 (CPolygon::make_plane, AdjPlanes,
// docs/terrain.md). Terrain triangles, asset polygons and BSP nodes share it.
struct Plane {
  Vec3 n;
  float d = 0.0f;
  friend bool operator==(const Plane&, const Plane&) = default;
};

// A colour as the retail client stores it: RGBAUnion, the 32-bit word 0xAARRGGBB
// (RGBColor::SetColor32, docs/sky.md "Pre-multiplied colours"; bytes in file order b, g, r, a).
// Channels are unsigned 0..255.
struct Color8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 0xFF;

  static constexpr Color8 from_argb(std::uint32_t v) {
    return Color8{static_cast<std::uint8_t>(v >> 16), static_cast<std::uint8_t>(v >> 8),
                  static_cast<std::uint8_t>(v), static_cast<std::uint8_t>(v >> 24)};
  }
  constexpr std::uint32_t argb() const {
    return (std::uint32_t{a} << 24) | (std::uint32_t{r} << 16) | (std::uint32_t{g} << 8) | b;
  }
  friend bool operator==(const Color8&, const Color8&) = default;
};

// float(1/255) = 0x3B808081, the retail byte→float factor (RGBColor::SetColor32, docs/lighting.md
// "Float versus x87 double"; docs/sky.md "Pre-multiplied colours").
inline constexpr float kByteToFloat = 0.0039215689f;

}  // namespace aclight
