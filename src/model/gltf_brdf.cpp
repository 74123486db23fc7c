// The glTF 2.0 BRDF (model/gltf_brdf.h, docs/MODEL.md §15).
#include "model/gltf_brdf.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace p3ds {
namespace {

double clean(double v, double lo, double hi, double fallback) {
  return std::isfinite(v) ? std::clamp(v, lo, hi) : fallback;
}

// v / |v| scaled by its largest component first (tiny or huge finite vectors work); false for a
// zero or non-finite vector.
bool unit(glm::dvec3 v, glm::dvec3& out) {
  const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  if (!(m > 0.0) || !std::isfinite(m)) return false;
  v /= m;
  out = v / std::sqrt(glm::dot(v, v));
  return true;
}

double maxValue(glm::dvec3 c) { return std::max({c.x, c.y, c.z}); }

}  // namespace

double iorF0(double ior) {
  if (std::isinf(ior)) return 1.0;
  const double r = (ior - 1.0) / (ior + 1.0);
  return r * r;
}

GltfBrdfParams gltfBrdfParams(const GltfPbr& m, glm::vec3 base_color) {
  GltfBrdfParams p;
  for (int i = 0; i < 3; ++i) p.base[i] = clean(static_cast<double>(base_color[i]), 0.0, 1.0, 1.0);
  p.metallic = clean(static_cast<double>(m.metallic), 0.0, 1.0, 1.0);
  const double r = clean(static_cast<double>(m.roughness), 0.0, 1.0, 1.0);
  p.alpha2 = r * r * r * r;
  const double ior = std::isnan(m.ior) ? 1.5 : std::max(static_cast<double>(m.ior), 0.0);
  const double f0 = iorF0(ior);
  const double spec = clean(static_cast<double>(m.specular), 0.0, 1.0, 1.0);
  for (int i = 0; i < 3; ++i) {
    const double sc = clean(static_cast<double>(m.specular_color[i]), 0.0, HUGE_VAL, 1.0);
    p.f0_dielectric[i] = std::min(f0 * sc, 1.0) * spec;
  }
  p.f90_dielectric = spec;
  return p;
}

double ggxD(double alpha2, double NH, double sin2_NH) {
  if (!(NH > 0.0) || !(alpha2 > 0.0)) return 0.0;
  const double d = alpha2 * NH * NH + sin2_NH;  // = (N·H)²(α² − 1) + 1 for unit vectors
  return alpha2 / (kPi * d * d);
}

double smithVisibility(double alpha2, double NL, double NV) {
  if (!(NL > 0.0) || !(NV > 0.0)) return 0.0;
  const double lv = NL * std::sqrt(alpha2 + (1.0 - alpha2) * NV * NV);
  const double ll = NV * std::sqrt(alpha2 + (1.0 - alpha2) * NL * NL);
  return 0.5 / (lv + ll);
}

glm::dvec3 schlickFresnel(glm::dvec3 F0, glm::dvec3 F90, double VH) {
  const double x = 1.0 - std::min(std::abs(VH), 1.0);
  const double x2 = x * x, w = x2 * x2 * x;
  return F0 + (F90 - F0) * w;
}

GltfBrdfValue gltfBrdf(const GltfBrdfParams& p, glm::dvec3 N, glm::dvec3 L, glm::dvec3 V) {
  GltfBrdfValue out;
  glm::dvec3 n, l, v, h;
  if (!unit(N, n) || !unit(L, l) || !unit(V, v)) return out;
  const double NL = glm::dot(n, l), NV = glm::dot(n, v);
  if (!(NL > 0.0) || !(NV > 0.0)) return out;
  // L + V is not zero here: both are on N's side.
  if (!unit(l + v, h)) return out;
  const double NH = glm::dot(n, h), VH = glm::dot(v, h);
  const glm::dvec3 c = glm::cross(n, h);
  const double VD = smithVisibility(p.alpha2, NL, NV) * ggxD(p.alpha2, NH, glm::dot(c, c));
  const glm::dvec3 F_d = schlickFresnel(p.f0_dielectric, glm::dvec3(p.f90_dielectric), VH);
  const glm::dvec3 F_m = schlickFresnel(p.base, glm::dvec3(1.0), VH);
  const double m = p.metallic;
  out.diffuse = (1.0 - m) * (1.0 - maxValue(F_d)) * p.base / kPi;
  out.specular = ((1.0 - m) * F_d + m * F_m) * VD;
  return out;
}

GltfFast makeGltfFast(const GltfBrdfParams& p) {
  GltfFast g;
  g.base = glm::vec3(p.base);
  g.f0_d = glm::vec3(p.f0_dielectric);
  g.f90_d = static_cast<float>(p.f90_dielectric);
  g.metallic = static_cast<float>(p.metallic);
  g.alpha2 = static_cast<float>(p.alpha2);
  g.diffuse_weight = glm::vec3((1.0 - p.metallic) * p.base / kPi);
  return g;
}

GltfFastValue gltfBrdfFast(const GltfFast& g, glm::vec3 N, glm::vec3 L, glm::vec3 V) {
  GltfFastValue out;
  const float NL = glm::dot(N, L), NV = glm::dot(N, V);
  if (!(NL > 0.0f) || !(NV > 0.0f)) return out;
  const glm::vec3 Hs = L + V;
  const glm::vec3 H = Hs / std::sqrt(glm::dot(Hs, Hs));  // |L + V| > 0: both on N's side
  const float NH = glm::dot(N, H), VH = std::min(std::abs(glm::dot(V, H)), 1.0f);
  const glm::vec3 c = glm::cross(N, H);
  const float a2 = g.alpha2;
  float VD = 0.0f;
  if (a2 > 0.0f && NH > 0.0f) {
    const float d = a2 * NH * NH + glm::dot(c, c);
    const float lv = NL * std::sqrt(a2 + (1.0f - a2) * NV * NV);
    const float ll = NV * std::sqrt(a2 + (1.0f - a2) * NL * NL);
    VD = 0.5f * a2 / (static_cast<float>(kPi) * d * d * (lv + ll));
  }
  const float x = 1.0f - VH, x2 = x * x, w = x2 * x2 * x;
  const glm::vec3 F_d = g.f0_d + (glm::vec3(g.f90_d) - g.f0_d) * w;
  const glm::vec3 F_m = g.base + (glm::vec3(1.0f) - g.base) * w;
  const float m = g.metallic;
  out.diffuse = (1.0f - std::max({F_d.x, F_d.y, F_d.z})) * g.diffuse_weight;
  out.specular = ((1.0f - m) * F_d + m * F_m) * VD;
  return out;
}

glm::vec3 srgbEncode(glm::vec3 c) { return {srgbEncode(c.x), srgbEncode(c.y), srgbEncode(c.z)}; }

}  // namespace p3ds
