// The colour-bias report of `aclight diff` (docs/diff.md): per-channel mean shift B − A in bytes,
// ΔE2000 mean / 95th percentile (nearest rank) / max, mean Lab shift, and the warmth verdict.
#include "aclight/image_diff.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace aclight {

std::string_view warmth_verdict_name(WarmthVerdict v) {
  switch (v) {
    case WarmthVerdict::kWarmer:
      return "warmer";
    case WarmthVerdict::kCooler:
      return "cooler";
    case WarmthVerdict::kNeutral:
      break;
  }
  return "neutral";
}

Result<ImageDiff> diff_images(const RgbaImage& a, const RgbaImage& b) {
  if (a.width != b.width || a.height != b.height) {
    return Error{ErrorCode::kBadValue, "images differ in size: " + std::to_string(a.width) + "x" +
                                           std::to_string(a.height) + " vs " +
                                           std::to_string(b.width) + "x" +
                                           std::to_string(b.height)};
  }
  const std::size_t n = static_cast<std::size_t>(a.width) * static_cast<std::size_t>(a.height);
  if (n == 0 || a.rgba.size() != n * 4 || b.rgba.size() != n * 4) {
    return Error{ErrorCode::kBadValue, "empty image or pixel buffer that does not match its size"};
  }
  ImageDiff d;
  d.width = a.width;
  d.height = a.height;
  d.pixels = n;
  // Integer sums are exact for any image kMaxPixels allows; divide once at the end.
  std::int64_t sum[3] = {0, 0, 0};
  double lab_sum[3] = {0, 0, 0};
  std::vector<double> de(n);
  double de_sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* pa = &a.rgba[i * 4];
    const std::uint8_t* pb = &b.rgba[i * 4];
    for (int c = 0; c < 3; ++c) sum[c] += int{pb[c]} - int{pa[c]};
    const Lab la = srgb8_to_lab(pa[0], pa[1], pa[2]);
    const Lab lb = srgb8_to_lab(pb[0], pb[1], pb[2]);
    lab_sum[0] += lb.l - la.l;
    lab_sum[1] += lb.a - la.a;
    lab_sum[2] += lb.b - la.b;
    de[i] = delta_e2000(la, lb);
    de_sum += de[i];
  }
  const double dn = static_cast<double>(n);
  for (int c = 0; c < 3; ++c) {
    d.mean_shift[c] = static_cast<double>(sum[c]) / dn;
    d.mean_delta_lab[c] = lab_sum[c] / dn;
  }
  d.delta_e_mean = de_sum / dn;
  // Nearest-rank percentile: the smallest value with at least 95 % of pixels at or below it,
  // rank ceil(0.95·n) (1-based); computed in integers so n = 20 gives rank 19 exactly.
  const std::size_t rank = (95 * n + 99) / 100;
  std::nth_element(de.begin(), de.begin() + static_cast<std::ptrdiff_t>(rank - 1), de.end());
  d.delta_e_p95 = de[rank - 1];
  d.delta_e_max = *std::max_element(de.begin() + static_cast<std::ptrdiff_t>(rank - 1), de.end());
  d.warmth = d.mean_shift[0] - d.mean_shift[2];
  if (d.warmth > kWarmthThreshold) {
    d.verdict = WarmthVerdict::kWarmer;
  } else if (d.warmth < -kWarmthThreshold) {
    d.verdict = WarmthVerdict::kCooler;
  }
  return d;
}

}  // namespace aclight
