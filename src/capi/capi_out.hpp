// Private helpers of the C API's newer entry points (capi_calendar.cpp, capi_sky_state.cpp): the
// caller's buffers for strings and arrays, the moment arguments and the C sky-object record.
#pragma once

#include <cmath>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "capi_internal.hpp"

namespace aclight::capi {

// Copies `text` and a NUL into buf (docs/c-api.md "Strings and arrays"): *length_out = its length
// whenever given; buf NULL with capacity 0 only reports it; a buffer too small is an error.
inline aclight_status write_string(const char* function, std::string_view text, char* buf,
                                   size_t capacity, size_t* length_out) {
  if (length_out != nullptr) *length_out = text.size();
  if (buf == nullptr && capacity == 0) return ACLIGHT_OK;
  if (buf == nullptr) return fail(function, "buf is NULL with a non-zero capacity");
  if (capacity < text.size() + 1) {
    return fail(function, "buffer of " + std::to_string(capacity) + " bytes is too small for " +
                              std::to_string(text.size()) + " bytes and the NUL");
  }
  std::memcpy(buf, text.data(), text.size());
  buf[text.size()] = '\0';
  return ACLIGHT_OK;
}

// The moment of (day_group, t) as aclight_sky_at takes it: t finite in [0, 1], day_group -1 or
// an index (checked against the region by snapshot_at).
inline Result<Moment> group_moment(int day_group, float t) {
  if (!std::isfinite(t)) return Error{ErrorCode::kBadValue, "t is not a finite number"};
  if (t < 0.0f || t > 1.0f) {
    return Error{ErrorCode::kBadValue, "t " + std::to_string(t) + " is outside [0, 1]"};
  }
  if (day_group < -1) {
    return Error{ErrorCode::kBadIndex,
                 "day_group " + std::to_string(day_group) + " is invalid (-1 or a group index)"};
  }
  Moment moment;
  moment.t = t;
  if (day_group >= 0) moment.group = day_group;
  return moment;
}

inline aclight_sky_object to_c(const SkyObjectState& o) {
  aclight_sky_object c{};
  c.gfx_id = o.gfx_id;
  c.pes_id = o.pes_id;
  c.heading = o.heading;
  c.rotation = o.rotation;
  c.tex_velocity[0] = o.tex_velocity.x;
  c.tex_velocity[1] = o.tex_velocity.y;
  c.transparent = o.transparent;
  c.luminosity = o.luminosity;
  c.max_bright = o.max_bright;
  c.properties = o.properties;
  return c;
}

// Writes the objects into out (capacity records), with the same rules as write_string.
inline aclight_status write_sky_objects(const char* function,
                                        const std::vector<SkyObjectState>& objects,
                                        aclight_sky_object* out, size_t capacity,
                                        size_t* count_out) {
  if (count_out != nullptr) *count_out = objects.size();
  if (out == nullptr && capacity == 0) return ACLIGHT_OK;
  if (out == nullptr) return fail(function, "out is NULL with a non-zero capacity");
  if (capacity < objects.size()) {
    return fail(function, "capacity " + std::to_string(capacity) + " is less than the " +
                              std::to_string(objects.size()) + " sky objects");
  }
  for (size_t i = 0; i < objects.size(); ++i) out[i] = to_c(objects[i]);
  return ACLIGHT_OK;
}

}  // namespace aclight::capi
