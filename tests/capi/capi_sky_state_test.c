/* The calendar, sun angles, sky objects, settings and object-ambient entry points from C (part of
 * test_capi_c and test_capi_c_shared; capi_test.c calls capi_sky_state_tests). Expected numbers
 * are worked out by hand or with python3 from the documented behaviour of the builtin region
 * (docs/sky.md "The builtin region"), never printed by the code.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "aclight/aclight.h"
#include "capi_check.h"

int capi_sky_state_tests(void);

static uint32_t float_bits(float f) {
  uint32_t u;
  memcpy(&u, &f, sizeof u);
  return u;
}

static int rgb_is(const uint8_t* c, int r, int g, int b) {
  return c[0] == r && c[1] == g && c[2] == b;
}

static void test_calendar(const aclight_region* region) {
  /* 14478210 s: total = 14478210 + 3600 (zero_time_of_year) = 1900.5 days of 7620 s, so year
   * 10 + 1900 / 360 = 15, day 100, t 0.5, hour 8 of 16 (Midsong, not a night hour), season
   * 100 / 30 = 3 (Leafdawning, day 11 of it), the day began at 1900·7620 − 3600 = 14474400;
   * day group (hash(100, 360, 15)·20) >> 32 = 10 (docs/sky.md "Day groups, brackets, lerps"). */
  aclight_calendar c;
  CHECK(aclight_calendar_at(region, 14478210.0, &c) == ACLIGHT_OK);
  CHECK(c.year == 15);
  CHECK(c.day == 100);
  CHECK(c.season == 3);
  CHECK(c.hour == 8);
  CHECK(c.is_night == 0);
  CHECK(c.day_group == 10);
  CHECK(c.t == 0.5f);
  CHECK(c.time == 14478210.0);
  CHECK(c.time_of_day_begin == 14474400.0);

  char buf[64];
  size_t len = 0;
  CHECK(aclight_calendar_date_string(region, 14478210.0, buf, sizeof buf, &len) == ACLIGHT_OK);
  CHECK(strcmp(buf, "Leafdawning 11, 15 P.Y.") == 0);
  CHECK(len == strlen("Leafdawning 11, 15 P.Y."));
  /* The length alone, then a buffer one byte short: an error, the buffer untouched. */
  len = 0;
  CHECK(aclight_calendar_date_string(region, 14478210.0, NULL, 0, &len) == ACLIGHT_OK);
  CHECK(len == 23);
  memset(buf, 'x', sizeof buf);
  CHECK(aclight_calendar_date_string(region, 14478210.0, buf, 23, &len) == ACLIGHT_ERROR);
  CHECK(strstr(aclight_last_error(), "too small") != NULL);
  CHECK(buf[0] == 'x' && len == 23);
  CHECK(aclight_calendar_date_string(region, NAN, buf, sizeof buf, NULL) == ACLIGHT_ERROR);

  CHECK(aclight_calendar_hour_name(region, 8, buf, sizeof buf, &len) == ACLIGHT_OK);
  CHECK(strcmp(buf, "Midsong") == 0 && len == 7);
  CHECK(aclight_calendar_hour_name(region, 15, buf, sizeof buf, NULL) == ACLIGHT_OK);
  CHECK(strcmp(buf, "Gloaming-and-Half") == 0);
  CHECK(aclight_calendar_hour_name(region, 16, buf, sizeof buf, NULL) == ACLIGHT_ERROR);
  CHECK(strstr(aclight_last_error(), "hour 16 out of range") != NULL);
  CHECK(aclight_calendar_hour_name(region, -1, buf, sizeof buf, NULL) == ACLIGHT_ERROR);
  CHECK(aclight_calendar_season_name(region, 3, buf, sizeof buf, NULL) == ACLIGHT_OK);
  CHECK(strcmp(buf, "Leafdawning") == 0);
  CHECK(aclight_calendar_season_name(region, 12, buf, sizeof buf, NULL) == ACLIGHT_ERROR);

  /* 100 s into that day: t = 100 / 7620 < 1/16, hour 0 Darktide, a night hour. */
  CHECK(aclight_calendar_at(region, 14474500.0, &c) == ACLIGHT_OK);
  CHECK(c.hour == 0);
  CHECK(c.is_night == 1);
  CHECK(c.day == 100);
  CHECK(aclight_calendar_at(NULL, 0.0, &c) == ACLIGHT_ERROR);
  CHECK(aclight_calendar_at(region, INFINITY, &c) == ACLIGHT_ERROR);
  CHECK(aclight_calendar_at(region, 0.0, NULL) == ACLIGHT_ERROR);
}

static void test_sun_angles(const aclight_region* region) {
  /* Sunny (group 0), t 0.5 between the keys at 0.27 (heading 90, pitch 20) and 0.61 (90, 90):
   * ratio (0.5 − 0.27) / (0.61 − 0.27) with the float key times, pitch 20 + 70·ratio =
   * 67.352938 (python3); the heading stays 90. atan2 of the noon sun vector's z and x (0.70846,
   * 0.29559) gives the same 67.35. */
  double heading = 0.0, pitch = 0.0;
  CHECK(aclight_sun_angles(region, 0, 0.5f, &heading, &pitch) == ACLIGHT_OK);
  CHECK_NEAR(heading, 90.0, 1e-9);
  CHECK_NEAR(pitch, 67.352938, 1e-4);
  /* t 0.7: keys 0.611 (270, 90) and 0.84 (270, 20): 90 − 70·(0.7 − 0.611) / (0.84 − 0.611). */
  CHECK(aclight_sun_angles(region, 0, 0.7f, &heading, NULL) == ACLIGHT_OK);
  CHECK_NEAR(heading, 270.0, 1e-9);
  CHECK(aclight_sun_angles(region, 0, 0.7f, NULL, &pitch) == ACLIGHT_OK);
  CHECK_NEAR(pitch, 62.794761, 1e-4);
  CHECK(aclight_sun_angles(region, 20, 0.5f, &heading, &pitch) == ACLIGHT_ERROR);
  CHECK(aclight_sun_angles(region, 0, 1.5f, &heading, &pitch) == ACLIGHT_ERROR);
  CHECK(strstr(aclight_last_error(), "outside [0, 1]") != NULL);
  CHECK(aclight_sun_angles(region, -2, 0.5f, &heading, &pitch) == ACLIGHT_ERROR);
}

static void test_sky_objects(const aclight_region* region) {
  /* Sunny at t 0.5: Dereth's 7 objects; the sun (0x01001348, window 0.16–0.94, −23 → 203) is
   * visible at rotation −23 + 226·(0.5 − 0.16)/0.78 = 75.5128 (bits 0x42970691, python3); the
   * amber moon (0.04–0.21) is hidden; the cloud band scrolls (−0.013, 0.013); no replaces, so
   * every percentage is −1. */
  aclight_sky_object objects[8];
  size_t count = 0;
  CHECK(aclight_sky_objects(region, 0, 0.5f, NULL, 0, &count) == ACLIGHT_OK);
  CHECK(count == 7);
  CHECK(aclight_sky_objects(region, 0, 0.5f, objects, 3, &count) == ACLIGHT_ERROR);
  CHECK(count == 7);
  CHECK(aclight_sky_objects(region, 0, 0.5f, objects, 8, &count) == ACLIGHT_OK);
  CHECK(objects[0].gfx_id == 0x01001348u);
  CHECK(float_bits(objects[0].rotation) == 0x42970691u);
  CHECK(objects[0].transparent == -1.0f && objects[0].luminosity == -1.0f);
  CHECK(objects[0].max_bright == -1.0f);
  CHECK(objects[1].gfx_id == 0u);
  CHECK(objects[5].gfx_id == 0x01004C36u);
  CHECK(objects[5].tex_velocity[0] == -0.013f && objects[5].tex_velocity[1] == 0.013f);
  CHECK(objects[6].gfx_id == 0x02000714u);
  CHECK(aclight_sky_objects(region, 0, NAN, objects, 8, &count) == ACLIGHT_ERROR);
  CHECK(aclight_sky_objects(region, 0, 0.5f, NULL, 8, &count) == ACLIGHT_ERROR);
}

static void test_settings(const aclight_region* region) {
  aclight_sky_settings s;
  aclight_lighting l;
  aclight_object_ambient o;
  memset(&s, 0, sizeof s);
  /* Environs 1 (CPlayerSystem::Handle_Admin__Environs), settled: level 0.4, colour 0x64960000
   * verbatim, fog 0..50 of 0x64960000; the object ambient float(|S|·0.2 + 0.4f) = 0x3F0DB41B
   * from the noon sun (python3). */
  s.environs = 1;
  CHECK(aclight_sky_at_settings(region, 0, 0.5f, &s, &l, &o) == ACLIGHT_OK);
  CHECK(float_bits(l.ambient_level) == 0x3ECCCCCDu);
  CHECK(rgb_is(l.ambient_color, 150, 0, 0));
  CHECK(rgb_is(l.sun_color, 250, 215, 151));
  CHECK(l.fog_enabled == 1 && l.fog_min == 0.0f && l.fog_max == 50.0f);
  CHECK(rgb_is(l.fog_color, 150, 0, 0));
  CHECK(float_bits(o.intensity) == 0x3F0DB41Bu);
  CHECK(rgb_is(o.color, 150, 0, 0));

  /* Always daylight at t 0.1: the noon of Sunny (0.35, (230, 230, 255), sun (250, 215, 151)),
   * t 0.5; the fog of t 0.1, between the keys at 0.02 and 0.16: 0..400, blue trunc(35 + 5·0.08 /
   * 0.14) = 37. */
  memset(&s, 0, sizeof s);
  s.always_daylight = 1;
  CHECK(aclight_sky_at_settings(region, 0, 0.1f, &s, &l, NULL) == ACLIGHT_OK);
  CHECK(l.t == 0.5f);
  CHECK(float_bits(l.ambient_level) == 0x3EB33333u);
  CHECK(rgb_is(l.ambient_color, 230, 230, 255));
  CHECK(rgb_is(l.sun_color, 250, 215, 151));
  CHECK(l.fog_enabled == 1 && l.fog_min == 0.0f && l.fog_max == 400.0f);
  CHECK(rgb_is(l.fog_color, 23, 23, 37));

  /* Enclosed cell (CellManager::ChangePosition): object ambient 0.2f white. */
  memset(&s, 0, sizeof s);
  s.enclosed_cell = 1;
  CHECK(aclight_sky_at_settings(region, 0, 0.5f, &s, &l, &o) == ACLIGHT_OK);
  CHECK(float_bits(o.intensity) == 0x3E4CCCCDu);
  CHECK(rgb_is(o.color, 255, 255, 255));
  CHECK(float_bits(l.ambient_level) == 0x3EB33333u);

  /* NULL settings: aclight_sky_at itself. */
  aclight_lighting plain;
  CHECK(aclight_sky_at(region, 0, 0.5f, &plain) == ACLIGHT_OK);
  CHECK(aclight_sky_at_settings(region, 0, 0.5f, NULL, &l, NULL) == ACLIGHT_OK);
  CHECK(memcmp(&plain, &l, sizeof l) == 0);

  memset(&s, 0, sizeof s);
  s.environs = 101; /* sounds only */
  CHECK(aclight_sky_at_settings(region, 0, 0.5f, &s, &l, NULL) == ACLIGHT_ERROR);
  CHECK(strstr(aclight_last_error(), "environs option 101 changes sounds only") != NULL);
  s.environs = 7;
  CHECK(aclight_sky_at_settings(region, 0, 0.5f, &s, &l, NULL) == ACLIGHT_ERROR);
  CHECK(aclight_sky_at_settings(region, 0, 0.5f, NULL, NULL, NULL) == ACLIGHT_ERROR);
}

static void test_clock_state(const aclight_region* region) {
  aclight_clock* clock = NULL;
  CHECK(aclight_clock_create(region, &clock) == ACLIGHT_OK);
  if (!clock) return;
  /* Frame at 0: total 3600 s, day 0 of year 10, t = float(3600/7620) = 0x3EF1E3C8, hour
   * floor(16·0.4724) = 7, the day began at −3600; day 0 of year 10 is group 16 (Rainy). The
   * first tick does not relight (0 > 0 is false), so the lighting is LScape's constructor
   * state: level 0.4, sun (1.2, 0, 0.5), colours 0. */
  CHECK(aclight_clock_advance(clock, 0.0, NULL) == ACLIGHT_OK);
  aclight_calendar c;
  CHECK(aclight_clock_calendar(clock, &c) == ACLIGHT_OK);
  CHECK(c.year == 10 && c.day == 0 && c.hour == 7 && c.is_night == 0);
  CHECK(float_bits(c.t) == 0x3EF1E3C8u);
  CHECK(c.time_of_day_begin == -3600.0);
  CHECK(c.day_group == 16);
  size_t count = 0;
  aclight_sky_object objects[7];
  CHECK(aclight_clock_sky_objects(clock, objects, 7, &count) == ACLIGHT_OK);
  CHECK(count == 7);

  /* Enclosed: 0.2f white; back outside: float(sqrt(0.5² + 0 + 1.2f²)·0.2 + 0.4f) = 0x3F28F5C3
   * (python3) with the constructor's colour 0. */
  aclight_object_ambient o;
  CHECK(aclight_clock_set_enclosed_cell(clock, 1) == ACLIGHT_OK);
  CHECK(aclight_clock_object_ambient(clock, &o) == ACLIGHT_OK);
  CHECK(float_bits(o.intensity) == 0x3E4CCCCDu);
  CHECK(rgb_is(o.color, 255, 255, 255));
  CHECK(aclight_clock_set_enclosed_cell(clock, 0) == ACLIGHT_OK);
  CHECK(aclight_clock_object_ambient(clock, &o) == ACLIGHT_OK);
  CHECK(float_bits(o.intensity) == 0x3F28F5C3u);
  CHECK(rgb_is(o.color, 0, 0, 0));

  CHECK(aclight_clock_set_enclosed_cell(NULL, 1) == ACLIGHT_ERROR);
  CHECK(aclight_clock_object_ambient(clock, NULL) == ACLIGHT_ERROR);
  CHECK(aclight_clock_calendar(NULL, &c) == ACLIGHT_ERROR);
  CHECK(aclight_clock_sky_objects(NULL, NULL, 0, &count) == ACLIGHT_ERROR);
  aclight_clock_destroy(clock);
}

int capi_sky_state_tests(void) {
  aclight_region* region = NULL;
  CHECK(aclight_region_open("builtin", &region) == ACLIGHT_OK);
  if (!region) return g_failures;
  test_calendar(region);
  test_sun_angles(region);
  test_sky_objects(region);
  test_settings(region);
  test_clock_state(region);
  aclight_region_close(region);
  return g_failures;
}
