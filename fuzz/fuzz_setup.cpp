// libFuzzer: arbitrary bytes as a Setup record, under both animation-hook rules. What decodes
// re-encodes exactly under the same rule, and its parts and lights place without trouble.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "aclight/setup.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::uint8_t> input(data, data + size);
  for (auto rule : {aclight::AnimHookRule::kDatReaderWriter, aclight::AnimHookRule::kRetail}) {
    const aclight::SetupCodecOptions options{rule};
    auto s = aclight::decode_setup(input, options);
    if (!s.ok()) continue;
    if (aclight::encode_setup(*s, options) != input) std::abort();
    const auto parts = aclight::place_parts(*s, aclight::Frame{}, aclight::Vec3{2, 2, 2});
    if (parts.size() != s->parts.size()) std::abort();
    for (const aclight::LightInfo& l : s->lights) {
      (void)aclight::light_type(l);
      (void)aclight::light_world_frame(l, aclight::Frame{});
    }
  }
  return 0;
}
