// load_region: a REGION argument (docs/dat.md "Records"). Decided by content, not by name:
//   "builtin"                    -> builtin_region() (the embedded default)
//   DAT magic at 0x140 or 0x12C  -> record 0x13000000 of that dat (inflated if compressed)
//   first u32 = 0x13xxxxxx and version 3 after it -> a raw Region record (`region --encode`)
//   anything else                -> region JSON
#include "aclight/load_region.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

#include "aclight/dat.hpp"
#include "aclight/file_io.hpp"
#include "aclight/json.hpp"
#include "common/bytes.hpp"

namespace aclight {

namespace {

std::uint32_t u32_at(const std::vector<std::uint8_t>& b, std::size_t at) {
  return detail::load_u32_le(b.data() + at);
}

bool has_dat_magic(const std::vector<std::uint8_t>& b) {
  return (b.size() >= kDatHeaderOffset + 4 && u32_at(b, kDatHeaderOffset) == kDatMagic) ||
         (b.size() >= kDatHeaderOffsetPreTod + 4 && u32_at(b, kDatHeaderOffsetPreTod) == kDatMagic);
}

Error with_path(const std::string& path, const Error& e) {
  if (e.message.rfind(path, 0) == 0) return e;
  return Error{e.code, path + ": " + e.message};
}

}  // namespace

Result<Region> load_region(const std::string& path_or_builtin) {
  if (path_or_builtin == "builtin") return builtin_region();
  const std::string& path = path_or_builtin;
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
  ACLIGHT_TRY_ASSIGN(const std::vector<std::uint8_t> b, read_file(path));
  if (b.size() >= 12 && (b[3] == 0x13) && u32_at(b, 8) == 3) {
    auto region = decode_region(b);
    if (!region) return with_path(path, region.error());
    return region;
  }
  std::string_view text(reinterpret_cast<const char*>(b.data()), b.size());
  auto region = region_from_json(text);
  if (!region) return with_path(path, region.error());
  return region;
}

}  // namespace aclight
