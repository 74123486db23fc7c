#pragma once
// The glTF 2.0 BRDF (the specification's Appendix B, with KHR_materials_specular and
// KHR_materials_ior; docs/MODEL.md §15), as pure functions: exact in double, and a float fast form
// for the tracer's per-hit shading.
//
//   f = mix(dielectric, metal, metallic)
//   metal      = F_m · V · D,                         F_m = Schlick(baseColor, 1)
//   dielectric = F_d · V · D + (1 − max(F_d)) · baseColor / π,
//                F_d = Schlick(min(((ior − 1)/(ior + 1))² · specularColor, 1) · specular, specular)
//   D = α² / (π ((N·H)²(α² − 1) + 1)²),  α = roughness²       (Trowbridge-Reitz / GGX)
//   V = 1 / (2 (N·L √(α² + (1 − α²)(N·V)²) + N·V √(α² + (1 − α²)(N·L)²)))
//                                          (height-correlated Smith G2, with its 1/(4 N·L N·V))
//   Schlick(F0, F90) = F0 + (F90 − F0)(1 − |V·H|)⁵
//
// Conventions as model/shading.h: N the normal, L the direction to the light, V to the eye,
// H = normalize(L + V). f is 0 where N·L ≤ 0 or N·V ≤ 0 (the BRDF of a surface seen or lit from
// behind). The denominator of D is evaluated as α²(N·H)² + |N×H|², its exact equal for unit
// vectors that does not cancel near the mirror direction (there (N·H)² ≈ 1 and 1 − (N·H)² is
// smaller than α² at low roughness).
#include <glm/vec3.hpp>

#include "core/srgb.h"
#include "model/material.h"

namespace p3ds {

inline constexpr double kPi = 3.14159265358979323846;

// The per-material constants of the law, from a GltfPbr and the base colour of the hit (the
// factor times the texel, linear). Every value clamped to its range: base colour, metallic,
// roughness and specularFactor to [0,1], specularColor to ≥ 0, ior to ≥ 0 (0 and ∞ give F0 = 1);
// non-finite values take the glTF default.
struct GltfBrdfParams {
  glm::dvec3 base{1.0};
  double metallic = 1.0;
  double alpha2 = 1.0;  // α² = roughness⁴
  glm::dvec3 f0_dielectric{0.04};
  double f90_dielectric = 1.0;
};
GltfBrdfParams gltfBrdfParams(const GltfPbr& m, glm::vec3 base_color);
inline GltfBrdfParams gltfBrdfParams(const GltfPbr& m) { return gltfBrdfParams(m, m.base_color); }

// The dielectric F0 from the IOR alone: ((ior − 1)/(ior + 1))² (0.04 for 1.5).
double iorF0(double ior);

// D for α² and the cosine N·H with sin² = |N×H|² (pass 1 − c² when only c is known).
double ggxD(double alpha2, double NH, double sin2_NH);
// The height-correlated Smith visibility V (including 1/(4 N·L N·V)); 0 when N·L or N·V ≤ 0.
double smithVisibility(double alpha2, double NL, double NV);
// Schlick's Fresnel: F0 + (F90 − F0)(1 − |V·H|)⁵.
glm::dvec3 schlickFresnel(glm::dvec3 F0, glm::dvec3 F90, double VH);

// f split into its diffuse (the dielectric's Lambert base) and specular (both layers' V·D) parts,
// in 1/sr. Unit or not, any finite non-zero N, L, V; anything else gives 0.
struct GltfBrdfValue {
  glm::dvec3 diffuse{0.0}, specular{0.0};
  glm::dvec3 total() const { return diffuse + specular; }
};
GltfBrdfValue gltfBrdf(const GltfBrdfParams& p, glm::dvec3 N, glm::dvec3 L, glm::dvec3 V);

// ---- the float fast form -------------------------------------------------------------------

// The same constants in float, and the pieces of f that do not depend on the directions.
struct GltfFast {
  glm::vec3 base{1.0f};
  glm::vec3 f0_d{0.04f};
  float f90_d = 1.0f;
  float metallic = 1.0f, alpha2 = 1.0f;
  glm::vec3 diffuse_weight{0.0f};  // (1 − metallic) · base / π
};
GltfFast makeGltfFast(const GltfBrdfParams& p);

// f for unit N, L, V (the tracer's per-hit vectors; no sanitising). Same formulas as gltfBrdf,
// in float; within the tolerance docs/MODEL.md §15 states (tests/model/gltf_brdf_test.cpp).
struct GltfFastValue {
  glm::vec3 diffuse{0.0f}, specular{0.0f};
};
GltfFastValue gltfBrdfFast(const GltfFast& g, glm::vec3 N, glm::vec3 L, glm::vec3 V);

// Display encoding of a linear colour (core/srgb.h, channel by channel; values above 1 are
// encoded by the same curve, EXR keeps them): what a glTF viewer writes to an sRGB framebuffer.
glm::vec3 srgbEncode(glm::vec3 linear);

}  // namespace p3ds
