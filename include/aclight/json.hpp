// Region <-> JSON, exactly the schema of docs/dat.md "Region JSON" (docs/dat.md has the details).
//
// - Floats are written in shortest round-trip form (std::to_chars of the float itself), so
//   reading the number back as a double and rounding it to float gives the same float bits.
//   Non-finite floats, which JSON cannot hold, are written as strings: "inf", "-inf" and
//   "nan:0x7FC00000" (the bit pattern, so binary -> JSON -> binary stays exact).
// - Colours are written "0xAARRGGBB" and read from such a string or from an integer. Other u32
//   ids and masks are written as integers and also read from "0x..." strings.
// - Strings are code-page-1252 bytes in the record; in JSON they are UTF-8. The five bytes that
//   cp1252 leaves undefined (0x81 0x8D 0x8F 0x90 0x9D) map to U+0081.. (as Windows does), so every
//   byte string survives the trip. A JSON string with a character cp1252 cannot hold is an error.
// - The record bytes after SkyDesc are "tail", base64 (RFC 4648, with padding).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "aclight/export.hpp"
#include "aclight/region.hpp"
#include "aclight/result.hpp"

namespace aclight {

// How region JSON is read (docs/dat.md "Strict and lenient reading").
struct RegionJsonOptions {
  // false (strict, the default): an unknown key, or a missing scalar key that region_to_json
  // writes, is an error naming its JSON path (e.g. "sky.day_groups[0].sky_times[2].amb_colour:
  // unknown key"). Arrays and the parts sky/sound/scene/terrain, parts_mask and tail may be
  // absent; "aclight_sample" is a note, ignored anywhere. true (lenient): missing fields take the
  // Region struct's defaults and unknown keys are ignored.
  bool lenient = false;
};

// Parses region JSON. Wrong types, values out of range, version != 3, a parts_mask that disagrees
// with the presence of "sky", a land_height_table that is not 256 long, a replace whose
// object_index is out of range and (strict) unknown or missing keys are errors naming the JSON
// path.
ACLIGHT_API Result<Region> region_from_json(std::string_view text,
                                            const RegionJsonOptions& options = {});

// Writes region JSON. indent < 0 writes one line; otherwise `indent` spaces per level.
ACLIGHT_API std::string region_to_json(const Region& region, int indent = 2);

// Helpers, public because the CLI and tests use them.
ACLIGHT_API std::string format_float_shortest(float value);    // "0.16", "24.0", "-0.0", "1e+30"
ACLIGHT_API std::string format_double_shortest(double value);  // same for doubles
ACLIGHT_API std::string cp1252_to_utf8(std::string_view bytes);
ACLIGHT_API Result<std::string> utf8_to_cp1252(std::string_view utf8);
ACLIGHT_API std::string base64_encode(std::span<const std::uint8_t> bytes);
ACLIGHT_API Result<std::vector<std::uint8_t>> base64_decode(std::string_view text);

}  // namespace aclight
