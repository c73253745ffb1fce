// libFuzzer: arbitrary bytes as a GfxObj record. A record that decodes re-encodes to exactly the
// same bytes (the decoder accepts only the canonical form, docs/assets.md), and its drawing
// polygons triangulate without reading out of bounds.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "aclight/gfxobj.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto g = aclight::decode_gfxobj({data, size});
  if (!g.ok()) return 0;
  if (aclight::encode_gfxobj(*g) != std::vector<std::uint8_t>(data, data + size)) std::abort();
  const aclight::TriangleMesh mesh = aclight::triangulate(*g);
  for (const auto& s : mesh.subsets)
    if (s.positions.size() != s.uvs.size() || s.positions.size() % 3 != 0) std::abort();
  for (const aclight::Polygon& p : g->polygons) (void)aclight::polygon_plane(g->vertices, p);
  return 0;
}
