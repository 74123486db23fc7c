// core/float_text.h: the double handed to a JSON writer prints as the float's shortest decimal
// and reads back as the same float.
#include "core/float_text.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>

namespace p3ds {
namespace {

std::string shortestText(float f) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, f).ptr);
}
std::string shortestText(double d) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, d).ptr);
}

TEST(FloatText, HandPicked) {
  EXPECT_EQ(*shortestDouble(0.3f), 0.3);  // not 0.30000001192092896
  EXPECT_EQ(*shortestDouble(0.1f), 0.1);
  EXPECT_EQ(*shortestDouble(1.0f), 1.0);
  EXPECT_EQ(*shortestDouble(-2.5f), -2.5);
  EXPECT_EQ(*shortestDouble(16777216.0f), 16777216.0);
  EXPECT_EQ(*shortestDouble(1e-45f), 1e-45);  // the smallest subnormal
  const std::optional<double> nz = shortestDouble(-0.0f);
  ASSERT_TRUE(nz.has_value());
  EXPECT_EQ(*nz, 0.0);
  EXPECT_TRUE(std::signbit(*nz));
  EXPECT_FALSE(shortestDouble(std::numeric_limits<float>::quiet_NaN()).has_value());
  EXPECT_FALSE(shortestDouble(std::numeric_limits<float>::infinity()).has_value());
  EXPECT_FALSE(shortestDouble(-std::numeric_limits<float>::infinity()).has_value());
}

TEST(FloatText, EveryFloatReadsBackAndPrintsShortest) {
  std::mt19937 rng(11);
  int checked = 0;
  for (int i = 0; i < 200000; ++i) {
    const auto bits = static_cast<uint32_t>(rng());
    float f;
    std::memcpy(&f, &bits, sizeof f);
    if (!std::isfinite(f)) continue;
    const double d = *shortestDouble(f);
    ASSERT_EQ(static_cast<float>(d), f) << shortestText(f);
    ASSERT_EQ(shortestText(d), shortestText(f));
    ++checked;
  }
  EXPECT_GT(checked, 190000);
}

}  // namespace
}  // namespace p3ds
