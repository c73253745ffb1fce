// Test helper: record bytes typed in from the worked examples of docs/assets.md, as hex pairs
// ("01 00 00 01"), with "00*12" for a repeated byte, so tests never take bytes from the encoder.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

namespace aclight::test {

inline std::vector<std::uint8_t> hex(const std::string& text) {
  std::vector<std::uint8_t> out;
  std::istringstream in(text);
  std::string token;
  while (in >> token) {
    std::size_t star = token.find('*');
    const std::uint8_t byte =
        static_cast<std::uint8_t>(std::strtoul(token.substr(0, star).c_str(), nullptr, 16));
    const std::size_t n =
        star == std::string::npos ? 1 : std::strtoul(token.substr(star + 1).c_str(), nullptr, 10);
    out.insert(out.end(), n, byte);
  }
  return out;
}

inline std::vector<std::uint8_t> cat(std::vector<std::uint8_t> a,
                                     const std::vector<std::uint8_t>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// Overwrites bytes at `at` (for corrupting a typed-in record in one place).
inline void put(std::vector<std::uint8_t>& b, std::size_t at, const std::vector<std::uint8_t>& v) {
  for (std::size_t i = 0; i < v.size(); ++i) b.at(at + i) = v[i];
}
inline void append(std::vector<std::uint8_t>& b, const std::vector<std::uint8_t>& v) {
  b.insert(b.end(), v.begin(), v.end());
}

inline float bits_to_float(std::uint32_t bits) {
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}
inline std::uint32_t float_bits(float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, 4);
  return b;
}

}  // namespace aclight::test
