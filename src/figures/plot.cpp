// Figure 2: cos^n θ. The curve is what the Phong lobe does to the highlight: at θ = 0 (R along V)
// cos^n = 1 for every n, at 90° it is 0, and larger n narrow it (docs/MODEL.md §1, §2).
#include "figures/plot.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "core/html_text.h"

namespace p3ds::figures {

std::vector<double> defaultExponents() { return {1, 2, 4, 8, 32, 128, 1024}; }

std::string svgNumber(double v) {
  if (std::fabs(v) < 0.0005) v = 0.0;  // never print "-0.000"
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

namespace {

const char* const kColors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                               "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

std::string formatExponent(double n) {
  char buf[32];
  if (n == std::floor(n) && n < 1e9)
    std::snprintf(buf, sizeof buf, "%.0f", n);
  else
    std::snprintf(buf, sizeof buf, "%.3g", n);
  return buf;
}

}  // namespace

CosPowerPlot makeCosPowerPlot(const std::vector<double>& exponents, int samples, int width, int height) {
  if (samples < 2) samples = 2;
  CosPowerPlot p;
  p.width = width;
  p.height = height;
  // Frame: room for the y tick labels on the left, the legend on the right, title on top.
  p.x_left = 70;
  p.x_right = width - 150.0;
  p.y_top = 50;
  p.y_bottom = height - 60.0;
  const auto px = [&](double theta_deg) { return p.x_left + (p.x_right - p.x_left) * theta_deg / 90.0; };
  const auto py = [&](double v) { return p.y_bottom - (p.y_bottom - p.y_top) * v; };

  for (size_t c = 0; c < exponents.size(); ++c) {
    PlotCurve curve;
    curve.n = exponents[c];
    curve.color = kColors[c % (sizeof kColors / sizeof kColors[0])];
    for (int i = 0; i < samples; ++i) {
      const double theta = 90.0 * i / (samples - 1);
      // cos(90°) in double is 6e-17, not 0: clamp to [0,1] before the power (docs/MODEL.md §7).
      double cosv = std::cos(theta * std::numbers::pi / 180.0);
      cosv = std::fmin(std::fmax(cosv, 0.0), 1.0);
      const double v = std::pow(cosv, curve.n);
      curve.data.push_back({theta, v});
      // Round to what the SVG holds so that `pixels` is exactly the written path.
      curve.pixels.push_back({std::stod(svgNumber(px(theta))), std::stod(svgNumber(py(v)))});
    }
    p.curves.push_back(std::move(curve));
  }

  std::ostringstream s;
  const std::string font = "font-family=\"DejaVu Sans, Arial, Helvetica, sans-serif\"";
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" viewBox=\"0 0 " << width << ' ' << height << "\">\n"
    << "<title>Figure 2: cos^n(theta) for theta in [0, 90] degrees</title>\n"
    << "<rect x=\"0\" y=\"0\" width=\"" << width << "\" height=\"" << height << "\" fill=\"#ffffff\"/>\n";
  // Grid and ticks.
  s << "<g class=\"grid\" stroke=\"#dddddd\" stroke-width=\"1\">\n";
  for (int t = 0; t <= 90; t += 15)
    s << "  <line x1=\"" << svgNumber(px(t)) << "\" y1=\"" << svgNumber(p.y_top) << "\" x2=\""
      << svgNumber(px(t)) << "\" y2=\"" << svgNumber(p.y_bottom) << "\"/>\n";
  for (int k = 0; k <= 5; ++k)
    s << "  <line x1=\"" << svgNumber(p.x_left) << "\" y1=\"" << svgNumber(py(k / 5.0)) << "\" x2=\""
      << svgNumber(p.x_right) << "\" y2=\"" << svgNumber(py(k / 5.0)) << "\"/>\n";
  s << "</g>\n";
  s << "<g class=\"axes\" stroke=\"#000000\" stroke-width=\"1.5\" fill=\"none\">\n"
    << "  <line x1=\"" << svgNumber(p.x_left) << "\" y1=\"" << svgNumber(p.y_bottom) << "\" x2=\""
    << svgNumber(p.x_right) << "\" y2=\"" << svgNumber(p.y_bottom) << "\"/>\n"
    << "  <line x1=\"" << svgNumber(p.x_left) << "\" y1=\"" << svgNumber(p.y_bottom) << "\" x2=\""
    << svgNumber(p.x_left) << "\" y2=\"" << svgNumber(p.y_top) << "\"/>\n";
  for (int t = 0; t <= 90; t += 15)
    s << "  <line x1=\"" << svgNumber(px(t)) << "\" y1=\"" << svgNumber(p.y_bottom) << "\" x2=\""
      << svgNumber(px(t)) << "\" y2=\"" << svgNumber(p.y_bottom + 6) << "\"/>\n";
  for (int k = 0; k <= 5; ++k)
    s << "  <line x1=\"" << svgNumber(p.x_left - 6) << "\" y1=\"" << svgNumber(py(k / 5.0)) << "\" x2=\""
      << svgNumber(p.x_left) << "\" y2=\"" << svgNumber(py(k / 5.0)) << "\"/>\n";
  s << "</g>\n";
  s << "<g class=\"tick-labels\" " << font << " font-size=\"13\" fill=\"#000000\">\n";
  for (int t = 0; t <= 90; t += 15)
    s << "  <text x=\"" << svgNumber(px(t)) << "\" y=\"" << svgNumber(p.y_bottom + 22)
      << "\" text-anchor=\"middle\">" << t << "\u00B0</text>\n";
  for (int k = 0; k <= 5; ++k) {
    char label[16];
    std::snprintf(label, sizeof label, "%.1f", k / 5.0);
    s << "  <text x=\"" << svgNumber(p.x_left - 10) << "\" y=\"" << svgNumber(py(k / 5.0) + 4.5)
      << "\" text-anchor=\"end\">" << label << "</text>\n";
  }
  s << "</g>\n";
  s << "<text " << font << " font-size=\"15\" x=\"" << svgNumber((p.x_left + p.x_right) / 2) << "\" y=\""
    << svgNumber(height - 18.0) << "\" text-anchor=\"middle\">\u03B8 (degrees)</text>\n";
  s << "<text " << font << " font-size=\"15\" transform=\"translate(20 "
    << svgNumber((p.y_top + p.y_bottom) / 2)
    << ") rotate(-90)\" text-anchor=\"middle\">cos<tspan baseline-shift=\"super\" "
       "font-size=\"10\">n</tspan>\u03B8</text>\n";
  s << "<text " << font << " font-size=\"17\" x=\"" << svgNumber((p.x_left + p.x_right) / 2) << "\" y=\"30\""
    << " text-anchor=\"middle\">cos<tspan baseline-shift=\"super\" font-size=\"11\">n</tspan>\u03B8, "
    << "\u03B8 \u2208 [0\u00B0, 90\u00B0]</text>\n";
  // Curves.
  s << "<g class=\"curves\" fill=\"none\" stroke-width=\"2\" stroke-linejoin=\"round\">\n";
  for (const auto& c : p.curves) {
    s << "  <path class=\"curve\" data-n=\"" << formatExponent(c.n) << "\" stroke=\"" << c.color << "\" d=\"";
    for (size_t i = 0; i < c.pixels.size(); ++i)
      s << (i == 0 ? "M" : " L") << svgNumber(c.pixels[i].x) << ',' << svgNumber(c.pixels[i].y);
    s << "\"/>\n";
  }
  s << "</g>\n";
  // Legend.
  const double lx = p.x_right + 20, ly = p.y_top + 10;
  s << "<g class=\"legend\" " << font << " font-size=\"14\">\n"
    << "  <rect x=\"" << svgNumber(lx - 10) << "\" y=\"" << svgNumber(ly - 14) << "\" width=\"120\" height=\""
    << svgNumber(26.0 * static_cast<double>(p.curves.size()) + 12)
    << "\" fill=\"#ffffff\" stroke=\"#999999\"/>\n";
  for (size_t i = 0; i < p.curves.size(); ++i) {
    const double y = ly + 26.0 * static_cast<double>(i);
    s << "  <line x1=\"" << svgNumber(lx) << "\" y1=\"" << svgNumber(y) << "\" x2=\"" << svgNumber(lx + 30)
      << "\" y2=\"" << svgNumber(y) << "\" stroke=\"" << p.curves[i].color << "\" stroke-width=\"3\"/>\n"
      << "  <text x=\"" << svgNumber(lx + 38) << "\" y=\"" << svgNumber(y + 5) << "\">"
      << htmlEscape("n = " + formatExponent(p.curves[i].n)) << "</text>\n";
  }
  s << "</g>\n</svg>\n";
  p.svg = s.str();
  return p;
}

PlotPoint dataFromPixel(const CosPowerPlot& plot, PlotPoint pixel) {
  return {90.0 * (pixel.x - plot.x_left) / (plot.x_right - plot.x_left),
          (plot.y_bottom - pixel.y) / (plot.y_bottom - plot.y_top)};
}

}  // namespace p3ds::figures
