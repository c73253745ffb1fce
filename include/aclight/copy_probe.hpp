// The copy probe: how fast this machine moves memory, the bound every whole-world relight is
// measured against (docs/lighting.md "Benchmark", docs/relight-world.md "Bound"). Bytes moved are
// counted as bytes read plus bytes written, the accounting the relight stages use.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "aclight/export.hpp"

namespace aclight {

// One copy of `src` into `dst` (the same size; a mismatch stops the program), split into
// contiguous shares over `threads` threads (0: every hardware thread) that a common start
// signal releases. Returns the seconds from that signal to the last thread's finish, so thread
// creation is not counted. `streaming` writes with non-temporal stores where the CPU has them
// (SSE2), which skips the read-for-ownership of the destination; otherwise memcpy.
ACLIGHT_API double timed_copy(std::span<const std::uint8_t> src, std::span<std::uint8_t> dst,
                              unsigned threads, bool streaming = false);

// Memory bandwidth in bytes per second: the best of `repeats` memcpy copies (timed_copy) of a
// `bytes` buffer (at least 4096) on `threads` threads (0: every hardware thread), counted as
// bytes read + bytes written. Every page is touched before the first copy.
ACLIGHT_API double measure_copy_bandwidth(std::size_t bytes, unsigned threads, int repeats = 5);

}  // namespace aclight
