// The glTF 2.0 BRDF (model/gltf_brdf.h) against closed forms: the white furnace bound, reciprocity,
// Fresnel at normal and grazing incidence, the width of the distribution's lobe, the fast form
// against the exact one.
#include "model/gltf_brdf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <random>
#include <string>

namespace p3ds {
namespace {

GltfPbr pbr(float roughness, float metallic, glm::vec3 base = glm::vec3(1.0f), float specular = 1.0f,
            glm::vec3 specular_color = glm::vec3(1.0f), float ior = 1.5f) {
  GltfPbr m;
  m.base_color = base;
  m.roughness = roughness;
  m.metallic = metallic;
  m.specular = specular;
  m.specular_color = specular_color;
  m.ior = ior;
  return m;
}

glm::dvec3 dirFromAngles(double theta, double phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

// Directional albedo ∫ f(L, V) (N·L) dω_L over the hemisphere around N = +Z, by quadrature on two
// grids that make each part's integrand smooth: the specular part over the half vector H with
// θ_H = atan(α √(u/(1 − u))) (the inverse of GGX's cumulative distribution of D·(N·H); the
// Jacobian turns dω_L into 4 (V·H) dω_H / (D (N·H)) du dφ), the diffuse part over the
// cosine-weighted hemisphere (dω_L (N·L) = π du dφ / 2π). Midpoint rule, n × n cells each.
struct Albedo {
  double diffuse = 0.0, specular = 0.0;
  double total() const { return diffuse + specular; }
};
Albedo albedo(const GltfBrdfParams& p, glm::dvec3 V, int n) {
  const glm::dvec3 N(0.0, 0.0, 1.0);
  const double alpha = std::sqrt(p.alpha2);
  Albedo a;
  for (int i = 0; i < n; ++i) {
    const double u = (i + 0.5) / n;
    for (int j = 0; j < n; ++j) {
      const double phi = 2.0 * kPi * (j + 0.5) / n;
      // Specular, over H.
      const double th = std::atan(alpha * std::sqrt(u / (1.0 - u)));
      const glm::dvec3 H = dirFromAngles(th, phi);
      const double VH = glm::dot(V, H);
      if (VH > 0.0) {
        const glm::dvec3 L = 2.0 * VH * H - V;
        const double NL = L.z;
        if (NL > 0.0) {
          const double NH = H.z;
          const double D = ggxD(p.alpha2, NH, 1.0 - NH * NH);
          if (D > 0.0) {
            const glm::dvec3 f = gltfBrdf(p, N, L, V).specular;
            a.specular += f.x * NL * 4.0 * VH / (D * NH);
          }
        }
      }
      // Diffuse, cosine-weighted.
      const glm::dvec3 Ld(std::sqrt(u) * std::cos(phi), std::sqrt(u) * std::sin(phi), std::sqrt(1.0 - u));
      a.diffuse += gltfBrdf(p, N, Ld, V).diffuse.x * kPi;
    }
  }
  a.specular /= static_cast<double>(n) * n;
  a.diffuse /= static_cast<double>(n) * n;
  return a;
}

TEST(GltfBrdf, QuadratureIntegratesTheDistributionToOne) {
  // ∫ D (N·H) dω_H = 1 (the projected microfacet area), on a plain (θ, φ) grid, where D is broad
  // enough for it: the check of ggxD's normalisation independent of the albedo grid.
  for (double r : {0.5, 0.75, 1.0}) {
    const double a2 = r * r * r * r;
    const int n = 2000;
    double s = 0.0;
    for (int i = 0; i < n; ++i) {
      const double th = (i + 0.5) / n * (kPi / 2);
      s += ggxD(a2, std::cos(th), std::sin(th) * std::sin(th)) * std::cos(th) * std::sin(th);
    }
    s *= (kPi / 2) / n * 2.0 * kPi;
    EXPECT_NEAR(s, 1.0, 1e-5) << "roughness " << r;
  }
}

// The visibility is the height-correlated Smith G2 = 1/(1 + Λ(L) + Λ(V)) over 4 N·L N·V, with
// Λ(x) = (√(1 + α² tan²θx) − 1)/2 (Heitz 2014, eq. 72 and 99), evaluated here from Λ, not from
// the code's algebraic form. The separable G1(L)·G1(V) differs away from normal incidence.
TEST(GltfBrdf, VisibilityIsHeightCorrelatedSmith) {
  const auto lambda = [](double a2, double c) {
    return (std::sqrt(1.0 + a2 * (1.0 - c * c) / (c * c)) - 1.0) / 2.0;
  };
  struct Case {
    double a2, NL, NV;
  };
  for (const Case& k :
       {Case{0.25, 0.5, 0.8}, Case{1.0, 0.3, 0.9}, Case{1.0, 0.1, 0.1}, Case{0.0025, 0.7, 0.2}}) {
    const double g2 = 1.0 / (1.0 + lambda(k.a2, k.NL) + lambda(k.a2, k.NV));
    EXPECT_NEAR(smithVisibility(k.a2, k.NL, k.NV), g2 / (4.0 * k.NL * k.NV), 1e-12) << k.a2 << " " << k.NL;
    const double g1l = 1.0 / (1.0 + lambda(k.a2, k.NL)), g1v = 1.0 / (1.0 + lambda(k.a2, k.NV));
    EXPECT_GT(smithVisibility(k.a2, k.NL, k.NV), g1l * g1v / (4.0 * k.NL * k.NV));  // G2 ≥ G1·G1
  }
  // Hand values: α² = 1, N·L = N·V = 0.1 gives 0.5 / (2 · 0.1 · 1) = 2.5 (separable: 0.8264).
  EXPECT_NEAR(smithVisibility(1.0, 0.1, 0.1), 2.5, 1e-12);
  EXPECT_NEAR(smithVisibility(0.3, 1.0, 1.0), 0.25, 1e-12);  // normal incidence: 1/4 for any α
}

TEST(GltfBrdf, WhiteFurnaceBound) {
  // Directional albedo over roughness × F0 × view angle, the brightest cases of each layer: a white
  // metal (F0 = 1), a white dielectric with F0 from 0 to 1 (specularColor scales it, the product is
  // clamped to 1), specularFactor 1 and 0.5, half metal.
  //  - Each layer alone is bounded by 1 at every view: the metal, the dielectric's specular layer,
  //    its Lambert base (≤ base colour).
  //  - The dielectric's sum is ≤ 1 up to a view angle of 30° (1.0025 at 45°). Beyond, the specification's
  //    fresnel_mix is not energy-conserving: each light direction weights the base by 1 − F at its
  //    own V·H, which is small for most of the hemisphere, while the specular layer's own V·H at
  //    grazing view makes F ≈ F90; the sum reaches 1.87 at 89° (roughness 0.05, F0 0; docs/MODEL.md §15).
  struct Case {
    float metallic, specular;
    glm::vec3 specular_color;
  };
  const Case cases[] = {{1.0f, 1.0f, glm::vec3(1.0f)},  {0.0f, 1.0f, glm::vec3(0.0f)},
                        {0.0f, 1.0f, glm::vec3(1.0f)},  {0.0f, 1.0f, glm::vec3(10.0f)},
                        {0.0f, 1.0f, glm::vec3(25.0f)}, {0.0f, 0.5f, glm::vec3(1.0f)},
                        {0.5f, 1.0f, glm::vec3(1.0f)}};
  double worst_sum_grazing = 0.0;
  for (float r : {0.05f, 0.1f, 0.25f, 0.5f, 0.75f, 1.0f})
    for (const Case& c : cases)
      for (double view_deg : {0.0, 30.0, 45.0, 60.0, 80.0, 89.0}) {
        const GltfBrdfParams p =
            gltfBrdfParams(pbr(r, c.metallic, glm::vec3(1.0f), c.specular, c.specular_color));
        const Albedo a = albedo(p, dirFromAngles(view_deg * kPi / 180.0, 0.3), 300);
        const std::string where = "roughness " + std::to_string(r) + " metallic " +
                                  std::to_string(c.metallic) + " F0 " + std::to_string(p.f0_dielectric.x) +
                                  " view " + std::to_string(view_deg);
        EXPECT_LE(a.specular, 1.0 + 1e-3) << where;
        EXPECT_LE(a.diffuse, 1.0 + 1e-9) << where;
        if (view_deg <= 30.0 || c.metallic == 1.0f)
          EXPECT_LE(a.total(), 1.0 + 1e-3) << where;
        else
          worst_sum_grazing = std::max(worst_sum_grazing, a.total());
      }
  EXPECT_GT(worst_sum_grazing, 1.5);  // the overshoot documented above is real, not a quadrature artefact
  EXPECT_LT(worst_sum_grazing, 1.9);
  // The bound is nearly reached where nothing is lost: a white mirror-like metal seen head-on
  // (single-scattering GGX loses only what masking removes, < 1 % at roughness 0.05).
  const Albedo mirror = albedo(gltfBrdfParams(pbr(0.05f, 1.0f)), glm::dvec3(0, 0, 1), 300);
  EXPECT_GT(mirror.total(), 0.99);
  // A pure diffuse material (specularFactor 0) is Lambert: albedo = base colour.
  const Albedo lambert =
      albedo(gltfBrdfParams(pbr(0.5f, 0.0f, glm::vec3(0.8f), 0.0f)), glm::dvec3(0, 0, 1), 200);
  EXPECT_NEAR(lambert.total(), static_cast<double>(0.8f), 1e-12);
}

TEST(GltfBrdf, Reciprocity) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const GltfPbr mats[] = {pbr(0.05f, 0.0f, glm::vec3(0.2f, 0.5f, 0.9f)),
                          pbr(0.3f, 0.4f, glm::vec3(0.9f, 0.6f, 0.1f)), pbr(1.0f, 1.0f, glm::vec3(0.5f)),
                          pbr(0.6f, 0.0f, glm::vec3(0.7f), 0.7f, glm::vec3(2.0f, 1.0f, 0.5f), 1.8f)};
  for (const GltfPbr& m : mats) {
    const GltfBrdfParams p = gltfBrdfParams(m);
    for (int i = 0; i < 2000; ++i) {
      const glm::dvec3 N(0, 0, 1);
      glm::dvec3 L(u(rng), u(rng), std::abs(u(rng)) + 0.01), V(u(rng), u(rng), std::abs(u(rng)) + 0.01);
      const glm::dvec3 a = gltfBrdf(p, N, L, V).total(), b = gltfBrdf(p, N, V, L).total();
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], 1e-12 * std::max(1.0, a[c]));
    }
  }
}

TEST(GltfBrdf, FresnelAtNormalAndGrazingIncidence) {
  const glm::dvec3 F0(0.04, 0.2, 0.5), F90(0.7);
  EXPECT_EQ(schlickFresnel(F0, F90, 1.0), F0);
  EXPECT_EQ(schlickFresnel(F0, F90, 0.0), F90);
  EXPECT_NEAR(schlickFresnel(F0, F90, 0.5).x, 0.04 + 0.66 / 32.0, 1e-15);

  // The dielectric's F0: ((ior − 1)/(ior + 1))² · specularColor, clamped to 1, times specularFactor.
  const GltfBrdfParams d =
      gltfBrdfParams(pbr(0.5f, 0.0f, glm::vec3(1.0f), 0.5f, glm::vec3(1.0f, 2.0f, 40.0f), 2.0f));
  EXPECT_NEAR(d.f0_dielectric.x, 0.5 / 9.0, 1e-15);
  EXPECT_NEAR(d.f0_dielectric.y, 0.5 * 2.0 / 9.0, 1e-15);
  EXPECT_NEAR(d.f0_dielectric.z, 0.5, 1e-15);  // 40/9 clamped to 1, then × 0.5
  EXPECT_DOUBLE_EQ(d.f90_dielectric, 0.5);
  EXPECT_NEAR(iorF0(1.5), 0.04, 1e-16);
  EXPECT_DOUBLE_EQ(iorF0(0.0), 1.0);

  // Whole BRDF at L = V = N: D = 1/(π α²), V = 1/4, F = F0: f_spec = F0 / (4 π α²); the diffuse
  // part is (1 − max F0) · base / π.
  const float r = 0.4f;
  const double a2 = std::pow(static_cast<double>(r), 4);
  const glm::vec3 base(0.3f, 0.6f, 0.9f);
  const GltfBrdfParams p = gltfBrdfParams(pbr(r, 0.0f, base, 1.0f, glm::vec3(0.5f, 1.0f, 2.0f), 1.5f));
  const glm::dvec3 N(0, 0, 1);
  const GltfBrdfValue f = gltfBrdf(p, N, N, N);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(f.specular[c], p.f0_dielectric[c] / (4.0 * kPi * a2), 1e-12);
    EXPECT_NEAR(f.diffuse[c], (1.0 - 0.08) * static_cast<double>(base[c]) / kPi, 1e-12);
  }
  // A metal at normal incidence: F = base colour.
  const GltfBrdfParams mp = gltfBrdfParams(pbr(r, 1.0f, base));
  const GltfBrdfValue fm = gltfBrdf(mp, N, N, N);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(fm.specular[c], static_cast<double>(base[c]) / (4.0 * kPi * a2), 1e-12);
  EXPECT_EQ(fm.diffuse, glm::dvec3(0.0));

  // Grazing: L and V mirrored about N at θ → 90°, so H = N and V·H = cos θ → 0: F → F90.
  for (double deg : {89.0, 89.9, 89.999}) {
    const double th = deg * kPi / 180.0;
    const glm::dvec3 L(std::sin(th), 0, std::cos(th)), V(-std::sin(th), 0, std::cos(th));
    const double NL = std::cos(th);
    const double VD = smithVisibility(p.alpha2, NL, NL) * ggxD(p.alpha2, 1.0, 0.0);
    const glm::dvec3 F = gltfBrdf(p, N, L, V).specular / VD;
    const double w = std::pow(1.0 - std::cos(th), 5.0);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(F[c], p.f0_dielectric[c] + (p.f90_dielectric - p.f0_dielectric[c]) * w, 1e-9);
      EXPECT_NEAR(F[c], p.f90_dielectric, 5.0 * std::cos(th));  // F90 − F ≈ 5 cos θ (F90 − F0)
    }
  }
}

// The half-maximum angle of D from the closed form: D(θ)/D(0) = α⁴ / (α² cos²θ + sin²θ)² = ½ ⇔
// tan θ = α √((√2 − 1) / (1 − √2 α²)) (no solution for α² ≥ 1/√2: D never falls to half).
double halfMaxClosedForm(double alpha) {
  const double a2 = alpha * alpha;
  return std::atan(alpha * std::sqrt((std::sqrt(2.0) - 1.0) / (1.0 - std::sqrt(2.0) * a2)));
}

TEST(GltfBrdf, LobeWidth) {
  // Roughness 0.05: D falls to half its peak 0.092° from the normal (bisection on ggxD against the
  // closed form); the highlight is concentrated: > 90 % of the specular albedo lies within 1° of
  // the mirror direction (half vector within 0.5° of N).
  const double alpha = 0.05 * 0.05, a2 = alpha * alpha;
  auto ratio = [&](double th) {
    return ggxD(a2, std::cos(th), std::sin(th) * std::sin(th)) / ggxD(a2, 1.0, 0.0);
  };
  double lo = 0.0, hi = 0.1;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (ratio(mid) > 0.5 ? lo : hi) = mid;
  }
  EXPECT_NEAR(lo, halfMaxClosedForm(alpha), 1e-9 * halfMaxClosedForm(alpha));
  EXPECT_NEAR(lo * 180.0 / kPi, 0.0922, 1e-4);
  // Roughness 0.5 (α = 0.25): the same check where the lobe is wide.
  const double a2b = std::pow(0.25, 2);
  const double thb = halfMaxClosedForm(0.25);
  EXPECT_NEAR(ggxD(a2b, std::cos(thb), std::sin(thb) * std::sin(thb)) / ggxD(a2b, 1.0, 0.0), 0.5, 1e-12);
  // Roughness 1 (α = 1): D is 1/π for every half vector: no lobe at all.
  for (double th : {0.0, 0.3, 0.9, 1.5})
    EXPECT_NEAR(ggxD(1.0, std::cos(th), std::sin(th) * std::sin(th)), 1.0 / kPi, 1e-15);

  // The fraction of the specular albedo (V = N) whose half vector is within `deg` of N, from the
  // albedo quadrature restricted to those H.
  auto fraction = [](float roughness, double deg) {
    const GltfBrdfParams p = gltfBrdfParams(pbr(roughness, 1.0f));
    const glm::dvec3 N(0, 0, 1);
    const double a = std::sqrt(p.alpha2);
    const int n = 400;
    double in = 0.0, all = 0.0;
    for (int i = 0; i < n; ++i) {
      const double u = (i + 0.5) / n;
      const double th = std::atan(a * std::sqrt(u / (1.0 - u)));
      for (int j = 0; j < n; ++j) {
        const glm::dvec3 H = dirFromAngles(th, 2.0 * kPi * (j + 0.5) / n);
        const glm::dvec3 L = 2.0 * H.z * H - N;
        if (L.z <= 0.0) continue;
        const double D = ggxD(p.alpha2, H.z, 1.0 - H.z * H.z);
        const double v = gltfBrdf(p, N, L, N).specular.x * L.z * 4.0 * H.z / (D * H.z);
        all += v;
        if (th <= deg * kPi / 180.0) in += v;
      }
    }
    return in / all;
  };
  EXPECT_GT(fraction(0.05f, 0.5), 0.9);
  EXPECT_LT(fraction(1.0f, 0.5), 1e-3);
  EXPECT_LT(fraction(1.0f, 10.0), 0.15);
  EXPECT_GT(fraction(0.05f, 10.0), 0.999);
}

TEST(GltfBrdf, FastFormAgreesWithExact) {
  // Random unit float vectors on N's side; the fast form against the exact one evaluated on the same
  // float vectors. Tolerance (docs/MODEL.md §15): |fast − exact| ≤ (2e-5 + 5e-7/α) · exact
  // + 1e-7 · peak, the peak 1/(4πα²) being the scale of the specular value at the mirror direction.
  // 5e-7/α covers D's sensitivity to H's float rounding (d ln D/dθ_H ≤ 2/α, times ~1.2e-7) twice.
  std::mt19937 rng(11);
  std::normal_distribution<float> g(0.0f, 1.0f);
  auto randomUnit = [&](glm::vec3 N) {
    for (;;) {
      glm::vec3 v(g(rng), g(rng), g(rng));
      const float l = glm::length(v);
      if (l < 1e-3f) continue;
      v /= l;
      if (glm::dot(v, N) < 0.0f) v = -v;
      return v;
    }
  };
  // Where L + V nearly cancels (L and V mirrored at grazing angles), H = (L + V)/|L + V| carries the
  // float inputs' rounding divided by |L + V|: the tolerance grows as 1/|L + V| there, as it would
  // for any float evaluation of these vectors.
  double worst[3] = {0.0, 0.0, 0.0};  // relative error for |L + V| ≥ 1, in [0.1, 1), below 0.1
  for (float r : {0.05f, 0.1f, 0.3f, 0.7f, 1.0f})
    for (float metallic : {0.0f, 0.5f, 1.0f}) {
      const GltfBrdfParams p =
          gltfBrdfParams(pbr(r, metallic, glm::vec3(0.9f, 0.5f, 0.2f), 0.8f, glm::vec3(1.2f, 1.0f, 0.7f)));
      const GltfFast fast = makeGltfFast(p);
      const double peak = 1.0 / (4.0 * kPi * p.alpha2), alpha = std::sqrt(p.alpha2);
      for (int i = 0; i < 20000; ++i) {
        const glm::vec3 N = randomUnit(glm::vec3(0, 0, 1)), L = randomUnit(N);
        // Half the views near the mirror direction, where the lobe is steep.
        glm::vec3 V = randomUnit(N);
        if (i & 1) {
          const glm::vec3 R = 2.0f * glm::dot(N, L) * N - L;
          V = glm::normalize(R + 3.0f * r * r * (randomUnit(N) - N));
          if (glm::dot(N, V) <= 0.0f) continue;
        }
        const double lv = glm::length(glm::dvec3(L) + glm::dvec3(V));
        const GltfBrdfValue e = gltfBrdf(p, glm::dvec3(N), glm::dvec3(L), glm::dvec3(V));
        const GltfFastValue f = gltfBrdfFast(fast, N, L, V);
        for (int c = 0; c < 3; ++c) {
          const double et = e.total()[c],
                       ft = static_cast<double>(f.diffuse[c]) + static_cast<double>(f.specular[c]);
          const double err = std::abs(ft - et);
          EXPECT_LE(err, (2e-5 + 5e-7 / alpha) * std::max(1.0, 1.0 / lv) * et + 1e-7 * peak)
              << "roughness " << r << " |L+V| " << lv << " exact " << et << " fast " << ft;
          if (et > 1e-3 * peak) {
            double& w = worst[lv >= 1.0 ? 0 : lv >= 0.1 ? 1 : 2];
            w = std::max(w, err / et);
          }
        }
      }
    }
  std::printf("fast form, worst relative error: %.3g (|L+V| >= 1), %.3g ([0.1, 1)), %.3g (< 0.1)\n", worst[0],
              worst[1], worst[2]);
}

TEST(GltfBrdf, BadInputGivesZero) {
  const GltfBrdfParams p = gltfBrdfParams(pbr(0.5f, 0.0f));
  const glm::dvec3 N(0, 0, 1);
  const double nan = std::nan("");
  EXPECT_EQ(gltfBrdf(p, N, glm::dvec3(nan, 0, 1), N).total(), glm::dvec3(0.0));
  EXPECT_EQ(gltfBrdf(p, N, glm::dvec3(0.0), N).total(), glm::dvec3(0.0));
  EXPECT_EQ(gltfBrdf(p, N, glm::dvec3(0, 0, -1), N).total(), glm::dvec3(0.0));    // lit from behind
  EXPECT_EQ(gltfBrdf(p, N, N, glm::dvec3(1, 0, -0.1)).total(), glm::dvec3(0.0));  // seen from behind
  // Tiny and huge magnitudes are normalised.
  const glm::dvec3 a = gltfBrdf(p, N * 1e-300, glm::dvec3(1, 0, 1) * 1e300, glm::dvec3(0, 1, 2)).total();
  const glm::dvec3 b = gltfBrdf(p, N, glm::dvec3(1, 0, 1), glm::dvec3(0, 1, 2)).total();
  EXPECT_NEAR(a.x, b.x, 1e-14);
  // Non-finite material values take glTF's defaults; out-of-range ones are clamped.
  GltfPbr m = pbr(std::nanf(""), 2.0f, glm::vec3(-1.0f, 0.5f, 3.0f));
  const GltfBrdfParams q = gltfBrdfParams(m);
  EXPECT_EQ(q.alpha2, 1.0);
  EXPECT_EQ(q.metallic, 1.0);
  EXPECT_EQ(q.base, glm::dvec3(0.0, 0.5, 1.0));
}

TEST(GltfBrdf, SrgbEncoding) {
  EXPECT_FLOAT_EQ(srgbEncode(0.0f), 0.0f);
  EXPECT_FLOAT_EQ(srgbEncode(1.0f), 1.0f);
  EXPECT_FLOAT_EQ(srgbEncode(0.002f), 12.92f * 0.002f);
  EXPECT_NEAR(srgbEncode(0.214041f), 0.5f, 1e-5f);  // 0.5 display is 0.214 linear
  for (float x : {0.001f, 0.01f, 0.2f, 0.5f, 0.9f}) EXPECT_NEAR(srgbDecode(srgbEncode(x)), x, 1e-6f);
}

}  // namespace
}  // namespace p3ds
