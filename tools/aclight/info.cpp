// `aclight info DAT [--json]`: the container header, record counts and tree shape.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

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
  auto stats = dat->tree_stats();
  if (!stats) return aclight::cli::fail(stats.error());
  std::size_t compressed = 0;
  std::uint64_t stored = 0;
  for (const auto& e : *entries) {
    compressed += e.compressed() ? 1 : 0;
    stored += e.size;
  }
  const auto& h = dat->header();
  if (a.json) {
    nlohmann::ordered_json j;
    j["path"] = a.path;
    j["layout"] = h.pre_tod ? "pre_tod" : "tod";
    j["block_size"] = h.block_size;
    j["file_size"] = h.file_size;
    j["data_set"] = h.data_set;
    j["data_subset"] = h.data_subset;
    j["root"] = h.root;
    j["first_free"] = h.first_free;
    j["last_free"] = h.last_free;
    j["free_count"] = h.free_count;
    j["engine_version"] = h.engine_version;
    j["game_version"] = h.game_version;
    j["minor_version"] = h.minor_version;
    j["iteration"] = h.iteration;
    j["records"] = entries->size();
    j["compressed"] = compressed;
    j["stored_bytes"] = stored;
    j["tree_depth"] = stats->depth;
    j["tree_nodes"] = stats->nodes;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  const char* set = h.data_set == 1   ? "portal"
                    : h.data_set == 2 ? "cell"
                    : h.data_set == 3 ? "local"
                                      : "?";
  std::cout << a.path << "\n"
            << "  layout          "
            << (h.pre_tod ? "pre-ToD (header at 0x12C)" : "ToD (header at 0x140)") << "\n"
            << "  block size      " << h.block_size << "\n"
            << "  file size       " << h.file_size << "\n"
            << "  data set        " << h.data_set << " (" << set << "), subset " << h.data_subset
            << "\n"
            << "  versions        engine " << h.engine_version << ", game " << h.game_version
            << ", minor " << h.minor_version << "\n"
            << "  free blocks     " << h.free_count << "\n"
            << "  root node       " << aclight::format_record_id(static_cast<std::uint32_t>(h.root))
            << "\n"
            << "  records         " << entries->size() << " (" << compressed << " compressed, "
            << stored << " bytes stored)\n"
            << "  tree            depth " << stats->depth << ", " << stats->nodes << " nodes\n";
  return 0;
}

aclight::cli::CommandRegistrar reg{"info", "dat container header, record counts, tree depth",
                                   [](CLI::App& app) {
                                     auto a = std::make_shared<Args>();
                                     app.add_option("DAT", a->path, "a .dat file")->required();
                                     app.add_flag("--json", a->json, "print one JSON object");
                                     return aclight::cli::Runner{[a] { return run(*a); }};
                                   }};

}  // namespace ACLIGHT_FILE_LOCAL
