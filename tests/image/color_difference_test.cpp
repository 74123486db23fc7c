// CIEDE2000 against the 34 pairs of Sharma, Wu & Dalal (2005), Table 1, and the sRGB → CIELAB
// conversion against values derived by hand from the CIE formulas (image/color_difference.h).
#include "image/color_difference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace p3ds {
namespace {

struct Pair {
  Lab x, y;
  double dE;
};

// Sharma, Wu & Dalal (2005), Table 1: L*, a*, b* of both samples and ΔE00 to 4 decimals.
const Pair kTable1[34] = {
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

TEST(ColorDifference, SharmaTable1To4Decimals) {
  for (int i = 0; i < 34; ++i) {
    const Pair& p = kTable1[i];
    const double d = deltaE2000(p.x, p.y);
    // The table rounds to 4 decimals: the exact value lies within half a unit of the last digit.
    EXPECT_NEAR(d, p.dE, 0.5e-4) << "pair " << (i + 1);
    EXPECT_DOUBLE_EQ(std::round(d * 1e4) / 1e4, p.dE) << "pair " << (i + 1);
  }
}

TEST(ColorDifference, SymmetricAndZeroOnEqual) {
  for (const Pair& p : kTable1) {
    EXPECT_NEAR(deltaE2000(p.x, p.y), deltaE2000(p.y, p.x), 1e-12);
    EXPECT_EQ(deltaE2000(p.x, p.x), 0.0);
    EXPECT_EQ(deltaE2000(p.y, p.y), 0.0);
  }
  // A pure lightness difference at L̄ = 50: S_L = 1, so ΔE00 = |ΔL|.
  EXPECT_NEAR(deltaE2000({45, 0, 0}, {55, 0, 0}), 10.0, 1e-12);
}

TEST(ColorDifference, SrgbWhiteBlackAndGrey) {
  // White: X/Xn = Y/Yn = Z/Zn = 1 (the white is the matrix's rows' sums) → f = 1, L = 116 − 16.
  const Lab w = labFromSrgb8(255, 255, 255);
  EXPECT_NEAR(w.L, 100.0, 1e-12);
  EXPECT_NEAR(w.a, 0.0, 1e-12);
  EXPECT_NEAR(w.b, 0.0, 1e-12);
  const Lab k = labFromSrgb8(0, 0, 0);  // f(0) = 4/29 → L = 116·4/29 − 16 = 0
  EXPECT_NEAR(k.L, 0.0, 1e-12);
  EXPECT_NEAR(k.a, 0.0, 1e-12);
  EXPECT_NEAR(k.b, 0.0, 1e-12);
  // Grey 128: c = 128/255 = 0.501961; linear ((c + 0.055)/1.055)^2.4 = 0.527925^2.4 = 0.215861;
  // a grey has Y/Yn = linear, so L = 116·0.215861^(1/3) − 16 = 116·0.599871 − 16 = 53.5850.
  const Lab g = labFromSrgb8(128, 128, 128);
  EXPECT_NEAR(g.L, 53.5850, 1e-3);
  EXPECT_NEAR(g.a, 0.0, 1e-9);
  EXPECT_NEAR(g.b, 0.0, 1e-9);
  // Below (6/29)³ = 0.008856 the line: L = 116·t·29²/(3·6²) = 903.296·t; linear grey 0.001.
  EXPECT_NEAR(labFromLinearSrgb(glm::dvec3(0.001)).L, 0.903296, 1e-6);
  // Display and 8-bit forms agree.
  const Lab d = labFromSrgb(glm::dvec3(128 / 255.0));
  EXPECT_DOUBLE_EQ(d.L, g.L);
}

TEST(ColorDifference, SrgbPrimaryRed) {
  // Linear red (1,0,0): X = 0.4124, Y = 0.2126, Z = 0.0193 against the white (0.9505, 1, 1.089):
  // fy = 0.2126^(1/3) = 0.596835 → L = 116·fy − 16 = 53.2329; fx = 0.433877^(1/3) = 0.757046,
  // fz = 0.017723^(1/3) = 0.260721 → a = 500·(fx − fy) = 80.105, b = 200·(fy − fz) = 67.223.
  const Lab r = labFromSrgb8(255, 0, 0);
  EXPECT_NEAR(r.L, 53.2329, 1e-4);
  EXPECT_NEAR(r.a, 80.105, 1e-3);
  EXPECT_NEAR(r.b, 67.223, 1e-3);
}

TEST(ColorDifference, ImagesStatistics) {
  ImageF x(4, 1, glm::vec3(0.5f)), y(4, 1, glm::vec3(0.5f));
  y.set(1, 0, glm::vec3(1.0f));  // grey 128 against white: ΔE00 of a pure lightness difference
  y.set(3, 0, glm::vec3(0.0f));
  DeltaEImage d;
  ASSERT_TRUE(deltaEImages(x, y, nullptr, d));
  const Lab g = labFromSrgb8(128, 128, 128);
  const double d_white = deltaE2000(g, labFromSrgb8(255, 255, 255));
  const double d_black = deltaE2000(g, labFromSrgb8(0, 0, 0));
  EXPECT_EQ(d.counted, 4u);
  EXPECT_DOUBLE_EQ(d.delta[0], 0.0);
  EXPECT_DOUBLE_EQ(d.delta[1], d_white);
  EXPECT_DOUBLE_EQ(d.delta[3], d_black);
  EXPECT_DOUBLE_EQ(d.mean, (d_white + d_black) / 4.0);
  EXPECT_DOUBLE_EQ(d.max, std::max(d_white, d_black));
  EXPECT_DOUBLE_EQ(d.p95, d.max);  // ⌈0.95·4⌉ = 4: the largest
  // A mask leaves pixels out.
  const std::vector<uint8_t> mask = {1, 0, 1, 0};
  ASSERT_TRUE(deltaEImages(x, y, &mask, d));
  EXPECT_EQ(d.counted, 2u);
  EXPECT_DOUBLE_EQ(d.mean, 0.0);
  EXPECT_DOUBLE_EQ(d.delta[1], d_white);
  // Sizes must agree.
  EXPECT_FALSE(deltaEImages(x, ImageF(3, 1), nullptr, d));
  const std::vector<uint8_t> short_mask = {1};
  EXPECT_FALSE(deltaEImages(x, y, &short_mask, d));
}

// The maps' grey scale: 0 black, 20 or more white, linear between; a PNG byte round(255·ΔE/20).
TEST(ColorDifference, GreyMapScale) {
  DeltaEImage d;
  d.width = 5;
  d.height = 1;
  d.delta = {0.0, 5.0, 10.0, 20.0, 57.0};
  const ImageF g = deltaEGrey(d);
  ASSERT_EQ(g.width, 5);
  ASSERT_EQ(g.height, 1);
  const float want[5] = {0.0f, 0.25f, 0.5f, 1.0f, 1.0f};
  for (int x = 0; x < 5; ++x) EXPECT_EQ(g.at(x, 0), glm::vec3(want[x])) << x;
  EXPECT_EQ(toByte(g.at(1, 0).x), 64);  // round(255 · 5/20) = round(63.75)
  // A malformed map (fewer values than pixels) gives a black image of its size, never a read past.
  d.delta.resize(2);
  EXPECT_EQ(deltaEGrey(d).at(4, 0), glm::vec3(0.0f));
}

TEST(ColorDifference, PercentileNearestRank) {
  std::vector<double> v;
  for (int i = 20; i >= 1; --i) v.push_back(i);
  EXPECT_DOUBLE_EQ(percentileNearestRank(v, 95.0), 19.0);  // ⌈19⌉ = 19th smallest
  EXPECT_DOUBLE_EQ(percentileNearestRank(v, 100.0), 20.0);
  EXPECT_DOUBLE_EQ(percentileNearestRank(v, 50.0), 10.0);
  std::vector<double> none;
  EXPECT_DOUBLE_EQ(percentileNearestRank(none, 95.0), 0.0);
}

}  // namespace
}  // namespace p3ds
