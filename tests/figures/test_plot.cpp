// Figure 2: the plotted curves, read back from the SVG's path coordinates, are cos^n θ —
// 1 at 0° and 0 at 90° for every n, and the closed form in between.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "figures/plot.h"

namespace p3ds::figures {
namespace {

struct ParsedCurve {
  double n = 0;
  std::vector<PlotPoint> pixels;
};

// Independent reading of the SVG text: every <path class="curve" data-n=".." d="M x,y L x,y ...">.
// (A plain scan, not std::regex: GCC 12 warns falsely, -Wmaybe-uninitialized, inside <regex>.)
std::vector<ParsedCurve> parseCurves(const std::string& svg) {
  std::vector<ParsedCurve> out;
  const std::string open = "<path class=\"curve\" data-n=\"";
  for (size_t p = svg.find(open); p != std::string::npos; p = svg.find(open, p + 1)) {
    const size_t n0 = p + open.size(), n1 = svg.find('"', n0), tag_end = svg.find('>', n0);
    const size_t d0 = svg.find(" d=\"", n0);
    if (n1 == std::string::npos || d0 == std::string::npos || d0 > tag_end) continue;
    const size_t d1 = svg.find('"', d0 + 4);
    if (d1 == std::string::npos) break;
    ParsedCurve c;
    c.n = std::stod(svg.substr(n0, n1 - n0));
    // "M x,y L x,y ...": a command letter, then two numbers split by a comma.
    const std::string d = svg.substr(d0 + 4, d1 - (d0 + 4));
    for (size_t k = 0; k < d.size(); ++k) {
      if (d[k] != 'M' && d[k] != 'L') continue;
      size_t used = 0;
      const double x = std::stod(d.substr(k + 1), &used);
      const size_t comma = k + 1 + used;
      if (comma >= d.size() || d[comma] != ',') continue;
      const double y = std::stod(d.substr(comma + 1), &used);
      c.pixels.push_back({x, y});
      k = comma + used;
    }
    out.push_back(std::move(c));
  }
  return out;
}

TEST(Fig2Plot, SvgHasTheSevenCurvesOfSpec5) {
  const CosPowerPlot plot = makeCosPowerPlot();
  const auto curves = parseCurves(plot.svg);
  ASSERT_EQ(curves.size(), 7u);
  const double expected[] = {1, 2, 4, 8, 32, 128, 1024};
  for (size_t i = 0; i < 7; ++i) EXPECT_EQ(curves[i].n, expected[i]);
  for (double n : expected) {
    std::string entry = "n = ";  // appended: GCC 12 warns falsely (-Wrestrict) on an operator+ chain
    entry += std::to_string(static_cast<int>(n));
    entry += "</text>";
    EXPECT_NE(plot.svg.find(entry), std::string::npos) << "legend entry " << entry;
  }
}

TEST(Fig2Plot, EveryCurveIsOneAtZeroAndZeroAtNinety) {
  const CosPowerPlot plot = makeCosPowerPlot();
  const double px_tol = 0.001 / (plot.y_bottom - plot.y_top);  // rounding to 3 decimals in the SVG
  for (const auto& c : parseCurves(plot.svg)) {
    ASSERT_GE(c.pixels.size(), 2u);
    const PlotPoint first = dataFromPixel(plot, c.pixels.front());
    const PlotPoint last = dataFromPixel(plot, c.pixels.back());
    EXPECT_NEAR(first.x, 0.0, 1e-4) << "n=" << c.n;
    EXPECT_NEAR(first.y, 1.0, 1e-4 + px_tol) << "n=" << c.n;
    EXPECT_NEAR(last.x, 90.0, 1e-4) << "n=" << c.n;
    EXPECT_NEAR(last.y, 0.0, 1e-4 + px_tol) << "n=" << c.n;
    // The paths' pixels, in data units, follow cos^n θ everywhere (within the 0.001 px rounding)
    // and never increase.
    double prev = 2.0;
    for (const auto& px : c.pixels) {
      const PlotPoint d = dataFromPixel(plot, px);
      const double expect = std::pow(std::max(0.0, std::cos(d.x * std::numbers::pi / 180.0)), c.n);
      ASSERT_NEAR(d.y, expect, 2e-3) << "n=" << c.n << " theta=" << d.x;
      ASSERT_LE(d.y, prev + 1e-6) << "n=" << c.n;
      prev = d.y;
    }
  }
}

TEST(Fig2Plot, HandWorkedValues) {
  // cos 60° = 1/2: n = 1 gives 0.5, n = 2 gives 0.25, n = 8 gives 1/256. Sample 120 of 181 is 60°.
  const CosPowerPlot plot = makeCosPowerPlot();
  ASSERT_EQ(plot.curves[0].data.size(), 181u);
  EXPECT_DOUBLE_EQ(plot.curves[0].data[120].x, 60.0);
  EXPECT_NEAR(plot.curves[0].data[120].y, 0.5, 1e-12);
  EXPECT_NEAR(plot.curves[1].data[120].y, 0.25, 1e-12);
  EXPECT_NEAR(plot.curves[3].data[120].y, 1.0 / 256.0, 1e-12);
  // n = 1024 is below 1 % already at 5.5°: 0.5^(1/1024) = cos 2.1°, the half-width at half
  // maximum of the sharpest lobe.
  EXPECT_NEAR(std::acos(std::pow(0.5, 1.0 / 1024)) * 180.0 / std::numbers::pi, 2.1, 0.05);
  EXPECT_LT(plot.curves[6].data[11].y, 0.01);
}

TEST(Fig2Plot, AxesTicksAndLabels) {
  const CosPowerPlot plot = makeCosPowerPlot();
  for (int t = 0; t <= 90; t += 15) {
    // Appended, not "a" + s + "b": GCC 12 warns falsely (-Wrestrict) on that operator+ chain.
    std::string label = ">";
    label += std::to_string(t);
    label += "\u00B0</text>";
    EXPECT_NE(plot.svg.find(label), std::string::npos) << t;
  }
  for (const char* v : {">0.0<", ">0.2<", ">0.4<", ">0.6<", ">0.8<", ">1.0<"})
    EXPECT_NE(plot.svg.find(v), std::string::npos) << v;
  EXPECT_NE(plot.svg.find("\u03B8 (degrees)"), std::string::npos);
  EXPECT_NE(plot.svg.find("class=\"axes\""), std::string::npos);
  EXPECT_NE(plot.svg.find("class=\"legend\""), std::string::npos);
  EXPECT_EQ(plot.svg.find("NaN"), std::string::npos);
  EXPECT_EQ(plot.svg.find("inf"), std::string::npos);
}

TEST(Fig2Plot, SvgNumberNeverNegativeZero) {
  EXPECT_EQ(svgNumber(-0.0), "0.000");
  EXPECT_EQ(svgNumber(-0.0001), "0.000");
  EXPECT_EQ(svgNumber(1.23456), "1.235");
}

}  // namespace
}  // namespace p3ds::figures
