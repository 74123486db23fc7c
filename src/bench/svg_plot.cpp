// Log-log SVG plot (svg_plot.h). Axes snap to whole decades so curves from different runs
// can be compared by eye; ticks at 1, 2, 5 × 10^k when the span is under three decades.
#include "bench/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace p3ds::bench {

namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '&')
      o += "&amp;";
    else if (c == '"')
      o += "&quot;";
    else
      o += c;
  }
  return o;
}

std::string tickLabel(double v) {
  char b[32];
  const double e = std::log10(v);
  if (std::abs(e - std::round(e)) < 1e-9 && (e < -2 || e > 3))
    std::snprintf(b, sizeof b, "1e%d", static_cast<int>(std::lround(e)));
  else
    std::snprintf(b, sizeof b, "%g", v);
  return b;
}

}  // namespace

std::string svgLogLog(const LogLogPlot& p) {
  double xmin = std::numeric_limits<double>::infinity(), xmax = 0, ymin = xmin, ymax = 0;
  for (const auto& s : p.series)
    for (const auto& q : s.points) {
      if (!(q.cost > 0) || !(q.error > 0) || !std::isfinite(q.cost) || !std::isfinite(q.error)) continue;
      xmin = std::min(xmin, q.cost), xmax = std::max(xmax, q.cost);
      ymin = std::min(ymin, q.error), ymax = std::max(ymax, q.error);
    }
  if (!(xmax > 0)) xmin = 1, xmax = 10, ymin = 1, ymax = 10;
  double lx0 = std::floor(std::log10(xmin)), lx1 = std::ceil(std::log10(xmax));
  double ly0 = std::floor(std::log10(ymin)), ly1 = std::ceil(std::log10(ymax));
  if (lx1 <= lx0) lx1 = lx0 + 1;
  if (ly1 <= ly0) ly1 = ly0 + 1;
  const double L = 78, R = 170, T = 40, B = 58;
  const double W = p.width, H = p.height;
  auto X = [&](double v) { return L + (std::log10(v) - lx0) / (lx1 - lx0) * (W - L - R); };
  auto Y = [&](double v) { return H - B - (std::log10(v) - ly0) / (ly1 - ly0) * (H - T - B); };

  std::string s;
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(p.width) + "\" height=\"" +
       std::to_string(p.height) + "\" viewBox=\"0 0 " + std::to_string(p.width) + " " +
       std::to_string(p.height) + "\" font-family=\"DejaVu Sans, Arial, sans-serif\" font-size=\"12\">\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += "<text x=\"" + num(W / 2 - R / 2 + L / 2) + "\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">" +
       esc(p.title) + "</text>\n";
  auto ticks = [](double l0, double l1) {
    std::vector<std::pair<double, bool>> t;  // value, major
    const bool minor = (l1 - l0) < 3;
    for (int e = static_cast<int>(l0); e <= static_cast<int>(l1); ++e) {
      const double base = std::pow(10.0, e);
      t.push_back({base, true});
      if (minor && e < static_cast<int>(l1)) {
        t.push_back({2 * base, false});
        t.push_back({5 * base, false});
      }
    }
    return t;
  };
  for (auto [v, major] : ticks(lx0, lx1)) {
    const double x = X(v);
    s += "<line x1=\"" + num(x) + "\" y1=\"" + num(T) + "\" x2=\"" + num(x) + "\" y2=\"" + num(H - B) +
         "\" stroke=\"" + (major ? "#ccc" : "#eee") + "\"/>\n";
    s += "<text x=\"" + num(x) + "\" y=\"" + num(H - B + 16) + "\" text-anchor=\"middle\"" +
         (major ? "" : " font-size=\"10\" fill=\"#666\"") + ">" + tickLabel(v) + "</text>\n";
  }
  for (auto [v, major] : ticks(ly0, ly1)) {
    const double y = Y(v);
    s += "<line x1=\"" + num(L) + "\" y1=\"" + num(y) + "\" x2=\"" + num(W - R) + "\" y2=\"" + num(y) +
         "\" stroke=\"" + (major ? "#ccc" : "#eee") + "\"/>\n";
    s += "<text x=\"" + num(L - 6) + "\" y=\"" + num(y + 4) + "\" text-anchor=\"end\"" +
         (major ? "" : " font-size=\"10\" fill=\"#666\"") + ">" + tickLabel(v) + "</text>\n";
  }
  s += "<rect x=\"" + num(L) + "\" y=\"" + num(T) + "\" width=\"" + num(W - L - R) + "\" height=\"" +
       num(H - T - B) + "\" fill=\"none\" stroke=\"black\"/>\n";
  s += "<text x=\"" + num(L + (W - L - R) / 2) + "\" y=\"" + num(H - 16) + "\" text-anchor=\"middle\">" +
       esc(p.x_label) + "</text>\n";
  s += "<text transform=\"translate(18 " + num(T + (H - T - B) / 2) +
       ") rotate(-90)\" text-anchor=\"middle\">" + esc(p.y_label) + "</text>\n";
  double ly = T + 10;
  for (const auto& ser : p.series) {
    std::string path;
    for (size_t i = 0; i < ser.points.size(); ++i) {
      const auto& q = ser.points[i];
      if (!(q.cost > 0) || !(q.error > 0) || !std::isfinite(q.cost) || !std::isfinite(q.error)) continue;
      path += (path.empty() ? "M" : " L") + num(X(q.cost)) + " " + num(Y(q.error));
      s += "<circle cx=\"" + num(X(q.cost)) + "\" cy=\"" + num(Y(q.error)) + "\" r=\"3\" fill=\"" +
           ser.color + "\"/>\n";
      if (i < ser.point_labels.size() && !ser.point_labels[i].empty())
        s += "<text x=\"" + num(X(q.cost) + 5) + "\" y=\"" + num(Y(q.error) - 5) +
             "\" font-size=\"9\" fill=\"" + ser.color + "\">" + esc(ser.point_labels[i]) + "</text>\n";
    }
    if (!path.empty())
      s += "<path d=\"" + path + "\" fill=\"none\" stroke=\"" + ser.color + "\" stroke-width=\"1.8\"/>\n";
    s += "<line x1=\"" + num(W - R + 12) + "\" y1=\"" + num(ly) + "\" x2=\"" + num(W - R + 36) + "\" y2=\"" +
         num(ly) + "\" stroke=\"" + ser.color + "\" stroke-width=\"2\"/>\n";
    s += "<text x=\"" + num(W - R + 42) + "\" y=\"" + num(ly + 4) + "\">" + esc(ser.label) + "</text>\n";
    ly += 18;
  }
  s += "</svg>\n";
  return s;
}

}  // namespace p3ds::bench
