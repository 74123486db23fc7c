// See float_text.h. std::to_chars without a precision is the shortest round-trip form; the
// parse back is exact (correctly rounded), so the double prints as that same decimal.
#include "core/float_text.h"

#include <charconv>
#include <cmath>

namespace p3ds {

std::optional<double> shortestDouble(float f) {
  if (!std::isfinite(f)) return std::nullopt;
  char buf[32];
  const auto w = std::to_chars(buf, buf + sizeof buf, f);
  double d = 0.0;
  std::from_chars(buf, w.ptr, d);
  return d;
}

}  // namespace p3ds
