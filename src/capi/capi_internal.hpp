// Private helpers of the C API: the opaque objects, the thread-local error and the guard that
// keeps every exception on this side of the interface.
#pragma once

#include <exception>
#include <new>
#include <string>

#include "aclight/aclight.h"
#include "aclight/lighting.hpp"
#include "aclight/region.hpp"
#include "aclight/result.hpp"
#include "aclight/sky.hpp"

struct aclight_region {
  aclight::Region region;
};

struct aclight_clock {
  aclight::SkyClock clock;
  aclight::Region region;  // the clock's copy, for aclight_clock_calendar's names and day group
};

namespace aclight::capi {

void clear_error() noexcept;
void set_error(const char* function, const std::string& message) noexcept;
inline aclight_status fail(const char* function, const std::string& message) noexcept {
  set_error(function, message);
  return ACLIGHT_ERROR;
}
inline aclight_status fail(const char* function, const Error& error) noexcept {
  return fail(function, error.message);
}

// Runs body() (which returns aclight_status) with the error cleared first and every exception
// turned into ACLIGHT_ERROR plus a message.
template <class Body>
aclight_status guarded(const char* function, Body&& body) noexcept {
  clear_error();
  try {
    return body();
  } catch (const std::bad_alloc&) {
    set_error(function, "out of memory");
  } catch (const std::exception& e) {
    set_error(function, e.what());
  } catch (...) {
    set_error(function, "unknown exception");
  }
  return ACLIGHT_ERROR;
}

// The C lighting record of a snapshot, and back (only the fields a relight uses).
aclight_lighting to_c(const AtmosphereSnapshot& snapshot);
LightingState to_state(const aclight_lighting& lighting);
// A snapshot carrying what a relight and the uniform block use (lighting, object ambient, fog).
AtmosphereSnapshot to_snapshot(const aclight_lighting& lighting);
// The preset for a C model value; an error for a value outside the enum.
Result<LightingModel> to_model(aclight_model model);

}  // namespace aclight::capi
