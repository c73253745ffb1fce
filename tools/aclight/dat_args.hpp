// Argument helpers shared by the dat subcommands (info, ls, extract, pack).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "aclight/record_id.hpp"

namespace aclight::cli {

// Record ids are parsed and printed by the library's one helper (aclight/record_id.hpp).
inline std::optional<std::uint32_t> parse_record_id(const std::string& s) {
  return aclight::parse_record_id(s);
}
inline std::string hex_id(std::uint32_t id) {
  return aclight::format_record_id(id);
}

}  // namespace aclight::cli
