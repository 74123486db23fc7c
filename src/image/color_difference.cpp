// sRGB → CIELAB and CIEDE2000 (image/color_difference.h). The ΔE00 steps follow Sharma, Wu &
// Dalal (2005), eqs. (1)–(22), in their order and with their symbols (primes as a suffix 'p').
#include "image/color_difference.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/srgb.h"

namespace p3ds {
namespace {

constexpr double kPiD = 3.14159265358979323846;
constexpr double kDeg = kPiD / 180.0;

// The sRGB EOTF (core/srgb.h) of one display value, clamped to [0, 1].
double decode(double c) { return c >= 1.0 ? 1.0 : srgbDecode(c); }

// CIE 15 f(t): the cube root above (6/29)³, its tangent line below.
double labF(double t) {
  constexpr double d = 6.0 / 29.0;
  return t > d * d * d ? std::cbrt(t) : t / (3.0 * d * d) + 4.0 / 29.0;
}

// The IEC 61966-2-1 matrix, linear sRGB → XYZ, and its white (the rows' sums).
constexpr double kM[3][3] = {{0.4124, 0.3576, 0.1805}, {0.2126, 0.7152, 0.0722}, {0.0193, 0.1192, 0.9505}};
constexpr double kXn = kM[0][0] + kM[0][1] + kM[0][2];
constexpr double kYn = kM[1][0] + kM[1][1] + kM[1][2];
constexpr double kZn = kM[2][0] + kM[2][1] + kM[2][2];

// Hue angle in degrees, [0, 360); 0 when both coordinates are 0 (eq. 4).
double hueDeg(double b, double ap) {
  if (ap == 0.0 && b == 0.0) return 0.0;
  double h = std::atan2(b, ap) / kDeg;
  if (h < 0.0) h += 360.0;
  return h;
}

}  // namespace

Lab labFromLinearSrgb(glm::dvec3 c) {
  const double X = kM[0][0] * c.x + kM[0][1] * c.y + kM[0][2] * c.z;
  const double Y = kM[1][0] * c.x + kM[1][1] * c.y + kM[1][2] * c.z;
  const double Z = kM[2][0] * c.x + kM[2][1] * c.y + kM[2][2] * c.z;
  const double fx = labF(X / kXn), fy = labF(Y / kYn), fz = labF(Z / kZn);
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

Lab labFromSrgb(glm::dvec3 d) { return labFromLinearSrgb({decode(d.x), decode(d.y), decode(d.z)}); }

Lab labFromSrgb8(uint8_t r, uint8_t g, uint8_t b) {
  // decode(v/255) of every byte, computed once (the values labFromSrgb takes).
  static const std::array<double, 256> lin = [] {
    std::array<double, 256> t{};
    for (size_t i = 0; i < t.size(); ++i) t[i] = decode(static_cast<double>(i) / 255.0);
    return t;
  }();
  return labFromLinearSrgb({lin[r], lin[g], lin[b]});
}

double deltaE2000(const Lab& x, const Lab& y) {
  // (2)–(5): C*, the mean chroma, G, a', C', h'.
  const double C1 = std::hypot(x.a, x.b), C2 = std::hypot(y.a, y.b);
  const double Cbar = 0.5 * (C1 + C2);
  const double Cbar7 = std::pow(Cbar, 7.0), k25_7 = 6103515625.0;  // 25⁷
  const double G = 0.5 * (1.0 - std::sqrt(Cbar7 / (Cbar7 + k25_7)));
  const double a1p = (1.0 + G) * x.a, a2p = (1.0 + G) * y.a;
  const double C1p = std::hypot(a1p, x.b), C2p = std::hypot(a2p, y.b);
  const double h1p = hueDeg(x.b, a1p), h2p = hueDeg(y.b, a2p);

  // (8)–(11): ΔL', ΔC', Δh', ΔH'.
  const double dLp = y.L - x.L;
  const double dCp = C2p - C1p;
  const double CpProd = C1p * C2p;
  double dhp = 0.0;
  if (CpProd != 0.0) {
    dhp = h2p - h1p;
    if (dhp > 180.0)
      dhp -= 360.0;
    else if (dhp < -180.0)
      dhp += 360.0;
  }
  const double dHp = 2.0 * std::sqrt(CpProd) * std::sin(0.5 * dhp * kDeg);

  // (12)–(14): the means L̄', C̄', h̄'.
  const double Lbarp = 0.5 * (x.L + y.L);
  const double Cbarp = 0.5 * (C1p + C2p);
  double hbarp = h1p + h2p;
  if (CpProd != 0.0) {
    if (std::abs(h1p - h2p) <= 180.0)
      hbarp = 0.5 * (h1p + h2p);
    else if (h1p + h2p < 360.0)
      hbarp = 0.5 * (h1p + h2p + 360.0);
    else
      hbarp = 0.5 * (h1p + h2p - 360.0);
  }

  // (15)–(21): T, Δθ, R_C, S_L, S_C, S_H, R_T.
  const double T = 1.0 - 0.17 * std::cos((hbarp - 30.0) * kDeg) + 0.24 * std::cos(2.0 * hbarp * kDeg) +
                   0.32 * std::cos((3.0 * hbarp + 6.0) * kDeg) - 0.20 * std::cos((4.0 * hbarp - 63.0) * kDeg);
  const double dtheta = 30.0 * std::exp(-((hbarp - 275.0) / 25.0) * ((hbarp - 275.0) / 25.0));
  const double Cbarp7 = std::pow(Cbarp, 7.0);
  const double RC = 2.0 * std::sqrt(Cbarp7 / (Cbarp7 + k25_7));
  const double l50 = (Lbarp - 50.0) * (Lbarp - 50.0);
  const double SL = 1.0 + 0.015 * l50 / std::sqrt(20.0 + l50);
  const double SC = 1.0 + 0.045 * Cbarp;
  const double SH = 1.0 + 0.015 * Cbarp * T;
  const double RT = -std::sin(2.0 * dtheta * kDeg) * RC;

  // (22), kL = kC = kH = 1.
  const double l = dLp / SL, c = dCp / SC, h = dHp / SH;
  return std::sqrt(std::max(0.0, l * l + c * c + h * h + RT * c * h));
}

double percentileNearestRank(std::vector<double>& v, double p) {
  if (v.empty()) return 0.0;
  const double rank = std::ceil(p / 100.0 * static_cast<double>(v.size()));
  const size_t k = static_cast<size_t>(std::clamp(rank, 1.0, static_cast<double>(v.size()))) - 1;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

bool deltaEImages(const ImageF& x, const ImageF& y, const std::vector<uint8_t>* mask, DeltaEImage& out) {
  if (x.width != y.width || x.height != y.height || x.width < 0 || x.height < 0) return false;
  const size_t n = static_cast<size_t>(x.width) * static_cast<size_t>(x.height);
  if (mask && mask->size() != n) return false;
  if (x.rgb.size() != 3 * n || y.rgb.size() != 3 * n) return false;
  DeltaEImage r;
  r.width = x.width;
  r.height = x.height;
  r.delta.resize(n);
  std::vector<double> counted;
  counted.reserve(n);
  double sum = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const float* p = &x.rgb[3 * i];
    const float* q = &y.rgb[3 * i];
    const uint8_t bx[3] = {toByte(p[0]), toByte(p[1]), toByte(p[2])};
    const uint8_t by[3] = {toByte(q[0]), toByte(q[1]), toByte(q[2])};
    // Equal bytes (the background, clipped white) are 0 without the formula.
    const double d = (bx[0] == by[0] && bx[1] == by[1] && bx[2] == by[2])
                         ? 0.0
                         : deltaE2000(labFromSrgb8(bx[0], bx[1], bx[2]), labFromSrgb8(by[0], by[1], by[2]));
    r.delta[i] = d;
    if (mask && !(*mask)[i]) continue;
    counted.push_back(d);
    sum += d;
    r.max = std::max(r.max, d);
  }
  r.counted = counted.size();
  if (!counted.empty()) {
    r.mean = sum / static_cast<double>(counted.size());
    r.p95 = percentileNearestRank(counted, 95.0);
  }
  out = std::move(r);
  return true;
}

ImageF deltaEGrey(const DeltaEImage& d) {
  ImageF img(d.width, d.height);
  if (img.rgb.size() != 3 * d.delta.size()) return img;
  for (size_t k = 0; k < d.delta.size(); ++k) {
    const float v = static_cast<float>(std::min(d.delta[k], kDeltaEWhite) / kDeltaEWhite);
    img.rgb[3 * k] = img.rgb[3 * k + 1] = img.rgb[3 * k + 2] = v;
  }
  return img;
}

}  // namespace p3ds
