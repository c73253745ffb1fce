// libFuzzer: arbitrary bytes as a dat file, through DatFile::open_memory (the same parser as
// DatFile::open, without the file system), then a tree walk, lookups and record reads.
#include <cassert>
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
      const aclight::Status read_status = dat->read_into(e, buf);
      // What find returns for a listed id is an entry with that id (a damaged tree may hold an
      // id twice, or in a node out of order where the binary search of DatFile::find cannot see
      // it: then find fails, as the retail lookup would), and reading it agrees with reading by
      // id.
      auto found = dat->find(e.id);
      if (!found.ok()) continue;
      assert(found->id == e.id);
      if (found->offset == e.offset && found->size == e.size && found->flags == e.flags) {
        auto by_id = dat->read(e.id);
        assert(by_id.ok() == read_status.ok());
        if (by_id.ok()) assert(*by_id == buf);
      }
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
