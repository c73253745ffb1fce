// Byte-level pieces the asset records add to common/bytes.hpp (docs/assets.md "Encodings"):
// the compressed u32 count of GfxObj (SB_As32Bit_Compressed), counts of other widths checked
// against the bytes that remain, zero pad bytes, the end-of-record check, and the fixed
// geometry structures (Vector3, Quaternion w-first, Frame, Plane, Sphere, CylSphere).
//
// Decoders accept only the canonical form retail's writers produce (shortest compressed counts,
// zero pads, nothing after the last field), so every record a decoder accepts re-encodes to the
// same bytes.
#pragma once

#include <cstdint>
#include <string>

#include "aclight/asset_geometry.hpp"
#include "common/bytes.hpp"
#include "common/check.hpp"

namespace aclight::detail {

inline std::string at_offset(std::size_t offset) {
  return " at byte offset " + std::to_string(offset);
}

// Compressed u32: 1 byte for 0-0x7F, 2 bytes (b0 | 0x80, b1) for 0x80-0x3FFF, 4 bytes
// (b0 | 0xC0, b1, then the low u16 little-endian) above. A value written in a longer form than
// it needs is rejected: retail never writes one and it could not be re-encoded exactly.
inline std::uint32_t read_compressed_u32(ByteReader& r, const char* field) {
  const std::size_t at = r.offset();
  const std::uint8_t b0 = r.u8(field);
  if (r.failed() || (b0 & 0x80) == 0) return b0;
  std::uint32_t v = 0;
  std::uint32_t smallest = 0;
  if ((b0 & 0xC0) == 0x80) {
    v = (std::uint32_t{b0 & 0x7Fu} << 8) | r.u8(field);
    smallest = 0x80;
  } else {
    const std::uint32_t hi = (std::uint32_t{b0 & 0x3Fu} << 8) | r.u8(field);
    v = (hi << 16) | r.u16(field);
    smallest = 0x4000;
  }
  if (r.failed()) return 0;
  if (v < smallest) {
    r.fail(ErrorCode::kBadValue, std::string("compressed ") + field + at_offset(at) + " holds " +
                                     std::to_string(v) + " in a longer form than it needs");
    return 0;
  }
  return v;
}

inline void write_compressed_u32(ByteWriter& w, std::uint32_t v) {
  ACLIGHT_CHECK(v <= 0x3FFFFFFFu, "a compressed u32 holds at most 0x3FFFFFFF");
  if (v <= 0x7Fu) {
    w.u8(static_cast<std::uint8_t>(v));
  } else if (v <= 0x3FFFu) {
    w.u8(static_cast<std::uint8_t>((v >> 8) | 0x80u));
    w.u8(static_cast<std::uint8_t>(v));
  } else {
    // Retail's order: the top two bytes, then the low u16 little-endian.
    w.u8(static_cast<std::uint8_t>((v >> 24) | 0xC0u));
    w.u8(static_cast<std::uint8_t>(v >> 16));
    w.u16(static_cast<std::uint16_t>(v));
  }
}

// A DID of known type stored as an offset from its type's base (Unpack_AsDataIDOfKnownType):
// u16 v; when bit 15 is set a second u16 lo follows and the offset is ((v & 0x3FFF) << 16) | lo.
inline std::uint32_t read_packed_did(ByteReader& r, std::uint32_t base, const char* field) {
  const std::uint16_t v = r.u16(field);
  if ((v & 0x8000u) == 0) return base + v;
  const std::uint16_t lo = r.u16(field);
  return base + ((std::uint32_t{v & 0x3FFFu} << 16) | lo);
}

// Pack_AsDataIDOfKnownType: an id of 0 is written as the base (offset 0); offsets up to 0x3FFF
// take one u16, larger ones two.
inline void write_packed_did(ByteWriter& w, std::uint32_t id, std::uint32_t base) {
  const std::uint32_t off = (id == 0 ? base : id) - base;
  ACLIGHT_CHECK(off <= 0x3FFFFFFFu, "a packed DID holds an offset of at most 0x3FFFFFFF");
  if (off <= 0x3FFFu) {
    w.u16(static_cast<std::uint16_t>(off));
  } else {
    w.u16(static_cast<std::uint16_t>((off >> 16) | 0x8000u));
    w.u16(static_cast<std::uint16_t>(off));
  }
}

// Rejects a count (read at byte offset `at`) whose elements, each at least min_element bytes,
// cannot fit in what remains. Returns the count, or 0 after failing.
inline std::uint32_t bounded_count(ByteReader& r, std::uint64_t n, std::size_t min_element,
                                   std::size_t at, const char* field) {
  if (r.failed()) return 0;
  // Divided rather than multiplied, so no product can overflow.
  if (min_element != 0 && n > r.remaining() / min_element) {
    r.fail(ErrorCode::kBadCount, std::string("count of ") + field + at_offset(at) + " is " +
                                     std::to_string(n) + ", more than the " +
                                     std::to_string(r.remaining()) + " bytes remaining allow");
    return 0;
  }
  return static_cast<std::uint32_t>(n);
}

inline std::uint32_t compressed_count(ByteReader& r, const char* field, std::size_t min_element) {
  const std::size_t at = r.offset();
  const std::uint32_t n = read_compressed_u32(r, field);
  return bounded_count(r, n, min_element, at, field);
}

inline std::uint32_t u32_count(ByteReader& r, const char* field, std::size_t min_element) {
  const std::size_t at = r.offset();
  const std::uint32_t n = r.u32(field);
  return bounded_count(r, n, min_element, at, field);
}

inline std::uint16_t u16_count(ByteReader& r, const char* field, std::size_t min_element) {
  const std::size_t at = r.offset();
  const std::uint16_t n = r.u16(field);
  return static_cast<std::uint16_t>(bounded_count(r, n, min_element, at, field));
}

// n pad bytes, which must be zero.
inline void zero_pad(ByteReader& r, std::size_t n, const char* field) {
  const std::size_t at = r.offset();
  if (!r.need(n, field)) return;
  const std::span<const std::uint8_t> rest = r.rest();
  for (std::size_t i = 0; i < n; ++i) {
    if (rest[i] != 0) {
      r.fail(ErrorCode::kBadValue,
             std::string("pad byte of ") + field + at_offset(at + i) + " is not zero");
      return;
    }
  }
  for (std::size_t i = 0; i < n; ++i) r.u8(field);
}

// Zero pad bytes up to the next multiple of 4 from the start of the record.
inline void align4_zero(ByteReader& r, const char* field) {
  zero_pad(r, (4 - (r.offset() & 3)) & 3, field);
}

// The record's result: the reader's first error, else an error if bytes follow the last field.
inline Status finish(ByteReader& r) {
  if (r.failed()) return r.error();
  if (r.remaining() != 0) {
    const std::size_t at = r.offset();
    r.fail(ErrorCode::kBadValue,
           std::to_string(r.remaining()) + " bytes follow the end of the record" + at_offset(at));
    return r.error();
  }
  return {};
}

inline Vec3 read_vec3(ByteReader& r, const char* field) {
  Vec3 v;
  v.x = r.f32(field);
  v.y = r.f32(field);
  v.z = r.f32(field);
  return v;
}
inline Quaternion read_quaternion(ByteReader& r, const char* field) {
  Quaternion q;
  q.w = r.f32(field);
  q.x = r.f32(field);
  q.y = r.f32(field);
  q.z = r.f32(field);
  return q;
}
inline Frame read_frame(ByteReader& r, const char* field) {
  Frame f;
  f.origin = read_vec3(r, field);
  f.orientation = read_quaternion(r, field);
  return f;
}
inline Plane read_plane(ByteReader& r, const char* field) {
  Plane p;
  p.n = read_vec3(r, field);
  p.d = r.f32(field);
  return p;
}
inline Sphere read_sphere(ByteReader& r, const char* field) {
  Sphere s;
  s.center = read_vec3(r, field);
  s.radius = r.f32(field);
  return s;
}
inline CylSphere read_cylsphere(ByteReader& r, const char* field) {
  CylSphere c;
  c.low_point = read_vec3(r, field);
  c.radius = r.f32(field);
  c.height = r.f32(field);
  return c;
}

inline void write_vec3(ByteWriter& w, const Vec3& v) {
  w.f32(v.x);
  w.f32(v.y);
  w.f32(v.z);
}
inline void write_quaternion(ByteWriter& w, const Quaternion& q) {
  w.f32(q.w);
  w.f32(q.x);
  w.f32(q.y);
  w.f32(q.z);
}
inline void write_frame(ByteWriter& w, const Frame& f) {
  write_vec3(w, f.origin);
  write_quaternion(w, f.orientation);
}
inline void write_plane(ByteWriter& w, const Plane& p) {
  write_vec3(w, p.n);
  w.f32(p.d);
}
inline void write_sphere(ByteWriter& w, const Sphere& s) {
  write_vec3(w, s.center);
  w.f32(s.radius);
}
inline void write_cylsphere(ByteWriter& w, const CylSphere& c) {
  write_vec3(w, c.low_point);
  w.f32(c.radius);
  w.f32(c.height);
}

inline constexpr std::size_t kFrameSize = 28;
inline constexpr std::size_t kStaticObjectSize = 4 + kFrameSize;

}  // namespace aclight::detail
