// Little-endian bytes, the one place the library reads and writes them (docs/dat.md: every
// integer and float in a dat is little-endian, lists are count-prefixed, PStrings padded to 4).
// load_le/store_le are the raw helpers; ByteReader is the bounded reader every record decoder
// uses (it never reads past its span: each read checks the bytes remaining and records the first
// failure with the byte offset, so decoders can be written straight-line and check once);
// ByteWriter is its mirror for the encoders.
#pragma once

#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include "aclight/record_id.hpp"
#include "aclight/result.hpp"

namespace aclight::detail {

inline std::uint16_t load_u16_le(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (static_cast<unsigned>(p[1]) << 8));
}
inline std::uint32_t load_u32_le(const std::uint8_t* p) {
  return std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) | (std::uint32_t{p[2]} << 16) |
         (std::uint32_t{p[3]} << 24);
}
inline std::uint64_t load_u64_le(const std::uint8_t* p) {
  return std::uint64_t{load_u32_le(p)} | (std::uint64_t{load_u32_le(p + 4)} << 32);
}
inline float load_f32_le(const std::uint8_t* p) {
  const std::uint32_t b = load_u32_le(p);
  float f;
  std::memcpy(&f, &b, 4);
  return f;
}
inline void store_u16_le(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
inline void store_u32_le(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
inline void store_u64_le(std::uint8_t* p, std::uint64_t v) {
  store_u32_le(p, static_cast<std::uint32_t>(v));
  store_u32_le(p + 4, static_cast<std::uint32_t>(v >> 32));
}
inline void store_f32_le(std::uint8_t* p, float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, 4);
  store_u32_le(p, b);
}

class ByteReader {
 public:
  // `kind` names the record in messages ("region record 0x13000000"); the text is only built
  // when an error is recorded, so the happy path allocates nothing.
  ByteReader(std::span<const std::uint8_t> bytes, const char* kind) : bytes_(bytes), kind_(kind) {
    if (bytes.size() >= 4) {
      id_ = load_u32_le(bytes.data());
      has_id_ = true;
    }
  }
  // For records without an id field (a Surface starts with its type flags): the id named in
  // messages comes from the dat key instead of the first four bytes; 0 names none.
  ByteReader(std::span<const std::uint8_t> bytes, const char* kind, std::uint32_t id)
      : bytes_(bytes), kind_(kind), id_(id), has_id_(id != 0) {}

  std::size_t offset() const { return pos_; }
  std::size_t remaining() const { return bytes_.size() - pos_; }
  bool failed() const { return failed_; }
  const Error& error() const { return error_; }
  std::string what() const {
    return has_id_ ? std::string(kind_) + " record " + format_record_id(id_)
                   : std::string(kind_) + " record";
  }

  // Records an error (the first one wins) and puts the reader in the failed state.
  void fail(ErrorCode code, const std::string& message) {
    if (failed_) return;
    failed_ = true;
    error_ = Error{code, what() + ": " + message};
  }

  bool need(std::size_t n, const char* field) {
    if (failed_) return false;
    if (n > remaining()) {
      fail(ErrorCode::kTruncated, std::string("truncated reading ") + field + " at byte offset " +
                                      std::to_string(pos_) + " (need " + std::to_string(n) +
                                      " bytes, " + std::to_string(remaining()) + " remain)");
      return false;
    }
    return true;
  }

  std::uint32_t u32(const char* field) {
    if (!need(4, field)) return 0;
    std::uint32_t v = load_u32_le(bytes_.data() + pos_);
    pos_ += 4;
    return v;
  }
  std::uint16_t u16(const char* field) {
    if (!need(2, field)) return 0;
    std::uint16_t v = load_u16_le(bytes_.data() + pos_);
    pos_ += 2;
    return v;
  }
  std::uint8_t u8(const char* field) {
    if (!need(1, field)) return 0;
    return bytes_[pos_++];
  }
  // n raw bytes (a view into the record; empty after a failure).
  std::span<const std::uint8_t> raw(std::size_t n, const char* field) {
    if (!need(n, field)) return {};
    std::span<const std::uint8_t> v = bytes_.subspan(pos_, n);
    pos_ += n;
    return v;
  }
  std::int32_t i32(const char* field) { return static_cast<std::int32_t>(u32(field)); }
  float f32(const char* field) {
    std::uint32_t b = u32(field);
    float f;
    std::memcpy(&f, &b, 4);
    return f;
  }
  double f64(const char* field) {
    if (!need(8, field)) return 0.0;
    std::uint64_t lo = u32(field);
    std::uint64_t hi = u32(field);
    std::uint64_t b = lo | (hi << 32);
    double d;
    std::memcpy(&d, &b, 8);
    return d;
  }
  // Skips to the next multiple of 4 relative to the start of the record (docs/dat.md "Records").
  void align4(const char* field) {
    std::size_t pad = (4 - (pos_ & 3)) & 3;
    if (!need(pad, field)) return;
    pos_ += pad;
  }
  // PString (docs/dat.md "Records"): u16 length, 0xFFFF escape to a u32 length, bytes, align 4.
  std::string pstring(const char* field) {
    std::size_t start = pos_;
    std::uint32_t len = u16(field);
    if (len == 0xFFFFu) len = u32(field);
    if (failed_) return {};
    if (len > remaining()) {
      fail(ErrorCode::kBadCount, std::string("string ") + field + " at byte offset " +
                                     std::to_string(start) + " claims " + std::to_string(len) +
                                     " bytes but only " + std::to_string(remaining()) + " remain");
      return {};
    }
    std::string s(reinterpret_cast<const char*>(bytes_.data() + pos_), len);
    pos_ += len;
    align4(field);
    return s;
  }
  // A u32 list count, checked against the bytes remaining: each element needs at least
  // min_element_size bytes, so a count that cannot fit is rejected before anything is allocated.
  std::uint32_t count(const char* field, std::size_t min_element_size) {
    std::size_t at = pos_;
    std::uint32_t n = u32(field);
    if (failed_) return 0;
    if (static_cast<std::uint64_t>(n) * min_element_size > remaining()) {
      fail(ErrorCode::kBadCount, std::string("count of ") + field + " at byte offset " +
                                     std::to_string(at) + " is " + std::to_string(n) +
                                     ", more than the " + std::to_string(remaining()) +
                                     " bytes remaining allow");
      return 0;
    }
    return n;
  }
  std::span<const std::uint8_t> rest() const { return bytes_.subspan(pos_); }
  void skip_to_end() { pos_ = bytes_.size(); }

 private:
  std::span<const std::uint8_t> bytes_;
  const char* kind_;
  std::uint32_t id_ = 0;
  bool has_id_ = false;
  std::size_t pos_ = 0;
  bool failed_ = false;
  Error error_{ErrorCode::kTruncated, {}};
};

class ByteWriter {
 public:
  std::vector<std::uint8_t>& bytes() { return out_; }
  std::size_t size() const { return out_.size(); }
  void u8(std::uint8_t v) { out_.push_back(v); }
  void u16(std::uint16_t v) {
    out_.push_back(static_cast<std::uint8_t>(v));
    out_.push_back(static_cast<std::uint8_t>(v >> 8));
  }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void f32(float f) {
    std::uint32_t b;
    std::memcpy(&b, &f, 4);
    u32(b);
  }
  void f64(double d) {
    std::uint64_t b;
    std::memcpy(&b, &d, 8);
    u32(static_cast<std::uint32_t>(b));
    u32(static_cast<std::uint32_t>(b >> 32));
  }
  // Pad bytes are written as zero (the retail client zeroes them too, docs/dat.md "Records").
  void align4() {
    while (out_.size() & 3) out_.push_back(0);
  }
  void pstring(const std::string& s) {
    if (s.size() < 0xFFFFu) {
      u16(static_cast<std::uint16_t>(s.size()));
    } else {
      u16(0xFFFFu);
      u32(static_cast<std::uint32_t>(s.size()));
    }
    out_.insert(out_.end(), s.begin(), s.end());
    align4();
  }
  void raw(std::span<const std::uint8_t> b) { out_.insert(out_.end(), b.begin(), b.end()); }

 private:
  std::vector<std::uint8_t> out_;
};

}  // namespace aclight::detail
