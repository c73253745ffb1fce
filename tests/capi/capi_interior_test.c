/* The interior-lighting C API used from C: aclight_bake_static_lights, aclight_world_ambient and
 * aclight_d3d_light_vertices, with values worked out by hand from the retail formulas
 * (docs/interior.md; the derivations are beside each check). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "aclight/aclight.h"
#include "capi_check.h"

static aclight_static_light point_light(float x, float y, float z, float r, float g, float b,
                                        float intensity, float falloff) {
  aclight_static_light l;
  memset(&l, 0, sizeof l);
  l.type = 0;
  l.position[0] = x;
  l.position[1] = y;
  l.position[2] = z;
  l.color[0] = r;
  l.color[1] = g;
  l.color[2] = b;
  l.intensity = intensity;
  l.falloff = falloff;
  return l;
}

static void test_bake(void) {
  /* Vertex 0 at the origin facing up, a light 2 above, falloff 5, colour (1, 0.6, 0.3),
   * intensity 1: dist 2 < range 6.5; s = (2 + 0.5·2)/1.5 = 2; a = 2/2³ = 0.25;
   * w = 0.25·(1 − 2/6.5) = 0.1730769 → bytes trunc(44.13, 26.48, 13.24) = (44, 26, 13).
   * Vertex 1 facing down: s = (−2 + 1)/1.5 < 0, black. Vertex 2 beyond the range (7 ≥ 6.5). */
  const float positions[9] = {0, 0, 0, 0, 0, 0, 0, 0, -5};
  const float normals[9] = {0, 0, 1, 0, 0, -1, 0, 0, 1};
  aclight_static_light lights[2];
  lights[0] = point_light(0, 0, 2, 1.0f, 0.6f, 0.3f, 1.0f, 5.0f);
  /* A spot light is ignored by the bake, however bright. */
  lights[1] = point_light(0, 0, 1, 1, 1, 1, 1000.0f, 5.0f);
  lights[1].type = 2;
  uint8_t out[12];
  memset(out, 0xAB, sizeof out);
  CHECK(aclight_bake_static_lights(positions, normals, 3, lights, 2, out) == ACLIGHT_OK);
  CHECK(out[0] == 44 && out[1] == 26 && out[2] == 13 && out[3] == 255);
  CHECK(out[4] == 0 && out[5] == 0 && out[6] == 0 && out[7] == 255);
  CHECK(out[8] == 0 && out[9] == 0 && out[10] == 0 && out[11] == 255);

  /* Directional, k = 1, intensity 2, colour (1, 0.5, 0.25): no per-light clamp, so
   * (2, 1, 0.5) → (255, 255, 127). */
  aclight_static_light d;
  memset(&d, 0, sizeof d);
  d.type = 1;
  d.direction[2] = 1.0f;
  d.color[0] = 1.0f;
  d.color[1] = 0.5f;
  d.color[2] = 0.25f;
  d.intensity = 2.0f;
  CHECK(aclight_bake_static_lights(positions, normals, 1, &d, 1, out) == ACLIGHT_OK);
  CHECK(out[0] == 255 && out[1] == 255 && out[2] == 127 && out[3] == 255);

  /* No light: black; no vertex: nothing to do (NULL allowed). */
  CHECK(aclight_bake_static_lights(positions, normals, 1, NULL, 0, out) == ACLIGHT_OK);
  CHECK(out[0] == 0 && out[1] == 0 && out[2] == 0 && out[3] == 255);
  CHECK(aclight_bake_static_lights(NULL, NULL, 0, NULL, 0, NULL) == ACLIGHT_OK);

  /* Errors: a NULL array, lights NULL with a count, an unknown type. */
  CHECK(aclight_bake_static_lights(NULL, normals, 1, lights, 1, out) == ACLIGHT_ERROR);
  CHECK(strstr(aclight_last_error(), "aclight_bake_static_lights") != NULL);
  CHECK(aclight_bake_static_lights(positions, normals, 1, NULL, 3, out) == ACLIGHT_ERROR);
  d.type = 7;
  CHECK(aclight_bake_static_lights(positions, normals, 1, &d, 1, out) == ACLIGHT_ERROR);
  CHECK(strstr(aclight_last_error(), "type 7") != NULL);
}

static void test_world_ambient(void) {
  /* Enclosed cell: SetWorldAmbientLight(0.2f, white). Red: q(0.2f) = trunc(51.0000008 + 0.5)
   * = 51; green and blue stay 255 in the decompile's red-only reading. */
  uint8_t rgb[3];
  CHECK(aclight_world_ambient(0.2f, 0xFFFFFFFFu, 1, rgb) == ACLIGHT_OK);
  CHECK(rgb[0] == 51 && rgb[1] == 255 && rgb[2] == 255);
  CHECK(aclight_world_ambient(0.2f, 0xFFFFFFFFu, 0, rgb) == ACLIGHT_OK);
  CHECK(rgb[0] == 51 && rgb[1] == 51 && rgb[2] == 51);
  CHECK(aclight_world_ambient(0.2f, 0xFFFFFFFFu, 0, NULL) == ACLIGHT_ERROR);
}

static void test_d3d(void) {
  /* A point light 2 above, colour (1, 0.5, 0.25) (bytes 255, 127, 63 after trunc(c·255)),
   * intensity 1, falloff 5 (range 7.5), atten 1/d = 0.5, N·L = 1, ambient 0:
   * red 1·0.5 = 0.5, green 127/255·0.5 = 0.2490196, blue 63/255·0.5 = 0.1235294. */
  const float positions[6] = {0, 0, 0, 0, 0, 0};
  const float normals[6] = {0, 0, 1, 0, 0, -1};
  aclight_static_light l = point_light(0, 0, 2, 1.0f, 0.5f, 0.25f, 1.0f, 5.0f);
  const uint8_t black[3] = {0, 0, 0};
  float out[6];
  CHECK(aclight_d3d_light_vertices(positions, normals, 2, &l, 1, black, NULL, NULL, out) ==
        ACLIGHT_OK);
  CHECK_NEAR(out[0], 0.5, 1e-6);
  CHECK_NEAR(out[1], 127.0 / 255.0 * 0.5, 1e-6);
  CHECK_NEAR(out[2], 63.0 / 255.0 * 0.5, 1e-6);
  CHECK(out[3] == 0.0f && out[4] == 0.0f && out[5] == 0.0f); /* facing away */

  /* In an enclosed cell with the red-only ambient (51, 255, 255) and a baked wall colour
   * (44, 26, 13) as emissive: red 44/255 + 0.2 + 0.5 = 0.8725490; green and blue saturate. */
  uint8_t amb[3];
  CHECK(aclight_world_ambient(0.2f, 0xFFFFFFFFu, 1, amb) == ACLIGHT_OK);
  const uint8_t baked[8] = {44, 26, 13, 255, 0, 0, 0, 255};
  CHECK(aclight_d3d_light_vertices(positions, normals, 2, &l, 1, amb, NULL, baked, out) ==
        ACLIGHT_OK);
  CHECK_NEAR(out[0], 44.0 / 255.0 + 0.2 + 0.5, 1e-6);
  CHECK(out[1] == 1.0f && out[2] == 1.0f);
  CHECK_NEAR(out[3], 0.2, 1e-6); /* facing away: baked black + ambient */

  /* A material: Md = 0.5 halves the light, Ma = 0 drops the ambient, Me = 0.1 adds. */
  aclight_d3d_material m;
  int i;
  for (i = 0; i < 3; ++i) {
    m.diffuse[i] = 0.5f;
    m.ambient[i] = 0.0f;
    m.emissive[i] = 0.1f;
  }
  CHECK(aclight_d3d_light_vertices(positions, normals, 1, &l, 1, amb, &m, NULL, out) == ACLIGHT_OK);
  CHECK_NEAR(out[0], 0.1 + 0.25, 1e-6);

  /* Only 8 lights reach the hardware slots: 9 copies give 8·0.5 → clamped 1 in red, and the
   * ninth is dropped (visible in blue: 8·0.1235 = 0.988 < 1, nine would saturate). */
  aclight_static_light nine[9];
  for (i = 0; i < 9; ++i) nine[i] = l;
  CHECK(aclight_d3d_light_vertices(positions, normals, 1, nine, 9, black, NULL, NULL, out) ==
        ACLIGHT_OK);
  CHECK(out[0] == 1.0f);
  CHECK_NEAR(out[2], 8.0 * 63.0 / 255.0 * 0.5, 1e-5);

  CHECK(aclight_d3d_light_vertices(positions, normals, 1, &l, 1, NULL, NULL, NULL, out) ==
        ACLIGHT_ERROR);
  CHECK(aclight_d3d_light_vertices(NULL, NULL, 0, NULL, 0, black, NULL, NULL, NULL) == ACLIGHT_OK);
}

int main(void) {
  test_bake();
  test_world_ambient();
  test_d3d();
  if (g_failures != 0) {
    fprintf(stderr, "%d check(s) failed\n", g_failures);
    return 1;
  }
  printf("capi interior: all checks passed\n");
  return 0;
}
