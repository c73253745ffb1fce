// The synthetic whole-world cell dat (see aclight/synthetic.hpp).
#include "aclight/dat.hpp"
#include "aclight/synthetic.hpp"

namespace aclight {

Status write_synthetic_world(const std::string& path, const SyntheticWorldOptions& options) {
  DatWriterOptions wo;
  wo.block_size = options.block_size;
  wo.data_set = 2;  // cell (docs/dat.md "Header checks")
  wo.data_subset = 1;
  wo.engine_version = 22;
  DatWriter writer(wo);
  for (int x = 0; x < options.blocks_x; ++x) {
    for (int y = 0; y < options.blocks_y; ++y) {
      Landblock b = synthetic_landblock(x, y, options.seed);
      writer.add(b.id, encode_landblock(b), options.compress);
    }
  }
  return writer.write(path);
}

}  // namespace aclight
