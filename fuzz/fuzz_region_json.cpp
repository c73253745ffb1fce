// libFuzzer: arbitrary text as region JSON. Parsed regions must survive
// Region -> JSON -> Region with identical binary encodings, and JSON -> Region -> JSON exactly.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "aclight/json.hpp"
#include "aclight/region.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  auto region = aclight::region_from_json(text);
  if (!region.ok()) return 0;
  std::string json = aclight::region_to_json(*region);
  auto back = aclight::region_from_json(json);
  if (!back.ok()) std::abort();
  if (aclight::encode_region(*back) != aclight::encode_region(*region)) std::abort();
  if (aclight::region_to_json(*back) != json) std::abort();
  // The binary record decodes again, except where the JSON kept bytes after SkyDesc that are not
  // a TerrainDesc as an opaque tail (old JSON): decode_region rejects those, as retail's
  // CRegionDesc::UnPack would (docs/terrain-texture.md "Region parts").
  if (region->terrain || region->tail.empty()) {
    auto decoded = aclight::decode_region(aclight::encode_region(*region));
    if (!decoded.ok()) std::abort();
  }
  return 0;
}
