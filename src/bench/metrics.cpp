// Error metrics and tables for the benchmark (metrics.h).
#include "bench/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace p3ds::bench {

namespace {
inline double shown(float v) {
  if (!(v > 0.0f)) return 0.0;  // also NaN
  return v >= 1.0f ? 1.0 : static_cast<double>(v);
}
}  // namespace

ImageError imageError(const ImageF& a, const ImageF& reference) {
  ImageError e;
  if (a.width != reference.width || a.height != reference.height || a.rgb.size() != reference.rgb.size() ||
      a.rgb.empty()) {
    e.rmse = e.max_abs = std::numeric_limits<double>::infinity();
    return e;
  }
  double sq = 0.0;
  for (size_t i = 0; i < a.rgb.size(); ++i) {
    const double d = std::abs(shown(a.rgb[i]) - shown(reference.rgb[i]));
    sq += d * d;
    e.max_abs = std::max(e.max_abs, d);
  }
  e.rmse = std::sqrt(sq / static_cast<double>(a.rgb.size()));
  return e;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double costAtError(std::vector<CurvePoint> curve, double error) {
  curve.erase(std::remove_if(curve.begin(), curve.end(),
                             [](const CurvePoint& p) { return !(p.cost > 0.0) || !(p.error > 0.0); }),
              curve.end());
  if (curve.empty() || !(error > 0.0)) return -1.0;
  std::sort(curve.begin(), curve.end(),
            [](const CurvePoint& a, const CurvePoint& b) { return a.error < b.error; });
  if (error < curve.front().error || error > curve.back().error) return -1.0;
  for (size_t i = 0; i + 1 < curve.size(); ++i) {
    const CurvePoint& lo = curve[i];
    const CurvePoint& hi = curve[i + 1];
    if (error >= lo.error && error <= hi.error) {
      if (hi.error == lo.error) return std::min(lo.cost, hi.cost);
      const double f = (std::log(error) - std::log(lo.error)) / (std::log(hi.error) - std::log(lo.error));
      return std::exp(std::log(lo.cost) + f * (std::log(hi.cost) - std::log(lo.cost)));
    }
  }
  return curve.front().cost;  // a single point equal to error
}

std::string Table::markdown() const {
  std::string s;
  if (!title.empty()) s += "### " + title + "\n\n";
  s += "|";
  for (const auto& c : columns) s += " " + c + " |";
  s += "\n|";
  for (size_t i = 0; i < columns.size(); ++i) s += "---|";
  s += "\n";
  for (const auto& r : rows) {
    s += "|";
    for (const auto& c : r) s += " " + c + " |";
    s += "\n";
  }
  if (!notes.empty()) {
    s += "\n";
    for (const auto& n : notes) s += n + "\n";
  }
  return s + "\n";
}

std::string Table::tsv() const {
  std::string s;
  for (size_t i = 0; i < columns.size(); ++i) s += (i ? "\t" : "") + columns[i];
  s += "\n";
  for (const auto& r : rows) {
    for (size_t i = 0; i < r.size(); ++i) s += (i ? "\t" : "") + r[i];
    s += "\n";
  }
  return s;
}

std::string fmtNum(double v, int digits) {
  if (!std::isfinite(v)) return v > 0 ? "inf" : (v < 0 ? "-inf" : "nan");
  char buf[64];
  const double a = std::abs(v);
  if (a != 0.0 && (a < 1e-2 || a >= 1e5))
    std::snprintf(buf, sizeof buf, "%.*e", std::max(digits - 1, 0), v);
  else
    std::snprintf(buf, sizeof buf, "%.*g", std::max(digits, 1), v);
  return buf;
}

std::string fmtFixed(double v, int decimals) {
  if (!std::isfinite(v)) return v > 0 ? "inf" : (v < 0 ? "-inf" : "nan");
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace p3ds::bench
