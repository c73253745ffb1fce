// libFuzzer: arbitrary bytes as a GfxObjDegradeInfo record; what decodes re-encodes exactly.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "aclight/gfxobj.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto d = aclight::decode_gfxobj_degrade({data, size});
  if (!d.ok()) return 0;
  if (aclight::encode_gfxobj_degrade(*d) != std::vector<std::uint8_t>(data, data + size))
    std::abort();
  return 0;
}
