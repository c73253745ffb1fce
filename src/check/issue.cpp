// Issue helpers of the dat check (docs/check.md "Failures"): stage names and the byte offset an
// error message names.
#include <cctype>

#include "aclight/dat_check.hpp"
#include "check/record_check.hpp"

namespace aclight {

const char* dat_check_stage_name(DatCheckStage stage) {
  switch (stage) {
    case DatCheckStage::kRead:
      return "read";
    case DatCheckStage::kDecode:
      return "decode";
    case DatCheckStage::kPixels:
      return "pixels";
    case DatCheckStage::kTexture:
      return "texture";
    case DatCheckStage::kRoundTrip:
      return "round_trip";
    case DatCheckStage::kInternal:
      return "internal";
  }
  return "unknown";
}

std::optional<std::uint64_t> error_byte_offset(std::string_view message) {
  constexpr std::string_view kKey = "byte offset ";
  const std::size_t at = message.find(kKey);
  if (at == std::string_view::npos) return std::nullopt;
  std::size_t i = at + kKey.size();
  if (i >= message.size() || !std::isdigit(static_cast<unsigned char>(message[i]))) {
    return std::nullopt;
  }
  std::uint64_t v = 0;
  for (; i < message.size() && std::isdigit(static_cast<unsigned char>(message[i])); ++i) {
    const auto digit = static_cast<std::uint64_t>(message[i] - '0');
    if (v > (UINT64_MAX - digit) / 10) return std::nullopt;  // not an offset any file has
    v = v * 10 + digit;
  }
  return v;
}

namespace check {

DatCheckIssue make_issue(std::uint32_t id, AssetType type, DatCheckStage stage, const Error& error,
                         std::optional<std::uint64_t> offset) {
  DatCheckIssue issue;
  issue.id = id;
  issue.type = type;
  issue.stage = stage;
  issue.code = error.code;
  issue.offset = offset ? offset : error_byte_offset(error.message);
  issue.message = error.message;
  return issue;
}

}  // namespace check
}  // namespace aclight
