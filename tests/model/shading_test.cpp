// Hand-worked numbers for the 3ds Max law (docs/MODEL.md §2). Every expected value below is
// derived in the comment beside it, not copied from the program's output.
#include "model/shading.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/diag.h"

namespace p3ds {
namespace {

// A Phong material with white colours and no ambient, for isolating terms.
Material white(float level, float gloss, float soften) {
  Material m;
  m.shader = Shader::Phong;
  m.ambient = glm::vec3(1.0f);
  m.diffuse = glm::vec3(1.0f);
  m.specular = glm::vec3(1.0f);
  m.specular_level = level;
  m.glossiness = gloss;
  m.soften = soften;
  return m;
}

// Direction in the x-z plane at `deg` degrees from +z (N), towards +x.
glm::vec3 dirDeg(double deg) {
  const double r = deg * std::numbers::pi / 180.0;
  return {static_cast<float>(std::sin(r)), 0.0f, static_cast<float>(std::cos(r))};
}

TEST(Exponent, GlossinessPointThreeIsEight) {
  // n = 2^(10·0.3) = 2^3 = 8 (Phong); Blinn 4·8 = 32.
  EXPECT_NEAR(specularExponent(Shader::Phong, 0.3f), 8.0, 1e-5);
  EXPECT_NEAR(specularExponent(Shader::Blinn, 0.3f), 32.0, 1e-4);
  // g = 0 → 1, g = 1 → 1024 (Blinn 4096); g = 0.5 → 32.
  EXPECT_DOUBLE_EQ(specularExponent(Shader::Phong, 0.0f), 1.0);
  EXPECT_DOUBLE_EQ(specularExponent(Shader::Phong, 1.0f), 1024.0);
  EXPECT_DOUBLE_EQ(specularExponent(Shader::Blinn, 1.0f), 4096.0);
  EXPECT_DOUBLE_EQ(specularExponent(Shader::Phong, 0.5f), 32.0);
}

TEST(Soften, HalfThresholdGivesThreeQuarters) {
  // s(r) = r(2 − r): r = 1/2 → 0.5·1.5 = 0.75; s(0) = 0, s(1) = 1.
  EXPECT_DOUBLE_EQ(softenFactor(0.5), 0.75);
  EXPECT_DOUBLE_EQ(softenFactor(0.0), 0.0);
  EXPECT_DOUBLE_EQ(softenFactor(1.0), 1.0);
}

TEST(Soften, AppliedInsideThePowerBelowThreshold) {
  // soften 0.6, N·L = 0.3 = soften/2 → s = 0.75. Put V on R so R·V = 1, g = 0 (n = 1):
  // lobe = (1·0.75)^1 = 0.75. With g = 0.1 (n = 2): 0.75² = 0.5625 (inside the power).
  const glm::vec3 N(0, 0, 1);
  const double theta = std::acos(0.3) * 180.0 / std::numbers::pi;  // N·L = 0.3
  const glm::vec3 L = dirDeg(theta);
  const glm::vec3 R(-L.x, -L.y, L.z);  // mirror of L about N
  for (auto [g, expect] : {std::pair{0.0f, 0.75}, std::pair{0.1f, 0.5625}}) {
    const PreparedMaterial pm = prepare(white(1.0f, g, 0.6f));
    LightAccum acc;
    const double lobe = accumulateLight(pm, makeShadingPoint(N, R), L, glm::vec3(1.0f), acc);
    EXPECT_NEAR(lobe, expect, 1e-6) << "g = " << g;
  }
  // Above the threshold (N·L = 0.8 > 0.6): untouched, lobe = 1.
  const glm::vec3 L2 = dirDeg(std::acos(0.8) * 180.0 / std::numbers::pi);
  LightAccum acc;
  EXPECT_NEAR(accumulateLight(prepare(white(1.0f, 0.0f, 0.6f)),
                              makeShadingPoint(N, glm::vec3(-L2.x, 0, L2.z)), L2, glm::vec3(1.0f), acc),
              1.0, 1e-6);
}

TEST(Level, TwoAtMirrorIsTwoThenClampsToOne) {
  // Level 2 (200 %), white colours, V = R: specular = 2·1^n·1·1 = 2 before the clamp, 1 after.
  Material m = white(2.0f, 0.3f, 0.0f);
  const glm::vec3 N(0, 0, 1), L = dirDeg(30), V = dirDeg(-30);
  const LightSample light{L, glm::vec3(1.0f)};
  const ShadeResult r = shade(prepare(m), N, V, std::span(&light, 1), glm::vec3(0.0f), {false, false, true});
  EXPECT_NEAR(r.specular.x, 2.0f, 1e-5f);
  EXPECT_NEAR(r.total.y, 2.0f, 1e-5f);
  EXPECT_FLOAT_EQ(clampOutput(r.total).z, 1.0f);
}

TEST(Phong, LobeAtKnownAngle) {
  // g = 0.3 (n = 8), L at 30°, V at −30°+20° = −10°: R is at −30°, so the angle R–V is 20°:
  // lobe = cos(20°)^8 = 0.93969262^8 = 0.60813... (0.93969262² = 0.88302222, ^4 = 0.77972824,
  // ^8 = 0.60797615).
  const PreparedMaterial pm = prepare(white(1.0f, 0.3f, 0.0f));
  LightAccum acc;
  const double lobe =
      accumulateLight(pm, makeShadingPoint({0, 0, 1}, dirDeg(-10)), dirDeg(30), glm::vec3(1.0f), acc);
  EXPECT_NEAR(lobe, 0.60797615, 2e-7);
  // diffuse accumulator = N·L = cos 30° = 0.8660254
  EXPECT_NEAR(acc.diffuse.x, 0.8660254f, 1e-6f);
}

TEST(Blinn, UsesHalfVectorAndFourTimesExponent) {
  // Blinn, g = 0.3: n = 32. L at 30°, V at −10°: H bisects them at 10°, N·H = cos 10° =
  // 0.98480775; lobe = 0.98480775^32 = exp(32·ln 0.98480775) = exp(32·(−0.01530883)) =
  // exp(−0.48988256) = 0.6126983. The inputs are float vectors (cos/sin rounded to float), so
  // agreement is to float input precision.
  Material m = white(1.0f, 0.3f, 0.0f);
  m.shader = Shader::Blinn;
  LightAccum acc;
  const double lobe =
      accumulateLight(prepare(m), makeShadingPoint({0, 0, 1}, dirDeg(-10)), dirDeg(30), glm::vec3(1.0f), acc);
  EXPECT_NEAR(lobe, 0.6126983, 1e-6);
}

TEST(Skip, LightBehindContributesNothing) {
  // N·L ≤ 0: no diffuse and no specular, even where R·V would be positive.
  const PreparedMaterial pm = prepare(white(5.0f, 0.0f, 0.0f));
  LightAccum acc;
  EXPECT_EQ(accumulateLight(pm, makeShadingPoint({0, 0, 1}, {0, 0, 1}), {1, 0, -0.01f}, glm::vec3(1.0f), acc),
            0.0);
  EXPECT_EQ(accumulateLight(pm, makeShadingPoint({0, 0, 1}, {0, 0, 1}), {1, 0, 0}, glm::vec3(1.0f), acc),
            0.0);
  EXPECT_EQ(acc.diffuse, glm::vec3(0.0f));
  EXPECT_EQ(acc.specular, glm::vec3(0.0f));
}

TEST(SelfIllum, MonoDimsAmbientAndDiffuseAndAddsDiffuseColour) {
  // si = 0.25, diffuse colour (0.4, 0.8, 0.2), ambient colour 0.5 grey, scene ambient 0.2,
  // one light at N·L = 1 with colour 1, level 0:
  //   ambient = 0.75·0.2·0.5 = 0.075; diffuse = 0.75·1·(0.4,0.8,0.2) = (0.3,0.6,0.15);
  //   self = 0.25·(0.4,0.8,0.2) = (0.1,0.2,0.05); total = (0.475, 0.875, 0.275).
  Material m;
  m.diffuse = {0.4f, 0.8f, 0.2f};
  m.ambient = glm::vec3(0.5f);
  m.self_illum = 0.25f;
  const LightSample light{{0, 0, 1}, glm::vec3(1.0f)};
  const ShadeResult r = shade(prepare(m), {0, 0, 1}, {0, 0, 1}, std::span(&light, 1), glm::vec3(0.2f));
  EXPECT_NEAR(r.ambient.x, 0.075f, 1e-6f);
  EXPECT_NEAR(r.diffuse.y, 0.6f, 1e-6f);
  EXPECT_NEAR(r.self_illum.z, 0.05f, 1e-6f);
  EXPECT_NEAR(r.total.x, 0.475f, 1e-6f);
  EXPECT_NEAR(r.total.y, 0.875f, 1e-6f);
  EXPECT_NEAR(r.total.z, 0.275f, 1e-6f);
}

TEST(SelfIllum, ColourModeAddsWithoutDimming) {
  // colour self-illum (0.1, 0.2, 0.3): diffuse 0.5 grey lit at N·L = 1 → 0.5 + colour.
  Material m;
  m.diffuse = glm::vec3(0.5f);
  m.self_illum_color = glm::vec3(0.1f, 0.2f, 0.3f);
  m.self_illum = 0.9f;  // ignored in colour mode
  const LightSample light{{0, 0, 1}, glm::vec3(1.0f)};
  const ShadeResult r = shade(prepare(m), {0, 0, 1}, {0, 0, 1}, std::span(&light, 1), glm::vec3(0.0f));
  EXPECT_NEAR(r.total.x, 0.6f, 1e-6f);
  EXPECT_NEAR(r.total.z, 0.8f, 1e-6f);
}

TEST(Opacity, DoesNotDimTheHighlight) {
  // opacity 0.25, level 1, white, V = R, N·L = cos 30°, no ambient:
  // total = 0.25·(0.8660254·diffuse 1) + 1·1 = 1.21650635.
  Material m = white(1.0f, 0.3f, 0.0f);
  m.opacity = 0.25f;
  const LightSample light{dirDeg(30), glm::vec3(1.0f)};
  const ShadeResult r = shade(prepare(m), {0, 0, 1}, dirDeg(-30), std::span(&light, 1), glm::vec3(0.0f));
  EXPECT_NEAR(r.specular.x, 1.0f, 1e-6f);
  EXPECT_NEAR(r.total.x, 1.21650635f, 1e-6f);
}

TEST(Terms, EachAlone) {
  // ambient 0.5 grey × scene 0.2 = 0.1; diffuse 0.5·cos 60° = 0.25; specular at R = V with
  // level 0.5, specular colour 0.8 → 0.4. Alone and summed.
  Material m;
  m.ambient = glm::vec3(0.5f);
  m.diffuse = glm::vec3(0.5f);
  m.specular = glm::vec3(0.8f);
  m.specular_level = 0.5f;
  m.glossiness = 0.5f;
  const PreparedMaterial pm = prepare(m);
  const LightSample light{dirDeg(60), glm::vec3(1.0f)};
  auto total = [&](TermMask t) {
    return shade(pm, {0, 0, 1}, dirDeg(-60), std::span(&light, 1), glm::vec3(0.2f), t).total.x;
  };
  EXPECT_NEAR(total({true, false, false}), 0.1f, 1e-6f);
  EXPECT_NEAR(total({false, true, false}), 0.25f, 1e-6f);
  EXPECT_NEAR(total({false, false, true}), 0.4f, 1e-6f);
  EXPECT_NEAR(total({}), 0.75f, 1e-6f);
  EXPECT_EQ(total({false, false, false}), 0.0f);
}

TEST(KModes, InsideOutsideAndSoften) {
  // n = 8 (g = 0.3), V = R so c = 1, N·L = 1 (no soften effect), k = 0.5:
  //   InsideConst: (0.5·1)^8 = 1/256 = 0.00390625; OutsideConst: 0.5·1^8 = 0.5; Soften: 1.
  // At an angle R–V of 20° (c = 0.93969262): inside (0.46984631)^8 = 0.0023749; outside
  // 0.5·0.60797615 = 0.30398808. (0.3f is not exact: n = 2^(10·0.3f) = 8·(1 + 8e-7), hence the
  // relative tolerance of 1e-5.)
  Material m = white(1.0f, 0.3f, 0.1f);
  m.k = 0.5f;
  const glm::vec3 N(0, 0, 1), L(0, 0, 1);
  auto lobe = [&](KMode mode, glm::vec3 V, glm::vec3 Lx) {
    m.k_mode = mode;
    LightAccum acc;
    return accumulateLight(prepare(m), makeShadingPoint(N, V), Lx, glm::vec3(1.0f), acc);
  };
  EXPECT_NEAR(lobe(KMode::InsideConst, N, L), 0.00390625, 0.00390625 * 1e-5);
  EXPECT_NEAR(lobe(KMode::OutsideConst, N, L), 0.5, 1e-9);
  EXPECT_NEAR(lobe(KMode::Soften, N, L), 1.0, 1e-9);
  EXPECT_NEAR(lobe(KMode::InsideConst, dirDeg(-10), dirDeg(30)), 0.0023749068, 0.0023749068 * 1e-5);
  EXPECT_NEAR(lobe(KMode::OutsideConst, dirDeg(-10), dirDeg(30)), 0.30398808, 1e-7);
}

TEST(Numerics, UnnormalisedAndExtremeMagnitudes) {
  // N = (0,0,1), L = (3,0,4)/5, V = (0,0,1): R = (−3,0,4)/5, R·V = 0.8, n = 8 (g = 0.3):
  // lobe = 0.8^8 = 0.16777216. Scaled by powers of two, the components stay exact, down to
  // denormals (2^-140·3 needs 2 bits) and up to 2^120; the lobe must not change.
  const PreparedMaterial pm = prepare(white(1.0f, 0.3f, 0.0f));
  for (int e : {-140, -126, -60, 0, 1, 60, 120}) {
    const float s = std::ldexp(1.0f, e);
    LightAccum acc;
    const double lobe = accumulateLight(pm, makeShadingPoint(glm::vec3(0, 0, 1) * s, glm::vec3(0, 0, 1) * s),
                                        glm::vec3(3, 0, 4) * s, glm::vec3(1.0f), acc);
    EXPECT_NEAR(lobe, 0.16777216, 0.16777216 * 1e-5) << "scale 2^" << e;
    EXPECT_NEAR(acc.diffuse.x, 0.8f, 1e-6f);
  }
}

TEST(Numerics, NonFiniteInputIsRejectedNotPropagated) {
  const PreparedMaterial pm = prepare(white(1.0f, 0.3f, 0.1f));
  const float nan = std::nanf(""), inf = INFINITY;
  LightAccum acc;
  accumulateLight(pm, makeShadingPoint({nan, 0, 1}, {0, 0, 1}), {0, 0, 1}, glm::vec3(1.0f), acc);
  accumulateLight(pm, makeShadingPoint({0, 0, 1}, {0, inf, 1}), {0, 0, 1}, glm::vec3(1.0f), acc);
  accumulateLight(pm, makeShadingPoint({0, 0, 1}, {0, 0, 1}), {0, 0, 0}, glm::vec3(1.0f), acc);
  accumulateLight(pm, makeShadingPoint({0, 0, 1}, {0, 0, 1}), {0, 0, 1}, {nan, 1.0f, -1.0f}, acc);
  EXPECT_EQ(acc.rejected, 5u);  // 3 bad vectors + NaN and negative colour channels
  EXPECT_EQ(acc.diffuse.x, 0.0f);
  EXPECT_EQ(acc.diffuse.y, 1.0f);  // the finite channel of the last light still counts
  HitColors hc = baseColors(pm);
  hc.diffuse.x = nan;
  hc.level = inf;
  const ShadeResult r = finish(pm, hc, acc, {nan, 0.1f, 0.1f});
  EXPECT_GE(r.rejected, 3u);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::isfinite(r.total[i]));
  EXPECT_EQ(clampOutput({nan, -1.0f, 7.0f}), glm::vec3(0.0f, 0.0f, 1.0f));
}

TEST(Numerics, SafePow) {
  EXPECT_EQ(safePow(0.0, 8.0), 0.0);
  EXPECT_EQ(safePow(-0.5, 8.0), 0.0);  // never a power of a negative base
  EXPECT_EQ(safePow(std::nan(""), 8.0), 0.0);
  EXPECT_EQ(safePow(1.0, 4096.0), 1.0);
  EXPECT_NEAR(safePow(0.5, 3.0), 0.125, 1e-15);
  EXPECT_EQ(safePow(0.5, 101.0), 0.0);  // 2^-101 < 2^-100: flushed
  EXPECT_NEAR(safePow(0.5, 99.0), std::ldexp(1.0, -99), 1e-40);
}

TEST(Prepare, PathsChosenOnce) {
  Material m = white(0.0f, 0.3f, 0.1f);
  EXPECT_EQ(prepare(m).path, SpecularPath::None);  // level 0
  m.specular_level = 1.0f;
  EXPECT_EQ(prepare(m).path, SpecularPath::PhongSoften);
  m.soften = 0.0f;
  EXPECT_EQ(prepare(m).path, SpecularPath::PhongInside);
  m.shader = Shader::Blinn;
  m.k_mode = KMode::OutsideConst;
  EXPECT_EQ(prepare(m).path, SpecularPath::BlinnOutside);
  m.exponent_override = 0.0f;  // n = 0 from foreign data: no highlight
  EXPECT_EQ(prepare(m).path, SpecularPath::None);
  m.exponent_override = 0.5f;  // n < 1 → 1
  EXPECT_EQ(prepare(m).n, 1.0);
}

TEST(Sanitize, ClampsWithWarnings) {
  Material m;
  m.glossiness = 1.5f;
  m.specular_level = 20.0f;
  m.opacity = std::nanf("");
  m.diffuse = {-0.5f, 0.5f, 2.0f};
  m.exponent_override = -3.0f;
  Diagnostics d;
  const Material s = sanitizeMaterial(m, d, "mat");
  EXPECT_EQ(s.glossiness, 1.0f);
  EXPECT_EQ(s.specular_level, 0.0f);  // the unusable exponent removes the highlight
  EXPECT_EQ(s.opacity, 1.0f);
  EXPECT_EQ(s.diffuse, glm::vec3(0.0f, 0.5f, 1.0f));
  EXPECT_FALSE(s.exponent_override.has_value());
  EXPECT_GE(d.count(Severity::Warning), 6u);
  for (const auto& item : d.items()) EXPECT_EQ(item.where.rfind("mat/", 0), 0u) << item.where;
}

TEST(Reference, AgreesOnHandWorkedCase) {
  Material m = white(1.0f, 0.3f, 0.0f);
  const LightSample light{dirDeg(30), glm::vec3(1.0f)};
  const ReferenceResult ref =
      shadeReference(m, {0, 0, 1}, dirDeg(-10), std::span(&light, 1), glm::vec3(0.0f), {false, false, true});
  EXPECT_NEAR(static_cast<double>(ref.total[0]), 0.60797615, 2e-7);
}

}  // namespace
}  // namespace p3ds
