// Recoverable errors as values (docs/architecture.md "Errors"): a Result<T> holds either a T or
// an Error whose message names what went wrong and where (file, record id, byte offset).
// Programmer errors are not values: ACLIGHT_CHECK (src/common/check.hpp) stops the program where
// a violated precondition would corrupt memory, and assert() checks the rest in the asan and
// fuzz builds.
#pragma once

#include <cassert>
#include <cstdint>
#include <string>
#include <utility>
#include <variant>

#include "aclight/export.hpp"

namespace aclight {

enum class ErrorCode : std::uint8_t {
  kIo,                // a file could not be opened, mapped, read or written
  kTruncated,         // fewer bytes than the format needs
  kBadMagic,          // DAT header magic is not 0x5442
  kBadBlockSize,      // DAT block size out of range
  kBadFileSize,       // DAT header file size disagrees with the real size
  kOffsetOutOfRange,  // an offset points outside the file
  kFreeBlockInChain,  // a block link carries the free mark (bit 31)
  kChainCycle,        // a block chain revisits a block
  kChainTooShort,     // a block chain ends before the record size
  kBadZlib,           // a compressed record is not a valid zlib stream
  kBadInflatedSize,   // inflated size differs from the stored size
  kTreeTooDeep,       // the B-tree is deeper than possible
  kTreeLoop,          // the B-tree revisits a node
  kNotFound,          // no record with that id
  kBadVersion,        // a record version the retail client rejects
  kBadCount,          // a count larger than the bytes remaining allow
  kBadIndex,          // an index out of range (e.g. a replace's object index)
  kBadValue,          // a value outside its valid range
  kParse,             // text (JSON, arguments) that does not parse
  kUnsupported,       // a valid input this build cannot handle
  kGl,                // EGL/OpenGL failure
};

// A short stable name for the code ("truncated", "bad_magic", ...).
ACLIGHT_API const char* error_code_name(ErrorCode code);

struct Error {
  ErrorCode code;
  std::string message;  // human readable, names what and where
};

template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}      // NOLINT(google-explicit-constructor)
  Result(Error error) : v_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & {
    assert(ok());
    return std::get<0>(v_);
  }
  const T& value() const& {
    assert(ok());
    return std::get<0>(v_);
  }
  T&& value() && {
    assert(ok());
    return std::get<0>(std::move(v_));
  }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  const Error& error() const {
    assert(!ok());
    return std::get<1>(v_);
  }

 private:
  std::variant<T, Error> v_;
};

// Result<void>: success or an Error.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(Error error)
      : error_(std::move(error)), ok_(false) {}  // NOLINT(google-explicit-constructor)
  bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  const Error& error() const {
    assert(!ok_);
    return error_;
  }

 private:
  Error error_{ErrorCode::kIo, {}};
  bool ok_ = true;
};

}  // namespace aclight

// Early return on a recoverable error, so decoders read straight-line:
//   ACLIGHT_TRY(write_header(out));                    // a Status or a Result<T>
//   ACLIGHT_TRY_ASSIGN(Region region, decode_region(bytes));
//   ACLIGHT_TRY_ASSIGN(existing.field, decode_part(r));
// On failure the enclosing function returns the Error (it must return a Result<U> or a Status).
#define ACLIGHT_RESULT_CONCAT_INNER(a, b) a##b
#define ACLIGHT_RESULT_CONCAT(a, b) ACLIGHT_RESULT_CONCAT_INNER(a, b)
// Each expansion names its temporary uniquely (__COUNTER__), so one ACLIGHT_TRY may hold a
// lambda that uses ACLIGHT_TRY itself without shadowing.
#define ACLIGHT_TRY(expr) \
  ACLIGHT_TRY_IMPL(ACLIGHT_RESULT_CONCAT(aclight_try_result_, __COUNTER__), expr)
#define ACLIGHT_TRY_IMPL(tmp, expr) \
  do {                              \
    auto&& tmp = (expr);            \
    if (!tmp) return tmp.error();   \
  } while (false)
#define ACLIGHT_TRY_ASSIGN(lhs, expr) \
  ACLIGHT_TRY_ASSIGN_IMPL(ACLIGHT_RESULT_CONCAT(aclight_try_result_, __COUNTER__), lhs, expr)
#define ACLIGHT_TRY_ASSIGN_IMPL(tmp, lhs, expr) \
  auto tmp = (expr);                            \
  if (!tmp) return tmp.error();                 \
  lhs = std::move(tmp).value()
