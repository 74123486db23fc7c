#pragma once
// Perceptual colour difference: sRGB → CIELAB and the CIEDE2000 difference ΔE00, per colour and
// per pixel of two images (docs/MODEL.md §16 states every formula).
//
//  - sRGB (IEC 61966-2-1): display value → linear by the sRGB EOTF, linear RGB → CIE XYZ by the
//    standard's matrix; the white point is the matrix applied to (1, 1, 1) (D65: X 0.9505,
//    Y 1, Z 1.0890), so sRGB white is L = 100, a = b = 0 exactly.
//  - CIELAB (CIE 15): L = 116 f(Y/Yn) − 16, a = 500 (f(X/Xn) − f(Y/Yn)), b = 200 (f(Y/Yn) − f(Z/Zn)),
//    f(t) = t^(1/3) above (6/29)³, else t/(3 (6/29)²) + 4/29.
//  - ΔE00 exactly as Sharma, Wu & Dalal (2005), "The CIEDE2000 color-difference formula:
//    implementation notes, supplementary test data and mathematical observations", Color Res.
//    Appl. 30(1), eqs. (1)–(22), with kL = kC = kH = 1: hue angles in [0°, 360°) and 0 where
//    a' = b = 0; Δh' and the mean hue by the paper's rules for a difference above 180° and for
//    a zero chroma product.
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "image/image.h"

namespace p3ds {

struct Lab {
  double L = 0.0, a = 0.0, b = 0.0;
};

// Linear sRGB (any finite values; the curve of f extends below 0 and above 1) → CIELAB.
Lab labFromLinearSrgb(glm::dvec3 linear);
// Display-encoded sRGB, each channel clamped to [0,1] (NaN → 0), → CIELAB.
Lab labFromSrgb(glm::dvec3 display);
// An 8-bit sRGB colour (value/255 display-encoded) → CIELAB.
Lab labFromSrgb8(uint8_t r, uint8_t g, uint8_t b);

// CIEDE2000 (kL = kC = kH = 1). Symmetric, 0 for equal colours, ≥ 0.
double deltaE2000(const Lab& x, const Lab& y);

// Per pixel ΔE00 of two images of one size, each pixel taken as the 8-bit value a PNG stores
// (toByte() of each channel, image/image.h), so that the numbers are those of the written files.
// `mask` (optional, width·height entries, row-major): pixels with 0 are left out of the
// statistics (their ΔE is still computed). With no pixel counted, every statistic is 0.
struct DeltaEImage {
  int width = 0, height = 0;
  std::vector<double> delta;  // width·height, row-major
  size_t counted = 0;         // pixels in the statistics
  double mean = 0.0;
  double p95 = 0.0;  // the 95th percentile, nearest rank: the ⌈0.95·n⌉-th smallest of n values
  double max = 0.0;
};
// Returns false (and leaves out untouched) when the sizes differ or the mask has the wrong size.
bool deltaEImages(const ImageF& x, const ImageF& y, const std::vector<uint8_t>* mask, DeltaEImage& out);

// The grey scale of every ΔE map the project writes (`phong3ds compare`'s .delta.png, figure 8):
// ΔE00 0 is black, kDeltaEWhite or more white, linear between, so a PNG stores
// round(255 · min(ΔE, 20) / 20).
inline constexpr double kDeltaEWhite = 20.0;
// That image of `d`: d.width × d.height, every pixel (masked or not), grey min(ΔE, 20) / 20.
ImageF deltaEGrey(const DeltaEImage& d);

// The nearest-rank percentile p ∈ (0, 100] of `values` (reordered): the ⌈p/100·n⌉-th smallest;
// 0 for no values.
double percentileNearestRank(std::vector<double>& values, double p);

}  // namespace p3ds
