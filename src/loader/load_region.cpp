// load_region: a REGION argument (docs/dat.md "Records", "What a REGION argument may be"). The
// file's kind is decided first, by what it is and by its content, never by its name:
//   "builtin"                    -> builtin_region() (the embedded default)
//   not a regular file, empty    -> an error saying what was given and what is expected
//   DAT magic at 0x140 or 0x12C  -> record 0x13000000 of that dat (inflated if compressed)
//   first u32 = 0x13xxxxxx and version 3 after it -> a raw Region record (`region --encode`)
//   first non-blank byte '{'     -> region JSON (strict unless options.lenient)
//   anything else (a PNG, a dat without its header, other bytes) -> an error naming the kind
#include "aclight/load_region.hpp"

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "aclight/dat.hpp"
#include "aclight/file_io.hpp"
#include "common/bytes.hpp"

namespace aclight {

namespace {

// What every "this is not a region" message ends with.
constexpr const char* kExpected =
    "expected a client_portal.dat, a region JSON file, a raw Region record (region --encode) or "
    "the word builtin";

std::uint32_t u32_at(const std::vector<std::uint8_t>& b, std::size_t at) {
  return detail::load_u32_le(b.data() + at);
}

bool has_dat_magic(const std::vector<std::uint8_t>& b) {
  return (b.size() >= kDatHeaderOffset + 4 && u32_at(b, kDatHeaderOffset) == kDatMagic) ||
         (b.size() >= kDatHeaderOffsetPreTod + 4 && u32_at(b, kDatHeaderOffsetPreTod) == kDatMagic);
}

bool is_raw_region(const std::vector<std::uint8_t>& b) {
  return b.size() >= 12 && b[3] == 0x13 && u32_at(b, 8) == 3;
}

bool starts_with(const std::vector<std::uint8_t>& b, std::string_view magic) {
  return b.size() >= magic.size() && std::memcmp(b.data(), magic.data(), magic.size()) == 0;
}

// The first byte that is not JSON white space (after a UTF-8 byte order mark), or -1.
int first_text_byte(const std::vector<std::uint8_t>& b) {
  std::size_t i = starts_with(b, "\xEF\xBB\xBF") ? 3 : 0;
  for (; i < b.size(); ++i) {
    if (b[i] != ' ' && b[i] != '\t' && b[i] != '\n' && b[i] != '\r') return b[i];
  }
  return -1;
}

// A name for content that is none of the region kinds, so the message says what was given.
std::string kind_of(const std::vector<std::uint8_t>& b) {
  if (starts_with(b, "\x89PNG\r\n\x1a\n")) return "a PNG image";
  if (starts_with(b, "\x1f\x8b")) return "a gzip file";
  if (starts_with(b, "PK\x03\x04")) return "a zip file";
  const int c = first_text_byte(b);
  if (c == '[') return "JSON whose top level is an array, not a region object";
  char buf[64];
  std::snprintf(buf, sizeof buf, "a file starting with the byte 0x%02X", b.empty() ? 0u : b[0]);
  return buf;
}

Error with_path(const std::string& path, const Error& e) {
  if (e.message.rfind(path, 0) == 0) return e;
  return Error{e.code, path + ": " + e.message};
}

// The file system's answer for `path`: an error unless it is a non-empty regular file.
Status check_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) {
    return Error{ErrorCode::kIo, path + ": no such file (" + std::string(kExpected) + ")"};
  }
  if (fs::is_directory(st)) {
    return Error{ErrorCode::kIo, path + ": is a directory, not a region (" + kExpected + ")"};
  }
  if (!fs::is_regular_file(st)) {
    return Error{ErrorCode::kIo, path + ": not a regular file (" + std::string(kExpected) + ")"};
  }
  if (fs::file_size(path, ec) == 0 && !ec) {
    return Error{ErrorCode::kTruncated, path + ": empty file (" + std::string(kExpected) + ")"};
  }
  return {};
}

}  // namespace

Result<Region> load_region(const std::string& path_or_builtin, const RegionJsonOptions& options) {
  if (path_or_builtin == "builtin") return builtin_region();
  const std::string& path = path_or_builtin;
  ACLIGHT_TRY(check_file(path));
  // Sniff the first bytes so a (large) portal dat is mapped, not read whole.
  std::vector<std::uint8_t> head(kDatHeaderOffset + 4, 0);
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) return Error{ErrorCode::kIo, path + ": cannot open: " + std::strerror(errno)};
    in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
  }
  if (has_dat_magic(head)) {
    ACLIGHT_TRY_ASSIGN(const DatFile dat, DatFile::open(path));
    ACLIGHT_TRY_ASSIGN(const std::vector<std::uint8_t> record, dat.read(kRegionRecordId));
    auto region = decode_region(record);
    if (!region) return with_path(path, region.error());
    return region;
  }
  if (!is_raw_region(head) && first_text_byte(head) != '{') {
    return Error{ErrorCode::kBadMagic, path + ": " + kind_of(head) + ", not a region (" +
                                           kExpected +
                                           "; a dat has the magic 0x5442 at byte 0x140 or 0x12C)"};
  }
  ACLIGHT_TRY_ASSIGN(const std::vector<std::uint8_t> b, read_file(path));
  if (is_raw_region(b)) {
    auto region = decode_region(b);
    if (!region) return with_path(path, region.error());
    return region;
  }
  std::string_view text(reinterpret_cast<const char*>(b.data()), b.size());
  auto region = region_from_json(text, options);
  if (!region) return with_path(path, region.error());
  return region;
}

}  // namespace aclight
