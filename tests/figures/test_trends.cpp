// What the paper says each figure shows, measured on the rendered panels (small renders of the
// same scene files: longer side 128 px, 4 samples per pixel).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <numbers>

#include "figures/catalog.h"
#include "figures/shading_error.h"
#include "scene/mesh_shapes.h"
#include "support.h"
#include "tracer/render.h"

namespace p3ds::figures {
namespace {

using test::maxChannel;
using test::renderCatalogPanel;

constexpr int kSize = 128;
constexpr int kSpp = 4;

// Figure 1: I = A + D + S. The three single-term panels add up to the combined one, in float
// before the clamp — checked on the EXR files the figure writes (written and read back here).
TEST(Fig1Trend, TermPanelsAddUpToTheCombinedOneInExr) {
  test::TempDir dir;
  ImageF img[4];
  for (size_t i = 0; i < 4; ++i) {
    const PanelImages p = renderCatalogPanel(1, i, kSize, kSpp);
    static const char* const kNames[] = {"ambient.exr", "diffuse.exr", "specular.exr", "all.exr"};
    const auto path = dir.path / kNames[i];
    ASSERT_EQ(writeExr(path, p.total), "");
    ASSERT_EQ(readExr(path, img[i]), "");
    ASSERT_EQ(img[i].width, kSize);
  }
  double max_err = 0, max_total = 0;
  for (size_t k = 0; k < img[3].rgb.size(); ++k) {
    const double sum = double{img[0].rgb[k]} + double{img[1].rgb[k]} + double{img[2].rgb[k]};
    max_err = std::max(max_err, std::fabs(sum - double{img[3].rgb[k]}));
    max_total = std::max(max_total, double{img[3].rgb[k]});
  }
  std::printf("fig1: max |A + D + S - all| = %.3g, max of all = %.3f\n", max_err, max_total);
  EXPECT_LT(max_err, 1e-5);
  // The sum exceeds 1 in the highlight (0.15·0.55 + 0.89·0.55 + 0.9 in green), so this is a
  // test of the unclamped values, not of the PNG.
  EXPECT_GT(max_total, 1.2);
  // Each term alone is really there: ambient 0.15 × diffuse colour, a lit diffuse, a highlight.
  EXPECT_NEAR(maxChannel(img[0], 1), 0.15f * 0.55f, 1e-4f);
  EXPECT_GT(maxChannel(img[1], 1), 0.45f);
  EXPECT_GT(maxChannel(img[2], 0), 0.85f);
  EXPECT_EQ(maxChannel(img[0], 0), maxChannel(img[0], 2));  // ambient of a (0.1, 0.55, 0.1) material
}

// Figure 5: the peak specular grows linearly with the level; after the clamp the peak saturates
// from 100 % on (3ds Max's "overloading"), and the saturated core then widens.
TEST(Fig5Trend, PeakGrowsWithLevelAndSaturatesPast100) {
  const double levels[] = {0, 0.25, 0.5, 1, 2, 5};
  double peak[6], clamped_red[6];
  long white[6];
  for (size_t i = 0; i < 6; ++i) {
    const PanelImages p = renderCatalogPanel(5, i, kSize, kSpp);
    peak[i] = maxChannel(p.specular, 0);
    clamped_red[i] = 0;
    white[i] = 0;
    const auto bytes = test::toBytes(p.total);
    for (size_t k = 0; k < bytes.size(); k += 3) {
      clamped_red[i] = std::max(clamped_red[i], bytes[k] / 255.0);
      white[i] += bytes[k] == 255 && bytes[k + 1] == 255 && bytes[k + 2] == 255;
    }
  }
  for (size_t i = 0; i < 6; ++i)
    std::printf("fig5 level %3.0f %%: float peak specular %.4f, clamped peak red %.3f, white pixels %ld\n",
                levels[i] * 100, peak[i], clamped_red[i], white[i]);
  EXPECT_EQ(peak[0], 0.0);
  // Linear in the level (the lobe is the same, only scaled): peak/level constant, close to
  // level × specular colour 0.9 × max (R·V)^8 ≈ 0.9 (the pixel mean is a little below 1).
  for (size_t i = 1; i < 6; ++i) {
    EXPECT_GT(peak[i], peak[i - 1]) << levels[i];
    EXPECT_NEAR(peak[i] / levels[i], peak[3], 1e-4 * peak[3]) << levels[i];
  }
  EXPECT_NEAR(peak[3], 0.9, 0.02);
  // After the clamp (red, the channel the green diffuse adds least to: peak red =
  // 0.015 + 0.089 + 0.9·level): below white up to 50 %, (nearly) white at 100 %, white beyond,
  // where it no longer grows although the float peak does.
  EXPECT_LT(clamped_red[2], 0.6);
  EXPECT_GT(clamped_red[3], 0.98);
  EXPECT_EQ(clamped_red[4], 1.0);
  EXPECT_EQ(clamped_red[5], 1.0);
  EXPECT_EQ(white[0] + white[1] + white[2], 0);
  EXPECT_GT(white[4], white[3]);
  EXPECT_GT(white[5], white[4]);
  EXPECT_GT(white[5], 3 * std::max(white[3], 1L));
}

// Figure 6: glossiness shrinks the highlight (area above half the peak the lobe can reach,
// level·specular = 0.9) while its peak stays (no energy normalisation).
TEST(Fig6Trend, HighlightAreaShrinksAsGlossinessGrows) {
  constexpr int kSize6 = 160;  // n = 1024 at glossiness 100 needs a few pixels to show
  long area[6];
  double peak[6];
  for (size_t i = 0; i < 6; ++i) {
    const PanelImages p = renderCatalogPanel(6, i, kSize6, kSpp);
    area[i] = 0;
    for (size_t k = 0; k < p.specular.rgb.size(); k += 3) area[i] += p.specular.rgb[k] >= 0.45f;
    peak[i] = maxChannel(p.specular, 0);
  }
  for (size_t i = 0; i < 6; ++i)
    std::printf("fig6 panel %zu: highlight area %ld px (of %d^2), peak %.4f\n", i, area[i], kSize6, peak[i]);
  for (size_t i = 1; i < 6; ++i) EXPECT_LT(area[i], area[i - 1]) << "glossiness step " << i;
  EXPECT_GT(area[0], 40 * std::max(area[4], 1L));  // n = 1 vs n = 181: a large lobe vs a spot
  for (size_t i = 0; i < 4; ++i) EXPECT_NEAR(peak[i], 0.9, 0.03) << i;  // same peak (G ≤ 50)
}

// Figure 7: soften removes the specular near the terminator (N·L small) while the highlight's
// centre barely moves. N·L per pixel is computed here independently: the pixel-centre camera ray
// (docs/SCENE.md) against the unit sphere of the scene, and the light direction of the scene file.
TEST(Fig7Trend, SoftenFadesTheTerminatorNotTheCentre) {
  double band[5];
  int cx[5], cy[5];
  for (size_t i = 0; i < 5; ++i) {
    Scene scene;
    const PanelImages p = renderCatalogPanel(7, i, kSize, kSpp, &scene);
    ASSERT_EQ(scene.lights.size(), 1u);
    const glm::vec3 L = -glm::normalize(scene.lights[0].direction);
    // The light is about 110° from the camera (docs/MODEL.md §14).
    const glm::vec3 V0 = glm::normalize(scene.camera.eye - scene.camera.target);
    EXPECT_NEAR(std::acos(double{glm::dot(L, V0)}) * 180.0 / std::numbers::pi, 110.0, 2.0);
    band[i] = 0;
    float best = -1;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const CameraRay r =
            cameraRay(scene.camera, kSize, kSize, static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
        const glm::vec3 f = r.origin - scene.objects[0].center;
        const float b = glm::dot(f, r.direction), c = glm::dot(f, f) - 1.0f, disc = b * b - c;
        const float s = p.specular.at(x, y).x;
        if (s > best) {
          best = s;
          cx[i] = x;
          cy[i] = y;
        }
        if (disc <= 0) continue;
        const glm::vec3 N = glm::normalize(f + (-b - std::sqrt(disc)) * r.direction);
        const float NL = glm::dot(N, L);
        if (NL > 0.0f && NL < 0.15f) band[i] += double{s};
      }
  }
  for (size_t i = 0; i < 5; ++i)
    std::printf(
        "fig7 panel %zu: specular near the terminator (0 < N.L < 0.15) %.2f, brightest pixel (%d, %d)\n", i,
        band[i], cx[i], cy[i]);
  for (size_t i = 1; i < 5; ++i) EXPECT_LT(band[i], band[i - 1]) << "soften step " << i;
  EXPECT_LT(band[4], 0.1 * band[0]);  // soften 1 removes > 90 % of it (closed form: 97 %)
  // The highlight's brightest pixel moves by at most 5 px of 128 (the sphere's image radius is
  // ~52 px) — the closed form moves it by 4 px at soften 1.
  for (size_t i = 1; i < 5; ++i) {
    const double d = std::hypot(cx[i] - cx[0], cy[i] - cy[0]);
    EXPECT_LE(d, 5.0) << "soften step " << i;
  }
}

// Figure 9, per-vertex (Gouraud) against per-pixel lighting of UV spheres, each against the
// analytic sphere (panel 0). What the figure claims, with the expected values derived here:
// - Phong's highlight peaks where R·V = 1, i.e. where N bisects L and V: N* is the fixed point
//   of N = normalize(L + normalize(E − N)) on the unit sphere (the law's maximum, lobe 1).
// - Under Gouraud the specular term is linear across each triangle, so its maximum is at a
//   vertex: the vertex v* where the law's lobe (R·V)^n is largest (computed by hand from the
//   mesh's vertices). The highlight's peak moves from N* to v* and drops to level·Ks·lobe(v*).
// - Linear interpolation is second order: its error shrinks ~16× when the facets shrink 4×.
//   The test asks for at least 4× (what a first-order method would give) from 16×32 to 64×128,
//   and for every per-pixel render to be closer than the per-vertex one of the same mesh.
TEST(Fig9Trend, GouraudErrorFallsWithTessellationAndItsHighlightMovesToAVertex) {
  constexpr int kSize9 = 128;
  const FigureDef* fig = findFigure(9);
  ASSERT_NE(fig, nullptr);
  ASSERT_EQ(fig->panels.size(), 7u);
  std::vector<PanelImages> img(7);
  std::vector<Scene> scenes(7);
  for (size_t i = 0; i < 7; ++i) img[i] = renderCatalogPanel(9, i, kSize9, kSpp, &scenes[i]);
  const Scene& ref = scenes[0];
  ASSERT_EQ(ref.objects.size(), 1u);
  ASSERT_EQ(ref.objects[0].type, ObjectDesc::Type::Sphere);
  ASSERT_EQ(ref.lights.size(), 1u);
  const glm::dvec3 C(ref.objects[0].center);
  const double radius = ref.objects[0].radius;
  ASSERT_EQ(C, glm::dvec3(0.0));
  ASSERT_EQ(radius, 1.0);
  const glm::dvec3 E(ref.camera.eye), L = -glm::normalize(glm::dvec3(ref.lights[0].direction));
  const Material& m = ref.materials[0];
  const double n = std::exp2(10.0 * double{m.glossiness}),
               ks = double{m.specular_level} * double{m.specular.x};
  auto lobe = [&](glm::dvec3 N, glm::dvec3 P) {  // docs/MODEL.md §2 at a point P with normal N
    const glm::dvec3 V = glm::normalize(E - P);
    const double nl = glm::dot(N, L);
    if (nl <= 0) return 0.0;
    double c = std::max(glm::dot(2.0 * nl * N - L, V), 0.0);
    const double soften = m.soften;
    if (nl < soften) c *= (nl / soften) * (2.0 - nl / soften);
    return std::pow(c, n);
  };
  glm::dvec3 Ns = glm::normalize(L + glm::normalize(E));
  for (int k = 0; k < 100; ++k) Ns = glm::normalize(L + glm::normalize(E - Ns));
  EXPECT_NEAR(lobe(Ns, Ns), 1.0, 1e-9);
  // One pixel's angle on the sphere at N*: its footprint at distance |E − N*| over the
  // sphere's foreshortening N*·V.
  const double dist = glm::length(E - Ns);
  const double px_world =
      dist * 2.0 * std::tan(double{ref.camera.fov_deg} * std::numbers::pi / 360.0) / kSize9;
  const double px_deg = px_world / (radius * glm::dot(Ns, glm::normalize(E - Ns))) * 180.0 / std::numbers::pi;
  const double tol = 2.5 * px_deg;
  auto angleDeg = [](glm::dvec3 a, glm::dvec3 b) {
    return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) * 180.0 /
           std::numbers::pi;
  };

  ShadingError e[7];
  for (size_t i = 0; i < 7; ++i)
    e[i] = compareShading(img[0], img[i], ref.camera, ref.objects[0].center, ref.objects[0].radius, nullptr);
  // The analytic render peaks at N*.
  EXPECT_LE(angleDeg(e[0].peak_dir, Ns), tol);
  EXPECT_NEAR(e[0].peak_value, ks, 0.02 * ks);

  const int tess[3][2] = {{8, 16}, {16, 32}, {64, 128}};
  for (int t = 0; t < 3; ++t) {
    const ShadingError& ev = e[1 + 2 * t];
    const ShadingError& ep = e[2 + 2 * t];
    const TriMesh mesh = uvSphereMesh(glm::vec3(0.0f), 1.0f, tess[t][0], tess[t][1]);
    glm::dvec3 vbest(0.0);
    double lbest = -1;
    for (size_t k = 0; k < mesh.positions.size(); ++k) {
      const double l = lobe(glm::dvec3(mesh.normals[k]), glm::dvec3(mesh.positions[k]));
      if (l > lbest) lbest = l, vbest = glm::dvec3(mesh.positions[k]);
    }
    const double shift = angleDeg(vbest, Ns);
    std::printf(
        "fig9 %3dx%-3d per vertex: mean |d| %.5f, peak %.3f at %.1f deg from N* (best vertex: %.1f deg, "
        "lobe %.3f -> %.3f); per pixel: mean |d| %.5f, peak %.3f at %.1f deg\n",
        tess[t][0], tess[t][1], ev.mean_abs, ev.peak_value, angleDeg(ev.peak_dir, Ns), shift, lbest,
        ks * lbest, ep.mean_abs, ep.peak_value, angleDeg(ep.peak_dir, Ns));
    // Gouraud's peak is the best vertex, with that vertex's value (a pixel's samples around it a
    // little less: ≥ 90 %).
    EXPECT_LE(angleDeg(ev.peak_dir, vbest), tol) << tess[t][0];
    EXPECT_LE(ev.peak_value, ks * lbest + 1e-4) << tess[t][0];
    EXPECT_GE(ev.peak_value, 0.9 * ks * lbest) << tess[t][0];
    // Per pixel, the mesh's highlight stays at N* (its normals are interpolated).
    EXPECT_LE(angleDeg(ep.peak_dir, Ns), tol) << tess[t][0];
    EXPECT_LT(ep.mean_abs, ev.mean_abs) << tess[t][0];
  }
  // At the coarsest tessellation the highlight is displaced and dimmed: the best vertex lies
  // more than the measuring tolerance from N*, and its lobe is below half the peak.
  {
    const TriMesh mesh = uvSphereMesh(glm::vec3(0.0f), 1.0f, 8, 16);
    double lbest = -1;
    glm::dvec3 vbest(0.0);
    for (size_t k = 0; k < mesh.positions.size(); ++k) {
      const double l = lobe(glm::dvec3(mesh.normals[k]), glm::dvec3(mesh.positions[k]));
      if (l > lbest) lbest = l, vbest = glm::dvec3(mesh.positions[k]);
    }
    EXPECT_GT(angleDeg(e[1].peak_dir, Ns), angleDeg(vbest, Ns) - tol);
    EXPECT_GT(angleDeg(vbest, Ns), tol);
    EXPECT_LT(e[1].peak_value, 0.5 * e[0].peak_value);
  }
  // The per-vertex error falls as the tessellation grows, at least first-order from 16×32 to
  // 64×128; the finest mesh lit per pixel is closer than the coarsest lit per vertex.
  EXPECT_GT(e[1].mean_abs, e[3].mean_abs);
  EXPECT_GT(e[3].mean_abs, 4.0 * e[5].mean_abs);
  EXPECT_LT(e[6].mean_abs, e[1].mean_abs);
}

}  // namespace
}  // namespace p3ds::figures
