// libFuzzer: arbitrary bytes as a LandBlockInfo record; what decodes re-encodes exactly.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "aclight/landblock_info.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto info = aclight::decode_landblock_info({data, size});
  if (!info.ok()) return 0;
  if (aclight::encode_landblock_info(*info) != std::vector<std::uint8_t>(data, data + size))
    std::abort();
  return 0;
}
