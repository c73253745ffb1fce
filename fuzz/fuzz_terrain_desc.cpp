// libFuzzer: arbitrary bytes as a Region TerrainDesc part (docs/terrain-texture.md "Region
// parts"). A part that decodes must re-encode to bytes that decode to the same value and encode
// the same again (exactly the input when its string pads are zero), and survive the region JSON.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "aclight/json.hpp"
#include "aclight/region.hpp"
#include "aclight/terrain_desc.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto desc = aclight::decode_terrain_desc({data, size});
  if (!desc.ok()) return 0;
  const std::vector<std::uint8_t> bytes = aclight::encode_terrain_desc(*desc);
  if (bytes.size() != size) std::abort();  // pads are the only bytes that may differ
  auto again = aclight::decode_terrain_desc(bytes);
  if (!again.ok() || !(*again == *desc) || aclight::encode_terrain_desc(*again) != bytes) {
    std::abort();
  }
  aclight::Region region;
  region.parts_mask = 0;
  region.terrain = *desc;
  auto from_json = aclight::region_from_json(aclight::region_to_json(region));
  if (!from_json.ok() || !(from_json->terrain == region.terrain)) std::abort();
  return 0;
}
