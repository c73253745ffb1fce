// `aclight show DAT ID [--json]` (docs/assets.md): show.cpp finds the record, decides its type
// from the id range and the dat's kind, and hands the bytes to the handler registered for that
// type. Each record family prints itself in a file of its own (show_<family>.cpp) with a static
// ShowRegistrar, as subcommands register with command.hpp.
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "aclight/asset_type.hpp"
#include "aclight/dat.hpp"

namespace aclight::cli {

struct ShowRequest {
  const DatFile& dat;
  std::uint32_t id;
  AssetType type;
  std::span<const std::uint8_t> bytes;  // the record, inflated
  bool json;
};

// Prints the record (one JSON object with "type" and "id" first under --json, else a readable
// summary) and returns the exit code: 0, or 1 after printing the decode error.
using ShowHandler = std::function<int(const ShowRequest&)>;

struct ShowRegistrar {
  ShowRegistrar(AssetType type, ShowHandler handler);
};

// nullptr when no handler is registered for the type.
const ShowHandler* find_show_handler(AssetType type);

// The object every handler starts from: {"type": "<name>", "id": "0x%08X"}.
nlohmann::ordered_json show_header(const ShowRequest& request);

}  // namespace aclight::cli
