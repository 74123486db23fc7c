// The checked-in fitted table (src/gltf/pbr_fit_table.inc) against its generator: a few cells
// re-fitted here must reach the table's objective (so the table cannot silently go stale), the
// table's factors must beat the formulas' on the objective (measured, per cell), and the
// converter's interpolation must give the nodes at the nodes and stay between them elsewhere.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/srgb.h"
#include "gltf/gltf_writer.h"
#include "gltf/pbr_fit.h"
#include "pbrfit/fit.h"

namespace p3ds {
namespace {

struct Node {
  int shader, g, l, s;
};

// Cells spread over the table: both shaders, low and high glossiness, levels below and above 1,
// each soften; chosen where the search is well conditioned (a perturbed search — other tolerance
// or budget — lands within 0.5 % of the same objective), so a build whose floating point differs
// slightly re-fits the same optimum.
std::vector<Node> sampleNodes(const PbrFitTableView& t) {
  if (t.n_glossiness < 10 || t.n_level < 7 || t.n_soften < 3) return {};  // AxesMatchTheGenerator fails
  return {{0, 1, 3, 0}, {0, 8, 2, 1}, {1, 5, 4, 2}, {1, 9, 6, 0}, {1, 2, 2, 0}, {1, 0, 0, 0}};
}

Material nodeMaterial(const PbrFitTableView& t, const Node& n) {
  return fitMaterial(n.shader, t.glossiness[n.g], t.level[n.l], t.soften[n.s], fitColors().front());
}

TEST(PbrFitTable, AxesMatchTheGenerator) {
  const PbrFitTableView t = pbrFitTable();
  const PbrFitGrid g = defaultPbrFitGrid();
  ASSERT_EQ(static_cast<size_t>(t.n_glossiness), g.glossiness.size());
  ASSERT_EQ(static_cast<size_t>(t.n_level), g.level.size());
  ASSERT_EQ(static_cast<size_t>(t.n_soften), g.soften.size());
  for (int i = 0; i < t.n_glossiness; ++i)
    EXPECT_FLOAT_EQ(t.glossiness[i], g.glossiness[static_cast<size_t>(i)]);
  for (int i = 0; i < t.n_level; ++i) EXPECT_FLOAT_EQ(t.level[i], g.level[static_cast<size_t>(i)]);
  for (int i = 0; i < t.n_soften; ++i) EXPECT_FLOAT_EQ(t.soften[i], g.soften[static_cast<size_t>(i)]);
}

TEST(PbrFitTable, ReFittedCellsReproduceTheTable) {
  const PbrFitTableView t = pbrFitTable();
  for (const Node& n : sampleNodes(t)) {
    SCOPED_TRACE(testing::Message() << "shader " << n.shader << " g " << t.glossiness[n.g] << " level "
                                    << t.level[n.l] << " soften " << t.soften[n.s]);
    const PbrFitCell& c = t.cell(n.shader, n.g, n.l, n.s);
    // The stored objective is the objective of the stored factors (rounded to 6 digits).
    const FitObjective obj(n.shader, t.glossiness[n.g], t.level[n.l], t.soften[n.s]);
    EXPECT_NEAR(obj(c.f).objective, c.objective, 2e-3 * static_cast<double>(c.objective) + 1e-3);
    EXPECT_NEAR(obj.formulasValue().objective, c.objective_formulas,
                2e-3 * static_cast<double>(c.objective_formulas) + 1e-3);
    // A fresh fit reaches it within the search's tolerance.
    const PbrFitCell r = fitCell(n.shader, t.glossiness[n.g], t.level[n.l], t.soften[n.s],
                                 t.cell(n.shader, 0, 0, 0).f.base_scale);
    EXPECT_NEAR(r.objective, c.objective, 0.01 * static_cast<double>(c.objective) + 2e-3);
    if (t.level[n.l] > 0.0f) {  // level 0 has no highlight: its roughness acts on nothing
      EXPECT_NEAR(r.f.roughness, c.f.roughness, 0.03);
    }
    EXPECT_NEAR(r.f.base_scale, c.f.base_scale, 0.03);
  }
}

TEST(PbrFitTable, FittedCellsBeatTheFormulas) {
  const PbrFitTableView t = pbrFitTable();
  for (const Node& n : sampleNodes(t)) {
    const FitObjective obj(n.shader, t.glossiness[n.g], t.level[n.l], t.soften[n.s]);
    const FitObjective::Value fitted = obj(t.cell(n.shader, n.g, n.l, n.s).f), formulas = obj.formulasValue();
    EXPECT_LT(fitted.objective, formulas.objective) << n.shader << " " << n.g << " " << n.l << " " << n.s;
    // The objective adds the highlight's mean ΔE to the sphere's, so the fit may give some of the
    // sphere's mean for a far better highlight (Phong, glossiness 0.8, level 0.5, soften 0.5:
    // objective 28.7 → 8.8 for a mean 3.18 → 3.80), but never more than a tenth of its gain.
    EXPECT_LT(fitted.mean, formulas.mean + 0.1 * (formulas.objective - fitted.objective) + 0.25);
  }
  // Every stored cell: the fit never ends above the formulas.
  const size_t n = static_cast<size_t>(2 * t.n_glossiness * t.n_level * t.n_soften);
  for (size_t i = 0; i < n; ++i) EXPECT_LE(t.cells[i].objective, t.cells[i].objective_formulas + 1e-4f) << i;
}

TEST(PbrFitTable, InterpolationGivesTheNodesAtTheNodes) {
  const PbrFitTableView t = pbrFitTable();
  for (int sh = 0; sh < 2; ++sh)
    for (int g = 0; g < t.n_glossiness; ++g)
      for (int l = 0; l < t.n_level; ++l)
        for (int s = 0; s < t.n_soften; ++s) {
          const PbrFitFactors f = interpolatePbrFit(t, pbrFitPoint(nodeMaterial(t, {sh, g, l, s})));
          const PbrFitFactors& e = t.cell(sh, g, l, s).f;
          EXPECT_NEAR(f.roughness, e.roughness, 1e-4);
          EXPECT_NEAR(f.specular_factor, e.specular_factor, 1e-4);
          EXPECT_NEAR(f.f0, e.f0, 1e-4);
          EXPECT_NEAR(f.base_scale, e.base_scale, 1e-4);
        }
}

TEST(PbrFitTable, InterpolationStaysBetweenTheNodes) {
  const PbrFitTableView t = pbrFitTable();
  auto get = [](const PbrFitFactors& f, int k) {
    return k == 0 ? f.roughness : k == 1 ? f.specular_factor : k == 2 ? f.f0 : f.base_scale;
  };
  for (int sh = 0; sh < 2; ++sh)
    for (int g = 0; g + 1 < t.n_glossiness; ++g)
      for (int l = 0; l + 1 < t.n_level; ++l)
        for (int s = 0; s + 1 < t.n_soften; ++s) {
          PbrFitPoint p;
          p.shader = sh;
          // Along glossiness between two nodes (level and soften at nodes): linear, so monotone.
          float prev[4];
          for (int step = 0; step <= 4; ++step) {
            p.glossiness =
                t.glossiness[g] + 0.25f * static_cast<float>(step) * (t.glossiness[g + 1] - t.glossiness[g]);
            p.level = t.level[l];
            p.soften = t.soften[s];
            const PbrFitFactors f = interpolatePbrFit(t, p);
            for (int k = 0; k < 4; ++k) {
              const float a = get(t.cell(sh, g, l, s).f, k), b = get(t.cell(sh, g + 1, l, s).f, k);
              EXPECT_GE(get(f, k), std::min(a, b) - 1e-5f);
              EXPECT_LE(get(f, k), std::max(a, b) + 1e-5f);
              if (step > 0) {
                EXPECT_GE((get(f, k) - prev[k]) * (b - a), -1e-9f);
              }
              prev[k] = get(f, k);
            }
          }
          // Inside a cell: within the 8 corners' range.
          p.glossiness = 0.5f * (t.glossiness[g] + t.glossiness[g + 1]);
          p.level = 0.3f * t.level[l] + 0.7f * t.level[l + 1];
          p.soften = 0.6f * t.soften[s] + 0.4f * t.soften[s + 1];
          const PbrFitFactors f = interpolatePbrFit(t, p);
          for (int k = 0; k < 4; ++k) {
            float lo = 1e9f, hi = -1e9f;
            for (int c = 0; c < 8; ++c) {
              const float v = get(t.cell(sh, g + (c & 1), l + ((c >> 1) & 1), s + ((c >> 2) & 1)).f, k);
              lo = std::min(lo, v), hi = std::max(hi, v);
            }
            EXPECT_GE(get(f, k), lo - 1e-5f);
            EXPECT_LE(get(f, k), hi + 1e-5f);
          }
        }
}

TEST(PbrFitTable, ConverterAppliesTheTableToTheFormulasColours) {
  const PbrFitTableView t = pbrFitTable();
  const Node n = sampleNodes(t)[0];
  Material m = nodeMaterial(t, n);
  m.diffuse = {0.5f, 0.25f, 0.75f};
  m.specular = {0.9f, 0.6f, 0.3f};
  const PbrFitFactors& e = t.cell(n.shader, n.g, n.l, n.s).f;
  const PbrApprox fitted = pbrApproximation(m), formulas = pbrApproximation(m, PbrMode::Formulas);
  EXPECT_NEAR(fitted.roughness, e.roughness, 1e-4);
  const float mx = srgbDecode(0.9f);  // the specular colour's largest linear channel
  EXPECT_NEAR(fitted.specular_factor, e.specular_factor * mx, 1e-4);
  for (int i = 0; i < 3; ++i) {
    // F0 = 0.04 · specularColorFactor · specularFactor = f0 · linear(specular), never clipped.
    EXPECT_NEAR(0.04f * fitted.specular_color[i] * fitted.specular_factor, srgbDecode(m.specular[i]) * e.f0,
                1e-5);
    EXPECT_LE(0.04f * fitted.specular_color[i], 1.0f);
    EXPECT_NEAR(fitted.base_color[i], std::min(srgbDecode(m.diffuse[i]) * e.base_scale, 1.0f), 1e-4);
    EXPECT_NEAR(formulas.specular_color[i], srgbDecode(m.specular[i]), 1e-6);
  }
  EXPECT_EQ(fitted.base_color[3], formulas.base_color[3]);
  EXPECT_EQ(fitted.metallic, 0.0f);
}

}  // namespace
}  // namespace p3ds
