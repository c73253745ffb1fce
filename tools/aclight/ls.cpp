// `aclight ls DAT [--json]`: every record of a dat, in id order.
// JSON: {"records": [{"id": 318767104, "size": N, "compressed": false, "date": D,
// "iteration": I, "version": V}, ...]}. Ids are JSON numbers (as DESIGN.md's region "id").
#include <cstdio>
#include <iostream>
#include <memory>

#include "aclight/dat.hpp"
#include "aclight/record_id.hpp"
#include "command.hpp"

inline namespace ACLIGHT_FILE_LOCAL {

struct Args {
  std::string path;
  bool json = false;
};

int run(const Args& a) {
  auto dat = aclight::DatFile::open(a.path);
  if (!dat) return aclight::cli::fail(dat.error());
  auto entries = dat->entries();
  if (!entries) return aclight::cli::fail(entries.error());
  // Written by hand: a cell dat has ~800,000 records.
  std::string out;
  out.reserve(entries->size() * 96 + 32);
  char line[160];
  if (a.json) out += "{\"records\": [";
  bool first = true;
  for (const auto& e : *entries) {
    if (a.json) {
      std::snprintf(line, sizeof line,
                    "%s\n  {\"id\": %u, \"size\": %u, \"compressed\": %s, \"date\": %d, "
                    "\"iteration\": %d, \"version\": %u}",
                    first ? "" : ",", e.id, e.size, e.compressed() ? "true" : "false", e.date,
                    e.iteration, static_cast<unsigned>(e.version()));
    } else {
      std::snprintf(line, sizeof line, "%s %10u %s date %d iteration %d\n",
                    aclight::format_record_id(e.id).c_str(), e.size, e.compressed() ? "z" : "-",
                    e.date, e.iteration);
    }
    out += line;
    first = false;
  }
  if (a.json) out += first ? "]}\n" : "\n]}\n";
  std::fwrite(out.data(), 1, out.size(), stdout);
  return std::fflush(stdout) == 0 ? 0 : 1;
}

aclight::cli::CommandRegistrar reg{"ls", "list the records of a dat", [](CLI::App& app) {
                                     auto a = std::make_shared<Args>();
                                     app.add_option("DAT", a->path, "a .dat file")->required();
                                     app.add_flag("--json", a->json, "print one JSON object");
                                     return aclight::cli::Runner{[a] { return run(*a); }};
                                   }};

}  // namespace ACLIGHT_FILE_LOCAL
