// Figure 8 (the Phong law beside the glTF BRDF on the written factors, figures/gltf_compare.h):
// what its caption claims, measured on small renders of the same scene files (128 px, 4 samples
// per pixel) against values derived here from the two laws' closed forms at the pixel centres —
// the glTF 2.0 BRDF written out below from the specification (Appendix B) and
// KHR_materials_specular, not taken from model/gltf_brdf.h; the Phong law's diffuse and ambient
// terms from docs/MODEL.md §2. The factors are whatever gltf/gltf_writer.h writtenGltfPbr gives
// (the expectations follow them, not a copy of today's numbers).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <numbers>
#include <optional>

#include "figures/catalog.h"
#include "figures/gltf_compare.h"
#include "gltf/gltf_writer.h"
#include "image/color_difference.h"
#include "support.h"
#include "tracer/render.h"

namespace p3ds::figures {
namespace {

constexpr int kSpp = 4;
constexpr double kPi = std::numbers::pi;

// The glTF 2.0 metallic-roughness BRDF for a dielectric (metallic 0, ior 1.5: F0 of the IOR
// ((1.5 − 1)/(1.5 + 1))² = 0.04), with KHR_materials_specular, under a directional light of
// linear colour C: the radiance π·f·C·(N·L), split into its diffuse and specular parts.
//   D = α²/(π((N·H)²(α² − 1) + 1)²), α = roughness²;
//   Vis = G2/(4 N·L N·V), G2 = 1/(1 + Λ(L) + Λ(V)), Λ(x) = (√(1 + α² tan²θx) − 1)/2 (height-correlated);
//   F = F0 + (F90 − F0)(1 − V·H)⁵, F0 = min(0.04·specularColor, 1)·specular, F90 = specular;
//   f = F·Vis·D + (1 − max(F))·base/π.
// unit_fresnel: F ≡ 1, the largest value any specular factors can give.
struct Radiance {
  glm::dvec3 diffuse{0.0}, specular{0.0};
};
Radiance gltfRadiance(const GltfPbr& m, glm::dvec3 N, glm::dvec3 L, glm::dvec3 V, glm::dvec3 C,
                      bool unit_fresnel = false) {
  const double NL = glm::dot(N, L), NV = glm::dot(N, V);
  if (NL <= 0.0 || NV <= 0.0) return {};
  const glm::dvec3 H = glm::normalize(L + V);
  const double NH = glm::dot(N, H), VH = glm::dot(V, H);
  const double a = double{m.roughness} * double{m.roughness}, a2 = a * a;
  const double t = NH * NH * (a2 - 1.0) + 1.0;
  const double D = a2 / (kPi * t * t);
  // Height-correlated Smith (Heitz 2014): G2 = 1/(1 + Λ(L) + Λ(V)), Vis = G2 / (4 N·L N·V).
  const auto lambda = [a2](double c) { return (std::sqrt(1.0 + a2 * (1.0 - c * c) / (c * c)) - 1.0) / 2.0; };
  const double vis = 1.0 / ((1.0 + lambda(NL) + lambda(NV)) * 4.0 * NL * NV);
  glm::dvec3 F(1.0);
  if (!unit_fresnel) {
    const double s = m.specular;
    const glm::dvec3 F0 = glm::min(0.04 * glm::dvec3(m.specular_color), glm::dvec3(1.0)) * s;
    F = F0 + (glm::dvec3(s) - F0) * std::pow(1.0 - VH, 5.0);
  }
  const double fmax = std::max({F.x, F.y, F.z});
  Radiance r;
  r.specular = kPi * F * vis * D * C * NL;
  r.diffuse = kPi * (1.0 - fmax) * glm::dvec3(m.base_color) / kPi * C * NL;
  return r;
}

// The sRGB encoding (IEC 61966-2-1) of a linear value, as a viewer writes an sRGB framebuffer.
double encode(double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055; }
glm::dvec3 encode(glm::dvec3 c) { return {encode(c.x), encode(c.y), encode(c.z)}; }

// A panel's pixel-centre rays against its unit sphere: per pixel the normal and the view
// direction, or nothing where the centre misses it.
struct PixelGeometry {
  glm::dvec3 N, V;
};
std::optional<PixelGeometry> pixelGeometry(const Scene& s, int W, int H, int x, int y) {
  const CameraRay r = cameraRay(s.camera, W, H, static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
  const glm::dvec3 o(r.origin), d = glm::normalize(glm::dvec3(r.direction));
  const glm::dvec3 f = o - glm::dvec3(s.objects[0].center);
  const double radius = s.objects[0].radius;
  const double b = glm::dot(f, d), c = glm::dot(f, f) - radius * radius, disc = b * b - c;
  if (disc <= 0.0) return std::nullopt;
  const glm::dvec3 P = o + (-b - std::sqrt(disc)) * d;
  return PixelGeometry{glm::normalize(P - glm::dvec3(s.objects[0].center)), -d};
}

// What every figure 8 scene is (docs/MODEL.md §14): one unit sphere with one material, one white
// directional light, a grey ambient; the written glTF material is a dielectric of ior 1.5.
void checkScene(const Scene& phong, const Scene& gltf) {
  ASSERT_EQ(phong.objects.size(), 1u);
  ASSERT_EQ(phong.objects[0].type, ObjectDesc::Type::Sphere);
  ASSERT_EQ(phong.lights.size(), 1u);
  ASSERT_EQ(phong.lights[0].type, LightDesc::Type::Directional);
  ASSERT_EQ(phong.materials.size(), 1u);
  ASSERT_EQ(gltf.materials.size(), 1u);
  ASSERT_TRUE(gltf.materials[0].gltf.has_value());
  EXPECT_FALSE(phong.materials[0].gltf.has_value());
  EXPECT_EQ(gltf.materials[0].gltf->metallic, 0.0f);
  EXPECT_EQ(gltf.materials[0].gltf->ior, 1.5f);
  EXPECT_EQ(gltf.materials[0].gltf->emissive, glm::vec3(0.0f));
  EXPECT_EQ(phong.materials[0].self_illum, 0.0f);
}

struct Rendered {
  Scene phong_scene, gltf_scene;
  PanelImages phong, gltf;
};
Rendered renderBoth(size_t index, int size) {
  Rendered r;
  r.phong = test::renderCatalogPanel(8, index, size, kSpp, &r.phong_scene);
  r.gltf = test::renderCatalogPanelGltf(8, index, size, kSpp, &r.gltf_scene);
  return r;
}

size_t pixelIndex(const ImageF& img, int x, int y) {
  return static_cast<size_t>(y) * static_cast<size_t>(img.width) + static_cast<size_t>(x);
}

// Figure 5's level 0: no highlight on either side, so the whole ΔE is the display-space Phong
// law against the linear glTF shading, I = A·Ka + Kd·(N·L)·C in display values against
// encode(lin(A)·base + base·(N·L)·lin(C)) (the tracer's glTF ambient: the scene ambient × base;
// the glTF side's light and ambient as the converter writes a light, through the EOTF). Computed
// here at every pixel wholly on the sphere, taken as bytes like the PNGs, and compared with the
// figure's map: per pixel at the brightest pixel, across the falloff and on the unlit side, and
// the mean and 95th percentile over the sphere.
TEST(Fig8Trend, LevelZeroIsTheDisplayAgainstLinearFloor) {
  constexpr int kSize = 128;
  ASSERT_EQ(findFigure(8)->panels[0].value, 0.0);
  const Rendered r = renderBoth(0, kSize);
  ASSERT_NO_FATAL_FAILURE(checkScene(r.phong_scene, r.gltf_scene));
  const Material& m = r.phong_scene.materials[0];
  const GltfPbr& g = *r.gltf_scene.materials[0].gltf;
  ASSERT_EQ(m.specular_level, 0.0f);
  const DeltaEImage d = panelDeltaE(r.phong, r.gltf);
  ASSERT_EQ(d.width, kSize);
  const glm::dvec3 L = -glm::normalize(glm::dvec3(r.phong_scene.lights[0].direction));
  const glm::dvec3 C(r.phong_scene.lights[0].color), A(r.phong_scene.ambient);
  const auto eotf = [](glm::dvec3 c) {
    for (int k = 0; k < 3; ++k) c[k] = c[k] <= 0.04045 ? c[k] / 12.92 : std::pow((c[k] + 0.055) / 1.055, 2.4);
    return c;
  };
  const glm::dvec3 Cg = eotf(C), Ag = eotf(A);  // grey: the converter's lin(c / m) · lin(m)
  auto byte3 = [](glm::dvec3 c) {
    return Lab(labFromSrgb8(toByte(static_cast<float>(c.x)), toByte(static_cast<float>(c.y)),
                            toByte(static_cast<float>(c.z))));
  };
  std::vector<double> closed;
  double sum_closed = 0.0, sum_rendered = 0.0;
  struct Probe {
    double target_nl;  // the pixel whose N·L is nearest
    int x = -1, y = -1;
    double nl = 0.0, closed = 0.0;
  };
  Probe probes[] = {{1.0}, {0.7}, {0.4}, {0.15}, {-0.5}};
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const size_t k = pixelIndex(r.phong.total, x, y);
      if (r.phong.coverage[k] < 1.0f || r.gltf.coverage[k] < 1.0f) continue;
      const auto px = pixelGeometry(r.phong_scene, kSize, kSize, x, y);
      if (!px) continue;
      const double nl = glm::dot(px->N, L);
      const glm::dvec3 phong = A * glm::dvec3(m.ambient) + glm::dvec3(m.diffuse) * std::max(nl, 0.0) * C;
      const Radiance rad = gltfRadiance(g, px->N, L, px->V, Cg);
      const glm::dvec3 gltf = encode(Ag * glm::dvec3(g.base_color) + rad.diffuse + rad.specular);
      const double de = deltaE2000(byte3(phong), byte3(gltf));
      closed.push_back(de);
      sum_closed += de;
      sum_rendered += d.delta[k];
      for (Probe& p : probes)
        if (p.x < 0 || std::abs(nl - p.target_nl) < std::abs(p.nl - p.target_nl))
          p = {p.target_nl, x, y, nl, de};
    }
  ASSERT_GT(closed.size(), 5000u);  // the sphere's image radius is ~52 px
  const double n = static_cast<double>(closed.size());
  const double mean_closed = sum_closed / n, p95_closed = percentileNearestRank(closed, 95.0);
  std::printf("fig8 level 0: mean dE rendered %.3f, closed form %.3f; p95 %.3f / %.3f over %zu px\n", d.mean,
              mean_closed, d.p95, p95_closed, d.counted);
  for (const Probe& p : probes) {
    const double rendered = d.delta[pixelIndex(r.phong.total, p.x, p.y)];
    std::printf("  pixel (%d, %d) N.L %+.3f: dE rendered %.3f, closed form %.3f\n", p.x, p.y, p.nl, rendered,
                p.closed);
    // A pixel's 4 samples average the shading over its footprint (N·L moves ~0.02 across it) and
    // each side rounds to bytes: a byte step is ≤ 0.6 ΔE00 at these colours.
    EXPECT_NEAR(rendered, p.closed, 0.75) << "N.L " << p.nl;
  }
  EXPECT_EQ(d.counted, closed.size());
  EXPECT_NEAR(sum_rendered / n, mean_closed, 0.02 * mean_closed);
  EXPECT_NEAR(d.mean, mean_closed, 0.02 * mean_closed);
  EXPECT_NEAR(d.p95, p95_closed, 0.03 * p95_closed);
}

// The highlight's peak (of the specular term alone) and its extent, at the pixel centres, from
// the closed form of the glTF side: encode(π·F·Vis·D·C·(N·L)), the specular term image's values.
struct Lobe {
  double peak = 0.0;
  long half_area = 0;  // pixels at or above half the peak
};
Lobe closedGltfLobe(const Scene& s, const PanelImages& img, int size, bool unit_fresnel) {
  const GltfPbr& g = *s.materials[0].gltf;
  const glm::dvec3 L = -glm::normalize(glm::dvec3(s.lights[0].direction)), C(s.lights[0].color);
  std::vector<double> v;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      if (img.coverage[pixelIndex(img.total, x, y)] < 1.0f) continue;
      const auto px = pixelGeometry(s, size, size, x, y);
      if (!px) continue;
      v.push_back(encode(gltfRadiance(g, px->N, L, px->V, C, unit_fresnel).specular.x));
    }
  Lobe l;
  for (double e : v) l.peak = std::max(l.peak, e);
  for (double e : v) l.half_area += e >= 0.5 * l.peak;
  return l;
}

Lobe renderedLobe(const PanelImages& img) {
  Lobe l;
  for (size_t k = 0; k < img.specular.rgb.size(); k += 3)
    l.peak = std::max(l.peak, double{img.specular.rgb[k]});
  for (size_t k = 0; k < img.specular.rgb.size(); k += 3)
    l.half_area += double{img.specular.rgb[k]} >= 0.5 * l.peak;
  return l;
}

// Figure 5's levels: Phong's lobe is scaled by the level without bound (its float peak is
// level × 0.9), while the glTF BRDF's specular is F·Vis·D with F ≤ specularFactor ≤ 1: its peak
// is at most the F ≡ 1 lobe of its roughness, whatever the level. Each glTF panel's peak is the
// closed form of its written factors; panels with equal factors render equally.
TEST(Fig8Trend, PhongPeakScalesWithLevelTheGgxPeakIsCapped) {
  constexpr int kSize = 128;
  const FigureDef* fig = findFigure(8);
  double phong_peak[6];
  Lobe ggx[6], closed[6], bound[6];
  Rendered r[6];
  for (size_t i = 0; i < 6; ++i) {
    r[i] = renderBoth(i, kSize);
    ASSERT_NO_FATAL_FAILURE(checkScene(r[i].phong_scene, r[i].gltf_scene));
    ASSERT_EQ(fig->panels[i].scene.rfind("fig5/", 0), 0u);
    phong_peak[i] = test::maxChannel(r[i].phong.specular, 0);
    ggx[i] = renderedLobe(r[i].gltf);
    closed[i] = closedGltfLobe(r[i].gltf_scene, r[i].gltf, kSize, false);
    bound[i] = closedGltfLobe(r[i].gltf_scene, r[i].gltf, kSize, true);
    const GltfPbr& g = *r[i].gltf_scene.materials[0].gltf;
    std::printf(
        "fig8 %-20s roughness %.4f specular %.4f: Phong peak %.3f, glTF peak %.4f (closed form %.4f, "
        "F = 1 bound %.4f)\n",
        fig->panels[i].label.c_str(), static_cast<double>(g.roughness), static_cast<double>(g.specular),
        phong_peak[i], ggx[i].peak, closed[i].peak, bound[i].peak);
    EXPECT_LE(g.specular, 1.0f) << i;  // KHR_materials_specular's range
    // At glossiness 30 the lobe spans many pixels: the pixel mean is within 3 % of the centre's.
    EXPECT_NEAR(ggx[i].peak, closed[i].peak, 0.03 * closed[i].peak + 2e-3) << i;
    EXPECT_LE(ggx[i].peak, bound[i].peak + 2e-3) << i;
  }
  // Phong: linear in the level, 5× from 100 % to 500 %.
  for (size_t i = 1; i < 6; ++i)
    EXPECT_NEAR(phong_peak[i] / phong_peak[3], fig->panels[i].value / 100.0, 1e-3);
  // glTF: the same factors give the same picture, whatever the Phong level behind them.
  for (size_t i = 0; i < 6; ++i)
    for (size_t j = i + 1; j < 6; ++j) {
      const GltfPbr &a = *r[i].gltf_scene.materials[0].gltf, &b = *r[j].gltf_scene.materials[0].gltf;
      if (a.roughness == b.roughness && a.specular == b.specular && a.specular_color == b.specular_color &&
          a.base_color == b.base_color) {
        EXPECT_EQ(r[i].gltf.total.rgb, r[j].gltf.total.rgb) << i << " " << j;
      }
    }
}

// Figure 6's glossiness: the GGX highlight's extent (pixels at or above half its own peak)
// shrinks as glossiness grows, as the closed form of each panel's written roughness says; its
// peak is the closed form's where the lobe spans several pixels (glossiness ≤ 50).
TEST(Fig8Trend, GgxHighlightShrinksAsGlossinessGrows) {
  constexpr int kSize = 160;  // as Fig6Trend: glossiness 100's lobe needs a few pixels
  const FigureDef* fig = findFigure(8);
  Lobe ggx[6], closed[6];
  float roughness[6];
  for (size_t i = 0; i < 6; ++i) {
    const Rendered r = renderBoth(6 + i, kSize);
    ASSERT_NO_FATAL_FAILURE(checkScene(r.phong_scene, r.gltf_scene));
    ASSERT_EQ(fig->panels[6 + i].scene.rfind("fig6/", 0), 0u);
    ggx[i] = renderedLobe(r.gltf);
    closed[i] = closedGltfLobe(r.gltf_scene, r.gltf, kSize, false);
    roughness[i] = r.gltf_scene.materials[0].gltf->roughness;
    std::printf(
        "fig8 %-14s roughness %.4f: glTF highlight %ld px above half its peak %.4f (closed form %ld px, "
        "%.4f)\n",
        fig->panels[6 + i].label.c_str(), static_cast<double>(roughness[i]), ggx[i].half_area, ggx[i].peak,
        closed[i].half_area, closed[i].peak);
  }
  for (size_t i = 1; i < 6; ++i) {
    EXPECT_LT(roughness[i], roughness[i - 1]) << i;
    EXPECT_LT(closed[i].half_area, closed[i - 1].half_area) << i;
    EXPECT_LT(ggx[i].half_area, ggx[i - 1].half_area) << i;
  }
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(static_cast<double>(ggx[i].half_area), static_cast<double>(closed[i].half_area),
                0.1 * static_cast<double>(closed[i].half_area) + 4.0)
        << i;
    EXPECT_NEAR(ggx[i].peak, closed[i].peak, 0.03 * closed[i].peak + 2e-3) << i;
  }
}

// The comparison's pieces on images built by hand: which pixels count, and what the glTF
// scene changes.
TEST(GltfCompare, StatisticsOverCoveredPixelsAndTheHighlight) {
  PanelImages a, b;
  a.total = ImageF(4, 1, glm::vec3(0.5f));
  b.total = a.total;
  b.total.set(1, 0, glm::vec3(1.0f));  // grey 128 against white
  b.total.set(2, 0, glm::vec3(1.0f));
  b.total.set(3, 0, glm::vec3(1.0f));
  a.coverage = {1.0f, 1.0f, 1.0f, 0.5f};  // pixel 3: the outline, left out
  b.coverage = {1.0f, 1.0f, 1.0f, 1.0f};
  a.specular = ImageF(4, 1);
  a.specular.set(1, 0, glm::vec3(0.0f, 0.06f, 0.0f));  // the highlight (any channel above 0.05)
  a.specular.set(2, 0, glm::vec3(0.049f));             // not above
  a.specular.set(3, 0, glm::vec3(0.9f));               // above, but not covered
  const double white = deltaE2000(labFromSrgb8(128, 128, 128), labFromSrgb8(255, 255, 255));
  const DeltaEImage d = panelDeltaE(a, b);
  EXPECT_EQ(d.counted, 3u);
  EXPECT_DOUBLE_EQ(d.mean, 2.0 * white / 3.0);
  EXPECT_DOUBLE_EQ(d.delta[3], white);  // computed, not counted
  const DeltaEImage h = highlightDeltaE(d, a, b);
  EXPECT_EQ(h.counted, 1u);
  EXPECT_DOUBLE_EQ(h.mean, white);
  EXPECT_DOUBLE_EQ(h.p95, white);
  // Without coverage: nothing counted.
  PanelImages bare = b;
  bare.coverage.clear();
  EXPECT_EQ(panelDeltaE(a, bare).counted, 0u);
  EXPECT_EQ(highlightDeltaE(d, a, bare).counted, 0u);
}

// The glTF side of a panel: its materials as a reader of our glTF gets them, its lights and
// ambient as the converter writes lights (each channel through the sRGB EOTF for a grey light),
// everything else the same.
TEST(GltfCompare, GltfSceneChangesTheMaterialsAndLinearisesTheLights) {
  Scene phong;
  test::renderCatalogPanel(8, 3, 8, 1, &phong);
  ASSERT_FALSE(phong.materials.empty());
  const Scene g = writtenGltfScene(phong);
  ASSERT_EQ(g.materials.size(), phong.materials.size());
  for (const Material& m : g.materials) EXPECT_TRUE(m.gltf.has_value());
  EXPECT_EQ(g.materials[0].name, phong.materials[0].name);
  EXPECT_EQ(g.materials[0].diffuse, phong.materials[0].diffuse);
  ASSERT_EQ(g.lights.size(), phong.lights.size());
  const auto lin = [](float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); };
  for (size_t i = 0; i < g.lights.size(); ++i) {
    const glm::vec3 c = phong.lights[i].color;
    ASSERT_EQ(c.r, c.g);  // the figures' lights are grey
    ASSERT_EQ(c.r, c.b);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(g.lights[i].color[k], lin(c[k]), 1e-6f * std::max(1.0f, c[k]));
    EXPECT_EQ(g.lights[i].direction, phong.lights[i].direction);
  }
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(g.ambient[k], lin(phong.ambient[k]), 1e-6f);
  EXPECT_EQ(g.camera.eye, phong.camera.eye);
  EXPECT_EQ(g.image.width, phong.image.width);
  EXPECT_EQ(g.shadows, phong.shadows);
  EXPECT_EQ(g.objects.size(), phong.objects.size());
}

}  // namespace
}  // namespace p3ds::figures
