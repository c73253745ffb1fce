// The colour-bias report of `aclight diff` (docs/diff.md): per-channel mean shift B − A in bytes,
// ΔE2000 mean / 95th percentile (nearest rank) / max, mean Lab shift, the warmth and lightness
// verdicts, over the pixels an optional mask includes; and the per-pixel ΔE2000 heat map.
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

std::string_view brightness_verdict_name(BrightnessVerdict v) {
  switch (v) {
    case BrightnessVerdict::kLighter:
      return "lighter";
    case BrightnessVerdict::kDarker:
      return "darker";
    case BrightnessVerdict::kSame:
      break;
  }
  return "same";
}

namespace {

std::string size_text(const RgbaImage& img) {
  return std::to_string(img.width) + "x" + std::to_string(img.height);
}

// The checks diff_images and delta_e_heatmap share: equal sizes, buffers that match them, and a
// mask of the same size that includes at least one pixel. Returns the pixel count.
Result<std::size_t> check_inputs(const RgbaImage& a, const RgbaImage& b, const RgbaImage* mask) {
  if (a.width != b.width || a.height != b.height) {
    return Error{ErrorCode::kBadValue,
                 "images differ in size: " + size_text(a) + " vs " + size_text(b)};
  }
  const std::size_t n = static_cast<std::size_t>(a.width) * static_cast<std::size_t>(a.height);
  if (a.width <= 0 || a.height <= 0 || a.rgba.size() != n * 4 || b.rgba.size() != n * 4) {
    return Error{ErrorCode::kBadValue, "empty image or pixel buffer that does not match its size"};
  }
  if (mask) {
    if (mask->width != a.width || mask->height != a.height || mask->rgba.size() != n * 4) {
      return Error{ErrorCode::kBadValue,
                   "mask is " + size_text(*mask) + ", the images " + size_text(a)};
    }
    bool any = false;
    for (std::size_t i = 0; i < n && !any; ++i) any = mask_includes(&mask->rgba[i * 4]);
    if (!any) {
      return Error{ErrorCode::kBadValue,
                   "mask excludes every pixel (all black or transparent): nothing to compare"};
    }
  }
  return n;
}

}  // namespace

Result<ImageDiff> diff_images(const RgbaImage& a, const RgbaImage& b, const RgbaImage* mask) {
  ACLIGHT_TRY_ASSIGN(const std::size_t n, check_inputs(a, b, mask));
  ImageDiff d;
  d.width = a.width;
  d.height = a.height;
  // Integer sums are exact for any image kMaxPngPixels allows; divide once at the end.
  std::int64_t sum[3] = {0, 0, 0};
  double lab_sum[3] = {0, 0, 0};
  std::vector<double> de;
  de.reserve(n);
  double de_sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (mask && !mask_includes(&mask->rgba[i * 4])) continue;
    const std::uint8_t* pa = &a.rgba[i * 4];
    const std::uint8_t* pb = &b.rgba[i * 4];
    for (int c = 0; c < 3; ++c) sum[c] += int{pb[c]} - int{pa[c]};
    const Lab la = srgb8_to_lab(pa[0], pa[1], pa[2]);
    const Lab lb = srgb8_to_lab(pb[0], pb[1], pb[2]);
    lab_sum[0] += lb.l - la.l;
    lab_sum[1] += lb.a - la.a;
    lab_sum[2] += lb.b - la.b;
    de.push_back(delta_e2000(la, lb));
    de_sum += de.back();
  }
  const std::size_t m = de.size();  // >= 1: check_inputs refuses a mask that excludes all
  d.pixels = m;
  d.masked = n - m;
  const double dm = static_cast<double>(m);
  for (int c = 0; c < 3; ++c) {
    d.mean_shift[c] = static_cast<double>(sum[c]) / dm;
    d.mean_delta_lab[c] = lab_sum[c] / dm;
  }
  d.delta_e_mean = de_sum / dm;
  // Nearest-rank percentile: the smallest value with at least 95 % of pixels at or below it,
  // rank ceil(0.95·m) (1-based); computed in integers so m = 20 gives rank 19 exactly.
  const std::size_t rank = (95 * m + 99) / 100;
  std::nth_element(de.begin(), de.begin() + static_cast<std::ptrdiff_t>(rank - 1), de.end());
  d.delta_e_p95 = de[rank - 1];
  d.delta_e_max = *std::max_element(de.begin() + static_cast<std::ptrdiff_t>(rank - 1), de.end());
  d.warmth = d.mean_shift[0] - d.mean_shift[2];
  if (d.warmth > kWarmthThreshold) {
    d.verdict = WarmthVerdict::kWarmer;
  } else if (d.warmth < -kWarmthThreshold) {
    d.verdict = WarmthVerdict::kCooler;
  }
  if (d.mean_delta_lab[0] >= kLightnessThreshold) {
    d.brightness = BrightnessVerdict::kLighter;
  } else if (d.mean_delta_lab[0] <= -kLightnessThreshold) {
    d.brightness = BrightnessVerdict::kDarker;
  }
  return d;
}

std::array<std::uint8_t, 4> heatmap_colour(double delta_e) {
  if (!(delta_e < kHeatmapMaxDeltaE)) return {255, 0, 0, 255};  // NaN too: flagged, not hidden
  const double v = std::round(255.0 * std::max(delta_e, 0.0) / kHeatmapMaxDeltaE);
  const auto g = static_cast<std::uint8_t>(v);
  return {g, g, g, 255};
}

Result<RgbaImage> delta_e_heatmap(const RgbaImage& a, const RgbaImage& b, const RgbaImage* mask) {
  ACLIGHT_TRY_ASSIGN(const std::size_t n, check_inputs(a, b, mask));
  RgbaImage out{a.width, a.height, std::vector<std::uint8_t>(n * 4, 0)};
  for (std::size_t i = 0; i < n; ++i) {
    if (mask && !mask_includes(&mask->rgba[i * 4])) continue;  // stays (0, 0, 0, 0)
    const std::uint8_t* pa = &a.rgba[i * 4];
    const std::uint8_t* pb = &b.rgba[i * 4];
    const double de =
        delta_e2000(srgb8_to_lab(pa[0], pa[1], pa[2]), srgb8_to_lab(pb[0], pb[1], pb[2]));
    const std::array<std::uint8_t, 4> c = heatmap_colour(de);
    std::copy(c.begin(), c.end(), out.rgba.begin() + static_cast<std::ptrdiff_t>(i * 4));
  }
  return out;
}

}  // namespace aclight
