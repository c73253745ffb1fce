// libFuzzer: arbitrary bytes as an Environment record. What decodes re-encodes exactly, and each
// cell struct triangulates (with a few surface counts) without reading out of bounds.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "aclight/environment.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto e = aclight::decode_environment({data, size});
  if (!e.ok()) return 0;
  if (aclight::encode_environment(*e) != std::vector<std::uint8_t>(data, data + size)) std::abort();
  for (const aclight::CellStruct& c : e->cell_structs)
    for (std::size_t surfaces : {0, 1, 8}) (void)aclight::triangulate(c, surfaces);
  return 0;
}
