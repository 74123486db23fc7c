// What the paper says each figure shows, measured on the rendered panels (small renders of the
// same scene files: longer side 128 px, 4 samples per pixel).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <numbers>

#include "figures/catalog.h"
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

}  // namespace
}  // namespace p3ds::figures
