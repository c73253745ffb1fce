// Colour-bias report between two images (`aclight diff A.png B.png`, issue 5): per-channel mean
// shift, CIE ΔE2000 statistics and a warmer/cooler verdict, for checking a port's output against
// a retail screenshot. Definitions (colour pipeline, percentile rule, verdict threshold) are in
// docs/diff.md.
#pragma once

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

struct ImageDiff {
  int width = 0;
  int height = 0;
  std::uint64_t pixels = 0;
  double mean_shift[3] = {0, 0, 0};      // mean of B − A per channel r, g, b, in bytes
  double mean_delta_lab[3] = {0, 0, 0};  // mean of B − A in L*, a*, b*
  double delta_e_mean = 0.0;             // mean CIE ΔE2000 over all pixels
  double delta_e_p95 = 0.0;              // 95th percentile (nearest rank) of ΔE2000
  double delta_e_max = 0.0;
  double warmth = 0.0;  // mean_shift[r] − mean_shift[b], bytes: > 0 is warmer
  WarmthVerdict verdict = WarmthVerdict::kNeutral;
};

// B compared with A ("how does B differ from A"). Alpha is ignored. Images of different sizes,
// or empty images, are an error.
ACLIGHT_API Result<ImageDiff> diff_images(const RgbaImage& a, const RgbaImage& b);

}  // namespace aclight
