// `aclight extract DAT ID -o FILE [--stored]`: one record's bytes (inflated unless --stored).
#include <iostream>
#include <memory>

#include "aclight/dat.hpp"
#include "aclight/file_io.hpp"
#include "aclight/record_id.hpp"
#include "command.hpp"

inline namespace ACLIGHT_FILE_LOCAL {

struct Args {
  std::string path, id, out;
  bool stored = false;
};

int run(const Args& a) {
  auto id = aclight::parse_record_id(a.id);
  if (!id) {
    std::cerr << "aclight: extract: ID \"" << a.id
              << "\" is not a 32-bit hex (0x...) or decimal id\n";
    return 2;
  }
  auto dat = aclight::DatFile::open(a.path);
  if (!dat) return aclight::cli::fail(dat.error());
  auto entry = dat->find(*id);
  if (!entry) return aclight::cli::fail(entry.error());
  auto bytes = a.stored ? dat->read_stored(*entry) : dat->read(*entry);
  if (!bytes) return aclight::cli::fail(bytes.error());
  aclight::Status s = aclight::write_file_atomic(a.out, *bytes);
  if (!s) return aclight::cli::fail(s.error());
  std::cerr << "aclight: wrote " << bytes->size() << " bytes of record "
            << aclight::format_record_id(*id) << " to " << a.out << "\n";
  return 0;
}

aclight::cli::CommandRegistrar reg{
    "extract", "write one record's bytes (inflated) to a file", [](CLI::App& app) {
      auto a = std::make_shared<Args>();
      app.add_option("DAT", a->path, "a .dat file")->required();
      app.add_option("ID", a->id, "record id, 0x... hex or decimal")->required();
      app.add_option("-o,--output", a->out, "output file")->required();
      app.add_flag("--stored", a->stored, "write the stored bytes, not inflated");
      return aclight::cli::Runner{[a] { return run(*a); }};
    }};

}  // namespace ACLIGHT_FILE_LOCAL
