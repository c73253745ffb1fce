// Test helper: record bytes typed in as hex text ("01 00 00 04 ..."), as docs/assets.md prints
// its worked examples.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace aclight::test {

inline std::vector<std::uint8_t> hex_bytes(const std::string& text) {
  std::vector<std::uint8_t> out;
  int nibbles = 0;
  unsigned value = 0;
  for (char c : text) {
    int v;
    if (c >= '0' && c <= '9') {
      v = c - '0';
    } else if (c >= 'A' && c <= 'F') {
      v = c - 'A' + 10;
    } else if (c >= 'a' && c <= 'f') {
      v = c - 'a' + 10;
    } else if (c == ' ' || c == '\n') {
      continue;
    } else {
      throw std::invalid_argument("hex_bytes: bad character");
    }
    value = value * 16 + static_cast<unsigned>(v);
    if (++nibbles == 2) {
      out.push_back(static_cast<std::uint8_t>(value));
      nibbles = 0;
      value = 0;
    }
  }
  if (nibbles != 0) throw std::invalid_argument("hex_bytes: odd digit count");
  return out;
}

}  // namespace aclight::test
