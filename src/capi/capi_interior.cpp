// C API: the static-light bake, the world ambient and D3D-style vertex lighting
// (include/aclight/aclight.h, docs/interior.md).
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "aclight/d3d_lighting.hpp"
#include "aclight/static_light_bake.hpp"
#include "capi_internal.hpp"

using aclight::capi::fail;
using aclight::capi::guarded;

static_assert(sizeof(aclight::Vec3) == 3 * sizeof(float) &&
              alignof(aclight::Vec3) == alignof(float));
static_assert(sizeof(aclight::Rgba8) == 4 && alignof(aclight::Rgba8) == 1);
static_assert(sizeof(aclight::Rgb) == 3 * sizeof(float) && alignof(aclight::Rgb) == alignof(float));

// The C records are plain arrays of 4-byte fields without padding: C# and ctypes declare them
// with sequential layout at these offsets (docs/c-api.md).
static_assert(offsetof(aclight_static_light, position) == 4);
static_assert(offsetof(aclight_static_light, direction) == 16);
static_assert(offsetof(aclight_static_light, color) == 28);
static_assert(offsetof(aclight_static_light, intensity) == 40);
static_assert(offsetof(aclight_static_light, falloff) == 44);
static_assert(offsetof(aclight_static_light, cone_angle) == 48);
static_assert(sizeof(aclight_static_light) == 52);
static_assert(sizeof(aclight_d3d_material) == 36);

namespace {

aclight::Vec3 vec(const float v[3]) {
  return aclight::Vec3{v[0], v[1], v[2]};
}

// The C records as StaticLight; false (with the error set) for an unknown type.
bool to_lights(const char* fn, const aclight_static_light* in, std::size_t count,
               std::vector<aclight::StaticLight>& out) {
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const aclight_static_light& c = in[i];
    if (c.type < 0 || c.type > 2) {
      fail(fn, "light " + std::to_string(i) + " has type " + std::to_string(c.type) +
                   " (0 point, 1 directional, 2 spot)");
      return false;
    }
    aclight::StaticLight l;
    l.type = static_cast<aclight::LightType>(c.type);
    l.position = vec(c.position);
    l.direction = vec(c.direction);
    l.color = vec(c.color);
    l.intensity = c.intensity;
    l.falloff = c.falloff;
    l.cone_angle = c.cone_angle;
    out.push_back(l);
  }
  return true;
}

// Common argument checks; returns false (with the error set) when the call must fail.
bool check_arrays(const char* fn, const float* positions, const float* normals,
                  std::size_t vertex_count, const void* lights, std::size_t light_count,
                  const void* out) {
  if (light_count > 0 && lights == nullptr) {
    fail(fn, "lights is NULL with light_count " + std::to_string(light_count));
    return false;
  }
  if (light_count > std::numeric_limits<std::size_t>::max() / sizeof(aclight_static_light)) {
    fail(fn, "light_count " + std::to_string(light_count) + " is too large");
    return false;
  }
  if (vertex_count == 0) return true;
  if (positions == nullptr || normals == nullptr || out == nullptr) {
    fail(fn, "positions, normals or output is NULL");
    return false;
  }
  if (vertex_count > std::numeric_limits<std::size_t>::max() / (4 * sizeof(float))) {
    fail(fn, "vertex_count " + std::to_string(vertex_count) + " is too large");
    return false;
  }
  return true;
}

}  // namespace

extern "C" {

int aclight_bake_static_lights(const float* positions, const float* normals, size_t vertex_count,
                               const aclight_static_light* lights, size_t light_count,
                               uint8_t* out_rgba) {
  static constexpr const char* fn = "aclight_bake_static_lights";
  return guarded(fn, [&]() -> aclight_status {
    if (!check_arrays(fn, positions, normals, vertex_count, lights, light_count, out_rgba)) {
      return ACLIGHT_ERROR;
    }
    std::vector<aclight::StaticLight> ls;
    if (!to_lights(fn, lights, light_count, ls)) return ACLIGHT_ERROR;
    if (vertex_count == 0) return ACLIGHT_OK;
    aclight::bake_static_lights(
        std::span<const aclight::Vec3>(reinterpret_cast<const aclight::Vec3*>(positions),
                                       vertex_count),
        std::span<const aclight::Vec3>(reinterpret_cast<const aclight::Vec3*>(normals),
                                       vertex_count),
        ls, std::span<aclight::Rgba8>(reinterpret_cast<aclight::Rgba8*>(out_rgba), vertex_count));
    return ACLIGHT_OK;
  });
}

aclight_status aclight_world_ambient(float intensity, uint32_t argb, int red_only,
                                     uint8_t* out_rgb) {
  return guarded("aclight_world_ambient", [&] {
    if (out_rgb == nullptr) return fail("aclight_world_ambient", "out_rgb is NULL");
    const aclight::Color8 c = aclight::set_world_ambient_light(
        intensity, aclight::Color8::from_argb(argb), red_only != 0);
    out_rgb[0] = c.r;
    out_rgb[1] = c.g;
    out_rgb[2] = c.b;
    return ACLIGHT_OK;
  });
}

aclight_status aclight_d3d_light_vertices(const float* positions, const float* normals,
                                          size_t vertex_count, const aclight_static_light* lights,
                                          size_t light_count, const uint8_t* ambient_rgb,
                                          const aclight_d3d_material* material,
                                          const uint8_t* baked_rgba, float* out_rgb) {
  static constexpr const char* fn = "aclight_d3d_light_vertices";
  return guarded(fn, [&]() -> aclight_status {
    if (ambient_rgb == nullptr) return fail(fn, "ambient_rgb is NULL");
    if (!check_arrays(fn, positions, normals, vertex_count, lights, light_count, out_rgb)) {
      return ACLIGHT_ERROR;
    }
    std::vector<aclight::StaticLight> ls;
    if (!to_lights(fn, lights, light_count, ls)) return ACLIGHT_ERROR;
    if (vertex_count == 0) return ACLIGHT_OK;
    aclight::D3DLightingState state;
    state.ambient = aclight::Color8{ambient_rgb[0], ambient_rgb[1], ambient_rgb[2], 255};
    // The hardware slots: lights beyond the eighth are dropped, as add_active_light drops them.
    for (std::size_t i = 0; i < ls.size() && i < aclight::kHardwareLightSlots; ++i) {
      state.lights[i] = aclight::config_hardware_light(ls[i]);
    }
    aclight::D3DMaterial m;
    if (material != nullptr) {
      m.diffuse = vec(material->diffuse);
      m.ambient = vec(material->ambient);
      m.emissive = vec(material->emissive);
    }
    const auto ubo = aclight::HardwareLightingUbo::build(state);
    std::span<const aclight::Rgba8> baked;
    if (baked_rgba != nullptr) {
      baked = std::span<const aclight::Rgba8>(reinterpret_cast<const aclight::Rgba8*>(baked_rgba),
                                              vertex_count);
    }
    aclight::d3d_light_vertices(
        ubo, m,
        std::span<const aclight::Vec3>(reinterpret_cast<const aclight::Vec3*>(positions),
                                       vertex_count),
        std::span<const aclight::Vec3>(reinterpret_cast<const aclight::Vec3*>(normals),
                                       vertex_count),
        baked, std::span<aclight::Rgb>(reinterpret_cast<aclight::Rgb*>(out_rgb), vertex_count));
    return ACLIGHT_OK;
  });
}

}  // extern "C"
