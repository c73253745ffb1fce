// check_dat (docs/check.md): the directory walk, then every record read and checked on the
// process-wide pool (parallel_chunks, docs/architecture.md "Threads"), each in isolation, the
// tallies merged per chunk.
#include "aclight/dat_check.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <exception>
#include <iterator>
#include <mutex>
#include <string>
#include <vector>

#include "aclight/record_id.hpp"
#include "check/record_check.hpp"
#include "common/parallel.hpp"

namespace aclight {

namespace {

using Clock = std::chrono::steady_clock;

// AssetType values run from kUnknown (0) to kEnvCell; the report lists kUnknown last.
constexpr std::size_t kTypeCount = static_cast<std::size_t>(AssetType::kEnvCell) + 1;
// Records per task: small, because one texture can cost as much as a thousand landblocks.
constexpr std::size_t kChunk = 16;

struct Tally {
  std::array<DatCheckTypeStats, kTypeCount> types{};
  std::vector<DatCheckIssue> failures, round_trips, missing;
};

// Reads a record a Surface or RenderSurface names: from the dat, or a RenderSurface the dat does
// not hold from the high-res dat (texture_reader of `aclight extract`).
RecordReader reference_reader(const DatFile& dat, const DatFile* highres, DatKind kind) {
  return [&dat, highres, kind](std::uint32_t id) -> Result<std::vector<std::uint8_t>> {
    auto bytes = dat.read(id);
    if (!bytes && highres && bytes.error().code == ErrorCode::kNotFound &&
        asset_type_of(id, kind) == AssetType::kRenderSurface) {
      return highres->read(id);
    }
    return bytes;
  };
}

void check_one(const DatFile& dat, const DatEntry& entry, AssetType type, const RecordReader& read,
               std::vector<std::uint8_t>& buf, Tally& tally) {
  const Clock::time_point start = Clock::now();
  DatCheckTypeStats& stats = tally.types[static_cast<std::size_t>(type)];
  ++stats.count;
  check::RecordOutcome outcome;
  const Status s = dat.read_into(entry, buf);
  if (!s) {
    outcome.failure = check::make_issue(entry.id, type, DatCheckStage::kRead, s.error());
  } else {
    stats.bytes += buf.size();
    try {
      outcome = check::check_record(entry.id, type, buf, read);
    } catch (const std::exception& e) {
      // A decoder that throws (std::bad_alloc, a bug) fails this record, not the walk.
      outcome = {};
      outcome.failure = check::make_issue(
          entry.id, type, DatCheckStage::kInternal,
          Error{ErrorCode::kUnsupported, std::string(asset_type_name(type)) + " record " +
                                             format_record_id(entry.id) +
                                             ": the check threw: " + e.what()});
    }
  }
  if (outcome.decoded) ++stats.decoded;
  if (outcome.round_trip) ++stats.round_trip;
  if (outcome.failure) {
    ++stats.failed;
    tally.failures.push_back(std::move(*outcome.failure));
  }
  if (outcome.mismatch) tally.round_trips.push_back(std::move(*outcome.mismatch));
  if (outcome.missing) {
    ++stats.missing;
    tally.missing.push_back(std::move(*outcome.missing));
  }
  stats.seconds += std::chrono::duration<double>(Clock::now() - start).count();
}

void merge(Tally& into, Tally&& from) {
  for (std::size_t t = 0; t < kTypeCount; ++t) into.types[t] += from.types[t];
  auto append = [](std::vector<DatCheckIssue>& to, std::vector<DatCheckIssue>& v) {
    to.insert(to.end(), std::make_move_iterator(v.begin()), std::make_move_iterator(v.end()));
  };
  append(into.failures, from.failures);
  append(into.round_trips, from.round_trips);
  append(into.missing, from.missing);
}

void sort_by_id(std::vector<DatCheckIssue>& v) {
  std::sort(v.begin(), v.end(),
            [](const DatCheckIssue& a, const DatCheckIssue& b) { return a.id < b.id; });
}

}  // namespace

Result<DatCheckReport> check_dat(const DatFile& dat, const DatCheckOptions& options) {
  const Clock::time_point start = Clock::now();
  DatCheckReport report;
  report.kind = dat_kind_of_data_set(dat.header().data_set);
  report.jobs = detail::resolve_threads(options.jobs);
  ACLIGHT_TRY_ASSIGN(const std::vector<DatEntry> entries, dat.entries());
  report.records = entries.size();

  std::vector<const DatEntry*> work;
  std::vector<AssetType> types;
  work.reserve(entries.size());
  types.reserve(entries.size());
  for (const DatEntry& e : entries) {
    const AssetType t = asset_type_of(e.id, report.kind);
    if (options.type && t != *options.type) continue;
    work.push_back(&e);
    types.push_back(t);
  }

  const RecordReader read = reference_reader(dat, options.highres, report.kind);
  Tally total;
  std::mutex mutex;
  std::atomic<bool> stop{false};
  detail::parallel_chunks(
      work.size(), report.jobs, kChunk,
      [&](std::size_t begin, std::size_t end) {
        Tally local;
        std::vector<std::uint8_t> buf;
        for (std::size_t i = begin; i < end; ++i) {
          if (options.fail_fast && stop.load(std::memory_order_relaxed)) break;
          check_one(dat, *work[i], types[i], read, buf, local);
          if (options.fail_fast && !local.failures.empty()) {
            stop.store(true, std::memory_order_relaxed);
          }
        }
        const std::lock_guard<std::mutex> lock(mutex);
        merge(total, std::move(local));
      },
      [&](std::size_t done) {
        if (options.progress) options.progress(done, work.size());
      });

  constexpr auto kUnknown = static_cast<std::size_t>(AssetType::kUnknown);
  auto add_type = [&](std::size_t t) {
    const bool asked = options.type && static_cast<std::size_t>(*options.type) == t;
    if (total.types[t].count == 0 && !asked) return;
    total.types[t].type = static_cast<AssetType>(t);
    report.types.push_back(total.types[t]);
    report.checked += total.types[t].count;
  };
  for (std::size_t t = kUnknown + 1; t < kTypeCount; ++t) add_type(t);
  add_type(kUnknown);
  report.stopped_early = report.checked < work.size();
  report.failures = std::move(total.failures);
  report.round_trips = std::move(total.round_trips);
  report.missing = std::move(total.missing);
  sort_by_id(report.failures);
  sort_by_id(report.round_trips);
  sort_by_id(report.missing);
  report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return report;
}

}  // namespace aclight
