// Colour-bias report between two images (`aclight diff A.png B.png`, issues 5 and 15): per-channel
// mean shift, CIE ΔE2000 statistics, a warmer/cooler and a lighter/darker verdict, an optional
// mask and a per-pixel ΔE2000 heat map, for checking a port's output against a retail screenshot.
// Definitions (colour pipeline, percentile rule, verdict thresholds, mask rule, heat-map scale)
// are in docs/diff.md.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "aclight/export.hpp"
#include "aclight/image.hpp"
#include "aclight/result.hpp"

namespace aclight {

struct Lab {
  double l = 0.0, a = 0.0, b = 0.0;
};

// One sRGB byte triple → CIELAB (D65 white): IEC 61966-2-1 decoding, the sRGB primaries' XYZ
// matrix, CIE 1976 L*a*b*. docs/diff.md gives the constants.
ACLIGHT_API Lab srgb8_to_lab(std::uint8_t r, std::uint8_t g, std::uint8_t b);

// CIE ΔE2000 with kL = kC = kH = 1, as defined in CIE 142-2001 and written out, with the
// implementation notes and test pairs used in tests/image, by G. Sharma, W. Wu, E. N. Dalal,
// "The CIEDE2000 color-difference formula: implementation notes, supplementary test data, and
// mathematical observations", Color Research & Application 30(1):21-30, 2005.
ACLIGHT_API double delta_e2000(const Lab& x, const Lab& y);

enum class WarmthVerdict : std::uint8_t { kNeutral, kWarmer, kCooler };
ACLIGHT_API std::string_view warmth_verdict_name(WarmthVerdict v);  // "neutral", "warmer", "cooler"

// Mean |warmth| (bytes) at or below which the verdict is neutral.
inline constexpr double kWarmthThreshold = 1.0;

enum class BrightnessVerdict : std::uint8_t { kSame, kLighter, kDarker };
// "same", "lighter", "darker"
ACLIGHT_API std::string_view brightness_verdict_name(BrightnessVerdict v);

// |mean ΔL*| at or above which B is lighter or darker than A: one unit of L*, about a
// just-noticeable difference of lightness side by side (docs/diff.md "Lighter / darker").
inline constexpr double kLightnessThreshold = 1.0;

// Whether a mask pixel (docs/diff.md "Mask") lets the pixel under it count: not when it is
// transparent (alpha 0) or black (r = g = b = 0).
constexpr bool mask_includes(const std::uint8_t* rgba) {
  return rgba[3] != 0 && (rgba[0] | rgba[1] | rgba[2]) != 0;
}

struct ImageDiff {
  int width = 0;
  int height = 0;
  // Pixels compared (those the mask includes); every figure below is over these.
  std::uint64_t pixels = 0;
  std::uint64_t masked = 0;              // pixels the mask excluded
  double mean_shift[3] = {0, 0, 0};      // mean of B − A per channel r, g, b, in bytes
  double mean_delta_lab[3] = {0, 0, 0};  // mean of B − A in L*, a*, b*
  double delta_e_mean = 0.0;             // mean CIE ΔE2000 over all pixels
  double delta_e_p95 = 0.0;              // 95th percentile (nearest rank) of ΔE2000
  double delta_e_max = 0.0;
  double warmth = 0.0;  // mean_shift[r] − mean_shift[b], bytes: > 0 is warmer
  WarmthVerdict verdict = WarmthVerdict::kNeutral;
  // From mean_delta_lab[0]: lighter when >= kLightnessThreshold, darker when <= −threshold.
  BrightnessVerdict brightness = BrightnessVerdict::kSame;
};

// B compared with A ("how does B differ from A"). Alpha is ignored. With a mask (same size),
// only the pixels it includes (mask_includes) count. Images of different sizes, empty images,
// or a mask that excludes every pixel are an error.
ACLIGHT_API Result<ImageDiff> diff_images(const RgbaImage& a, const RgbaImage& b,
                                          const RgbaImage* mask = nullptr);

// The heat-map colour of one ΔE2000 value (docs/diff.md "Heat map"): grey
// round(255·ΔE/kHeatmapMaxDeltaE) for 0 <= ΔE < kHeatmapMaxDeltaE, pure red (255, 0, 0) at or
// above it; opaque.
inline constexpr double kHeatmapMaxDeltaE = 10.0;
ACLIGHT_API std::array<std::uint8_t, 4> heatmap_colour(double delta_e);

// The per-pixel ΔE2000 of B against A as a heat-map image the size of A: heatmap_colour of each
// pixel, and (0, 0, 0, 0) where the mask excludes the pixel. The same errors as diff_images.
ACLIGHT_API Result<RgbaImage> delta_e_heatmap(const RgbaImage& a, const RgbaImage& b,
                                              const RgbaImage* mask = nullptr);

}  // namespace aclight
