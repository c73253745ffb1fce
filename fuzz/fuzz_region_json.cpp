// libFuzzer: arbitrary text as region JSON, read leniently and strictly (docs/dat.md "Strict and
// lenient reading"). A region either reading accepts must survive Region -> JSON -> Region with
// identical binary encodings, and JSON -> Region -> JSON exactly; the writer's JSON is complete,
// so it reads back strictly; and what strict reading accepts, lenient reading accepts as the
// same region.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "aclight/json.hpp"
#include "aclight/region.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  auto strict = aclight::region_from_json(text);
  auto region = aclight::region_from_json(text, aclight::RegionJsonOptions{true});
  // Compared as records: NaN fields make Region's == false even for identical bits.
  if (strict.ok() &&
      (!region.ok() || aclight::encode_region(*strict) != aclight::encode_region(*region))) {
    std::abort();
  }
  if (!region.ok()) return 0;
  std::string json = aclight::region_to_json(*region);
  auto back = aclight::region_from_json(json);  // strict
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
