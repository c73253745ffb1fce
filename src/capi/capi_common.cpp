// C API: version, the thread-local last error, conversions shared by the entry points.
#include <cstddef>
#include <cstdio>
#include <string>

#include "capi_internal.hpp"

// The layout docs/c-api.md promises to P/Invoke and ctypes users (natural C alignment).
static_assert(offsetof(aclight_lighting, ambient_level) == 0);
static_assert(offsetof(aclight_lighting, ambient_color) == 4);
static_assert(offsetof(aclight_lighting, sun) == 8);
static_assert(offsetof(aclight_lighting, sun_color) == 20);
static_assert(offsetof(aclight_lighting, fog_enabled) == 24);
static_assert(offsetof(aclight_lighting, fog_min) == 28);
static_assert(offsetof(aclight_lighting, fog_max) == 32);
static_assert(offsetof(aclight_lighting, fog_color) == 36);
static_assert(offsetof(aclight_lighting, day_group) == 40);
static_assert(offsetof(aclight_lighting, t) == 44);
static_assert(sizeof(aclight_lighting) == 48);

namespace aclight::capi {
namespace {

// aclight_last_error() returns c_str() of this; it stays valid until the next call on the thread
// (docs/c-api.md "Errors").
thread_local std::string t_last_error;

}  // namespace

void clear_error() noexcept {
  t_last_error.clear();
}

void set_error(const char* function, const std::string& message) noexcept {
  try {
    t_last_error = std::string(function) + ": " + message;
  } catch (...) {
    t_last_error.clear();  // out of memory while reporting: an empty message, still a failure
  }
}

aclight_lighting to_c(const AtmosphereSnapshot& s) {
  aclight_lighting out{};
  out.ambient_level = s.amb_bright;
  out.ambient_color[0] = s.amb_color_raw.r;
  out.ambient_color[1] = s.amb_color_raw.g;
  out.ambient_color[2] = s.amb_color_raw.b;
  out.sun[0] = s.sun.x;
  out.sun[1] = s.sun.y;
  out.sun[2] = s.sun.z;
  out.sun_color[0] = s.dir_color_raw.r;
  out.sun_color[1] = s.dir_color_raw.g;
  out.sun_color[2] = s.dir_color_raw.b;
  out.fog_enabled = s.fog.enabled ? 1 : 0;
  out.fog_min = s.fog.min;
  out.fog_max = s.fog.max;
  out.fog_color[0] = s.fog.color.r;
  out.fog_color[1] = s.fog.color.g;
  out.fog_color[2] = s.fog.color.b;
  out.day_group = s.day_group;
  out.t = s.t;
  return out;
}

LightingState to_state(const aclight_lighting& l) {
  LightingState s;
  s.ambient_level = l.ambient_level;
  s.ambient_color = Color8{l.ambient_color[0], l.ambient_color[1], l.ambient_color[2], 255};
  s.sun = Vec3{l.sun[0], l.sun[1], l.sun[2]};
  s.sun_color = Color8{l.sun_color[0], l.sun_color[1], l.sun_color[2], 255};
  return s;
}

AtmosphereSnapshot to_snapshot(const aclight_lighting& l) {
  AtmosphereSnapshot s;
  s.t = l.t;
  s.day_group = l.day_group;
  set_snapshot_lighting(s, l.ambient_level, to_state(l));
  // The C struct carries one fog flag; the UBO built from it enables fog exactly when it is set
  // (docs/c-api.md), as before the device's FOGENABLE (fog_on) was told apart.
  s.fog.enabled = l.fog_enabled != 0;
  s.fog_on = s.fog.enabled;
  s.fog.min = l.fog_min;
  s.fog.max = l.fog_max;
  s.fog.color = Color8{l.fog_color[0], l.fog_color[1], l.fog_color[2], 255};
  return s;
}

Result<LightingModel> to_model(aclight_model model) {
  LightingModelKind kind{};
  // A value from another language may be any integer: map explicitly, reject the rest.
  switch (static_cast<int>(model)) {
    case ACLIGHT_MODEL_RETAIL_TERRAIN:
      kind = LightingModelKind::kRetailTerrain;
      break;
    case ACLIGHT_MODEL_RETAIL_OBJECT:
      kind = LightingModelKind::kRetailObject;
      break;
    case ACLIGHT_MODEL_SEED:
      kind = LightingModelKind::kSeed;
      break;
    case ACLIGHT_MODEL_LEGACY_TERRAIN:
      kind = LightingModelKind::kLegacyTerrain;
      break;
    case ACLIGHT_MODEL_LEGACY_MESH:
      kind = LightingModelKind::kLegacyMesh;
      break;
    case ACLIGHT_MODEL_LEGACY_SKY:
      kind = LightingModelKind::kLegacySky;
      break;
    default:
      return Error{ErrorCode::kBadValue,
                   "unknown model " + std::to_string(static_cast<int>(model))};
  }
  return LightingModel::preset(kind);
}

}  // namespace aclight::capi

using aclight::capi::guarded;

extern "C" {

const char* aclight_version(void) {
#define ACLIGHT_STR2(x) #x
#define ACLIGHT_STR(x) ACLIGHT_STR2(x)
  return ACLIGHT_STR(ACLIGHT_VERSION_MAJOR) "." ACLIGHT_STR(ACLIGHT_VERSION_MINOR) "." ACLIGHT_STR(
      ACLIGHT_VERSION_PATCH);
#undef ACLIGHT_STR
#undef ACLIGHT_STR2
}

uint32_t aclight_version_number(void) {
  return ACLIGHT_VERSION_MAJOR * 10000u + ACLIGHT_VERSION_MINOR * 100u + ACLIGHT_VERSION_PATCH;
}

const char* aclight_last_error(void) {
  return aclight::capi::t_last_error.c_str();
}

}  // extern "C"
