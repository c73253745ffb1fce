// A procedural dungeon corridor for the interior tests, pictures and benchmark: a straight
// corridor along +y (x from −2 to 2, z from 0 to 4) made of finely subdivided floor, ceiling
// and wall grids with inward normals, lit by wall torches (static point lights). Not retail
// data: the EnvCell geometry comes from the asset records.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "aclight/static_light.hpp"

namespace aclight::test {

struct CorridorSurface {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;
  std::vector<std::uint32_t> indices;
  Vec3 albedo;
};

struct Corridor {
  std::vector<CorridorSurface> surfaces;  // floor, ceiling, west, east and end walls
  std::vector<StaticLight> torches;       // in the corridor's frame
  float length = 0.0f;
};

// A grid of (nu + 1) × (nv + 1) vertices at origin + u·i/nu + v·j/nv with one normal.
inline CorridorSurface grid(Vec3 origin, Vec3 u, Vec3 v, int nu, int nv, Vec3 normal, Vec3 albedo) {
  CorridorSurface s;
  s.albedo = albedo;
  for (int j = 0; j <= nv; ++j) {
    for (int i = 0; i <= nu; ++i) {
      const float a = static_cast<float>(i) / static_cast<float>(nu);
      const float b = static_cast<float>(j) / static_cast<float>(nv);
      s.positions.push_back(Vec3{origin.x + u.x * a + v.x * b, origin.y + u.y * a + v.y * b,
                                 origin.z + u.z * a + v.z * b});
      s.normals.push_back(normal);
    }
  }
  const auto at = [&](int i, int j) { return static_cast<std::uint32_t>(j * (nu + 1) + i); };
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      s.indices.insert(s.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j),
                                         at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  return s;
}

// `length` units long, `per_unit` grid cells per unit, a torch every `torch_spacing` units on
// alternating walls, 2.6 up, 0.3 out from the wall, warm (1, 0.62, 0.32), intensity 1.2, falloff 8.
inline Corridor make_corridor(float length = 24.0f, int per_unit = 4, float torch_spacing = 6.0f) {
  Corridor c;
  c.length = length;
  const int nl = static_cast<int>(length) * per_unit;
  const Vec3 stone{0.62f, 0.58f, 0.52f}, floor_col{0.45f, 0.42f, 0.38f};
  c.surfaces.push_back(grid(Vec3{-2, 0, 0}, Vec3{4, 0, 0}, Vec3{0, length, 0}, 4 * per_unit, nl,
                            Vec3{0, 0, 1}, floor_col));
  c.surfaces.push_back(grid(Vec3{-2, 0, 4}, Vec3{4, 0, 0}, Vec3{0, length, 0}, 4 * per_unit, nl,
                            Vec3{0, 0, -1}, stone));
  c.surfaces.push_back(grid(Vec3{-2, 0, 0}, Vec3{0, 0, 4}, Vec3{0, length, 0}, 4 * per_unit, nl,
                            Vec3{1, 0, 0}, stone));
  c.surfaces.push_back(grid(Vec3{2, 0, 0}, Vec3{0, 0, 4}, Vec3{0, length, 0}, 4 * per_unit, nl,
                            Vec3{-1, 0, 0}, stone));
  c.surfaces.push_back(grid(Vec3{-2, length, 0}, Vec3{4, 0, 0}, Vec3{0, 0, 4}, 4 * per_unit,
                            4 * per_unit, Vec3{0, -1, 0}, stone));
  bool west = true;
  for (float y = torch_spacing * 0.5f; y < length; y += torch_spacing) {
    StaticLight t;
    t.type = LightType::kPoint;
    t.position = Vec3{west ? -1.7f : 1.7f, y, 2.6f};
    t.color = Vec3{1.0f, 0.62f, 0.32f};
    t.intensity = 1.2f;
    t.falloff = 8.0f;
    c.torches.push_back(t);
    west = !west;
  }
  return c;
}

// A UV sphere (an object standing in the corridor).
inline CorridorSurface sphere(Vec3 center, float radius, int rings, int segments, Vec3 albedo) {
  CorridorSurface s;
  s.albedo = albedo;
  const float pi = 3.14159265f;
  for (int r = 0; r <= rings; ++r) {
    const float th = pi * static_cast<float>(r) / static_cast<float>(rings);
    for (int k = 0; k <= segments; ++k) {
      const float ph = 2.0f * pi * static_cast<float>(k) / static_cast<float>(segments);
      const Vec3 n{std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)};
      s.normals.push_back(n);
      s.positions.push_back(
          Vec3{center.x + radius * n.x, center.y + radius * n.y, center.z + radius * n.z});
    }
  }
  const auto at = [&](int r, int k) { return static_cast<std::uint32_t>(r * (segments + 1) + k); };
  for (int r = 0; r < rings; ++r) {
    for (int k = 0; k < segments; ++k) {
      s.indices.insert(s.indices.end(), {at(r, k), at(r + 1, k), at(r + 1, k + 1), at(r, k),
                                         at(r + 1, k + 1), at(r, k + 1)});
    }
  }
  return s;
}

}  // namespace aclight::test
