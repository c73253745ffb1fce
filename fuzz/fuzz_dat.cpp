// libFuzzer: arbitrary bytes as a dat file, through DatFile::open_memory (the same parser as
// DatFile::open, without the file system), then a tree walk, lookups and record reads.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "aclight/dat.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto dat = aclight::DatFile::open_memory(std::vector<std::uint8_t>(data, data + size), "fuzz");
  if (!dat.ok()) return 0;
  (void)dat->tree_stats();
  auto entries = dat->entries();
  std::vector<std::uint8_t> buf;
  if (entries.ok()) {
    std::size_t n = 0;
    for (const auto& e : *entries) {
      if (++n > 64) break;
      (void)dat->read_into(e, buf);
      auto found = dat->find(e.id);
      if (!found.ok()) continue;
    }
  }
  // Lookups of ids taken from the input itself.
  for (std::size_t i = 0; i + 4 <= size && i < 64; i += 4) {
    std::uint32_t id = data[i] | (data[i + 1] << 8) | (data[i + 2] << 16) |
                       (static_cast<std::uint32_t>(data[i + 3]) << 24);
    (void)dat->read(id);
  }
  return 0;
}
