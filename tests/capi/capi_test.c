/* The C API used from C (tests/capi). Expected numbers are worked out from the documented behaviour
 * with an independent python3 evaluation (derivations beside each check); argv[1] is a scratch
 * directory.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aclight/aclight.h"
#include "capi_check.h"

int capi_sky_state_tests(void); /* capi_sky_state_test.c */

static void test_version(void) {
  char expect[32];
  snprintf(expect, sizeof expect, "%d.%d.%d", ACLIGHT_VERSION_MAJOR, ACLIGHT_VERSION_MINOR,
           ACLIGHT_VERSION_PATCH);
  CHECK(strcmp(aclight_version(), expect) == 0);
  CHECK(aclight_version_number() ==
        (uint32_t)(ACLIGHT_VERSION_MAJOR * 10000 + ACLIGHT_VERSION_MINOR * 100 +
                   ACLIGHT_VERSION_PATCH));
}

static void test_errors(const char* dir) {
  aclight_region* region = (aclight_region*)0x1; /* must stay untouched on failure */
  CHECK(aclight_region_open(NULL, &region) == ACLIGHT_ERROR);
  CHECK(strstr(aclight_last_error(), "aclight_region_open") != NULL);
  CHECK(region == (aclight_region*)0x1);
  CHECK(aclight_region_open("builtin", NULL) == ACLIGHT_ERROR);

  CHECK(aclight_region_open("/nonexistent/dir/region.json", &region) == ACLIGHT_ERROR);
  CHECK(strstr(aclight_last_error(), "/nonexistent/dir/region.json") != NULL);

  /* A file that is neither JSON nor a dat: an error naming the file, no crash. */
  char path[1024];
  snprintf(path, sizeof path, "%s/capi_garbage.json", dir);
  FILE* f = fopen(path, "wb");
  CHECK(f != NULL);
  if (f) {
    fputs("{ \"id\": 318767104, \"land_defs\": [ this is not json", f);
    fclose(f);
    CHECK(aclight_region_open(path, &region) == ACLIGHT_ERROR);
    CHECK(strlen(aclight_last_error()) > 0);
    remove(path);
  }

  /* A directory and an empty file are named as such (issue 15: a directory said "out of
   * memory", an empty file gave a JSON parse error). */
  CHECK(aclight_region_open(dir, &region) == ACLIGHT_ERROR);
  CHECK(strstr(aclight_last_error(), "is a directory, not a region") != NULL);
  CHECK(region == (aclight_region*)0x1);
  snprintf(path, sizeof path, "%s/capi_empty.dat", dir);
  f = fopen(path, "wb");
  CHECK(f != NULL);
  if (f) {
    fclose(f);
    CHECK(aclight_region_open(path, &region) == ACLIGHT_ERROR);
    CHECK(strstr(aclight_last_error(), "empty file") != NULL);
    remove(path);
  }

  /* NULL objects everywhere are errors, and close/destroy accept NULL. */
  aclight_lighting l;
  memset(&l, 0, sizeof l);
  CHECK(aclight_sky_at(NULL, 0, 0.5f, &l) == ACLIGHT_ERROR);
  CHECK(aclight_sky_at_time(NULL, 0.0, &l) == ACLIGHT_ERROR);
  CHECK(aclight_clock_advance(NULL, 1.0, NULL) == ACLIGHT_ERROR);
  CHECK(aclight_clock_lighting(NULL, &l) == ACLIGHT_ERROR);
  CHECK(aclight_light_vertices(NULL, ACLIGHT_MODEL_RETAIL_TERRAIN, NULL, 0, NULL) == ACLIGHT_ERROR);
  aclight_region_close(NULL);
  aclight_clock_destroy(NULL);

  /* A success clears the message. */
  aclight_model m;
  CHECK(aclight_model_from_name("no-such-model", &m) == ACLIGHT_ERROR);
  CHECK(strstr(aclight_last_error(), "no-such-model") != NULL);
  CHECK(aclight_model_from_name("legacy-mesh", &m) == ACLIGHT_OK);
  CHECK(m == ACLIGHT_MODEL_LEGACY_MESH);
  CHECK(strcmp(aclight_last_error(), "") == 0);
}

/* Builtin region, day group 0 ("Sunny", docs/sky.md "The builtin region"), t = 0.5: bracket 0.27 →
 * 0.61 (DayGroup::GetTimeOfDay, docs/sky.md "Day groups, brackets, lerps"), ratio = float((0.5f −
 * 0.27f)/(0.61f − 0.27f)) = 0.67647058. SkyDesc::GetLighting: ambient 0.35 (both keys), colour
 * (230,230,255) both keys; dir colour (250,215,151); bright = 0.7 + 0.1·r; pitch = 20 + 70·r
 * degrees, heading 90: sun = (0.295585185, 1.8e-17, 0.708457053). Fog (SkyDesc::GetWorldFog,
 * docs/gpu.md "Fog"): both keys 150 / 2400, (195,200,220). */
static void check_noon(const aclight_lighting* l) {
  CHECK_NEAR(l->ambient_level, 0.35f, 0.0);
  CHECK(l->ambient_color[0] == 230 && l->ambient_color[1] == 230 && l->ambient_color[2] == 255);
  CHECK(l->sun_color[0] == 250 && l->sun_color[1] == 215 && l->sun_color[2] == 151);
  CHECK_NEAR(l->sun[0], 0.295585185, 2e-7);
  CHECK_NEAR(l->sun[1], 0.0, 1e-7);
  CHECK_NEAR(l->sun[2], 0.708457053, 2e-7);
  CHECK(l->fog_enabled == 1);
  CHECK_NEAR(l->fog_min, 150.0, 0.0);
  CHECK_NEAR(l->fog_max, 2400.0, 0.0);
  CHECK(l->fog_color[0] == 195 && l->fog_color[1] == 200 && l->fog_color[2] == 220);
  CHECK_NEAR(l->t, 0.5, 0.0);
}

static void test_sky_and_light(void) {
  aclight_region* region = NULL;
  CHECK(aclight_region_open("builtin", &region) == ACLIGHT_OK);
  if (!region) return;
  CHECK(aclight_region_day_group_count(region) >= 1);

  aclight_lighting l;
  CHECK(aclight_sky_at(region, 0, 0.5f, &l) == ACLIGHT_OK);
  CHECK(l.day_group == 0);
  check_noon(&l);

  CHECK(aclight_sky_at(region, 9999, 0.5f, &l) == ACLIGHT_ERROR); /* no such group */
  CHECK(aclight_sky_at(region, -2, 0.5f, &l) == ACLIGHT_ERROR);
  CHECK(aclight_sky_at(region, 0, NAN, &l) == ACLIGHT_ERROR);
  /* t is a day fraction in [0, 1]: 1.5 and -0.1 are errors naming t and the range, *out is left
   * as it was; both ends are accepted. */
  l.t = 42.0f;
  CHECK(aclight_sky_at(region, 0, 1.5f, &l) == ACLIGHT_ERROR);
  CHECK(strstr(aclight_last_error(),
               "aclight_sky_at: t 1.5 is outside the day fraction range [0, 1]") != NULL);
  CHECK(l.t == 42.0f);
  CHECK(aclight_sky_at(region, 0, -0.1f, &l) == ACLIGHT_ERROR);
  CHECK(strstr(aclight_last_error(), "[0, 1]") != NULL);
  CHECK(aclight_sky_at(region, 0, 0.0f, &l) == ACLIGHT_OK);
  CHECK(aclight_sky_at(region, 0, 1.0f, &l) == ACLIGHT_OK);
  CHECK(l.t == 1.0f);
  CHECK(aclight_sky_at(region, -1, 0.5f, &l) == ACLIGHT_OK); /* group from the calendar */
  CHECK(l.day_group >= 0 && l.day_group < aclight_region_day_group_count(region));

  /* Retail terrain (CLandBlockStruct::calc_lighting, docs/lighting.md "retail-terrain"): L_c =
   * min(1, C_c/255·max(0, N·S) + L·A_c/255), in float. N up: dot = Sz = 0.708457053 → (min(1,
   * 0.98039·0.70846 + 0.35·0.90196) = 1, 0.913012862, 0.76951772). N = (0.6, 0, 0.8): dot = 0.6·Sx
   * + 0.8·Sz → (1, 0.943078876, 0.790633857). N = (−1, 0, 0): dot < 0 → the ambient alone,
   * 0.35·(230, 230, 255)/255 = (0.315686285, 0.315686285, 0.349999994). Bytes truncate
   * (ACRender::landPolyDraw): up → (255, 232, 196). */
  CHECK(aclight_sky_at(region, 0, 0.5f, &l) == ACLIGHT_OK);
  const float normals[9] = {0.0f, 0.0f, 1.0f, 0.6f, 0.0f, 0.8f, -1.0f, 0.0f, 0.0f};
  float rgb[9];
  memset(rgb, 0, sizeof rgb);
  CHECK(aclight_light_vertices(&l, ACLIGHT_MODEL_RETAIL_TERRAIN, normals, 3, rgb) == ACLIGHT_OK);
  const double expect[9] = {1.0,         0.913012862, 0.76951772,  1.0,        0.943078876,
                            0.790633857, 0.315686285, 0.315686285, 0.349999994};
  for (int i = 0; i < 9; ++i) CHECK_NEAR(rgb[i], expect[i], 1e-6);
  uint8_t rgba[12];
  memset(rgba, 0, sizeof rgba);
  CHECK(aclight_light_vertices_rgba8(&l, ACLIGHT_MODEL_RETAIL_TERRAIN, normals, 3, rgba) ==
        ACLIGHT_OK);
  CHECK(rgba[0] == 255 && rgba[1] == 232 && rgba[2] == 196 && rgba[3] == 255);
  /* count 0 with NULL buffers is fine; a bad model value is an error. */
  CHECK(aclight_light_vertices(&l, ACLIGHT_MODEL_SEED, NULL, 0, NULL) == ACLIGHT_OK);
  CHECK(aclight_light_vertices(&l, (aclight_model)77, normals, 3, rgb) == ACLIGHT_ERROR);
  CHECK(aclight_light_vertices(&l, (aclight_model)-1, normals, 3, rgb) == ACLIGHT_ERROR);
  CHECK(sizeof(aclight_model) == sizeof(int));
  CHECK(aclight_light_vertices(&l, ACLIGHT_MODEL_RETAIL_TERRAIN, NULL, 3, rgb) == ACLIGHT_ERROR);

  /* Every model runs and stays finite. */
  for (int m = ACLIGHT_MODEL_RETAIL_TERRAIN; m <= ACLIGHT_MODEL_LEGACY_SKY; ++m) {
    CHECK(aclight_light_vertices(&l, (aclight_model)m, normals, 3, rgb) == ACLIGHT_OK);
    for (int i = 0; i < 9; ++i) CHECK(isfinite(rgb[i]) && rgb[i] >= 0.0f);
  }

  /* Server time: the same lighting as the day fraction and day group the calendar gives. */
  aclight_lighting at_time, at_t;
  CHECK(aclight_sky_at_time(region, 123456.0, &at_time) == ACLIGHT_OK);
  CHECK(aclight_sky_at(region, at_time.day_group, at_time.t, &at_t) == ACLIGHT_OK);
  CHECK(memcmp(at_time.sun, at_t.sun, sizeof at_t.sun) == 0);
  CHECK(at_time.ambient_level == at_t.ambient_level);
  CHECK(aclight_sky_at_time(region, INFINITY, &at_time) == ACLIGHT_ERROR);

  aclight_region_close(region);
}

/* SkyClock cadence (LScape::UseTime, docs/sky.md "SkyClock"): ticks when now ≥ next_tick (tick_size
 * 3 s), relights when now > next_light_tick (strict; light_tick_size 20 s); both start at 0. */
static void test_clock(void) {
  aclight_region* region = NULL;
  CHECK(aclight_region_open("builtin", &region) == ACLIGHT_OK);
  if (!region) return;
  aclight_clock* clock = NULL;
  CHECK(aclight_clock_create(region, &clock) == ACLIGHT_OK);
  aclight_region_close(region); /* the clock keeps its own copy */
  if (!clock) return;

  int relit = -1;
  CHECK(aclight_clock_advance(clock, 10.0, &relit) == ACLIGHT_OK);
  CHECK(relit == 1); /* tick at 10 ≥ 0, light tick 10 > 0; next_tick 13, next_light_tick 30 */
  CHECK(aclight_clock_advance(clock, 11.0, &relit) == ACLIGHT_OK);
  CHECK(relit == 0); /* 11 < 13: no tick */
  CHECK(aclight_clock_advance(clock, 13.0, &relit) == ACLIGHT_OK);
  CHECK(relit == 0); /* a tick, but 13 ≤ 30 */
  CHECK(aclight_clock_advance(clock, 31.0, &relit) == ACLIGHT_OK);
  CHECK(relit == 1); /* 31 ≥ 16 and 31 > 30 */

  /* Always daylight (LScape::set_landscape_lighting, LScape::SetDay, docs/sky.md "SkyClock"): the
   * next frame relights with the noon values of the present day group. */
  CHECK(aclight_clock_set_always_daylight(clock, 1) == ACLIGHT_OK);
  CHECK(aclight_clock_advance(clock, 32.0, &relit) == ACLIGHT_OK);
  CHECK(relit == 1);
  aclight_lighting l, noon;
  CHECK(aclight_clock_lighting(clock, &l) == ACLIGHT_OK);
  aclight_region* again = NULL;
  CHECK(aclight_region_open("builtin", &again) == ACLIGHT_OK);
  if (again) {
    CHECK(aclight_sky_at(again, l.day_group, 0.5f, &noon) == ACLIGHT_OK);
    CHECK(memcmp(l.sun, noon.sun, sizeof noon.sun) == 0);
    CHECK(memcmp(l.sun_color, noon.sun_color, 3) == 0);
    CHECK(memcmp(l.ambient_color, noon.ambient_color, 3) == 0);
    CHECK(l.ambient_level == noon.ambient_level);
    aclight_region_close(again);
  }
  CHECK(aclight_clock_set_always_daylight(clock, 0) == ACLIGHT_OK);

  /* Environs (CPlayerSystem::Handle_Admin__Environs, docs/sky.md "SkyClock"): option 1 = ambient
   * 0.4, colour 0x64960000; 105 is a sound, no change. After 25 transition steps of 0.04 (light and
   * fog ticks both count) the override is taken verbatim. */
  int applied = -1;
  CHECK(aclight_clock_set_environs(clock, 105, &applied) == ACLIGHT_OK);
  CHECK(applied == 0);
  CHECK(aclight_clock_set_environs(clock, 1, &applied) == ACLIGHT_OK);
  CHECK(applied == 1);
  for (double now = 40.0; now < 40.0 + 600.0; now += 1.0) {
    CHECK(aclight_clock_advance(clock, now, NULL) == ACLIGHT_OK);
  }
  CHECK(aclight_clock_lighting(clock, &l) == ACLIGHT_OK);
  CHECK_NEAR(l.ambient_level, 0.4f, 0.0);
  CHECK(l.ambient_color[0] == 0x96 && l.ambient_color[1] == 0 && l.ambient_color[2] == 0);
  CHECK(aclight_clock_advance(clock, NAN, &relit) == ACLIGHT_ERROR);
  aclight_clock_destroy(clock);
}

static void test_ubo(void) {
  const size_t size = aclight_ubo_size();
  CHECK(size >= 16 && size % 16 == 0); /* std140 blocks are multiples of a vec4 */
  if (size < 16) return;
  unsigned char* bytes = (unsigned char*)malloc(size);
  CHECK(bytes != NULL);
  if (!bytes) return;
  aclight_region* region = NULL;
  CHECK(aclight_region_open("builtin", &region) == ACLIGHT_OK);
  if (!region) {
    free(bytes);
    return;
  }
  aclight_lighting l;
  CHECK(aclight_sky_at(region, 0, 0.5f, &l) == ACLIGHT_OK);
  CHECK(aclight_ubo_bytes(&l, ACLIGHT_MODEL_RETAIL_TERRAIN, ACLIGHT_UBO_LAYOUT_B, bytes, size) ==
        ACLIGHT_OK);
  /* cell_ambient is the block's first vec4 (docs/gpu.md): layout B holds the ambient already
   * multiplied, 0.35·(230, 230, 255)/255 for retail terrain (= the N·S < 0 colour above). */
  float cell_ambient[4];
  memcpy(cell_ambient, bytes, sizeof cell_ambient);
  CHECK_NEAR(cell_ambient[0], 0.315686285, 1e-6);
  CHECK_NEAR(cell_ambient[2], 0.349999994, 1e-6);
  CHECK(aclight_ubo_bytes(&l, ACLIGHT_MODEL_RETAIL_TERRAIN, ACLIGHT_UBO_LAYOUT_B, bytes,
                          size - 1) == ACLIGHT_ERROR);
  CHECK(aclight_ubo_bytes(&l, ACLIGHT_MODEL_RETAIL_TERRAIN, (aclight_ubo_layout)5, bytes, size) ==
        ACLIGHT_ERROR);
  aclight_region_close(region);
  free(bytes);
}

int main(int argc, char** argv) {
  const char* dir = argc > 1 ? argv[1] : ".";
  test_version();
  test_errors(dir);
  test_sky_and_light();
  test_clock();
  test_ubo();
  g_failures += capi_sky_state_tests();
  if (g_failures != 0) {
    fprintf(stderr, "%d check(s) failed\n", g_failures);
    return 1;
  }
  printf("all C API checks passed\n");
  return 0;
}
