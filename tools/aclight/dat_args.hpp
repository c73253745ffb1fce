// Argument helpers shared by the dat subcommands (info, ls, extract, pack).
#pragma once

#include <charconv>
#include <cstdint>
#include <optional>
#include <string>

namespace aclight::cli {

// A record id: "0x13000000" (hex) or "318767104" (decimal), the whole string, 32 bits.
inline std::optional<std::uint32_t> parse_record_id(const std::string& s) {
  const char* b = s.data();
  const char* e = s.data() + s.size();
  int base = 10;
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
    b += 2;
    base = 16;
  }
  if (b == e) return std::nullopt;
  std::uint64_t v = 0;
  auto r = std::from_chars(b, e, v, base);
  if (r.ec != std::errc() || r.ptr != e || v > 0xFFFFFFFFull) return std::nullopt;
  return static_cast<std::uint32_t>(v);
}

inline std::string hex_id(std::uint32_t id) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08X", id);
  return buf;
}

}  // namespace aclight::cli
