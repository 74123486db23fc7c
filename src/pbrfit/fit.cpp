// The fit of the glTF factors (pbrfit/fit.h; the method in docs/GLTF.md §2.1). The search is
// Nelder–Mead (Nelder & Mead 1965, with the standard coefficients 1, 2, ½, ½) over
// (roughness, a, q = f0 / a, base scale) of gltf/pbr_fit.h's PbrFitFactors, started at the
// formulas' values and the level-0 fit's base scale.
// With ior 1.5 the dielectric's Fresnel runs from F0 = q · a · lin(specular) at normal incidence
// to F90 = a · m at grazing (m the specular colour's largest linear channel): a is the grazing
// strength, q the ratio F0 / F90 for a grey specular colour, q ∈ [0, 1] keeps f0 ≤ a; outside the box of
// valid values the objective is the boundary's plus a penalty, so the simplex stays inside without a
// constrained method.
#include "pbrfit/fit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "gltf/gltf_writer.h"

namespace p3ds {
namespace {

constexpr int kDim = 4;
using Vec = std::array<double, kDim>;

// The search space's box: roughness, a, q, base scale.
constexpr double kBaseLo = 0.3, kBaseHi = 1.5;
constexpr Vec kLo = {0.03, 0.0, 0.0, kBaseLo};
constexpr Vec kHi = {1.0, 1.0, 1.0, kBaseHi};

PbrFitFactors factorsOf(const Vec& x) {
  PbrFitFactors f;
  f.roughness = static_cast<float>(std::clamp(x[0], kLo[0], kHi[0]));
  f.specular_factor = static_cast<float>(std::clamp(x[1], kLo[1], kHi[1]));
  f.f0 = f.specular_factor * static_cast<float>(std::clamp(x[2], kLo[2], kHi[2]));
  f.base_scale = static_cast<float>(std::clamp(x[3], kLo[3], kHi[3]));
  return f;
}

double outside(const Vec& x) {
  double d = 0.0;
  for (int i = 0; i < kDim; ++i) d += std::max(kLo[i] - x[i], 0.0) + std::max(x[i] - kHi[i], 0.0);
  return d;
}

double meanDelta(const std::vector<Lab>& phong, const std::vector<glm::dvec3>& gltf) {
  // phong and gltf have one entry per pixel of the region.
  if (phong.empty()) return 0.0;
  double s = 0.0;
  for (size_t i = 0; i < phong.size(); ++i) s += deltaE2000(phong[i], labFromSrgb(gltf[i]));
  return s / static_cast<double>(phong.size());
}

}  // namespace

std::vector<SwatchLighting> fitLightings() {
  return {slotLighting(), keyLighting(15.0), keyLighting(45.0), keyLighting(75.0)};
}

std::vector<FitColor> fitColors() {
  const glm::vec3 spec(229.0f / 255.0f);
  return {{glm::vec3(150.0f / 255.0f), spec},
          {glm::vec3(0.75f, 0.15f, 0.1f), spec},
          {glm::vec3(0.1f), glm::vec3(1.0f)}};
}

Material fitMaterial(int shader, float glossiness, float level, float soften, const FitColor& c) {
  Material m;
  m.name = "fit";
  m.shader = shader == 1 ? Shader::Blinn : Shader::Phong;
  m.glossiness = glossiness;
  m.specular_level = level;
  m.soften = soften;
  m.k_mode = KMode::Soften;
  m.diffuse = m.ambient = c.diffuse;
  m.specular = c.specular;
  return m;
}

FitObjective::FitObjective(int shader, float glossiness, float level, float soften, const FitOptions& o)
    : lightings_(fitLightings()), level_(level), weight_(o.highlight_weight) {
  const std::vector<SwatchPixel> coarse = swatchPixels(o.size), fine = swatchPixels(o.highlight_size);
  for (const FitColor& c : fitColors())
    for (size_t l = 0; l < lightings_.size(); ++l) {
      Case k;
      k.m = fitMaterial(shader, glossiness, level, soften, c);
      k.lighting = l;
      k.whole.lit = litPixels(coarse, lightings_[l]);
      for (const PhongPixel& p : phongSwatch(k.m, coarse, lightings_[l]))
        k.whole.phong.push_back(labFromSrgb(p.display));
      const std::vector<PhongPixel> ph = phongSwatch(k.m, fine, lightings_[l]);
      std::vector<size_t> region;
      for (size_t i = 0; i < ph.size(); ++i)
        if (ph[i].specular > o.highlight_threshold) region.push_back(i);
      const size_t step =
          std::max<size_t>(1, (region.size() + o.max_highlight_pixels - 1) / o.max_highlight_pixels);
      std::vector<SwatchPixel> hpx;
      for (size_t j = 0; j < region.size(); j += step) {
        hpx.push_back(fine[region[j]]);
        k.highlight.phong.push_back(labFromSrgb(ph[region[j]].display));
      }
      k.highlight.lit = litPixels(hpx, lightings_[l]);
      cases_.push_back(std::move(k));
    }
  formulas_ = formulasPbrFit(cases_.front().m);
}

FitObjective::Value FitObjective::evaluate(const PbrFitFactors* f) const {
  Value v;
  size_t with_highlight = 0;
  for (const Case& k : cases_) {
    PbrApprox p = pbrApproximation(k.m, PbrMode::Formulas);
    if (f) applyPbrFit(*f, p);
    const GltfPbr g = gltfPbrOf(p);
    const double mean = meanDelta(k.whole.phong, gltfSwatch(g, k.whole.lit));
    double hl = 0.0;
    if (!k.highlight.phong.empty()) {
      hl = meanDelta(k.highlight.phong, gltfSwatch(g, k.highlight.lit));
      ++with_highlight;
    }
    v.mean += mean;
    v.highlight += hl;
    v.objective += mean + weight_ * hl;
  }
  const double n = static_cast<double>(cases_.size());
  v.mean /= n;
  v.objective /= n;
  v.highlight = with_highlight ? v.highlight / static_cast<double>(with_highlight) : 0.0;
  return v;
}

PbrFitCell fitCell(int shader, float glossiness, float level, float soften, float base_scale,
                   const FitOptions& o, FitObjective::Value* fitted, FitObjective::Value* formulas) {
  const FitObjective obj(shader, glossiness, level, soften, o);
  const PbrFitFactors start = obj.formulas();
  PbrFitCell cell;
  const FitObjective::Value v0 = obj.formulasValue();
  if (formulas) *formulas = v0;
  cell.objective_formulas = static_cast<float>(v0.objective);
  if (!obj.hasHighlight()) {
    // No highlight: the specular factors do nothing; the base scale by golden-section search.
    auto at = [&](double b) {
      PbrFitFactors f = start;
      f.base_scale = static_cast<float>(b);
      return obj(f).objective;
    };
    const double r = (std::sqrt(5.0) - 1.0) / 2.0;
    double a = kBaseLo, b = kBaseHi;
    double c = b - r * (b - a), d = a + r * (b - a), fc = at(c), fd = at(d);
    for (int i = 0; i < 40 && b - a > 1e-4; ++i) {
      if (fc < fd) {
        b = d, d = c, fd = fc, c = b - r * (b - a), fc = at(c);
      } else {
        a = c, c = d, fc = fd, d = a + r * (b - a), fd = at(d);
      }
    }
    cell.f = start;
    cell.f.base_scale = static_cast<float>(fc < fd ? c : d);
    const FitObjective::Value v = obj(cell.f);
    if (fitted) *fitted = v;
    cell.objective = static_cast<float>(v.objective);
    return cell;
  }
  auto eval = [&](const Vec& x) { return obj(factorsOf(x)).objective + 100.0 * outside(x); };
  std::array<Vec, kDim + 1> s;
  std::array<double, kDim + 1> fs;
  // The base scale starts at the level-0 fit's; its first step reaches 1, the formulas' value.
  const double b0 = static_cast<double>(base_scale);
  s[0] = {static_cast<double>(start.roughness), static_cast<double>(start.specular_factor), 0.04, b0};
  const double b_step = std::abs(1.0 - b0) > 0.02 ? 1.0 - b0 : 0.1;
  const Vec step = {0.15, 0.25, 0.3, b_step};
  for (int i = 0; i < kDim; ++i) {
    s[i + 1] = s[0];
    // Toward the box's inside, so every vertex starts valid.
    s[i + 1][i] += s[0][i] + step[i] <= kHi[i] ? step[i] : -step[i];
  }
  int evals = 0;
  for (int i = 0; i <= kDim; ++i) fs[i] = eval(s[i]), ++evals;
  while (evals < o.max_evaluations) {
    std::array<int, kDim + 1> idx;
    std::iota(idx.begin(), idx.end(), 0);
    std::sort(idx.begin(), idx.end(), [&](int a, int b) { return fs[a] < fs[b]; });
    std::array<Vec, kDim + 1> s2;
    std::array<double, kDim + 1> f2;
    for (int i = 0; i <= kDim; ++i) s2[i] = s[idx[i]], f2[i] = fs[idx[i]];
    s = s2, fs = f2;
    if (fs[kDim] - fs[0] < o.tolerance) break;
    Vec c{};
    for (int i = 0; i < kDim; ++i)
      for (int j = 0; j < kDim; ++j) c[j] += s[i][j] / kDim;
    auto along = [&](double t) {
      Vec x;
      for (int j = 0; j < kDim; ++j) x[j] = c[j] + t * (s[kDim][j] - c[j]);
      return x;
    };
    const Vec xr = along(-1.0);
    const double fr = eval(xr);
    ++evals;
    if (fr < fs[0]) {
      const Vec xe = along(-2.0);
      const double fe = eval(xe);
      ++evals;
      if (fe < fr)
        s[kDim] = xe, fs[kDim] = fe;
      else
        s[kDim] = xr, fs[kDim] = fr;
    } else if (fr < fs[kDim - 1]) {
      s[kDim] = xr, fs[kDim] = fr;
    } else {
      const bool outer = fr < fs[kDim];
      const Vec xc = along(outer ? -0.5 : 0.5);
      const double fc = eval(xc);
      ++evals;
      if (fc < (outer ? fr : fs[kDim])) {
        s[kDim] = xc, fs[kDim] = fc;
      } else {
        for (int i = 1; i <= kDim; ++i) {
          for (int j = 0; j < kDim; ++j) s[i][j] = s[0][j] + 0.5 * (s[i][j] - s[0][j]);
          fs[i] = eval(s[i]);
          ++evals;
        }
      }
    }
  }
  const int best = static_cast<int>(std::min_element(fs.begin(), fs.end()) - fs.begin());
  cell.f = factorsOf(s[best]);
  const FitObjective::Value v = obj(cell.f);
  if (fitted) *fitted = v;
  cell.objective = static_cast<float>(v.objective);
  return cell;
}

PbrFitGrid defaultPbrFitGrid() {
  PbrFitGrid g;
  for (int i = 0; i <= 10; ++i) g.glossiness.push_back(static_cast<float>(i) / 10.0f);
  g.level = {0.0f, 0.25f, 0.5f, 1.0f, 2.0f, 4.0f, 9.99f};
  g.soften = {0.0f, 0.5f, 1.0f};
  return g;
}

}  // namespace p3ds
