// Test data for the scene tests: a portal dat in memory with one square GfxObj on one solid
// Surface, opened as an AssetCache. Kept in its own file because asset_cache.hpp and
// d3d_lighting.hpp cannot meet in one translation unit (aclight/gl_objects.hpp).
#pragma once

#include <cstdint>
#include <memory>

#include "aclight/types.hpp"

namespace aclight {
class AssetCache;
}

namespace aclight::test {

inline constexpr std::uint32_t kSquareGfxObj = 0x01000001u;
inline constexpr std::uint32_t kSquareSurface = 0x08000001u;

struct SquareSpec {
  float half = 1000.0f;  // x, y in [−half, half]
  float z = 500.0f;
  Vec3 normal{0.0f, 0.0f, -1.0f};     // every vertex's lighting normal
  bool facing_down = true;            // counter-clockwise seen from below (else from above)
  std::uint32_t color = 0xFF80FF40u;  // 0xAARRGGBB
  float luminosity = 0.0f;
  float translucency = 0.0f;
};

// A 5 × 5 vertex grid at z = 0, vertex (i, j) at (x0 + step·i, y0 + step·j), 16 quads facing up
// (counter-clockwise seen from above), every vertex with its own lighting normal `normals[5j+i]`,
// on kSquareSurface (solid `color`, luminosity `luminosity`).
inline constexpr std::uint32_t kGridGfxObj = 0x01000002u;
struct GridSpec {
  float x0 = 4.5f, y0 = 4.5f, step = 10.0f;
  Vec3 normals[25];
  std::uint32_t color = 0xFFFFFFFFu;
  float luminosity = 0.0f;
};
std::shared_ptr<const AssetCache> grid_assets(const GridSpec& spec);

// A portal dat holding kSquareGfxObj (one quad, sides_type 0) on kSquareSurface (solid colour).
std::shared_ptr<const AssetCache> square_assets(const SquareSpec& spec);

}  // namespace aclight::test
