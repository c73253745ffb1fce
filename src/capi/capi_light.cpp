// C API: per-vertex lighting through the batch kernels (light_vertices,
// CLandBlockStruct::calc_lighting, PrimD3DRender::UpdateLightsInternal, docs/lighting.md
// "retail-terrain", "retail-object").
#include <cstring>
#include <limits>
#include <span>
#include <string>

#include "capi_internal.hpp"

using aclight::capi::fail;
using aclight::capi::guarded;

// The C buffers are handed to the kernels as arrays of Vec3 / Rgb / Rgba8: three floats (four
// bytes) with no padding, so the layouts coincide.
static_assert(sizeof(aclight::Vec3) == 3 * sizeof(float) &&
              alignof(aclight::Vec3) == alignof(float));
static_assert(sizeof(aclight::Rgb) == 3 * sizeof(float) && alignof(aclight::Rgb) == alignof(float));
static_assert(sizeof(aclight::Rgba8) == 4 && alignof(aclight::Rgba8) == 1);

namespace {

template <class Out>
aclight_status light(const char* fn, const aclight_lighting* lighting, aclight_model model,
                     const float* normals_xyz, size_t count, Out* out) {
  if (lighting == nullptr) return fail(fn, "lighting is NULL");
  const aclight::Result<aclight::LightingModel> m = aclight::capi::to_model(model);
  if (!m) return fail(fn, m.error());
  if (count == 0) return ACLIGHT_OK;
  if (normals_xyz == nullptr || out == nullptr) return fail(fn, "normals or output is NULL");
  if (count > std::numeric_limits<size_t>::max() / (3 * sizeof(float))) {
    return fail(fn, "count " + std::to_string(count) + " is too large");
  }
  const aclight::FrameLighting frame =
      aclight::make_frame_lighting(aclight::capi::to_state(*lighting), *m);
  std::span<const aclight::Vec3> normals{reinterpret_cast<const aclight::Vec3*>(normals_xyz),
                                         count};
  aclight::light_vertices(frame, normals, std::span<Out>{out, count});
  return ACLIGHT_OK;
}

}  // namespace

extern "C" {

aclight_status aclight_light_vertices(const aclight_lighting* lighting, aclight_model model,
                                      const float* normals_xyz, size_t count, float* rgb_out) {
  return guarded("aclight_light_vertices", [&] {
    return light("aclight_light_vertices", lighting, model, normals_xyz, count,
                 reinterpret_cast<aclight::Rgb*>(rgb_out));
  });
}

aclight_status aclight_light_vertices_rgba8(const aclight_lighting* lighting, aclight_model model,
                                            const float* normals_xyz, size_t count,
                                            uint8_t* rgba_out) {
  return guarded("aclight_light_vertices_rgba8", [&] {
    return light("aclight_light_vertices_rgba8", lighting, model, normals_xyz, count,
                 reinterpret_cast<aclight::Rgba8*>(rgba_out));
  });
}

aclight_status aclight_model_from_name(const char* name, aclight_model* out) {
  return guarded("aclight_model_from_name", [&] {
    if (name == nullptr || out == nullptr) return fail("aclight_model_from_name", "NULL argument");
    auto m = aclight::LightingModel::from_name(name);
    if (!m) return fail("aclight_model_from_name", std::string("unknown model \"") + name + "\"");
    switch (m->kind) {
      case aclight::LightingModelKind::kRetailTerrain:
        *out = ACLIGHT_MODEL_RETAIL_TERRAIN;
        break;
      case aclight::LightingModelKind::kRetailObject:
        *out = ACLIGHT_MODEL_RETAIL_OBJECT;
        break;
      case aclight::LightingModelKind::kSeed:
        *out = ACLIGHT_MODEL_SEED;
        break;
      case aclight::LightingModelKind::kLegacyTerrain:
        *out = ACLIGHT_MODEL_LEGACY_TERRAIN;
        break;
      case aclight::LightingModelKind::kLegacyMesh:
        *out = ACLIGHT_MODEL_LEGACY_MESH;
        break;
      case aclight::LightingModelKind::kLegacySky:
        *out = ACLIGHT_MODEL_LEGACY_SKY;
        break;
    }
    return ACLIGHT_OK;
  });
}

}  // extern "C"
