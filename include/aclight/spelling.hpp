// "Did you mean …?": the edit distance the library's strict region JSON reader (unknown keys)
// and the CLI (unknown subcommands and options) use to name the nearest known word
// (docs/cli.md).
#pragma once

#include <cstddef>
#include <string_view>

#include "aclight/export.hpp"

namespace aclight {

// The Levenshtein distance: the fewest one-character insertions, deletions and substitutions
// that turn `a` into `b` ("amb_colour" → "amb_color": 1).
ACLIGHT_API std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace aclight
