// libFuzzer: arbitrary bytes as an EnvCell record; what decodes re-encodes exactly.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "aclight/env_cell.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto c = aclight::decode_env_cell({data, size});
  if (!c.ok()) return 0;
  if (aclight::encode_env_cell(*c) != std::vector<std::uint8_t>(data, data + size)) std::abort();
  return 0;
}
