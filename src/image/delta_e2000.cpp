// CIE ΔE2000 (kL = kC = kH = 1), written from the equations as numbered in Sharma, Wu & Dalal,
// Color Res. Appl. 30(1):21-30 (2005), §"The CIEDE2000 color-difference formula", including their
// implementation notes: hue is 0 where a' = b = 0, Δh' is 0 and the mean hue is the plain sum
// where either chroma is 0, and the ±360° cases for Δh' and the mean hue.
#include <cmath>
#include <numbers>

#include "aclight/image_diff.hpp"

namespace aclight {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double hue_degrees(double b, double a_prime) {
  if (a_prime == 0.0 && b == 0.0) return 0.0;  // Sharma et al., note (i)
  double h = std::atan2(b, a_prime) / kDeg;
  if (h < 0.0) h += 360.0;
  return h;
}

}  // namespace

double delta_e2000(const Lab& x, const Lab& y) {
  // Eq. (2)-(5): the a* rescaling by G from the mean chroma.
  const double c1 = std::hypot(x.a, x.b);
  const double c2 = std::hypot(y.a, y.b);
  const double c_bar = (c1 + c2) / 2.0;
  const double c_bar7 = std::pow(c_bar, 7.0);
  const double pow25_7 = 6103515625.0;  // 25^7
  const double g = 0.5 * (1.0 - std::sqrt(c_bar7 / (c_bar7 + pow25_7)));
  const double a1p = (1.0 + g) * x.a;
  const double a2p = (1.0 + g) * y.a;
  const double c1p = std::hypot(a1p, x.b);
  const double c2p = std::hypot(a2p, y.b);
  const double h1p = hue_degrees(x.b, a1p);
  const double h2p = hue_degrees(y.b, a2p);

  // Eq. (8)-(11): differences.
  const double dlp = y.l - x.l;
  const double dcp = c2p - c1p;
  double dhp = 0.0;
  const bool zero_chroma = c1p * c2p == 0.0;
  if (!zero_chroma) {
    dhp = h2p - h1p;
    if (dhp > 180.0) {
      dhp -= 360.0;
    } else if (dhp < -180.0) {
      dhp += 360.0;
    }
  }
  const double dHp = 2.0 * std::sqrt(c1p * c2p) * std::sin(dhp * kDeg / 2.0);

  // Eq. (12)-(22): weighting functions.
  const double l_bar = (x.l + y.l) / 2.0;
  const double c_bar_p = (c1p + c2p) / 2.0;
  double h_bar = h1p + h2p;
  if (!zero_chroma) {
    if (std::fabs(h1p - h2p) <= 180.0) {
      h_bar = (h1p + h2p) / 2.0;
    } else if (h1p + h2p < 360.0) {
      h_bar = (h1p + h2p + 360.0) / 2.0;
    } else {
      h_bar = (h1p + h2p - 360.0) / 2.0;
    }
  }
  const double t =
      1.0 - 0.17 * std::cos((h_bar - 30.0) * kDeg) + 0.24 * std::cos(2.0 * h_bar * kDeg) +
      0.32 * std::cos((3.0 * h_bar + 6.0) * kDeg) - 0.20 * std::cos((4.0 * h_bar - 63.0) * kDeg);
  const double d_theta = 30.0 * std::exp(-std::pow((h_bar - 275.0) / 25.0, 2.0));
  const double c_bar_p7 = std::pow(c_bar_p, 7.0);
  const double r_c = 2.0 * std::sqrt(c_bar_p7 / (c_bar_p7 + pow25_7));
  const double l50 = (l_bar - 50.0) * (l_bar - 50.0);
  const double s_l = 1.0 + 0.015 * l50 / std::sqrt(20.0 + l50);
  const double s_c = 1.0 + 0.045 * c_bar_p;
  const double s_h = 1.0 + 0.015 * c_bar_p * t;
  const double r_t = -std::sin(2.0 * d_theta * kDeg) * r_c;

  const double tl = dlp / s_l;
  const double tc = dcp / s_c;
  const double th = dHp / s_h;
  return std::sqrt(tl * tl + tc * tc + th * th + r_t * tc * th);
}

}  // namespace aclight
