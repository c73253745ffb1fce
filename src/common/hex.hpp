// Hexadecimal text the way every aclight output writes it (docs/architecture.md "Common layer"):
// "0x" and upper-case digits, zero-padded to the width of the value. format_record_id and
// parse_record_id (aclight/record_id.hpp) are the 32-bit record-id forms of these.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace aclight::detail {

std::string format_hex32(std::uint32_t value);  // "0x%08X": 0xFF171728 -> "0xFF171728"
std::string format_hex64(std::uint64_t value);  // "0x%016llX"

// "0x…"/"0X…" hex or decimal, the whole string, at most 64 bits; nullopt for anything else
// (empty, a sign, trailing text, an overflow).
std::optional<std::uint64_t> parse_uint(std::string_view text);

}  // namespace aclight::detail
