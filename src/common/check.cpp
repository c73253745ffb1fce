#include "common/check.hpp"

#include <cstdio>
#include <cstdlib>

#include "common/embedded.hpp"

namespace aclight::detail {

void check_failed(const char* file, int line, const char* function, const char* condition,
                  const char* message) {
  std::fprintf(stderr, "aclight: precondition failed in %s (%s:%d): %s: %s\n", function, file, line,
               condition, message);
  std::fflush(stderr);
  std::abort();
}

void embedded_data_defect(const char* file, const Error& error) {
  std::fprintf(stderr, "aclight: embedded %s does not parse (a build defect): %s\n", file,
               error.message.c_str());
  std::fflush(stderr);
  std::abort();
}

}  // namespace aclight::detail
