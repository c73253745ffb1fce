// ΔE2000 against the published test data: Table 1 of G. Sharma, W. Wu, E. N. Dalal, "The
// CIEDE2000 color-difference formula: implementation notes, supplementary test data, and
// mathematical observations", Color Res. Appl. 30(1):21-30, 2005 (34 pairs, ΔE to 4 decimals,
// chosen to exercise every branch: hue wrap-around, zero chroma, the mean-hue cases).
#include <gtest/gtest.h>

#include "aclight/image_diff.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

struct Pair {
  Lab x, y;
  double de;
};

const Pair kSharma[] = {
    {{50.0000, 2.6772, -79.7751}, {50.0000, 0.0000, -82.7485}, 2.0425},
    {{50.0000, 3.1571, -77.2803}, {50.0000, 0.0000, -82.7485}, 2.8615},
    {{50.0000, 2.8361, -74.0200}, {50.0000, 0.0000, -82.7485}, 3.4412},
    {{50.0000, -1.3802, -84.2814}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {{50.0000, -1.1848, -84.8006}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {{50.0000, -0.9009, -85.5211}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {{50.0000, 0.0000, 0.0000}, {50.0000, -1.0000, 2.0000}, 2.3669},
    {{50.0000, -1.0000, 2.0000}, {50.0000, 0.0000, 0.0000}, 2.3669},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0009}, 7.1792},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0010}, 7.1792},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0011}, 7.2195},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0012}, 7.2195},
    {{50.0000, -0.0010, 2.4900}, {50.0000, 0.0009, -2.4900}, 4.8045},
    {{50.0000, -0.0010, 2.4900}, {50.0000, 0.0010, -2.4900}, 4.8045},
    {{50.0000, -0.0010, 2.4900}, {50.0000, 0.0011, -2.4900}, 4.7461},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 0.0000, -2.5000}, 4.3065},
    {{50.0000, 2.5000, 0.0000}, {73.0000, 25.0000, -18.0000}, 27.1492},
    {{50.0000, 2.5000, 0.0000}, {61.0000, -5.0000, 29.0000}, 22.8977},
    {{50.0000, 2.5000, 0.0000}, {56.0000, -27.0000, -3.0000}, 31.9030},
    {{50.0000, 2.5000, 0.0000}, {58.0000, 24.0000, 15.0000}, 19.4535},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 3.1736, 0.5854}, 1.0000},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 3.2972, 0.0000}, 1.0000},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 1.8634, 0.5757}, 1.0000},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 3.2592, 0.3350}, 1.0000},
    {{60.2574, -34.0099, 36.2677}, {60.4626, -34.1751, 39.4387}, 1.2644},
    {{63.0109, -31.0961, -5.8663}, {62.8187, -29.7946, -4.0864}, 1.2630},
    {{61.2901, 3.7196, -5.3901}, {61.4292, 2.2480, -4.9620}, 1.8731},
    {{35.0831, -44.1164, 3.7933}, {35.0232, -40.0716, 1.5901}, 1.8645},
    {{22.7233, 20.0904, -46.6940}, {23.0331, 14.9730, -42.5619}, 2.0373},
    {{36.4612, 47.8580, 18.3852}, {36.2715, 50.5065, 21.2231}, 1.4146},
    {{90.8027, -2.0831, 1.4410}, {91.1528, -1.6435, 0.0447}, 1.4441},
    {{90.9257, -0.5406, -0.9208}, {88.6381, -0.8985, -0.7239}, 1.5381},
    {{6.7747, -0.2908, -2.4247}, {5.8714, -0.0985, -2.2286}, 0.6377},
    {{2.0776, 0.0795, -1.1350}, {0.9033, -0.0636, -0.5514}, 0.9082},
};

TEST(DeltaE2000Test, SharmaWuDalalTable1) {
  int i = 1;
  for (const Pair& p : kSharma) {
    // The table rounds to 4 decimals: the exact value lies within half a unit of the last place.
    EXPECT_NEAR(delta_e2000(p.x, p.y), p.de, 0.5e-4) << "pair " << i;
    ++i;
  }
}

TEST(DeltaE2000Test, SymmetricAndZeroForEqualColours) {
  // Sharma et al. note ΔE2000 is symmetric in its two arguments (the table lists pairs 7/8).
  for (const Pair& p : kSharma) {
    EXPECT_NEAR(delta_e2000(p.x, p.y), delta_e2000(p.y, p.x), 1e-12);
    EXPECT_EQ(delta_e2000(p.x, p.x), 0.0);
  }
}

TEST(SrgbToLabTest, KnownColours) {
  // White maps to L* = 100, a* = b* = 0 exactly by construction (the white point is the matrix
  // row sums). Black is L* = 0.
  Lab w = srgb8_to_lab(255, 255, 255);
  EXPECT_DOUBLE_EQ(w.l, 100.0);
  EXPECT_NEAR(w.a, 0.0, 1e-12);
  EXPECT_NEAR(w.b, 0.0, 1e-12);
  Lab k = srgb8_to_lab(0, 0, 0);
  EXPECT_NEAR(k.l, 0.0, 1e-12);
  // Expected values from an independent python3 evaluation of docs/diff.md's pipeline
  // (IEC 61966-2-1 decode, the 4-decimal sRGB matrix, CIE 15 Lab with the row-sum white); they
  // agree with the commonly quoted sRGB red ≈ (53.24, 80.09, 67.20) to within 0.03.
  Lab r = srgb8_to_lab(255, 0, 0);
  EXPECT_NEAR(r.l, 53.232882, 1e-5);
  EXPECT_NEAR(r.a, 80.105327, 1e-5);
  EXPECT_NEAR(r.b, 67.222782, 1e-5);
  Lab b = srgb8_to_lab(0, 0, 255);
  EXPECT_NEAR(b.l, 32.302587, 1e-5);
  EXPECT_NEAR(b.a, 79.193638, 1e-5);
  EXPECT_NEAR(b.b, -107.853734, 1e-5);
  Lab g = srgb8_to_lab(100, 100, 100);  // grey: a* = b* = 0
  EXPECT_NEAR(g.l, 42.374603, 1e-5);
  EXPECT_NEAR(g.a, 0.0, 1e-9);
  EXPECT_NEAR(g.b, 0.0, 1e-9);
  Lab o = srgb8_to_lab(110, 100, 90);  // a warm grey: b* > 0
  EXPECT_NEAR(o.l, 43.014587, 1e-5);
  EXPECT_NEAR(o.a, 2.131782, 1e-5);
  EXPECT_NEAR(o.b, 7.111383, 1e-5);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
