// Test helper: builds little-endian byte strings by hand, independently of the library's writer.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace aclight::test {

struct LeBytes {
  std::vector<std::uint8_t> b;
  LeBytes& u8(std::uint8_t v) {
    b.push_back(v);
    return *this;
  }
  LeBytes& u16(std::uint16_t v) { return u8(v & 0xFF).u8(v >> 8); }
  LeBytes& u32(std::uint32_t v) { return u16(v & 0xFFFF).u16(v >> 16); }
  LeBytes& f32(float f) {
    std::uint32_t x;
    std::memcpy(&x, &f, 4);
    return u32(x);
  }
  LeBytes& f64(double d) {
    std::uint64_t x;
    std::memcpy(&x, &d, 8);
    return u32(static_cast<std::uint32_t>(x)).u32(static_cast<std::uint32_t>(x >> 32));
  }
  // PString: u16 length, bytes, zero pad so the whole string record is a multiple of 4.
  LeBytes& pstr(const std::string& s) {
    std::size_t start = b.size();
    u16(static_cast<std::uint16_t>(s.size()));
    for (char c : s) u8(static_cast<std::uint8_t>(c));
    while ((b.size() - start) % 4) u8(0);
    return *this;
  }
  std::size_t size() const { return b.size(); }
};

}  // namespace aclight::test
