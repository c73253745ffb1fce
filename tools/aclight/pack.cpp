// `aclight pack -o OUT.dat [--compress] [--block-size N] [--data-set N] ID:FILE...`: a new dat
// holding each FILE's bytes as record ID (DatWriter: balanced B-tree, atomic write).
#include <iostream>
#include <memory>

#include "aclight/dat.hpp"
#include "aclight/file_io.hpp"
#include "aclight/record_id.hpp"
#include "command.hpp"

inline namespace ACLIGHT_FILE_LOCAL {

struct Args {
  std::string out;
  bool compress = false;
  int block_size = 1024;
  unsigned data_set = 1;
  std::vector<std::string> items;
};

int run(const Args& a) {
  aclight::DatWriterOptions o;
  o.block_size = a.block_size;
  o.data_set = a.data_set;
  if (a.block_size < aclight::kDatMinBlockSize || a.block_size > aclight::kDatMaxBlockSize) {
    std::cerr << "aclight: pack: --block-size " << a.block_size << " is outside ["
              << aclight::kDatMinBlockSize << ", " << aclight::kDatMaxBlockSize << "]\n";
    return 2;
  }
  aclight::DatWriter w(o);
  for (const auto& item : a.items) {
    auto colon = item.find(':');
    if (colon == std::string::npos) {
      std::cerr << "aclight: pack: \"" << item << "\" is not ID:FILE\n";
      return 2;
    }
    auto id = aclight::parse_record_id(item.substr(0, colon));
    if (!id) {
      std::cerr << "aclight: pack: \"" << item.substr(0, colon)
                << "\" is not a 32-bit hex (0x...) or decimal id\n";
      return 2;
    }
    auto bytes = aclight::read_file(item.substr(colon + 1));
    if (!bytes) return aclight::cli::fail(bytes.error());
    w.add(*id, std::move(bytes).value(), a.compress);
  }
  aclight::Status s = w.write(a.out);
  if (!s) return aclight::cli::fail(s.error());
  std::cerr << "aclight: wrote " << w.size() << " records to " << a.out << "\n";
  return 0;
}

aclight::cli::CommandRegistrar reg{
    "pack", "build a dat from ID:FILE pairs", [](CLI::App& app) {
      auto a = std::make_shared<Args>();
      app.add_option("-o,--output", a->out, "output .dat")->required();
      app.add_flag("--compress", a->compress, "store records zlib-compressed");
      app.add_option("--block-size", a->block_size, "block size (1024 portal, 256 cell)");
      app.add_option("--data-set", a->data_set, "header data set: 1 portal, 2 cell, 3 local");
      app.add_option("ITEMS", a->items, "ID:FILE, ID in 0x... hex or decimal")->required();
      return aclight::cli::Runner{[a] { return run(*a); }};
    }};

}  // namespace ACLIGHT_FILE_LOCAL
