// Record ids and hexadecimal text (aclight/record_id.hpp, common/hex.hpp): the one formatter
// and the one parser of "0x…" numbers in the library.
#include "aclight/record_id.hpp"

#include <charconv>
#include <cstdio>

#include "common/hex.hpp"

namespace aclight {

namespace detail {

std::string format_hex32(std::uint32_t value) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08X", value);
  return buf;
}

std::string format_hex64(std::uint64_t value) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%016llX", static_cast<unsigned long long>(value));
  return buf;
}

std::optional<std::uint64_t> parse_uint(std::string_view text) {
  const char* b = text.data();
  const char* e = text.data() + text.size();
  int base = 10;
  if (text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X')) {
    b += 2;
    base = 16;
  }
  if (b == e) return std::nullopt;
  std::uint64_t v = 0;
  const auto r = std::from_chars(b, e, v, base);
  if (r.ec != std::errc() || r.ptr != e) return std::nullopt;
  return v;
}

}  // namespace detail

std::string format_record_id(std::uint32_t id) {
  return detail::format_hex32(id);
}

std::optional<std::uint32_t> parse_record_id(std::string_view text) {
  const std::optional<std::uint64_t> v = detail::parse_uint(text);
  if (!v || *v > 0xFFFFFFFFull) return std::nullopt;
  return static_cast<std::uint32_t>(*v);
}

}  // namespace aclight
