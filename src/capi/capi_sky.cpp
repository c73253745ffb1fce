// C API: regions and the sky at a moment (snapshot_at, SkyDesc, LScape::set_landscape_lighting,
// docs/sky.md "Day groups, brackets, lerps", "SkyClock").
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "aclight/load_region.hpp"
#include "capi_internal.hpp"

using aclight::capi::fail;
using aclight::capi::guarded;

extern "C" {

aclight_status aclight_region_open(const char* path_or_builtin, aclight_region** out) {
  return guarded("aclight_region_open", [&] {
    if (path_or_builtin == nullptr) return fail("aclight_region_open", "path is NULL");
    if (out == nullptr) return fail("aclight_region_open", "out is NULL");
    auto region = aclight::load_region(path_or_builtin);
    if (!region) return fail("aclight_region_open", region.error());
    auto handle = std::make_unique<aclight_region>();
    handle->region = std::move(*region);
    *out = handle.release();
    return ACLIGHT_OK;
  });
}

void aclight_region_close(aclight_region* region) {
  delete region;
}

int aclight_region_day_group_count(const aclight_region* region) {
  if (region == nullptr || !region->region.sky) return 0;
  return static_cast<int>(region->region.sky->day_groups.size());
}

aclight_status aclight_sky_at(const aclight_region* region, int day_group, float t,
                              aclight_lighting* out) {
  return guarded("aclight_sky_at", [&] {
    if (region == nullptr) return fail("aclight_sky_at", "region is NULL");
    if (out == nullptr) return fail("aclight_sky_at", "out is NULL");
    if (!std::isfinite(t)) return fail("aclight_sky_at", "t is not a finite number");
    // A day fraction: the keyframes cover [0, 1] (SkyDesc::GetLighting, docs/sky.md "Day groups,
    // brackets, lerps"); outside it the lerp extrapolates and the colour bytes wrap.
    if (!(t >= 0.0f && t <= 1.0f)) {
      char text[32];
      std::snprintf(text, sizeof text, "%.9g", static_cast<double>(t));
      return fail("aclight_sky_at",
                  std::string("t ") + text + " is outside the day fraction range [0, 1]");
    }
    if (day_group < -1) {
      return fail("aclight_sky_at",
                  "day_group " + std::to_string(day_group) + " is invalid (-1 or a group index)");
    }
    aclight::Moment moment;
    moment.t = t;
    if (day_group >= 0) moment.group = day_group;
    auto snap = aclight::snapshot_at(region->region, moment);
    if (!snap) return fail("aclight_sky_at", snap.error());
    *out = aclight::capi::to_c(*snap);
    return ACLIGHT_OK;
  });
}

aclight_status aclight_sky_at_time(const aclight_region* region, double server_seconds,
                                   aclight_lighting* out) {
  return guarded("aclight_sky_at_time", [&] {
    if (region == nullptr) return fail("aclight_sky_at_time", "region is NULL");
    if (out == nullptr) return fail("aclight_sky_at_time", "out is NULL");
    if (!std::isfinite(server_seconds)) {
      return fail("aclight_sky_at_time", "server_seconds is not a finite number");
    }
    aclight::Moment moment;
    moment.server_seconds = server_seconds;
    auto snap = aclight::snapshot_at(region->region, moment);
    if (!snap) return fail("aclight_sky_at_time", snap.error());
    *out = aclight::capi::to_c(*snap);
    return ACLIGHT_OK;
  });
}

}  // extern "C"
