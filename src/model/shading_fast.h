#pragma once
// The tracer's fast path of the shading law of model/shading.h: the same steps, in float, with
// the per-material choices made once (FastMaterial) and inlined into the caller's sample loop.
//
// Why a second evaluation of one law: a preview shades millions of samples, and the double
// path with its per-input sanitising costs ≈ 100 ns a sample where this costs ≈ 15–25 ns.
// Its inputs come from a float tracer (hit point, normal and view direction carry a relative
// error of ~1e-7 each), so the highlight x^n already has a relative error of ~n·1e-7 before
// any shading; evaluating the cosine and the power in float adds an error of the same order
// (tests/model/shading_fast_test.cpp measures it against shadeReference()). Everything else in
// the project — the converter, the JSON schema, the accuracy stress test — uses shading.h.
//
// Preconditions (the caller checks them once, not per sample; fastLightOk() and the tracer's
// scene preparation): N and V unit length and finite; light colours finite, ≥ 0 and ≤ 1e30.
// The law's ill-conditioned corners are not evaluated here: when N·L is within 1e-4 of 0 (the
// gate and the soften factor need N·L's relative accuracy) or, for Blinn, when L + V nearly
// cancels, accumulateLightFast() adds nothing and returns false, and the caller evaluates that
// light with the exact accumulateLight(). finishFast() is finish() in float: the same cleaning
// (non-finite → 0, counted; clamps), the same self-illumination and opacity rules.
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "model/shading.h"

namespace p3ds {

// Every SpecularPath in one form: lobe = kout·x^n with x = kin·c·soft(N·L), where
// soft = r(2 − r), r = N·L/soften, applies only where N·L < soften (soften is 0, i.e. never,
// outside the *Soften paths): Soften kin = kout = 1; Inside kin = k; Outside kout = k; None kout = 0.
struct FastMaterial {
  SpecularPath path = SpecularPath::None;
  bool blinn = false;
  float n = 1.0f, soften = 0.0f, inv_soften = 0.0f, kin = 1.0f, kout = 0.0f;
};

inline FastMaterial makeFastMaterial(const PreparedMaterial& pm) {
  FastMaterial f;
  f.path = pm.path;
  f.blinn = pm.path == SpecularPath::BlinnSoften || pm.path == SpecularPath::BlinnInside ||
            pm.path == SpecularPath::BlinnOutside;
  f.n = static_cast<float>(pm.n);
  switch (pm.path) {
    case SpecularPath::None:
      break;
    case SpecularPath::PhongSoften:
    case SpecularPath::BlinnSoften:
      f.kout = 1.0f;
      f.soften = static_cast<float>(pm.soften);
      f.inv_soften = static_cast<float>(pm.inv_soften);
      break;
    case SpecularPath::PhongInside:
    case SpecularPath::BlinnInside:
      f.kout = 1.0f, f.kin = static_cast<float>(pm.k);
      break;
    case SpecularPath::PhongOutside:
    case SpecularPath::BlinnOutside:
      f.kout = static_cast<float>(pm.k);
      break;
  }
  return f;
}

// True when a light colour meets the fast path's precondition.
inline bool fastLightOk(glm::vec3 C) {
  for (int i = 0; i < 3; ++i)
    if (!(C[i] >= 0.0f && C[i] <= 1e30f)) return false;  // also NaN
  return true;
}

// safePow() in float: x ≤ 0 or NaN → 0, x ≥ 1 → 1, exactly 0 below 2^-100.
inline float safePowFast(float x, float n) {
  if (!(x > 0.0f)) return 0.0f;
  if (x >= 1.0f) return 1.0f;
  const float e = n * std::log2(x);
  return e < -100.0f ? 0.0f : std::exp2(e);
}

// log2 and exp2 written out so that a loop over samples vectorises (glibc's vector maths is
// only declared under -ffast-math). log2: x = m·2^e with m ∈ [√½, √2), log2 m from the atanh
// series in t = (m − 1)/(m + 1), |t| ≤ 0.172, to t⁹ (truncation < 4e-10); exp2: y = i + f with
// f ∈ [−½, ½], 2^f by its Taylor series to f⁷ (truncation < 1.1e-8), 2^i put into the exponent
// bits. Both are within a few float ulps (tests/model/shading_fast_test.cpp).
[[gnu::always_inline]] inline float log2Poly(float x) {  // x > 0, finite, normal
  uint32_t bits;
  std::memcpy(&bits, &x, 4);
  int e = static_cast<int>((bits >> 23) & 0xFFu) - 127;
  bits = (bits & 0x007FFFFFu) | 0x3F800000u;  // m ∈ [1, 2)
  float m;
  std::memcpy(&m, &bits, 4);
  const bool big = m > 1.41421356f;
  m = big ? 0.5f * m : m;
  e = big ? e + 1 : e;
  const float t = (m - 1.0f) / (m + 1.0f), t2 = t * t;
  const float series =
      t * (2.0f + t2 * (2.0f / 3.0f + t2 * (2.0f / 5.0f + t2 * (2.0f / 7.0f + t2 * (2.0f / 9.0f)))));
  return static_cast<float>(e) + series * 1.44269504088896341f;  // ln m / ln 2
}
[[gnu::always_inline]] inline float exp2Poly(float y) {  // y ∈ [−126, 0]
  const int ii = static_cast<int>(y - 0.5f);  // y ≤ 0: rounds to nearest (halves down), f ∈ [−½, ½]
  const float f = (y - static_cast<float>(ii)) * 0.693147180559945309f;  // ln 2
  const float p =
      1.0f +
      f * (1.0f + f * (0.5f + f * (1.0f / 6 + f * (1.0f / 24 + f * (1.0f / 120 +
                                                                    f * (1.0f / 720 + f * (1.0f / 5040)))))));
  const uint32_t scale_bits = static_cast<uint32_t>(ii + 127) << 23;
  float scale;
  std::memcpy(&scale, &scale_bits, 4);
  return p * scale;
}
// safePowFast() without branches, for vectorised loops.
[[gnu::always_inline]] inline float safePowPoly(float x, float n) {
  // xs ∈ [1e-30, 1] (NaN → 1e-30): log2Poly's domain, and v stays finite. x ≥ 1 gives xs = 1,
  // e = 0 and v = exp2Poly(0) = 1 exactly, so no select is needed for it; x ≤ 0 (or NaN) and
  // e < −100 are masked by multiplication. v is always computed: were it used only under a
  // condition, GCC would sink it into a branch and not vectorise the loop at AVX2/AVX-512
  // widths ("control flow in loop").
  const float xs = std::min(x > 1e-30f ? x : 1e-30f, 1.0f);
  const float e = n * log2Poly(xs);
  const float v = exp2Poly(std::max(e, -126.0f));
  const float keep = (x > 0.0f ? 1.0f : 0.0f) * (e >= -100.0f ? 1.0f : 0.0f);
  return v * keep;
}

// One light of one hit: accumulateLight() for unit N, V (NV = N·V), L towards the light (any
// length), C the light colour. Returns false, having added nothing, when the light must be
// evaluated by accumulateLight() (L zero or non-finite, |N·L| < 1e-4, Blinn with |L̂ + V|² < 1e-4).
[[gnu::always_inline]] inline bool accumulateLightFast(const FastMaterial& fm, glm::vec3 N, glm::vec3 V,
                                                       float NV, glm::vec3 L, glm::vec3 C, LightAccum& acc) {
  const float len2 = glm::dot(L, L);
  if (!(len2 > 0.0f) || !(len2 < FLT_MAX)) return false;
  const glm::vec3 l = L * (1.0f / std::sqrt(len2));
  const float NL = glm::dot(N, l);
  if (std::abs(NL) < 1e-4f) return false;
  if (NL < 0.0f) return true;  // 1. the light is behind the surface
  float c = 0.0f;
  if (fm.path != SpecularPath::None) {
    if (fm.blinn) {
      const glm::vec3 h = l + V;
      const float hl2 = glm::dot(h, h);
      if (hl2 < 1e-4f) return false;
      c = (NL + NV) / std::sqrt(hl2);
    } else {
      c = 2.0f * NL * NV - glm::dot(l, V);  // R·V with R = 2(N·L)N − L
    }
  }
  const float nl = std::min(NL, 1.0f);
  acc.diffuse += nl * C;  // 2.
  if (!(c > 0.0f)) return true;
  c = std::min(c, 1.0f);
  float x = fm.kin * c;  // the same products as the path-by-path form: kin or kout is 1 where unused
  if (nl < fm.soften) {
    const float r = std::min(nl * fm.inv_soften, 1.0f);
    x *= r * (2.0f - r);
  }
  const float lobe = fm.kout * safePowFast(x, fm.n);
  if (lobe > 0.0f) acc.specular += lobe * C;
  return true;
}

namespace fast_detail {
inline glm::vec3 finite(glm::vec3 v) {  // toFiniteFloat(): NaN → 0, ±overflow → ±FLT_MAX
  for (int i = 0; i < 3; ++i) v[i] = std::isnan(v[i]) ? 0.0f : std::clamp(v[i], -FLT_MAX, FLT_MAX);
  return v;
}
}  // namespace fast_detail

namespace fast_detail {
// The arithmetic of finish() on inputs already clean; `checked` says whether the outputs may
// overflow (they cannot when every input is in range and light colours are ≤ 1e30).
// finish()'s step 4 in float: mono self-illumination si shows si·diffuse and dims ambient and
// diffuse by (1 − si); the colour mode adds its colour and dims nothing.
inline void selfIllumination(const PreparedMaterial& pm, float si, glm::vec3 dif_col, float& scale,
                             glm::vec3& self) {
  if (pm.self_illum_mode == SelfIllumMode::Mono) {
    scale = 1.0f - si;
    self = si * dif_col;
  } else if (pm.self_illum_mode == SelfIllumMode::Color) {
    self = pm.self_illum_color;
  }
}

[[gnu::always_inline]] inline ShadeResult combine(const PreparedMaterial& pm, glm::vec3 amb_col,
                                                  glm::vec3 dif_col, glm::vec3 spe_col, float level,
                                                  float opacity, float si, glm::vec3 ambient_light,
                                                  glm::vec3 acc_d, glm::vec3 acc_s, TermMask terms,
                                                  bool checked) {
  ShadeResult r;
  float scale = 1.0f;
  glm::vec3 self(0.0f);
  selfIllumination(pm, si, dif_col, scale, self);
  const glm::vec3 A = scale * ambient_light * amb_col;
  const glm::vec3 D = scale * acc_d * dif_col;
  const glm::vec3 S = level * acc_s * spe_col;
  glm::vec3 lit(0.0f);
  if (terms.ambient) lit += A;
  if (terms.diffuse) lit += D + self;
  glm::vec3 total = opacity * lit;
  if (terms.specular) total += S;
  if (checked) {
    r.ambient = finite(A);
    r.diffuse = finite(D);
    r.specular = finite(S);
    r.total = finite(total);
  } else {
    r.ambient = A;
    r.diffuse = D;
    r.specular = S;
    r.total = total;
  }
  r.self_illum = self;
  return r;
}
}  // namespace fast_detail

// A material's untextured shading folded into three constants: the pixel is
// K0 + Kd·Σ(N·L)·C + Ks·Σ lobe·C (per channel), what finishFastUntextured() gives with its term
// mask and opacity applied. For the tracer's packet path, which sums the lights in SoA form.
struct UntexturedTerms {
  glm::vec3 K0{0.0f}, Kd{0.0f}, Ks{0.0f};
};
inline UntexturedTerms untexturedTerms(const PreparedMaterial& pm, glm::vec3 scene_ambient, TermMask terms) {
  float scale = 1.0f;
  glm::vec3 self(0.0f);
  fast_detail::selfIllumination(pm, pm.self_illum, pm.diffuse, scale, self);
  UntexturedTerms t;
  const glm::vec3 amb = scale * scene_ambient * pm.ambient;
  t.K0 = pm.opacity * ((terms.ambient ? amb : glm::vec3(0.0f)) + (terms.diffuse ? self : glm::vec3(0.0f)));
  t.Kd = terms.diffuse ? pm.opacity * scale * pm.diffuse : glm::vec3(0.0f);
  t.Ks = terms.specular ? pm.level * pm.specular : glm::vec3(0.0f);
  return t;
}

// finish() in float (same cleaning, same rules, same outputs).
inline ShadeResult finishFast(const PreparedMaterial& pm, const HitColors& hc, const LightAccum& acc,
                              glm::vec3 scene_ambient, TermMask terms = {}) {
  uint32_t rej = 0;
  const glm::vec3 amb_col = cleanVec(hc.ambient, 0.0f, 1.0f, rej);
  const glm::vec3 dif_col = cleanVec(hc.diffuse, 0.0f, 1.0f, rej);
  const glm::vec3 spe_col = cleanVec(hc.specular, 0.0f, 1.0f, rej);
  const float level = cleanScalar(hc.level, 0.0f, 9.99f, rej);
  const float opacity = std::isfinite(hc.opacity) ? std::clamp(hc.opacity, 0.0f, 1.0f) : (++rej, 1.0f);
  const float si = cleanScalar(hc.self_illum, 0.0f, 1.0f, rej);
  const glm::vec3 ambient_light = cleanVec(scene_ambient, 0.0f, FLT_MAX, rej);
  const glm::vec3 acc_d = cleanVec(acc.diffuse, 0.0f, FLT_MAX, rej);
  const glm::vec3 acc_s = cleanVec(acc.specular, 0.0f, FLT_MAX, rej);
  ShadeResult r = fast_detail::combine(pm, amb_col, dif_col, spe_col, level, opacity, si, ambient_light,
                                       acc_d, acc_s, terms, true);
  r.rejected = rej;
  return r;
}

// finishFast() for a hit whose colours are the prepared material's own (no texture map
// applied: prepare() has cleaned them), with a finite scene ambient in [0, 1e30] and an
// accumulator filled by accumulateLightFast()/accumulateLight() from lights meeting
// fastLightOk() (at most 1e6 of them): nothing can be non-finite or overflow, so nothing is checked.
[[gnu::always_inline]] inline ShadeResult finishFastUntextured(const PreparedMaterial& pm,
                                                               const LightAccum& acc, glm::vec3 scene_ambient,
                                                               TermMask terms = {}) {
  return fast_detail::combine(pm, pm.ambient, pm.diffuse, pm.specular, pm.level, pm.opacity, pm.self_illum,
                              scene_ambient, acc.diffuse, acc.specular, terms, false);
}

}  // namespace p3ds
