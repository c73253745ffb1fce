// The whole-dat check behind `aclight check DAT` (docs/check.md): every record of a dat is read
// through the container, decoded by the codec its id range names (asset_type_of), textures
// decoded to pixels and Surfaces resolved to their texture as `aclight extract --png` does, and
// re-encoded to compare with the bytes read. Each record is checked in isolation: a record that
// fails is counted and listed, and the walk goes on.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "aclight/asset_type.hpp"
#include "aclight/dat.hpp"
#include "aclight/export.hpp"
#include "aclight/result.hpp"

namespace aclight {

// Where a record's check stopped.
enum class DatCheckStage : std::uint8_t {
  kRead,       // the container: block chain, inflate
  kDecode,     // the record's decoder
  kPixels,     // decode_texture of a RenderSurface (with its default palette)
  kTexture,    // a Surface's texture chain (SurfaceTexture → RenderSurface [→ Palette])
  kRoundTrip,  // encode(decode(x)) differs from x
  kInternal,   // an exception escaped a decoder (a bug in aclight, reported as a failure)
};

// "read", "decode", "pixels", "texture", "round_trip", "internal".
ACLIGHT_API const char* dat_check_stage_name(DatCheckStage stage);

// One problem with one record.
struct DatCheckIssue {
  std::uint32_t id = 0;
  AssetType type = AssetType::kUnknown;
  DatCheckStage stage = DatCheckStage::kRead;
  ErrorCode code = ErrorCode::kIo;
  // The byte offset the message names: within the record for decoder errors, the first byte
  // that differs for a round trip, the field holding the reference for a texture chain or a
  // palette, and the file offset of the block at fault for container errors. nullopt when the
  // message names none.
  std::optional<std::uint64_t> offset;
  std::uint32_t reference = 0;  // missing references: the record id that is not in the dat
  std::string message;
};

// The tally of one record type.
struct DatCheckTypeStats {
  AssetType type = AssetType::kUnknown;
  std::size_t count = 0;       // records of this type checked
  std::size_t decoded = 0;     // read and decoded (pixels and texture chain included)
  std::size_t round_trip = 0;  // encode(decode(x)) == x byte for byte
  std::size_t failed = 0;      // not read or not decoded (each is listed in failures)
  std::size_t missing = 0;     // decoded, but naming a record the dat does not hold
  std::uint64_t bytes = 0;     // record bytes read (inflated)
  double seconds = 0.0;        // time spent on these records, summed over the threads

  // Adds `o`'s counts, bytes and seconds (the type stays): per-thread tallies, or a total row.
  DatCheckTypeStats& operator+=(const DatCheckTypeStats& o) {
    count += o.count;
    decoded += o.decoded;
    round_trip += o.round_trip;
    failed += o.failed;
    missing += o.missing;
    bytes += o.bytes;
    seconds += o.seconds;
    return *this;
  }
};

struct DatCheckOptions {
  // Only records of this type (AssetType::kUnknown: the records of no supported type).
  std::optional<AssetType> type;
  unsigned jobs = 0;       // threads, the caller included; 0: every hardware thread
  bool fail_fast = false;  // stop at the first failure (records in flight still finish)
  // client_highres.dat: RenderSurfaces a SurfaceTexture names that `dat` does not hold are read
  // from here (as `aclight extract --highres` does). May be null.
  const DatFile* highres = nullptr;
  // Progress on the calling thread: at the start (0), a few times a second, and at the end.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

struct DatCheckReport {
  DatKind kind = DatKind::kPortal;
  std::size_t records = 0;  // in the dat's directory
  std::size_t checked = 0;  // records checked (all of --type's, fewer after a fail-fast stop)
  unsigned jobs = 1;
  double seconds = 0.0;  // wall time, the directory walk included
  bool stopped_early = false;
  // In AssetType order with kUnknown last: each type with at least one record, and the type
  // asked for even when the dat holds none.
  std::vector<DatCheckTypeStats> types;
  std::vector<DatCheckIssue> failures;     // by id
  std::vector<DatCheckIssue> round_trips;  // records that decode but re-encode differently, by id
  std::vector<DatCheckIssue> missing;      // references the dat does not hold, by id
  bool ok() const { return failures.empty(); }
};

// Checks every record of `dat`. The Error is the container's when the directory itself cannot be
// walked (a broken B-tree); problems with single records are in the report.
ACLIGHT_API Result<DatCheckReport> check_dat(const DatFile& dat,
                                             const DatCheckOptions& options = {});

// The number after the first "byte offset " in an error message (every aclight decoder and the
// container name their offsets that way, docs/architecture.md "Errors"); nullopt when there is
// none.
ACLIGHT_API std::optional<std::uint64_t> error_byte_offset(std::string_view message);

}  // namespace aclight
