// `aclight synth world -o FILE [--blocks N] [--compress] [--seed S]`: the synthetic whole-world
// cell dat (N x N landblocks, default 255 = 65,025).
// `aclight synth region -o FILE [--groups N] [--seed S] [--encode]`: a synthetic region as JSON
// (or, with --encode, as the binary Region record). Nothing here is retail data (docs/dat.md).
// `aclight synth assets -o DIR [--compress]`: DIR/client_portal.dat and DIR/client_cell_1.dat
// with at least one record of every asset type; the sky objects are those of the builtin region
// (docs/assets.md "Synthetic assets").
#include <iostream>
#include <memory>

#include "aclight/dat.hpp"
#include "aclight/file_io.hpp"
#include "aclight/json.hpp"
#include "aclight/load_region.hpp"
#include "aclight/synthetic.hpp"
#include "aclight/synthetic_assets.hpp"
#include "command.hpp"

inline namespace ACLIGHT_FILE_LOCAL {

struct Args {
  std::string kind, out;
  int blocks = 255;
  int groups = 20;
  unsigned seed = 1;
  bool compress = false;
  bool encode = false;
};

int run(const Args& a) {
  if (a.kind == "world") {
    if (a.blocks < 1 || a.blocks > 255) {
      std::cerr << "aclight: synth: --blocks must be in [1, 255]\n";
      return 2;
    }
    aclight::SyntheticWorldOptions o;
    o.blocks_x = o.blocks_y = a.blocks;
    o.seed = a.seed;
    o.compress = a.compress;
    aclight::Status s = aclight::write_synthetic_world(a.out, o);
    if (!s) return aclight::cli::fail(s.error());
    std::cerr << "aclight: wrote " << a.blocks * a.blocks << " landblocks to " << a.out << "\n";
    return 0;
  }
  if (a.kind == "region") {
    if (a.groups < 0 || a.groups > 100000) {
      std::cerr << "aclight: synth: --groups must be in [0, 100000]\n";
      return 2;
    }
    aclight::Region r = aclight::synthetic_region(a.groups, a.seed);
    std::vector<std::uint8_t> bytes;
    if (a.encode) {
      bytes = aclight::encode_region(r);
    } else {
      std::string text = aclight::region_to_json(r) + "\n";
      bytes.assign(text.begin(), text.end());
    }
    aclight::Status s = aclight::write_file_atomic(a.out, bytes);
    if (!s) return aclight::cli::fail(s.error());
    return 0;
  }
  if (a.kind == "assets") {
    aclight::SyntheticAssetsOptions o;
    o.compress = a.compress;
    aclight::Status s = aclight::write_synthetic_assets(a.out, aclight::builtin_region(), o);
    if (!s) return aclight::cli::fail(s.error());
    std::cerr << "aclight: wrote " << a.out << "/client_portal.dat and " << a.out
              << "/client_cell_1.dat\n";
    return 0;
  }
  std::cerr << "aclight: synth: KIND must be world, region or assets\n";
  return 2;
}

aclight::cli::CommandRegistrar reg{
    "synth",
    "write synthetic test data: a whole-world cell dat, a region, or portal and cell assets",
    [](CLI::App& app) {
      auto a = std::make_shared<Args>();
      app.add_option("KIND", a->kind, "world, region or assets")->required();
      app.add_option("-o,--output", a->out, "output file (assets: a directory)")->required();
      app.add_option("--blocks", a->blocks, "world: blocks per side (default 255)");
      app.add_option("--groups", a->groups, "region: day groups (default 20)");
      app.add_option("--seed", a->seed, "generator seed (default 1)");
      app.add_flag("--compress", a->compress, "world, assets: zlib-compress the records");
      app.add_flag("--encode", a->encode, "region: write the binary record, not JSON");
      return aclight::cli::Runner{[a] { return run(*a); }};
    }};

}  // namespace ACLIGHT_FILE_LOCAL
