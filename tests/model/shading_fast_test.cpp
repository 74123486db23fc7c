// The fast path's own maths (model/shading_fast.h) against double precision: the polynomial
// log2/exp2 behind the packet shader's power, and safePowFast/safePowPoly against safePow.
#include "model/shading_fast.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace p3ds {
namespace {

// log2Poly: the atanh series to t⁹ truncates at < 4e-10 and float rounding adds a few ulps of
// the result, so |error| ≤ 4 ulp(log2 x) + 1e-7 (the mantissa part's own rounding).
TEST(FastMaths, Log2PolyIsWithinAFewUlps) {
  double worst = 0.0;
  for (int i = 0; i <= 200000; ++i) {
    const float x = static_cast<float>(std::exp2(-126.0 + 126.0 * i / 200000.0));
    const double want = std::log2(static_cast<double>(x));
    const double err = std::abs(static_cast<double>(log2Poly(x)) - want);
    const double ulp = std::max(std::abs(want), 1.0) * 1.2e-7;  // 2^-23 relative
    worst = std::max(worst, err / ulp);
    ASSERT_LE(err, 4.0 * ulp + 1e-7) << "x = " << x;
  }
  std::printf("[fast-maths] log2Poly worst error %.2f ulp\n", worst);
}

// exp2Poly on [−126, 0]: Taylor to f⁷ truncates at < 1.1e-8; ≤ 4e-7 relative in all.
TEST(FastMaths, Exp2PolyIsWithinAFewUlps) {
  double worst = 0.0;
  for (int i = 0; i <= 200000; ++i) {
    const float y = static_cast<float>(-125.0 * i / 200000.0);
    const double want = std::exp2(static_cast<double>(y));
    const double rel = std::abs(static_cast<double>(exp2Poly(y)) - want) / want;
    worst = std::max(worst, rel);
    ASSERT_LE(rel, 4e-7) << "y = " << y;
  }
  std::printf("[fast-maths] exp2Poly worst relative error %.3g\n", worst);
}

// x^n: the exponent e = n·log2 x carries log2Poly's error times n, which exp2 turns into a
// relative error of ln2·|Δe|; bound: 5e-7 + 2e-7·|e| relative (|e| ≤ 100, below that it is 0),
// the same rules as safePow (0 for x ≤ 0 and below 2^-100, 1 for x ≥ 1).
TEST(FastMaths, PowerAgreesWithSafePow) {
  double worst = 0.0;
  for (const float n : {1.0f, 2.0f, 8.0f, 100.0f, 1024.0f, 4096.0f}) {
    for (int i = 0; i <= 50000; ++i) {
      const float x = static_cast<float>(i) / 50000.0f;
      const double want = safePow(static_cast<double>(x), static_cast<double>(n));
      const float poly = safePowPoly(x, n), scalar = safePowFast(x, n);
      const double e = static_cast<double>(n) * std::log2(std::max(static_cast<double>(x), 1e-300));
      if (want == 0.0 || e < -99.0) {
        EXPECT_LE(poly, 1.6e-30f) << x << "^" << n;  // 0, or the last values above 2^-100
        continue;
      }
      const double bound = 5e-7 + 2e-7 * std::abs(e);
      const double rp = std::abs(static_cast<double>(poly) - want) / want,
                   rs = std::abs(static_cast<double>(scalar) - want) / want;
      worst = std::max(worst, rp / bound);
      ASSERT_LE(rp, bound) << x << "^" << n << " (poly)";
      ASSERT_LE(rs, bound) << x << "^" << n << " (libm float)";
    }
  }
  EXPECT_EQ(safePowPoly(0.0f, 8.0f), 0.0f);
  EXPECT_EQ(safePowPoly(-0.5f, 8.0f), 0.0f);
  EXPECT_EQ(safePowPoly(1.0f, 8.0f), 1.0f);
  EXPECT_EQ(safePowPoly(1.5f, 8.0f), 1.0f);
  EXPECT_EQ(safePowPoly(std::nanf(""), 8.0f), 0.0f);
  std::printf("[fast-maths] power worst error %.2f of its bound\n", worst);
}

}  // namespace
}  // namespace p3ds
