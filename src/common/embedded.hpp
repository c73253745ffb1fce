// Embedded data (data/*.json, compiled in by cmake/Embed.cmake) is part of the build, not input:
// a copy that does not parse is a build defect. builtin_region() and the builtin terrain
// parameters both go through embedded_or_die, which stops the program with the file and the
// reason (docs/architecture.md "Errors"); their tests parse both on every run.
#pragma once

#include <utility>

#include "aclight/result.hpp"

namespace aclight::detail {

[[noreturn]] void embedded_data_defect(const char* file, const Error& error);

template <class T>
T embedded_or_die(const char* file, Result<T> parsed) {
  if (!parsed) embedded_data_defect(file, parsed.error());
  return std::move(parsed).value();
}

}  // namespace aclight::detail
