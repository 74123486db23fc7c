#pragma once
// Figure 2: a plot of cos^n(θ), θ ∈ [0°, 90°], one curve per exponent n, as a self-contained SVG
// (axes, ticks, grid, legend; text drawn by whatever renders the SVG — a browser, librsvg).
//
// The data and the SVG come from one computation: CosPowerPlot keeps, per curve, the sampled
// (θ, cos^n θ) points and the pixel coordinates written into the path, and the pixel frame,
// so a test can map the path back to data (dataFromPixel) and check it independently.
#include <string>
#include <vector>

namespace p3ds::figures {

struct PlotPoint {
  double x = 0, y = 0;
};

struct PlotCurve {
  double n = 1;                   // exponent
  std::string color;              // SVG colour, "#rrggbb"
  std::vector<PlotPoint> data;    // (θ in degrees, cos^n θ), θ from 0 to 90 inclusive
  std::vector<PlotPoint> pixels;  // the same points in SVG user units (y down), as written
};

struct CosPowerPlot {
  int width = 0, height = 0;  // SVG size in px
  // Pixel frame of the axes: θ = 0° at x_left, 90° at x_right; value 0 at y_bottom, 1 at y_top.
  double x_left = 0, x_right = 0, y_bottom = 0, y_top = 0;
  std::vector<PlotCurve> curves;
  std::string svg;  // the whole document
};

// The exponents of the paper's figure 2: 1, 2, 4, 8, 32, 128, 1024.
std::vector<double> defaultExponents();

// Samples each curve at `samples` (≥ 2) evenly spaced θ from 0° to 90°. Size in px.
CosPowerPlot makeCosPowerPlot(const std::vector<double>& exponents = defaultExponents(), int samples = 181,
                              int width = 760, int height = 480);

// Inverse of the plot's axis transform: SVG user units → (θ degrees, value).
PlotPoint dataFromPixel(const CosPowerPlot& plot, PlotPoint pixel);

// "3.142" style fixed formatting used for every coordinate in the SVG (3 decimals, no "-0").
std::string svgNumber(double v);

}  // namespace p3ds::figures
