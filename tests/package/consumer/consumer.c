/* A C client of the installed aclight: the noon lighting of the builtin region and one vertex. */
#include <aclight/aclight.h>
#include <stdio.h>

int main(void) {
  aclight_region* region = NULL;
  if (aclight_region_open("builtin", &region) != ACLIGHT_OK) {
    fprintf(stderr, "region_open: %s\n", aclight_last_error());
    return 1;
  }
  aclight_lighting l;
  if (aclight_sky_at(region, 0, 0.5f, &l) != ACLIGHT_OK) {
    fprintf(stderr, "sky_at: %s\n", aclight_last_error());
    return 1;
  }
  const float up[3] = {0.0f, 0.0f, 1.0f};
  float rgb[3] = {0, 0, 0};
  if (aclight_light_vertices(&l, ACLIGHT_MODEL_RETAIL_TERRAIN, up, 1, rgb) != ACLIGHT_OK) {
    fprintf(stderr, "light_vertices: %s\n", aclight_last_error());
    return 1;
  }
  aclight_region_close(region);
  /* Noon on a level vertex is bright but not black or over-range. */
  if (!(rgb[0] > 0.5f && rgb[0] <= 1.0f && rgb[2] > 0.5f && rgb[2] <= 1.0f)) {
    fprintf(stderr, "unexpected colour %f %f %f\n", rgb[0], rgb[1], rgb[2]);
    return 1;
  }
  printf("aclight %s: noon rgb %.4f %.4f %.4f\n", aclight_version(), rgb[0], rgb[1], rgb[2]);
  return 0;
}
