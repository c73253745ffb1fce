/* aclight C API: the retail Asheron's Call sky, time of day and per-vertex lighting for clients in
 * other languages (C# P/Invoke, Rust, Python ctypes). Plain C11, also valid C++. docs/c-api.md.
 *
 * Rules every entry point follows:
 *  - No C++ exception crosses this interface; every failure is a returned ACLIGHT_ERROR, with a
 *    message from aclight_last_error() on the same thread.
 *  - A NULL pointer where an object is required is an ACLIGHT_ERROR, never a crash.
 *  - Objects (aclight_region, aclight_clock) are opaque; close/destroy accept NULL.
 *  - aclight_bake_static_lights returns int (ACLIGHT_OK or ACLIGHT_ERROR), the others
 *    aclight_status.
 *  - An object may be used from several threads only if no call on it mutates it at the same time:
 *    regions are read-only after open; a clock is mutated by aclight_clock_advance and the setters.
 */
#ifndef ACLIGHT_ACLIGHT_H
#define ACLIGHT_ACLIGHT_H

#include <stddef.h>
#include <stdint.h>

#ifndef ACLIGHT_API /* also defined, identically outside Windows, by aclight/export.hpp */
#if defined(_WIN32)
#if defined(ACLIGHT_C_API_BUILD)
#define ACLIGHT_API __declspec(dllexport)
#else
#define ACLIGHT_API
#endif
#else
#define ACLIGHT_API __attribute__((visibility("default")))
#endif
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* The version this header describes; aclight_version() tells what the library is. */
#define ACLIGHT_VERSION_MAJOR 0
#define ACLIGHT_VERSION_MINOR 1
#define ACLIGHT_VERSION_PATCH 0

typedef enum { ACLIGHT_OK = 0, ACLIGHT_ERROR = 1 } aclight_status;

/* The lighting formulas (aclight::LightingModelKind, docs/lighting.md), default parameters. */
typedef enum {
  ACLIGHT_MODEL_RETAIL_TERRAIN,
  ACLIGHT_MODEL_RETAIL_OBJECT,
  ACLIGHT_MODEL_SEED,
  ACLIGHT_MODEL_LEGACY_TERRAIN,
  ACLIGHT_MODEL_LEGACY_MESH,
  ACLIGHT_MODEL_LEGACY_SKY,
  /* Not models: they make the enum span every int in C and C++ alike, so a value from another
   * language outside the list above is defined behaviour and is rejected with ACLIGHT_ERROR. */
  ACLIGHT_MODEL_ENUM_MIN_ = -0x7FFFFFFF - 1,
  ACLIGHT_MODEL_ENUM_MAX_ = 0x7FFFFFFF
} aclight_model;

typedef struct aclight_region aclight_region;
typedef struct aclight_clock aclight_clock;

/* The lighting of one moment: what a relight uses (AtmosphereSnapshot, docs/sky.md, docs/c-api.md).
 * ambient_level: the ambient brightness L (minimum 0.2 applied); ambient_color: its colour bytes,
 * not pre-multiplied; sun: toward the light, |sun| = dir_bright, AC world axes (x east, y north,
 * z up); sun_color: bytes, not pre-multiplied; fog_*: world fog (fog_enabled 0 or 1, distances in
 * world units); day_group: the day group index used; t: the day fraction used. */
typedef struct {
  float ambient_level;
  uint8_t ambient_color[3];
  float sun[3];
  uint8_t sun_color[3];
  int fog_enabled;
  float fog_min, fog_max;
  uint8_t fog_color[3];
  int day_group;
  float t;
} aclight_lighting;

/* "major.minor.patch" of the library. Never NULL, never freed. */
ACLIGHT_API const char* aclight_version(void);
/* major·10000 + minor·100 + patch of the library. */
ACLIGHT_API uint32_t aclight_version_number(void);

/* The message of the last failed call on this thread ("" when it succeeded). Valid until the next
 * aclight call on that thread. Never NULL. */
ACLIGHT_API const char* aclight_last_error(void);

/* Opens a REGION: a client_portal.dat path (record 0x13000000), a region JSON path (read strictly:
 * an unknown or missing key is an error naming its JSON path), a raw Region record, or the word
 * "builtin" (the embedded default). A directory, an empty file or other content (a PNG, ...) is an
 * error saying what the path is and what was expected. *out is set only on success; free it with
 * aclight_region_close. */
ACLIGHT_API aclight_status aclight_region_open(const char* path_or_builtin, aclight_region** out);
ACLIGHT_API void aclight_region_close(aclight_region* region);
/* Number of day groups of the region's sky (0 if it has none). */
ACLIGHT_API int aclight_region_day_group_count(const aclight_region* region);

/* The lighting at day fraction t of day group `day_group`, as a light tick computes it (minimum
 * ambient applied, no override). day_group -1: the group of day 0 of the region's zero year.
 * t must be finite and within [0, 1]; otherwise ACLIGHT_ERROR, aclight_last_error() naming t and
 * the range, and *out untouched. */
ACLIGHT_API aclight_status aclight_sky_at(const aclight_region* region, int day_group, float t,
                                          aclight_lighting* out);
/* The lighting at server time `server_seconds`, through the region's calendar (day group and day
 * fraction from the calendar). */
ACLIGHT_API aclight_status aclight_sky_at_time(const aclight_region* region, double server_seconds,
                                               aclight_lighting* out);

/* Per-vertex colours: normals_xyz holds count·3 floats (x y z per vertex, unit length, AC world
 * axes); rgb_out receives count·3 floats. Bit-identical to aclight::light_vertices. count 0 is
 * allowed (pointers may then be NULL). */
ACLIGHT_API aclight_status aclight_light_vertices(const aclight_lighting* lighting,
                                                  aclight_model model, const float* normals_xyz,
                                                  size_t count, float* rgb_out);
/* The same as bytes the way retail's vertex diffuse is made (truncated, not rounded): rgba_out
 * receives count·4 bytes r g b a (a = 255). */
ACLIGHT_API aclight_status aclight_light_vertices_rgba8(const aclight_lighting* lighting,
                                                        aclight_model model,
                                                        const float* normals_xyz, size_t count,
                                                        uint8_t* rgba_out);
/* Model from its name ("retail-terrain", "retail-object", "seed", "legacy-terrain",
 * "legacy-mesh", "legacy-sky"). */
ACLIGHT_API aclight_status aclight_model_from_name(const char* name, aclight_model* out);

/* ---- Frame loop: a clock wrapping aclight::SkyClock (retail tick / light-tick cadence). ---- */

/* Creates a clock over a copy of the region (the region may be closed afterwards). */
ACLIGHT_API aclight_status aclight_clock_create(const aclight_region* region, aclight_clock** out);
ACLIGHT_API void aclight_clock_destroy(aclight_clock* clock);
/* One frame at client time `now` (seconds, the server clock; non-decreasing). *relit_out (may be
 * NULL) is set to 1 when a light tick ran this frame, so vertex colours must be recomputed, and
 * to 0 otherwise. */
ACLIGHT_API aclight_status aclight_clock_advance(aclight_clock* clock, double now, int* relit_out);
/* The lighting of the last relight. */
ACLIGHT_API aclight_status aclight_clock_lighting(const aclight_clock* clock,
                                                  aclight_lighting* out);
/* LScape::SetDay: pin lighting to noon (t = 0.5) when on != 0; relights on the next advance. */
ACLIGHT_API aclight_status aclight_clock_set_always_daylight(aclight_clock* clock, int on);
/* The server's "environs" admin option (0 turns the override off). *applied_out (may be NULL) is
 * 1 when the option changes lighting or fog, 0 when it does not (sound options, unknown). */
ACLIGHT_API aclight_status aclight_clock_set_environs(aclight_clock* clock, int option,
                                                      int* applied_out);

/* ---- GPU uniform block (std140 SceneLightingUbo, docs/gpu.md) ---- */

typedef enum {
  ACLIGHT_UBO_LAYOUT_A = 0, /* ambient brightness in cell_ambient.w, light count separate */
  ACLIGHT_UBO_LAYOUT_B = 1, /* the default: cell_ambient.xyz pre-multiplied, .w = light count */
  /* Not layouts: the enum spans every int (see aclight_model). */
  ACLIGHT_UBO_LAYOUT_ENUM_MIN_ = -0x7FFFFFFF - 1,
  ACLIGHT_UBO_LAYOUT_ENUM_MAX_ = 0x7FFFFFFF
} aclight_ubo_layout;

/* Size in bytes of the uniform block (the std140 size of SceneLightingUbo). */
ACLIGHT_API size_t aclight_ubo_size(void);
/* Writes the uniform block for `lighting` and `model` into out (capacity bytes, at least
 * aclight_ubo_size()), ready for glBufferSubData. */
ACLIGHT_API aclight_status aclight_ubo_bytes(const aclight_lighting* lighting, aclight_model model,
                                             aclight_ubo_layout layout, void* out, size_t capacity);

/* ---- Interior lighting: the static-light bake, D3D-style lighting (docs/interior.md) ---- */

/* A light in the frame of the mesh it lights. type: 0 point, 1 directional, 2 spot (ignored by
 * the bake; a spot light on objects). */
typedef struct aclight_static_light {
  int type;           /* 0 point, 1 directional, 2 spot (ignored by the bake) */
  float position[3];  /* point: in the mesh's local frame */
  float direction[3]; /* directional: toward the light, local frame */
  float color[3];     /* 0..1 */
  float intensity, falloff, cone_angle;
} aclight_static_light;

/* The static-light bake of env-cell walls, bit-identical to retail (docs/interior.md "The
 * static-light bake"): positions and normals hold vertex_count·3 floats (x y z per vertex, the
 * mesh's local frame), lights light_count records. Writes 4 bytes (r, g, b, 255) per vertex.
 * Returns ACLIGHT_OK or an error. vertex_count 0 is allowed (pointers may then be NULL); lights
 * may be NULL when light_count is 0 (every vertex is then black). */
ACLIGHT_API int aclight_bake_static_lights(const float* positions, const float* normals,
                                           size_t vertex_count, const aclight_static_light* lights,
                                           size_t light_count, uint8_t* out_rgba);

/* The D3DRS_AMBIENT bytes of SmartBox::SetWorldAmbientLight(intensity, argb) (argb as
 * 0xAARRGGBB): red_only != 0 scales only red, as the decompile reads; 0 scales all three
 * channels. An enclosed cell is intensity 0.2, argb 0xFFFFFFFF: (51, 255, 255) or (51, 51, 51).
 * Writes 3 bytes r, g, b. */
ACLIGHT_API aclight_status aclight_world_ambient(float intensity, uint32_t argb, int red_only,
                                                 uint8_t* out_rgb);

/* The D3D material after the colour sources are resolved. NULL where a material is asked for:
 * diffuse = ambient = 1, emissive 0 (an ordinary object). */
typedef struct aclight_d3d_material {
  float diffuse[3];  /* Md */
  float ambient[3];  /* Ma */
  float emissive[3]; /* Me (a luminosity); replaced per vertex by baked_rgba when given */
} aclight_d3d_material;

/* D3D9 fixed-function vertex lighting as retail lights objects (and cells) indoors
 * (docs/interior.md "Hardware lights"): colour = clamp01(Me + Ma·ambient + sum of Md·Ld·
 * max(0, N·L)·atten). Each light becomes the D3D light retail configures from it (colour
 * quantised to bytes, diffuse colour × intensity, point and spot: range falloff × 1.5 and
 * attenuation 1/d; spot: a hard cone of cone_angle radians; directional: the D3D Direction is
 * `direction` as given, the way the light travels, which read literally is the opposite of
 * the bake's sense, see the docs). Only the first 8 lights are used, as the 8 hardware slots
 * drop the rest. positions and normals: vertex_count·3 floats in the lights' frame;
 * ambient_rgb: the 3 D3DRS_AMBIENT bytes (aclight_world_ambient); material: NULL for an
 * ordinary object; baked_rgba: NULL, or vertex_count·4 bytes of baked colours (an env cell:
 * each is that vertex's emissive). Writes vertex_count·3 floats r g b. Float arithmetic as the
 * GPU does it: not bit-reproducible across drivers (docs/interior.md "Tolerance"). */
ACLIGHT_API aclight_status aclight_d3d_light_vertices(
    const float* positions, const float* normals, size_t vertex_count,
    const aclight_static_light* lights, size_t light_count, const uint8_t* ambient_rgb,
    const aclight_d3d_material* material, const uint8_t* baked_rgba, float* out_rgb);

/* ---- Calendar, sun angles, sky objects and the player's settings (docs/c-api.md) ---- */

/* The calendar at a server time as a fresh client's first GameTime::UseTime computes it
 * (aclight::Calendar::at, docs/sky.md "Calendar: stateless and stateful"). Offsets 0, 8, 16, 20,
 * 24, 28, 32, 36, 40; size 48. */
typedef struct aclight_calendar {
  double time;              /* the game time evaluated (server seconds) */
  double time_of_day_begin; /* server seconds at which the current day began */
  int32_t year;             /* zero_year + whole years since the zero time */
  int32_t day;              /* 0-based day of the year */
  int32_t season;           /* index into the region's seasons */
  int32_t hour;             /* index into the region's hours (times of day) */
  int32_t is_night;         /* 1 when that hour is a night hour, else 0 */
  int32_t day_group;        /* SkyDesc::CalcPresentDayGroup of that day; -1 without day groups */
  float t;                  /* the day fraction, present_time_of_day */
} aclight_calendar;

ACLIGHT_API aclight_status aclight_calendar_at(const aclight_region* region, double server_seconds,
                                               aclight_calendar* out);
/* The strings below are written NUL-terminated into buf (capacity bytes, the region's bytes as
 * they are). *length_out (may be NULL) receives the length without the NUL, also when buf is too
 * small (then ACLIGHT_ERROR, buf untouched). buf may be NULL when capacity is 0: only the length
 * is reported (ACLIGHT_OK). */
/* GameTime::GetDateTimeString's date: "<season> <day>, <year> <year_spec>" (" " when retail's
 * 60-character guard trips). */
ACLIGHT_API aclight_status aclight_calendar_date_string(const aclight_region* region,
                                                        double server_seconds, char* buf,
                                                        size_t capacity, size_t* length_out);
/* The name of hour `hour` (aclight_calendar.hour); an index out of range is an error. */
ACLIGHT_API aclight_status aclight_calendar_hour_name(const aclight_region* region, int hour,
                                                      char* buf, size_t capacity,
                                                      size_t* length_out);
/* The name of season `season` (aclight_calendar.season); an index out of range is an error. */
ACLIGHT_API aclight_status aclight_calendar_season_name(const aclight_region* region, int season,
                                                        char* buf, size_t capacity,
                                                        size_t* length_out);

/* The sun's lerped heading (compass degrees, not wrapped) and pitch (degrees above the horizon)
 * at day fraction t of day_group (-1 as in aclight_sky_at), before SkyDesc::GetLighting turns
 * them into the sun vector (aclight::sun_angles). Either pointer may be NULL. */
ACLIGHT_API aclight_status aclight_sun_angles(const aclight_region* region, int day_group, float t,
                                              double* heading_out, double* pitch_out);

/* A sky object's CelestialPosition (SkyDesc::GetSky, docs/gpu.md "Sky pass"). Offsets 0, 4, 8,
 * 12, 16, 24, 28, 32, 36; size 40. */
typedef struct aclight_sky_object {
  uint32_t gfx_id;       /* 0: not visible at this moment */
  uint32_t pes_id;       /* particle emitter, 0: none */
  float heading;         /* degrees */
  float rotation;        /* degrees, the angle along the arc */
  float tex_velocity[2]; /* texture scroll x, y */
  float transparent;     /* percent; -1: not specified */
  float luminosity;      /* percent; -1: not specified */
  float max_bright;      /* percent; -1: not specified */
  uint32_t properties;
} aclight_sky_object;

/* The sky objects of day_group (-1 as in aclight_sky_at) at day fraction t, one per object of the
 * group in its order. *count_out (may be NULL) receives their number, also when capacity is too
 * small (then ACLIGHT_ERROR, out untouched); out may be NULL when capacity is 0 (ACLIGHT_OK). */
ACLIGHT_API aclight_status aclight_sky_objects(const aclight_region* region, int day_group, float t,
                                               aclight_sky_object* out, size_t capacity,
                                               size_t* count_out);

/* The ambient objects are lit with (SmartBox::SetWorldAmbientLight's arguments): outdoors the
 * intensity L + 0.2*|S| with the ambient colour (LScape::set_landscape_lighting), in an enclosed
 * cell 0.2 with white (CellManager::ChangePosition). aclight_world_ambient turns it into the
 * D3DRS_AMBIENT bytes. Offsets 0, 4; size 8. */
typedef struct aclight_object_ambient {
  float intensity;
  uint8_t color[3];
} aclight_object_ambient;

/* The player's and the server's settings, each in the state SkyClock settles in (docs/sky.md
 * "snapshot_at"). A zeroed struct is retail's default. */
typedef struct aclight_sky_settings {
  int environs;        /* CPlayerSystem::Handle_Admin__Environs option, fully blended: 1-6, 9999;
                          0 none (101-124, sounds only, and unknown options are errors) */
  int always_daylight; /* != 0: LScape::SetDay, lighting from t = 0.5 (fog keeps the real t) */
  int enclosed_cell;   /* != 0: the viewer in an enclosed cell (object ambient 0.2 white) */
} aclight_sky_settings;

/* aclight_sky_at under `settings` (NULL: none, the same as aclight_sky_at). object_out (may be
 * NULL) receives the object ambient. */
ACLIGHT_API aclight_status aclight_sky_at_settings(const aclight_region* region, int day_group,
                                                   float t, const aclight_sky_settings* settings,
                                                   aclight_lighting* out,
                                                   aclight_object_ambient* object_out);

/* The clock's GameTime state after the last advance (aclight::SkyClock::calendar_time). */
ACLIGHT_API aclight_status aclight_clock_calendar(const aclight_clock* clock,
                                                  aclight_calendar* out);
/* The sky objects of the clock's last frame (GameSky::UseTime runs every frame), as
 * aclight_sky_objects reports them. */
ACLIGHT_API aclight_status aclight_clock_sky_objects(const aclight_clock* clock,
                                                     aclight_sky_object* out, size_t capacity,
                                                     size_t* count_out);
/* CellManager::ChangePosition: enclosed != 0 sets the object ambient to 0.2 white at once,
 * enclosed == 0 (outdoors, or a cell seen outside) back to the landscape's; the next relight
 * sets the landscape's again, as retail does (docs/sky.md "SkyClock"). */
ACLIGHT_API aclight_status aclight_clock_set_enclosed_cell(aclight_clock* clock, int enclosed);
/* The clock's object ambient now. */
ACLIGHT_API aclight_status aclight_clock_object_ambient(const aclight_clock* clock,
                                                        aclight_object_ambient* out);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* ACLIGHT_ACLIGHT_H */
