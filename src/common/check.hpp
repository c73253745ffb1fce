// Always-on precondition checks (the Filament style): a violated precondition of a public
// function is a programmer error, not bad input, so it is never returned as a value; but where it
// guards memory (a span shorter than the count it must hold, a buffer too small) it is checked in
// every build, release included, and stops the program with a message naming the function and
// the condition. Bad data from files is a recoverable Error (aclight/result.hpp), never a CHECK.
#pragma once

namespace aclight::detail {
[[noreturn]] void check_failed(const char* file, int line, const char* function,
                               const char* condition, const char* message);
}  // namespace aclight::detail

#define ACLIGHT_CHECK(condition, message)                                                   \
  do {                                                                                      \
    if (!(condition)) [[unlikely]]                                                          \
      ::aclight::detail::check_failed(__FILE__, __LINE__, __func__, #condition, (message)); \
  } while (false)
