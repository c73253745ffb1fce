// `aclight ls DAT [--json] [--type NAME]`: every record of a dat, in id order; --type keeps the
// records of one asset type (its name as `show` prints it, docs/assets.md), judged by the id range
// and the dat's kind. JSON: {"records": [{"id": 318767104, "size": N, "compressed": false, "date":
// D, "iteration": I, "version": V}, ...]}. Ids are JSON numbers (as the region JSON's "id",
// docs/dat.md "Region JSON").
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "aclight/asset_type.hpp"
#include "aclight/dat.hpp"
#include "aclight/record_id.hpp"
#include "command.hpp"

inline namespace ACLIGHT_FILE_LOCAL {

struct Args {
  std::string path;
  bool json = false;
  std::string type;
  bool type_given = false;
};

int run(const Args& a) {
  std::optional<aclight::AssetType> type;
  if (a.type_given) {
    type = aclight::asset_type_from_name(a.type);
    if (!type) {
      std::cerr << "aclight: ls: --type \"" << a.type
                << "\" is not a record type (gfxobj, setup, palette, surface_texture, "
                   "render_surface, surface, environment, gfxobj_degrade, region, landblock, "
                   "landblock_info, env_cell)\n";
      return 2;
    }
  }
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
  const aclight::DatKind kind = aclight::dat_kind_of_data_set(dat->header().data_set);
  for (const auto& e : *entries) {
    if (type && aclight::asset_type_of(e.id, kind) != *type) continue;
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
                                     CLI::Option* type =
                                         app.add_option("--type", a->type,
                                                        "only records of this type (e.g. gfxobj)");
                                     return aclight::cli::Runner{[a, type] {
                                       a->type_given = type->count() > 0;
                                       return run(*a);
                                     }};
                                   }};

}  // namespace ACLIGHT_FILE_LOCAL
