#pragma once
// A log-log line plot as a self-contained SVG (axes, decade ticks, grid, legend), for the
// benchmark's error-against-time curves.
#include <string>
#include <vector>

#include "bench/metrics.h"

namespace p3ds::bench {

struct PlotSeries {
  std::string label;
  std::string color = "#1f77b4";          // SVG colour
  std::vector<CurvePoint> points;         // x = cost, y = error; points ≤ 0 are left out
  std::vector<std::string> point_labels;  // optional, one per point (e.g. "64 spp")
};

struct LogLogPlot {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  int width = 680, height = 460;
};

// The SVG document. With no positive point the axes span [1, 10] on both sides.
std::string svgLogLog(const LogLogPlot& plot);

}  // namespace p3ds::bench
