// A C++ client of the installed aclight: region, sky, lighting and the image-diff colour maths.
#include <aclight/image_diff.hpp>
#include <aclight/lighting.hpp>
#include <aclight/load_region.hpp>
#include <aclight/region.hpp>
#include <aclight/sky.hpp>
#include <cstdio>

int main() {
  auto region = aclight::load_region("builtin");
  if (!region) {
    std::fprintf(stderr, "%s\n", region.error().message.c_str());
    return 1;
  }
  aclight::Moment moment;
  moment.t = 0.5f;
  moment.group = 0;
  auto snap = aclight::snapshot_at(*region, moment);
  if (!snap) {
    std::fprintf(stderr, "%s\n", snap.error().message.c_str());
    return 1;
  }
  const auto frame = aclight::make_frame_lighting(
      snap->lighting(), aclight::LightingModel::preset(aclight::LightingModelKind::kRetailTerrain));
  const aclight::Rgb c = aclight::light_vertex(frame, aclight::Vec3{0.0f, 0.0f, 1.0f});
  // Sharma, Wu & Dalal 2005, Table 1 pair 1: ΔE2000 = 2.0425.
  const double de = aclight::delta_e2000({50.0, 2.6772, -79.7751}, {50.0, 0.0, -82.7485});
  if (!(c.r > 0.5f && c.r <= 1.0f) || de < 2.04245 || de > 2.04255) {
    std::fprintf(stderr, "unexpected: rgb %f %f %f, dE %f\n", c.r, c.g, c.b, de);
    return 1;
  }
  std::printf("%s noon rgb %.4f %.4f %.4f\n", snap->day_group_name.c_str(), c.r, c.g, c.b);
  return 0;
}
