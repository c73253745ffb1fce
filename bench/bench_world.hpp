// The synthetic whole world the dat benchmarks read (bench_dat, bench_check): written once per
// run into the temp directory, plain or zlib-compressed, and shared by every benchmark of it.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

#include "aclight/synthetic.hpp"

namespace aclight::bench {

inline const std::string& synthetic_world_path(bool compressed) {
  static std::string paths[2];
  std::string& p = paths[compressed ? 1 : 0];
  if (p.empty()) {
    auto dir = std::filesystem::temp_directory_path() / "aclight-bench";
    std::filesystem::create_directories(dir);
    p = (dir / (compressed ? "world_z.dat" : "world.dat")).string();
    SyntheticWorldOptions o;
    o.compress = compressed;
    if (!write_synthetic_world(p, o).ok()) std::abort();
  }
  return p;
}

}  // namespace aclight::bench
