// `aclight check DAT [--type NAME] [--jobs N] [--json] [--fail-fast] [--highres DAT]`: reads and
// decodes every record of a dat (check_dat, docs/check.md) and prints a table per record type,
// then the first failures with id, byte offset and message. Exit 0 when every record checked
// decodes, 1 when any fails (the table is still printed) or the directory cannot be walked,
// 2 for bad usage. A progress bar goes to stderr when stderr is a terminal.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "aclight/asset_type.hpp"
#include "aclight/dat.hpp"
#include "aclight/dat_check.hpp"
#include "aclight/record_id.hpp"
#include "command.hpp"

inline namespace ACLIGHT_FILE_LOCAL {

struct Args {
  std::string path;
  std::string type;
  std::string highres;
  unsigned jobs = 0;
  bool json = false;
  bool fail_fast = false;
};

constexpr std::size_t kListed = 20;  // issues the table lists per kind (--json lists them all)

// One line redrawn in place on stderr: count, rate, ETA; erased when the check ends.
class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : enabled_(enabled) {}
  void update(std::size_t done, std::size_t total) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (done == 0) start_ = now;
    if (done >= total) {
      std::fputs("\r\x1b[K", stderr);
      std::fflush(stderr);
      return;
    }
    const double s = std::chrono::duration<double>(now - start_).count();
    const double rate = s > 0.0 ? static_cast<double>(done) / s : 0.0;
    const double eta = rate > 0.0 ? static_cast<double>(total - done) / rate : 0.0;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(kWidth * static_cast<double>(done) / total);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    std::fprintf(stderr, "\r\x1b[Kcheck [%s] %zu/%zu records  %.0f records/s  ETA %.1f s",
                 bar.c_str(), done, total, rate, eta);
    std::fflush(stderr);
  }

 private:
  bool enabled_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

const char* kind_name(aclight::DatKind kind) {
  return kind == aclight::DatKind::kCell ? "cell" : "portal";
}

nlohmann::json issue_json(const aclight::DatCheckIssue& i, bool reference) {
  nlohmann::json j = {{"id", aclight::format_record_id(i.id)},
                      {"type", aclight::asset_type_name(i.type)},
                      {"offset", nullptr},
                      {"message", i.message},
                      {"stage", aclight::dat_check_stage_name(i.stage)},
                      {"code", aclight::error_code_name(i.code)}};
  if (i.offset) j["offset"] = *i.offset;
  if (reference) j["reference"] = aclight::format_record_id(i.reference);
  return j;
}

nlohmann::json issues_json(const std::vector<aclight::DatCheckIssue>& v, bool reference = false) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& i : v) a.push_back(issue_json(i, reference));
  return a;
}

void print_json(const std::string& path, const aclight::DatCheckReport& r) {
  nlohmann::json types = nlohmann::json::array();
  for (const auto& t : r.types) {
    types.push_back({{"type", aclight::asset_type_name(t.type)},
                     {"count", t.count},
                     {"decoded", t.decoded},
                     {"round_trip", t.round_trip},
                     {"failed", t.failed},
                     {"missing", t.missing},
                     {"bytes", t.bytes},
                     {"seconds", t.seconds}});
  }
  const nlohmann::json j = {{"aclight", ACLIGHT_VERSION_STRING},
                            {"dat", path},
                            {"kind", kind_name(r.kind)},
                            {"records", r.records},
                            {"checked", r.checked},
                            {"jobs", r.jobs},
                            {"seconds", r.seconds},
                            {"stopped_early", r.stopped_early},
                            {"ok", r.ok()},
                            {"types", types},
                            {"failures", issues_json(r.failures)},
                            {"round_trips", issues_json(r.round_trips)},
                            {"missing", issues_json(r.missing, true)}};
  std::cout << j.dump(2) << "\n";
}

void print_issues(const char* title, const std::vector<aclight::DatCheckIssue>& v) {
  if (v.empty()) return;
  std::printf("\n%s (%s%zu):\n", title, v.size() > kListed ? "the first 20 of " : "", v.size());
  for (std::size_t k = 0; k < v.size() && k < kListed; ++k) {
    const auto& i = v[k];
    const std::string offset = i.offset ? std::to_string(*i.offset) : std::string("-");
    std::printf("  %s  %-15s %-10s offset %-8s %s\n", aclight::format_record_id(i.id).c_str(),
                aclight::asset_type_name(i.type), aclight::dat_check_stage_name(i.stage),
                offset.c_str(), i.message.c_str());
  }
}

void print_table(const std::string& path, const aclight::DatCheckReport& r, bool highres) {
  std::printf("%s: %s dat, %zu records (aclight %s)\n\n", path.c_str(), kind_name(r.kind),
              r.records, ACLIGHT_VERSION_STRING);
  std::printf("%-16s %9s %9s %10s %7s %8s %13s %9s\n", "type", "count", "decoded", "round_trip",
              "failed", "missing", "bytes", "seconds");
  aclight::DatCheckTypeStats sum;
  for (const auto& t : r.types) {
    std::printf("%-16s %9zu %9zu %10zu %7zu %8zu %13llu %9.3f\n", aclight::asset_type_name(t.type),
                t.count, t.decoded, t.round_trip, t.failed, t.missing,
                static_cast<unsigned long long>(t.bytes), t.seconds);
    sum += t;
  }
  std::printf("%-16s %9zu %9zu %10zu %7zu %8zu %13llu %9.3f\n", "total", sum.count, sum.decoded,
              sum.round_trip, sum.failed, sum.missing, static_cast<unsigned long long>(sum.bytes),
              sum.seconds);
  const double rate = r.seconds > 0.0 ? static_cast<double>(r.checked) / r.seconds : 0.0;
  std::printf(
      "\nchecked %zu records in %.3f s on %u threads (%.0f records/s): %s\n", r.checked, r.seconds,
      r.jobs, rate,
      r.ok() ? "every record decodes" : (std::to_string(r.failures.size()) + " failed").c_str());
  if (r.stopped_early) {
    std::printf("stopped at the first failure (--fail-fast): the other records were not checked\n");
  }
  print_issues("failures", r.failures);
  print_issues("decoded, but re-encoding differs", r.round_trips);
  print_issues("references this dat does not hold", r.missing);
  if (!r.missing.empty() && !highres && r.kind == aclight::DatKind::kPortal) {
    std::printf("(render surfaces may live in client_highres.dat: give --highres FILE)\n");
  }
}

int run(const Args& a, bool type_given) {
  std::optional<aclight::AssetType> type;
  if (type_given) {
    type = a.type == "unknown" ? std::optional(aclight::AssetType::kUnknown)
                               : aclight::asset_type_from_name(a.type);
    if (!type) {
      std::cerr << "aclight: check: --type \"" << a.type
                << "\" is not a record type (gfxobj, setup, palette, surface_texture, "
                   "render_surface, surface, environment, gfxobj_degrade, region, landblock, "
                   "landblock_info, env_cell, unknown)\n";
      return 2;
    }
  }
  auto dat = aclight::DatFile::open(a.path);
  if (!dat) return aclight::cli::fail(dat.error());
  std::optional<aclight::DatFile> highres;
  if (!a.highres.empty()) {
    auto h = aclight::DatFile::open(a.highres);
    if (!h) return aclight::cli::fail(h.error());
    highres = std::move(*h);
  }
  ProgressBar bar(isatty(STDERR_FILENO) != 0);
  aclight::DatCheckOptions options;
  options.type = type;
  options.jobs = a.jobs;
  options.fail_fast = a.fail_fast;
  options.highres = highres ? &*highres : nullptr;
  options.progress = [&bar](std::size_t done, std::size_t total) { bar.update(done, total); };
  auto report = aclight::check_dat(*dat, options);
  if (!report) {
    return aclight::cli::fail(report.error().message +
                              " (the directory cannot be walked, so no record was checked)");
  }
  if (a.json) {
    print_json(a.path, *report);
  } else {
    print_table(a.path, *report, highres.has_value());
  }
  if (std::fflush(stdout) != 0) return 1;
  return report->ok() ? 0 : 1;
}

aclight::cli::CommandRegistrar reg{
    "check", "decode every record of a dat and report what aclight reads", [](CLI::App& app) {
      auto a = std::make_shared<Args>();
      app.add_option("DAT", a->path, "a .dat file (client_portal.dat, client_cell_1.dat, ...)")
          ->required();
      CLI::Option* type = app.add_option(
          "--type", a->type, "only records of this type (e.g. gfxobj; unknown: of no known type)");
      app.add_option("--jobs", a->jobs, "threads (default: every hardware thread)")
          ->check(CLI::Range(1u, 256u));
      app.add_flag("--json", a->json, "print one JSON object");
      app.add_flag("--fail-fast", a->fail_fast, "stop at the first record that fails");
      app.add_option("--highres", a->highres,
                     "client_highres.dat: where render surfaces missing from DAT are looked up");
      return aclight::cli::Runner{[a, type] { return run(*a, type->count() > 0); }};
    }};

}  // namespace ACLIGHT_FILE_LOCAL
