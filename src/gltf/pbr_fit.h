#pragma once
// The fitted PBR factors (docs/GLTF.md §2.1): per (shader, glossiness, specular level, soften),
// the glTF factors that minimise the perceptual difference between the 3ds Max Phong swatch and
// the glTF BRDF's, as a correction of the closed-form formulas. The table
// (gltf/pbr_fit_table.inc) is written by p3ds-fit-pbr (src/pbrfit/) and interpolated here.
//
// Colours enter linearly: the table holds colour-free numbers, applied to the formulas' linear
// colours of the material at conversion time (applyPbrFit).
#include "model/material.h"

namespace p3ds {

struct PbrApprox;

// The dielectric's Fresnel (ior 1.5) of the written factors runs from F0 = f0·linear(specular)
// at normal incidence to F90 = a·m at grazing, m the largest channel of linear(specular)
// (applyPbrFit): the specular colour's hue is kept, and a dark specular colour has a dark rim.
// Both ends are linear in the table's numbers, so interpolating them interpolates the Fresnel.
struct PbrFitFactors {
  float roughness = 1.0f;        // roughnessFactor, [0,1]
  float specular_factor = 0.0f;  // a ∈ [0,1]: specularFactor = a·m
  float f0 = 0.0f;               // [0, a]: specularColorFactor = f0 / (0.04·a·m) · linear(specular)
  float base_scale = 1.0f;       // baseColorFactor RGB = scale × the formulas' base (the scale
                                 // lowered to bring the largest channel to 1 at most: hue kept)
};

// One node of the table: the fitted factors and the objective (docs/GLTF.md §2.1) they reach,
// beside the formulas' objective on the same cell.
struct PbrFitCell {
  PbrFitFactors f;
  float objective = 0.0f;           // fitted
  float objective_formulas = 0.0f;  // the formulas' factors
};

// The table's axes and nodes, as the checked-in table gives them.
struct PbrFitTableView {
  const float* glossiness;
  int n_glossiness;
  const float* level;
  int n_level;
  const float* soften;
  int n_soften;
  // cell(shader, g, l, s) = cells[((shader · n_g + g) · n_l + l) · n_s + s], shader 0 Phong, 1 Blinn.
  const PbrFitCell* cells;
  const PbrFitCell& cell(int shader, int g, int l, int s) const {
    return cells[((shader * n_glossiness + g) * n_level + l) * n_soften + s];
  }
};
PbrFitTableView pbrFitTable();

// The table's axes of a material: glossiness (an exponent override as the glossiness that gives
// it), specular level and soften (0 for the constant-k modes), each clamped to its axis.
struct PbrFitPoint {
  int shader = 0;
  float glossiness = 0.0f, level = 0.0f, soften = 0.0f;
};
PbrFitPoint pbrFitPoint(const Material& m);

// Multilinear interpolation of the table at p (clamped to the axes' ranges).
PbrFitFactors interpolatePbrFit(const PbrFitTableView& t, const PbrFitPoint& p);

// The fit factors nearest the formulas' (what a fit starts from): roughness of the Walter
// equivalence, a = min(level, 1), f0 = 0.04·a, base scale 1 — the formulas' values for a white
// specular colour (m = 1).
PbrFitFactors formulasPbrFit(const Material& m);

// p (the formulas' values of a material) with the fitted factors applied: roughness replaced,
// specularFactor and specularColorFactor as PbrFitFactors states, the base colour's RGB scaled.
void applyPbrFit(const PbrFitFactors& f, PbrApprox& p);

}  // namespace p3ds
