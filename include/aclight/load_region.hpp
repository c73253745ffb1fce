// Where a Region comes from (docs/architecture.md "Module graph"): the embedded default, a portal
// dat, the raw record bytes, or region JSON. This is the one place that joins the container
// (dat.hpp), the record codec (region.hpp) and the JSON schema (json.hpp).
#pragma once

#include <string>

#include "aclight/export.hpp"
#include "aclight/json.hpp"
#include "aclight/region.hpp"
#include "aclight/result.hpp"

namespace aclight {

// The embedded default region `builtin` (data/builtin_region.json, docs/sky.md "The builtin
// region"): the Dereth calendar and sample day groups whose group 0 is the Sunny group. Parsed
// once; the data is part of the build, so a copy that does not parse stops the program with a
// message (a build defect, like any other embedded data; never bad input).
ACLIGHT_API const Region& builtin_region();

// Loads a REGION argument, decided by content, not by name: the word "builtin", a
// client_portal.dat path (record 0x13000000), a raw Region record, or a region JSON path (read
// strictly unless json.lenient, json.hpp). What is none of these is an error saying what it is
// and what was expected (docs/dat.md "What a REGION argument may be"): a missing path or a
// directory (kIo), an empty file (kTruncated), other content such as a PNG (kBadMagic).
ACLIGHT_API Result<Region> load_region(const std::string& path_or_builtin,
                                       const RegionJsonOptions& json = {});

}  // namespace aclight
