// Shared by the texture and surface decoders: a record must end where its last field ends, so
// that encode(decode(x)) == x holds for every record the decoders accept (docs/assets.md).
#pragma once

#include <string>

#include "aclight/result.hpp"
#include "common/bytes.hpp"

namespace aclight::assets {

// The reader's error if it failed, an error naming the offset of the first extra byte if bytes
// remain, else success.
inline Status reject_trailing_bytes(detail::ByteReader& r) {
  if (!r.failed() && r.remaining() != 0) {
    r.fail(ErrorCode::kBadValue, std::to_string(r.remaining()) +
                                     " bytes after the end of the record at byte offset " +
                                     std::to_string(r.offset()));
  }
  if (r.failed()) return r.error();
  return {};
}

}  // namespace aclight::assets
