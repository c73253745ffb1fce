// C API: the std140 uniform block (SceneLightingUbo, include/aclight/ubo.hpp, docs/gpu.md) built
// per frame from a lighting record, as SceneLightingUbo::build does from a snapshot.
#include <cstring>
#include <string>

#include "aclight/ubo.hpp"
#include "capi_internal.hpp"

using aclight::capi::fail;
using aclight::capi::guarded;

extern "C" {

size_t aclight_ubo_size(void) {
  return sizeof(aclight::SceneLightingUbo);
}

aclight_status aclight_ubo_bytes(const aclight_lighting* lighting, aclight_model model,
                                 aclight_ubo_layout layout, void* out, size_t capacity) {
  return guarded("aclight_ubo_bytes", [&] {
    if (lighting == nullptr || out == nullptr) return fail("aclight_ubo_bytes", "NULL argument");
    if (capacity < sizeof(aclight::SceneLightingUbo)) {
      return fail("aclight_ubo_bytes", "capacity " + std::to_string(capacity) + " < " +
                                           std::to_string(sizeof(aclight::SceneLightingUbo)));
    }
    aclight::UboLayout ubo_layout{};
    switch (static_cast<int>(layout)) {
      case ACLIGHT_UBO_LAYOUT_A:
        ubo_layout = aclight::UboLayout::kA;
        break;
      case ACLIGHT_UBO_LAYOUT_B:
        ubo_layout = aclight::UboLayout::kB;
        break;
      default:
        return fail("aclight_ubo_bytes",
                    "unknown layout " + std::to_string(static_cast<int>(layout)));
    }
    const aclight::Result<aclight::LightingModel> m = aclight::capi::to_model(model);
    if (!m) return fail("aclight_ubo_bytes", m.error());
    const aclight::SceneLightingUbo ubo =
        aclight::SceneLightingUbo::build(aclight::capi::to_snapshot(*lighting), *m, ubo_layout);
    std::memcpy(out, &ubo, sizeof ubo);
    return ACLIGHT_OK;
  });
}

}  // extern "C"
