#include "core/srgb.h"

#include <cmath>

namespace p3ds {

double srgbDecode(double c) {
  if (!(c > 0.0)) return 0.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

double srgbEncode(double c) {
  if (!(c > 0.0)) return 0.0;
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

float srgbDecode(float c) {
  if (!(c > 0.0f)) return 0.0f;
  if (c <= 0.04045f) return c / 12.92f;
  return std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float srgbEncode(float c) {
  if (!(c > 0.0f)) return 0.0f;
  if (c <= 0.0031308f) return 12.92f * c;
  return 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

}  // namespace p3ds
