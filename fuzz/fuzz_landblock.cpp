// libFuzzer: arbitrary bytes as a landblock record; a decoded block re-encodes to 252 bytes that
// decode to the same block, equal to the input's first 251 bytes.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "aclight/landblock.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto block = aclight::decode_landblock({data, size});
  if (!block.ok()) return 0;
  auto bytes = aclight::encode_landblock(*block);
  if (bytes.size() != aclight::kLandblockRecordSize) std::abort();
  if (std::memcmp(bytes.data(), data, 251) != 0) std::abort();
  auto again = aclight::decode_landblock(bytes);
  if (!again.ok() || !(*again == *block)) std::abort();
  return 0;
}
