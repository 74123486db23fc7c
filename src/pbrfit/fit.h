#pragma once
// The fit of the glTF factors to the Phong swatch (docs/GLTF.md §2.1): the objective over a
// stated set of lightings and reference colours, a Nelder–Mead search per table cell, and the
// table's grid. p3ds-fit-pbr (fit_pbr_main.cpp) runs it over the grid and writes
// src/gltf/pbr_fit_table.inc; tests/pbrfit re-fit a few cells against the checked-in table.
#include <vector>

#include "gltf/pbr_fit.h"
#include "pbrfit/swatch_eval.h"

namespace p3ds {

struct FitOptions {
  int size = 40;                      // swatch side for the whole-sphere mean ΔE (≈ 1000 pixels)
  int highlight_size = 256;           // swatch side for the highlight region (compare's default)
  size_t max_highlight_pixels = 400;  // the region's pixels taken evenly down to this count
  double highlight_threshold = 0.05;  // the region: Phong specular term (largest channel) above this
  double highlight_weight = 1.0;      // objective = mean ΔE + weight × the region's mean ΔE
  int max_evaluations = 200;          // Nelder–Mead budget per cell
  double tolerance = 1e-3;            // stop when the simplex's objectives span less than this
};

// The lightings of the fit: the sample slot, and one key light at 15°, 45° and 75° from the view axis.
std::vector<SwatchLighting> fitLightings();

// The reference colours (display values; ambient = diffuse as 3ds Max locks them): 3ds Max's
// default grey (diffuse 0.588, specular 0.9), a saturated red with that specular, and a dark
// grey (0.1) with a white specular (the highlight on its own).
struct FitColor {
  glm::vec3 diffuse, specular;
};
std::vector<FitColor> fitColors();

// The material of a table cell with one reference colour: Soften k mode, no maps, opaque.
Material fitMaterial(int shader, float glossiness, float level, float soften, const FitColor& c);

// The objective for one cell: the Phong swatches are computed once; each call shades the glTF
// swatches of the factors and averages over lightings and colours.
class FitObjective {
 public:
  FitObjective(int shader, float glossiness, float level, float soften, const FitOptions& options = {});
  struct Value {
    double objective = 0.0;  // mean over the cases of (mean + weight × highlight)
    double mean = 0.0;       // mean ΔE over the sphere, averaged over the cases
    double highlight = 0.0;  // mean ΔE over the highlight region, averaged over the cases having one
  };
  Value operator()(const PbrFitFactors& f) const { return evaluate(&f); }
  // The objective of the formulas' own factors (3ds2gltf --pbr formulas).
  Value formulasValue() const { return evaluate(nullptr); }
  // The search's start: the fit factors nearest the formulas (formulasPbrFit).
  const PbrFitFactors& formulas() const { return formulas_; }
  bool hasHighlight() const { return level_ > 0.0f; }

 private:
  Value evaluate(const PbrFitFactors* f) const;
  struct Region {
    LitPixels lit;
    std::vector<Lab> phong;
  };
  struct Case {
    Material m;
    size_t lighting = 0;
    Region whole, highlight;
  };
  std::vector<SwatchLighting> lightings_;
  std::vector<Case> cases_;
  PbrFitFactors formulas_;
  float level_ = 0.0f;
  double weight_ = 1.0;
};

// The best factors found from the formulas' start, with the objective they reach and the
// formulas' objective. At level 0 (no highlight) only the base scale is searched (golden
// section); at other levels roughness, a, f0 and the base scale are searched (Nelder–Mead),
// the base scale from `base_scale` (the shader's level-0 fit).
// `fitted` and `formulas`, when given, receive the objective's parts at the two ends.
PbrFitCell fitCell(int shader, float glossiness, float level, float soften, float base_scale,
                   const FitOptions& options = {}, FitObjective::Value* fitted = nullptr,
                   FitObjective::Value* formulas = nullptr);

// The table's grid (shader Phong and Blinn × these axes).
struct PbrFitGrid {
  std::vector<float> glossiness, level, soften;
};
PbrFitGrid defaultPbrFitGrid();

}  // namespace p3ds
