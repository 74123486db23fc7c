// The benchmark's error metrics, curve interpolation, tables and log-log plot (bench/), against
// values worked by hand.
#include "bench/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "bench/svg_plot.h"

namespace p3ds::bench {
namespace {

TEST(ImageError, ConstantDifference) {
  ImageF a(4, 3, glm::vec3(0.5f)), b(4, 3, glm::vec3(0.25f));
  const ImageError e = imageError(a, b);
  EXPECT_DOUBLE_EQ(e.rmse, 0.25);
  EXPECT_DOUBLE_EQ(e.max_abs, 0.25);
  EXPECT_DOUBLE_EQ(imageError(a, a).rmse, 0.0);
}

TEST(ImageError, OnePixelOneChannel) {
  ImageF a(2, 2), b(2, 2);
  a.set(1, 0, glm::vec3(0.0f, 0.6f, 0.0f));  // one of 12 values differs by 0.6
  const ImageError e = imageError(a, b);
  EXPECT_NEAR(e.rmse, std::sqrt(0.36 / 12.0), 1e-7);
  EXPECT_NEAR(e.max_abs, 0.6, 1e-7);
}

TEST(ImageError, ComparesDisplayedValues) {
  ImageF a(1, 1, glm::vec3(2.0f, -1.0f, std::nanf(""))), b(1, 1, glm::vec3(1.0f, 0.0f, 0.0f));
  const ImageError e = imageError(a, b);  // 2 → 1, −1 → 0, NaN → 0: nothing differs
  EXPECT_DOUBLE_EQ(e.rmse, 0.0);
  EXPECT_DOUBLE_EQ(e.max_abs, 0.0);
  EXPECT_TRUE(std::isinf(imageError(ImageF(2, 2), ImageF(2, 3)).rmse));
  EXPECT_TRUE(std::isinf(imageError(ImageF(), ImageF()).max_abs));
}

TEST(Median, OddEvenEmpty) {
  EXPECT_DOUBLE_EQ(median({3, 1, 2}), 2);
  EXPECT_DOUBLE_EQ(median({4, 1, 3, 2}), 2.5);
  EXPECT_DOUBLE_EQ(median({}), 0);
}

TEST(CostAtError, ExactOnAPowerLaw) {
  // cost = error^-2 is a straight line in log-log: interpolation is exact between points.
  std::vector<CurvePoint> c;
  for (double e : {1e-1, 1e-2, 1e-3}) c.push_back({1.0 / (e * e), e});
  EXPECT_NEAR(costAtError(c, std::pow(10.0, -1.5)), 1e3, 1e-9);
  EXPECT_NEAR(costAtError(c, 2e-3), 1.0 / 4e-6, 1e-6);
  EXPECT_NEAR(costAtError(c, 1e-2), 1e4, 1e-9);  // on a point
  EXPECT_LT(costAtError(c, 0.5), 0);             // outside: no extrapolation
  EXPECT_LT(costAtError(c, 1e-4), 0);
  EXPECT_LT(costAtError({}, 1e-2), 0);
  EXPECT_LT(costAtError(c, 0.0), 0);
}

TEST(CostAtError, UnsortedAndNonPositivePointsIgnored) {
  std::vector<CurvePoint> c = {{100, 0.01}, {0, 0.5}, {1, 0.1}, {-3, 0.05}};
  EXPECT_NEAR(costAtError(c, std::sqrt(0.1 * 0.01)), 10.0,
              1e-9);  // midway in log between (1, 0.1) and (100, 0.01)
}

TEST(Table, MarkdownAndTsv) {
  Table t;
  t.title = "T";
  t.columns = {"a", "b"};
  t.rows = {{"1", "2"}, {"x", "y"}};
  t.notes = {"note"};
  EXPECT_EQ(t.markdown(), "### T\n\n| a | b |\n|---|---|\n| 1 | 2 |\n| x | y |\n\nnote\n\n");
  EXPECT_EQ(t.tsv(), "a\tb\n1\t2\nx\ty\n");
}

TEST(Format, Numbers) {
  EXPECT_EQ(fmtNum(0.25), "0.25");
  EXPECT_EQ(fmtNum(1.5e-3), "1.50e-03");
  EXPECT_EQ(fmtNum(123.456, 3), "123");
  EXPECT_EQ(fmtNum(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(fmtFixed(2.345, 1), "2.3");
}

// The first point of the path must sit where the axis transform puts it.
TEST(SvgLogLog, PointsOnTheDecadeFrame) {
  LogLogPlot p;
  p.width = 680, p.height = 460;
  PlotSeries s;
  s.points = {{1, 1}, {10, 0.1}, {100, 0.01}};
  p.series = {s};
  const std::string svg = svgLogLog(p);
  // Frame: x from L = 78 to W − R = 510 for 10^0…10^2; y from H − B = 402 (10^-2) up to T = 40 (10^0).
  EXPECT_NE(svg.find("M78.00 40.00 L294.00 221.00 L510.00 402.00"), std::string::npos) << svg;
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  // Non-positive points are left out, and an empty plot still has axes.
  PlotSeries bad;
  bad.points = {{0, 1}, {-1, 2}};
  p.series = {bad};
  EXPECT_EQ(svgLogLog(p).find("<path"), std::string::npos);
}

}  // namespace
}  // namespace p3ds::bench
