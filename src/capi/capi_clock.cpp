// C API: the frame-loop clock over SkyClock (GameTime::UseTime, SmartBox::UseTime, LScape::UseTime,
// docs/sky.md "Calendar: stateless and stateful", "SkyClock").
#include <cmath>
#include <memory>

#include "capi_internal.hpp"

using aclight::capi::fail;
using aclight::capi::guarded;

extern "C" {

aclight_status aclight_clock_create(const aclight_region* region, aclight_clock** out) {
  return guarded("aclight_clock_create", [&] {
    if (region == nullptr || out == nullptr) return fail("aclight_clock_create", "NULL argument");
    auto clock = std::make_unique<aclight_clock>();
    if (auto st = clock->clock.set_region(region->region); !st) {
      return fail("aclight_clock_create", st.error());
    }
    clock->region = region->region;
    *out = clock.release();
    return ACLIGHT_OK;
  });
}

void aclight_clock_destroy(aclight_clock* clock) {
  delete clock;
}

aclight_status aclight_clock_advance(aclight_clock* clock, double now, int* relit_out) {
  return guarded("aclight_clock_advance", [&] {
    if (relit_out != nullptr) *relit_out = 0;
    if (clock == nullptr) return fail("aclight_clock_advance", "clock is NULL");
    if (!std::isfinite(now)) return fail("aclight_clock_advance", "now is not a finite number");
    auto update = clock->clock.advance(now);
    if (relit_out != nullptr) *relit_out = update.relit ? 1 : 0;
    return ACLIGHT_OK;
  });
}

aclight_status aclight_clock_lighting(const aclight_clock* clock, aclight_lighting* out) {
  return guarded("aclight_clock_lighting", [&] {
    if (clock == nullptr || out == nullptr) return fail("aclight_clock_lighting", "NULL argument");
    *out = aclight::capi::to_c(clock->clock.snapshot());
    return ACLIGHT_OK;
  });
}

aclight_status aclight_clock_set_always_daylight(aclight_clock* clock, int on) {
  return guarded("aclight_clock_set_always_daylight", [&] {
    if (clock == nullptr) return fail("aclight_clock_set_always_daylight", "clock is NULL");
    clock->clock.set_always_daylight(on != 0);
    return ACLIGHT_OK;
  });
}

aclight_status aclight_clock_set_environs(aclight_clock* clock, int option, int* applied_out) {
  return guarded("aclight_clock_set_environs", [&] {
    if (applied_out != nullptr) *applied_out = 0;
    if (clock == nullptr) return fail("aclight_clock_set_environs", "clock is NULL");
    const bool applied = clock->clock.set_environs(option);
    if (applied_out != nullptr) *applied_out = applied ? 1 : 0;
    return ACLIGHT_OK;
  });
}

}  // extern "C"
