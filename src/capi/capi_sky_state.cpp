// C API: the sun's angles, the sky objects, the player's settings and the object ambient
// (SkyDesc::GetLighting, SkyDesc::GetSky, LScape::SetDay, CPlayerSystem::Handle_Admin__Environs,
// CellManager::ChangePosition; docs/sky.md "snapshot_at", "SkyClock", docs/c-api.md).
#include <cstddef>

#include "capi_out.hpp"

using aclight::capi::fail;
using aclight::capi::group_moment;
using aclight::capi::guarded;
using aclight::capi::write_sky_objects;

// The layouts docs/c-api.md gives (natural C alignment).
static_assert(offsetof(aclight_sky_object, gfx_id) == 0);
static_assert(offsetof(aclight_sky_object, pes_id) == 4);
static_assert(offsetof(aclight_sky_object, heading) == 8);
static_assert(offsetof(aclight_sky_object, rotation) == 12);
static_assert(offsetof(aclight_sky_object, tex_velocity) == 16);
static_assert(offsetof(aclight_sky_object, transparent) == 24);
static_assert(offsetof(aclight_sky_object, luminosity) == 28);
static_assert(offsetof(aclight_sky_object, max_bright) == 32);
static_assert(offsetof(aclight_sky_object, properties) == 36);
static_assert(sizeof(aclight_sky_object) == 40);
static_assert(offsetof(aclight_object_ambient, intensity) == 0);
static_assert(offsetof(aclight_object_ambient, color) == 4);
static_assert(sizeof(aclight_object_ambient) == 8);
static_assert(sizeof(aclight_sky_settings) == 12);

namespace {

aclight_object_ambient object_ambient(const aclight::AtmosphereSnapshot& s) {
  aclight_object_ambient o{};
  o.intensity = s.object_ambient_intensity;
  o.color[0] = s.object_ambient_color.r;
  o.color[1] = s.object_ambient_color.g;
  o.color[2] = s.object_ambient_color.b;
  return o;
}

}  // namespace

extern "C" {

aclight_status aclight_sun_angles(const aclight_region* region, int day_group, float t,
                                  double* heading_out, double* pitch_out) {
  constexpr const char* fn = "aclight_sun_angles";
  return guarded(fn, [&] {
    if (region == nullptr) return fail(fn, "region is NULL");
    auto moment = group_moment(day_group, t);
    if (!moment) return fail(fn, moment.error());
    auto snap = aclight::snapshot_at(region->region, *moment);  // the group, checked
    if (!snap) return fail(fn, snap.error());
    const aclight::DayGroup& group =
        region->region.sky->day_groups[static_cast<size_t>(snap->day_group)];
    const aclight::SunAngles a = aclight::sun_angles(group, t);
    if (heading_out != nullptr) *heading_out = a.heading;
    if (pitch_out != nullptr) *pitch_out = a.pitch;
    return ACLIGHT_OK;
  });
}

aclight_status aclight_sky_objects(const aclight_region* region, int day_group, float t,
                                   aclight_sky_object* out, size_t capacity, size_t* count_out) {
  constexpr const char* fn = "aclight_sky_objects";
  return guarded(fn, [&] {
    if (region == nullptr) return fail(fn, "region is NULL");
    auto moment = group_moment(day_group, t);
    if (!moment) return fail(fn, moment.error());
    auto snap = aclight::snapshot_at(region->region, *moment);
    if (!snap) return fail(fn, snap.error());
    return write_sky_objects(fn, snap->sky_objects, out, capacity, count_out);
  });
}

aclight_status aclight_sky_at_settings(const aclight_region* region, int day_group, float t,
                                       const aclight_sky_settings* settings, aclight_lighting* out,
                                       aclight_object_ambient* object_out) {
  constexpr const char* fn = "aclight_sky_at_settings";
  return guarded(fn, [&] {
    if (region == nullptr) return fail(fn, "region is NULL");
    if (out == nullptr) return fail(fn, "out is NULL");
    auto moment = group_moment(day_group, t);
    if (!moment) return fail(fn, moment.error());
    aclight::SnapshotSettings s;
    if (settings != nullptr) {
      s.environs = settings->environs;
      s.always_daylight = settings->always_daylight != 0;
      s.enclosed_cell = settings->enclosed_cell != 0;
    }
    auto snap = aclight::snapshot_at(region->region, *moment, s);
    if (!snap) return fail(fn, snap.error());
    *out = aclight::capi::to_c(*snap);
    if (object_out != nullptr) *object_out = object_ambient(*snap);
    return ACLIGHT_OK;
  });
}

aclight_status aclight_clock_sky_objects(const aclight_clock* clock, aclight_sky_object* out,
                                         size_t capacity, size_t* count_out) {
  constexpr const char* fn = "aclight_clock_sky_objects";
  return guarded(fn, [&] {
    if (clock == nullptr) return fail(fn, "clock is NULL");
    return write_sky_objects(fn, clock->clock.snapshot().sky_objects, out, capacity, count_out);
  });
}

aclight_status aclight_clock_set_enclosed_cell(aclight_clock* clock, int enclosed) {
  constexpr const char* fn = "aclight_clock_set_enclosed_cell";
  return guarded(fn, [&] {
    if (clock == nullptr) return fail(fn, "clock is NULL");
    clock->clock.change_cell(enclosed == 0);
    return ACLIGHT_OK;
  });
}

aclight_status aclight_clock_object_ambient(const aclight_clock* clock,
                                            aclight_object_ambient* out) {
  constexpr const char* fn = "aclight_clock_object_ambient";
  return guarded(fn, [&] {
    if (clock == nullptr) return fail(fn, "clock is NULL");
    if (out == nullptr) return fail(fn, "out is NULL");
    *out = object_ambient(clock->clock.snapshot());
    return ACLIGHT_OK;
  });
}

}  // extern "C"
