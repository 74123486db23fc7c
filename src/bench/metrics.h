#pragma once
// Error metrics, robust timing summaries and result tables for `phong3ds bench`.
//
// Images are compared as displayed: each channel clamped to [0, 1] first (what a PNG holds,
// docs/SCENE.md), NaN counted as 0. RMSE is over all pixels and all three channels; the maximum
// absolute error is the largest single-channel difference.
#include <string>
#include <vector>

#include "image/image.h"

namespace p3ds::bench {

struct ImageError {
  double rmse = 0.0;
  double max_abs = 0.0;
};

// a and reference must have the same size (else rmse = max_abs = +inf).
ImageError imageError(const ImageF& a, const ImageF& reference);

// Median (mean of the middle two for an even count); 0 for an empty list.
double median(std::vector<double> v);

// A measured curve: cost (e.g. seconds) against error, both > 0.
struct CurvePoint {
  double cost = 0.0, error = 0.0;
};

// The cost at which the curve reaches `error`, interpolating linearly in log-log between the two
// neighbouring points of the curve sorted by error (the curve should fall as cost rises).
// Returns a negative number when `error` is outside the curve's error range (no extrapolation).
double costAtError(std::vector<CurvePoint> curve, double error);

// A result table, written both as Markdown (for docs/PERFORMANCE.md) and as TSV.
struct Table {
  std::string title;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> notes;  // printed under the Markdown table

  std::string markdown() const;
  std::string tsv() const;
};

// "1.23e-03"-style formatting with `digits` significant digits, or fixed for moderate values.
std::string fmtNum(double v, int digits = 3);
std::string fmtFixed(double v, int decimals);

}  // namespace p3ds::bench
