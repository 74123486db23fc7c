#pragma once
// The sRGB transfer functions (IEC 61966-2-1), one channel at a time, in double and in float
// (the tracer's per-sample form; the same formulas in float arithmetic).
//
//   decode (EOTF, display → linear): c ≤ 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055)^2.4
//   encode (OETF, linear → display): c ≤ 0.0031308 ? 12.92 c : 1.055 c^(1/2.4) − 0.055
//
// Values ≤ 0 (and NaN) give 0; values above 1 follow the same curve (a light's colour times its
// multiplier, an EXR's values): callers that want [0, 1] clamp.

namespace p3ds {

double srgbDecode(double display);
double srgbEncode(double linear);
float srgbDecode(float display);
float srgbEncode(float linear);

}  // namespace p3ds
