/* aclight C API: the retail Asheron's Call sky, time of day and per-vertex lighting for clients in
 * other languages (C# P/Invoke, Rust, Python ctypes). Plain C11, also valid C++. docs/c-api.md.
 *
 * Rules every entry point follows:
 *  - No C++ exception crosses this interface; every failure is a returned ACLIGHT_ERROR, with a
 *    message from aclight_last_error() on the same thread.
 *  - A NULL pointer where an object is required is an ACLIGHT_ERROR, never a crash.
 *  - Objects (aclight_region, aclight_clock) are opaque; close/destroy accept NULL.
 *  - An object may be used from several threads only if no call on it mutates it at the same time:
 *    regions are read-only after open; a clock is mutated by aclight_clock_advance and the setters.
 */
#ifndef ACLIGHT_ACLIGHT_H
#define ACLIGHT_ACLIGHT_H

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32)
#if defined(ACLIGHT_C_API_BUILD)
#define ACLIGHT_API __declspec(dllexport)
#else
#define ACLIGHT_API
#endif
#else
#define ACLIGHT_API __attribute__((visibility("default")))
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

/* The lighting of one moment: what a relight uses (AtmosphereSnapshot, DESIGN.md).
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

/* Opens a REGION: a client_portal.dat path (record 0x13000000), a region JSON path, or the word
 * "builtin" (the embedded default). *out is set only on success; free it with
 * aclight_region_close. */
ACLIGHT_API aclight_status aclight_region_open(const char* path_or_builtin, aclight_region** out);
ACLIGHT_API void aclight_region_close(aclight_region* region);
/* Number of day groups of the region's sky (0 if it has none). */
ACLIGHT_API int aclight_region_day_group_count(const aclight_region* region);

/* The lighting at day fraction t of day group `day_group`, as a light tick computes it (minimum
 * ambient applied, no override). day_group -1: the group of day 0 of the region's zero year. */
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

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* ACLIGHT_ACLIGHT_H */
