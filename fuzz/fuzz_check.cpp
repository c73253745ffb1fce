// libFuzzer: arbitrary bytes as a dat, through check_dat (docs/check.md) on one thread. The check
// must never crash, and its tallies must add up: every record of the directory is checked, each
// either decodes or fails (and is listed once), round trips and missing references only count
// decoded records.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "aclight/dat.hpp"
#include "aclight/dat_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto dat = aclight::DatFile::open_memory(std::vector<std::uint8_t>(data, data + size), "fuzz");
  if (!dat.ok()) return 0;
  aclight::DatCheckOptions options;
  options.jobs = 1;
  auto report = aclight::check_dat(*dat, options);
  if (!report.ok()) return 0;
  if (report->checked != report->records || report->stopped_early) std::abort();
  std::size_t count = 0, failed = 0, missing = 0;
  for (const aclight::DatCheckTypeStats& t : report->types) {
    if (t.decoded + t.failed != t.count) std::abort();
    if (t.round_trip > t.decoded || t.missing > t.decoded) std::abort();
    count += t.count;
    failed += t.failed;
    missing += t.missing;
  }
  if (count != report->checked) std::abort();
  if (failed != report->failures.size() || missing != report->missing.size()) std::abort();
  for (const aclight::DatCheckIssue& f : report->failures) {
    if (f.message.empty()) std::abort();
  }
  return 0;
}
