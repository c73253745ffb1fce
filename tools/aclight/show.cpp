// `aclight show DAT ID [--json]`: any supported record by id (docs/assets.md).
#include "show.hpp"

#include <iostream>
#include <map>
#include <memory>

#include "aclight/record_id.hpp"
#include "command.hpp"

namespace aclight::cli {

namespace {
std::map<AssetType, ShowHandler>& show_registry() {
  static std::map<AssetType, ShowHandler> registry;
  return registry;
}
}  // namespace

ShowRegistrar::ShowRegistrar(AssetType type, ShowHandler handler) {
  show_registry()[type] = std::move(handler);
}

const ShowHandler* find_show_handler(AssetType type) {
  auto it = show_registry().find(type);
  return it == show_registry().end() ? nullptr : &it->second;
}

nlohmann::ordered_json show_header(const ShowRequest& request) {
  nlohmann::ordered_json j;
  j["type"] = asset_type_name(request.type);
  j["id"] = format_record_id(request.id);
  return j;
}

}  // namespace aclight::cli

inline namespace ACLIGHT_FILE_LOCAL {

struct Args {
  std::string path, id;
  bool json = false;
};

int run(const Args& a) {
  auto id = aclight::parse_record_id(a.id);
  if (!id) {
    std::cerr << "aclight: show: ID \"" << a.id << "\" is not a 32-bit hex (0x...) or decimal id\n";
    return 2;
  }
  auto dat = aclight::DatFile::open(a.path);
  if (!dat) return aclight::cli::fail(dat.error());
  const aclight::DatKind kind = aclight::dat_kind_of_data_set(dat->header().data_set);
  const aclight::AssetType type = aclight::asset_type_of(*id, kind);
  const aclight::cli::ShowHandler* handler = aclight::cli::find_show_handler(type);
  if (!handler) {
    return aclight::cli::fail(a.path + ": record " + aclight::format_record_id(*id) + " is " +
                              (type == aclight::AssetType::kUnknown
                                   ? std::string("of no type aclight decodes")
                                   : std::string("a ") + aclight::asset_type_name(type) +
                                         ", which show does not print yet"));
  }
  auto bytes = dat->read(*id);
  if (!bytes) return aclight::cli::fail(bytes.error());
  return (*handler)(aclight::cli::ShowRequest{*dat, *id, type, *bytes, a.json});
}

aclight::cli::CommandRegistrar reg{
    "show", "decode one record of a dat and print it", [](CLI::App& app) {
      auto a = std::make_shared<Args>();
      app.add_option("DAT", a->path, "a .dat file (portal or cell)")->required();
      app.add_option("ID", a->id, "record id, 0x... hex or decimal")->required();
      app.add_flag("--json", a->json, "print one JSON object");
      return aclight::cli::Runner{[a] { return run(*a); }};
    }};

}  // namespace ACLIGHT_FILE_LOCAL
