// aclight.h compiles as C++ and its entry points have C linkage.
#include <cstdio>
#include <cstring>

#include "aclight/aclight.h"

int main() {
  aclight_status (*open)(const char*, aclight_region**) = &aclight_region_open;
  aclight_region* region = nullptr;
  if (open("builtin", &region) != ACLIGHT_OK) return 1;
  aclight_region_close(region);
  return std::strcmp(aclight_last_error(), "") == 0 ? 0 : 1;
}
