// Links aclight::aclight_gl from the installed tree (its dependencies must resolve).
#include <aclight/gl.hpp>
#include <cstdio>

int main() {
  std::printf("aclight_gl linked\n");
  return 0;
}
