#include "common/check.hpp"

#include <cstdio>
#include <cstdlib>

namespace aclight::detail {

void check_failed(const char* file, int line, const char* function, const char* condition,
                  const char* message) {
  std::fprintf(stderr, "aclight: precondition failed in %s (%s:%d): %s: %s\n", function, file, line,
               condition, message);
  std::fflush(stderr);
  std::abort();
}

}  // namespace aclight::detail
