#pragma once
// The 3ds Max Phong/Blinn shading law (docs/MODEL.md §2), as pure functions.
//
// Use:
//   PreparedMaterial pm = prepare(material);          // once per material (chooses the path)
//   per hit:
//     ShadingPoint sp = makeShadingPoint(N, V);       // normalises and sanitises N, V once
//     LightAccum acc;
//     for each light: accumulateLight(pm, sp, L, C, acc);
//     HitColors hc = baseColors(pm);                   // then apply texture maps to hc
//     ShadeResult r = finish(pm, hc, acc, scene_ambient, terms);
//     pixel = clampOutput(r.total);                   // PNG; EXR keeps r.total unclamped
//
// Conventions: N the surface normal, L the direction from the point TO the light, V the
// direction from the point TO the eye. None of them needs to be unit length: each is
// normalised here (robustly: any finite non-zero magnitude, 1e-38 or 1e38, works). C is the
// light's colour (colour × multiplier × attenuation, display RGB, ≥ 0).
//
// Bad input never propagates: a NaN/Inf/zero-length N, V or L, or a NaN/Inf/negative light
// colour, makes that contribution zero and is counted in LightAccum::rejected (the caller turns
// the count into one diagnostic); NaN/Inf colours or scalars given to finish() are replaced by 0
// and counted in ShadeResult::rejected. Every output is finite.
//
// Internally the geometry and the power are evaluated in double: x^n multiplies the relative
// error of x by n (up to 4096 for Blinn at glossiness 1), so float cosines would cost ~1e-3
// relative error; in double the float result is within a few float ulps of the exact law.
// (The tracer's float fast path, model/shading_fast.h, trades that for speed where its inputs
// are float anyway; docs/MODEL.md §7.1.)
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/vec3.hpp>
#include <span>

#include "model/material.h"

namespace p3ds {

class Diagnostics;

// ---- the exponent --------------------------------------------------------------------------

// 3ds Max's law (stdShaders.cpp): Phong n = 2^(10·g), Blinn n = 4·2^(10·g), g ∈ [0,1] the
// glossiness fraction (clamped to [0,1] here; NaN → default 0.1). With exponent_override set,
// that value is returned as is (may be < 1 or NaN: prepare()/sanitizeMaterial() handle it).
double specularExponent(const Material& m);
double specularExponent(Shader shader, float glossiness);

// ---- cleaning a material -------------------------------------------------------------------

// Returns m with every field in its documented range (material.h): non-finite values take the
// default, colours are clamped to [0,1], specular_level to [0, 9.99], glossiness, soften, k,
// self_illum, opacity and map amounts to [0,1], an exponent_override in (0,1) becomes 1, one
// that is ≤ 0 or non-finite means "no highlight" (specular_level set to 0), uv scale 0 → 1.
// Every change is a warning in `diag` under `where` (e.g. "materials/green/glossiness").
Material sanitizeMaterial(const Material& m, Diagnostics& diag, const std::string& where);

// ---- preparation (once per material) -------------------------------------------------------

// The specular code path, chosen once from the material's feature set.
enum class SpecularPath : uint8_t {
  None,          // level 0 and no specular-level map: no highlight at all
  PhongSoften,   // c = R·V, k = s(N·L/soften) inside the power (3ds Max)
  PhongInside,   // c = R·V, x = k·c inside the power (KMode::InsideConst, or Soften with soften 0)
  PhongOutside,  // c = R·V, k·c^n (KMode::OutsideConst)
  BlinnSoften,   // c = N·H, same variants
  BlinnInside,
  BlinnOutside,
};

enum class SelfIllumMode : uint8_t { None, Mono, Color };

struct PreparedMaterial {
  SpecularPath path = SpecularPath::None;
  double n = 1.0;           // exponent, ≥ 1
  double soften = 0.0;      // (0,1] when the path is *Soften
  double inv_soften = 0.0;  // 1 / soften
  double k = 1.0;           // [0,1]: constant k for *Inside / *Outside (1 for Soften with soften 0)
  float level = 0.0f;       // base specular level [0, 9.99]
  float opacity = 1.0f;     // base opacity [0,1]
  float self_illum = 0.0f;  // base mono self-illum [0,1]
  SelfIllumMode self_illum_mode = SelfIllumMode::None;
  glm::vec3 self_illum_color{0.0f};
  glm::vec3 ambient{0.0f}, diffuse{0.0f}, specular{0.0f};  // base colours, [0,1]
};

// Pure; no diagnostics (run sanitizeMaterial first to get warnings). Values out of range are
// clamped the same way sanitizeMaterial does. The path is None when specular_level is 0 and
// there is no specular_level map, or when the exponent override is ≤ 0 / non-finite.
PreparedMaterial prepare(const Material& m);

// ---- per hit -------------------------------------------------------------------------------

struct ShadingPoint {
  double N[3] = {0, 0, 1};
  double V[3] = {0, 0, 1};
  double NV = 1.0;     // N·V
  bool valid = false;  // false: N or V was NaN/Inf/zero — no light contributes
  glm::vec3 N_in{0.0f, 0.0f, 1.0f}, V_in{0.0f, 0.0f, 1.0f};  // as given: the rare ill-conditioned
                                                             // cases are recomputed from these
};

// Normalises N and V (double; scale by the largest component first so huge and tiny
// magnitudes and denormals work). Invalid input gives valid = false.
ShadingPoint makeShadingPoint(glm::vec3 N, glm::vec3 V);

struct LightAccum {
  glm::vec3 diffuse{0.0f};   // Σ (N·L)·C over lights with N·L > 0
  glm::vec3 specular{0.0f};  // Σ lobe·C — WITHOUT the level (finish() multiplies by the hit's level)
  uint32_t rejected = 0;     // inputs that were NaN/Inf/zero-length and were ignored
};

// One light. Skips the light when N·L ≤ 0. diffuse += (N·L)·C. If the path is not None and
// the cosine c (R·V or N·H, clamped to [0,1]) is > 0: Soften paths multiply c by
// s(N·L/soften), s(r) = r(2−r), where N·L < soften; specular += lobe·C with
// lobe = c^n (Soften/Inside: (k·c)^n; Outside: k·c^n).
// Returns the lobe value added (0 when none) — useful for tests.
double accumulateLight(const PreparedMaterial& pm, const ShadingPoint& sp, glm::vec3 L, glm::vec3 C,
                       LightAccum& acc);

// The per-hit colours and scalars: the material's base values, which the caller replaces
// with texture-resolved ones (see blendColorMap / modulateLevel in model/mapping.h).
struct HitColors {
  glm::vec3 ambient{0.0f}, diffuse{0.0f}, specular{0.0f};
  float level = 0.0f;       // specular level for this hit [0, 9.99]
  float opacity = 1.0f;     // [0,1]
  float self_illum = 0.0f;  // mono self-illum [0,1] (used when the mode is Mono)
};
HitColors baseColors(const PreparedMaterial& pm);

// Which terms are summed (figure 1 shows each alone). Self-illumination goes with the diffuse
// term: it is the diffuse colour shown regardless of light (3ds Max's mono self-illum).
struct TermMask {
  bool ambient = true, diffuse = true, specular = true;
};

struct ShadeResult {
  glm::vec3 ambient{0.0f};     // (1−si)·scene_ambient·ambient colour            (before opacity)
  glm::vec3 diffuse{0.0f};     // (1−si)·acc.diffuse·diffuse colour              (before opacity)
  glm::vec3 self_illum{0.0f};  // si·diffuse colour (mono) or the self-illum colour (colour mode)
  glm::vec3 specular{0.0f};    // level·acc.specular·specular colour (never dimmed by opacity)
  glm::vec3 total{0.0f};  // opacity·(selected of ambient, diffuse + self) + selected specular; unclamped
  uint32_t rejected = 0;  // non-finite inputs replaced by 0
};

// After all lights. final = opacity·(ambient + diffuse + self) + specular, each term included
// only when selected in `terms`. Nothing is clamped above (EXR keeps values > 1).
ShadeResult finish(const PreparedMaterial& pm, const HitColors& hc, const LightAccum& acc,
                   glm::vec3 scene_ambient, TermMask terms = {});

// The output clamp of 3ds Max's frame buffer: each channel to [0,1] (NaN → 0).
glm::vec3 clampOutput(glm::vec3 c);

// Convenience: the whole evaluation for one hit with untextured colours.
struct LightSample {
  glm::vec3 L;  // point → light (any length)
  glm::vec3 C;  // light colour
};
ShadeResult shade(const PreparedMaterial& pm, glm::vec3 N, glm::vec3 V, std::span<const LightSample> lights,
                  glm::vec3 scene_ambient, TermMask terms = {});

// The soften polynomial s(r) = r(2 − r) (shaderUtil.h SoftSpline2), r clamped to [0,1].
double softenFactor(double r);

// x^n for x ∈ [0,1], n ≥ 1: exp2(n·log2 x), flushed to exactly 0 below 2^-100 so neither
// the power nor the colour products after it produce denormals; x ≤ 0 or NaN → 0.
double safePow(double x, double n);

// ---- input cleaning (finish() and its float twin finishFast() in shading_fast.h) ----------

// v if finite, clamped to [lo, hi]; a NaN or infinite v gives 0 and is counted in `rejected`.
inline float cleanScalar(float v, float lo, float hi, uint32_t& rejected) {
  if (!std::isfinite(v)) {
    ++rejected;
    return 0.0f;
  }
  return std::clamp(v, lo, hi);
}
inline glm::vec3 cleanVec(glm::vec3 v, float lo, float hi, uint32_t& rejected) {
  return {cleanScalar(v.x, lo, hi, rejected), cleanScalar(v.y, lo, hi, rejected),
          cleanScalar(v.z, lo, hi, rejected)};
}

// ---- reference -----------------------------------------------------------------------------

// The same law evaluated independently, in long double, from the unprepared material: the
// vectors normalised in long double, R built explicitly as 2(N·L)N − L, H = normalize(L + V),
// powl for the power, n from powl(2, 10·g). No flushing. Used by the accuracy test; slow.
struct ReferenceResult {
  long double ambient[3], diffuse[3], self_illum[3], specular[3], total[3];
};
ReferenceResult shadeReference(const Material& m, glm::vec3 N, glm::vec3 V,
                               std::span<const LightSample> lights, glm::vec3 scene_ambient,
                               TermMask terms = {});

}  // namespace p3ds
