// libFuzzer: arbitrary bytes as a Region record. A record that decodes must re-encode to bytes
// that decode to the same encoding, and survive the JSON round trip byte for byte.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "aclight/json.hpp"
#include "aclight/region.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto region = aclight::decode_region({data, size});
  if (!region.ok()) return 0;
  auto bytes = aclight::encode_region(*region);
  auto again = aclight::decode_region(bytes);
  if (!again.ok() || aclight::encode_region(*again) != bytes) std::abort();
  auto from_json = aclight::region_from_json(aclight::region_to_json(*region));
  if (!from_json.ok() || aclight::encode_region(*from_json) != bytes) std::abort();
  return 0;
}
