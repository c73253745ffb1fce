// Record ids as people write them: "0x13000000" (the form every aclight output uses, eight
// upper-case hex digits) or plain decimal. One formatter and one parser for the library, the CLI
// and the tests, so every message and every JSON document spells an id the same way.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "aclight/export.hpp"

namespace aclight {

// "0x%08X": 0x13000000 -> "0x13000000", 5 -> "0x00000005".
ACLIGHT_API std::string format_record_id(std::uint32_t id);

// "0x…"/"0X…" hex or decimal, the whole string, at most 32 bits; nullopt for anything else
// (empty, a sign, trailing text, a value above 0xFFFFFFFF).
ACLIGHT_API std::optional<std::uint32_t> parse_record_id(std::string_view text);

}  // namespace aclight
