// Interpolation of the fitted PBR table (gltf/pbr_fit.h; the method in docs/GLTF.md §2.1).
#include "gltf/pbr_fit.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "gltf/gltf_writer.h"
#include "model/shading.h"

namespace p3ds {
namespace {

#include "gltf/pbr_fit_table.inc"

// The cell [i, i + 1] of a sorted axis holding v (clamped to the axis), and v's weight t of i + 1.
void fitLocate(const float* axis, int n, float v, int& i, float& t) {
  if (n == 1 || !(v > axis[0])) {
    i = 0, t = 0.0f;
    return;
  }
  if (v >= axis[n - 1]) {
    i = n - 2, t = 1.0f;
    return;
  }
  i = static_cast<int>(std::upper_bound(axis, axis + n, v) - axis) - 1;
  t = (v - axis[i]) / (axis[i + 1] - axis[i]);
}

float fitClamp01(float v) { return std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f; }

}  // namespace

PbrFitTableView pbrFitTable() {
  return {kPbrFitGlossiness, static_cast<int>(std::size(kPbrFitGlossiness)),
          kPbrFitLevel,      static_cast<int>(std::size(kPbrFitLevel)),
          kPbrFitSoften,     static_cast<int>(std::size(kPbrFitSoften)),
          &kPbrFitCells[0]};
}

PbrFitPoint pbrFitPoint(const Material& m) {
  PbrFitPoint p;
  p.shader = m.shader == Shader::Blinn ? 1 : 0;
  // The glossiness whose exponent is the material's (n = 2^(10 g), × 4 for Blinn): the same value
  // for a material without an exponent override.
  double n = specularExponent(m);
  if (!std::isfinite(n) || n < 1.0) n = 1.0;
  const double g = std::log2(n / (p.shader == 1 ? 4.0 : 1.0)) / 10.0;
  p.glossiness = static_cast<float>(std::clamp(g, 0.0, 1.0));
  p.level = std::isfinite(m.specular_level) ? std::clamp(m.specular_level, 0.0f, 9.99f) : 0.0f;
  p.soften = m.k_mode == KMode::Soften ? fitClamp01(m.soften) : 0.0f;
  return p;
}

PbrFitFactors interpolatePbrFit(const PbrFitTableView& t, const PbrFitPoint& p) {
  int ig, il, is;
  float tg, tl, ts;
  fitLocate(t.glossiness, t.n_glossiness, p.glossiness, ig, tg);
  fitLocate(t.level, t.n_level, p.level, il, tl);
  fitLocate(t.soften, t.n_soften, p.soften, is, ts);
  PbrFitFactors r{0.0f, 0.0f, 0.0f, 0.0f};
  for (int c = 0; c < 8; ++c) {
    const int dg = c & 1, dl = (c >> 1) & 1, ds = (c >> 2) & 1;
    const float w = (dg ? tg : 1.0f - tg) * (dl ? tl : 1.0f - tl) * (ds ? ts : 1.0f - ts);
    if (w == 0.0f) continue;
    const PbrFitFactors& f = t.cell(p.shader, std::min(ig + dg, t.n_glossiness - 1),
                                    std::min(il + dl, t.n_level - 1), std::min(is + ds, t.n_soften - 1))
                                 .f;
    r.roughness += w * f.roughness;
    r.specular_factor += w * f.specular_factor;
    r.f0 += w * f.f0;
    r.base_scale += w * f.base_scale;
  }
  return r;
}

PbrFitFactors formulasPbrFit(const Material& m) {
  const PbrApprox p = pbrApproximation(m, PbrMode::Formulas);
  PbrFitFactors f;
  f.roughness = p.roughness;
  f.specular_factor = p.specular_factor;
  f.f0 = 0.04f * p.specular_factor;
  f.base_scale = 1.0f;
  return f;
}

void applyPbrFit(const PbrFitFactors& f, PbrApprox& p) {
  p.roughness = fitClamp01(f.roughness);
  const float m = std::max({p.specular_color[0], p.specular_color[1], p.specular_color[2], 0.0f});
  const float a = fitClamp01(f.specular_factor);
  const float f0 = std::isfinite(f.f0) ? std::clamp(f.f0, 0.0f, a) : 0.0f;
  // The base scale, no more than brings the largest channel to 1: the hue is kept.
  const float top = std::max({p.base_color[0], p.base_color[1], p.base_color[2]});
  float bs = std::isfinite(f.base_scale) ? std::max(f.base_scale, 0.0f) : 1.0f;
  if (top > 0.0f) bs = std::min(bs, 1.0f / top);
  // specularFactor a·m and specularColorFactor f0/(0.04·a·m)·lin(specular): F0 =
  // min(0.04·specularColorFactor, 1)·specularFactor = f0·lin(specular) (f0 ≤ a: never clipped),
  // F90 = a·m. Without a highlight (a·m = 0) the colour keeps the formulas' value.
  p.specular_factor = fitClamp01(a * m);
  const float cs = p.specular_factor > 0.0f ? f0 / (0.04f * p.specular_factor) : 1.0f;
  for (int i = 0; i < 3; ++i) {
    p.specular_color[i] *= cs;
    p.base_color[i] = fitClamp01(p.base_color[i] * bs);
  }
}

}  // namespace p3ds
