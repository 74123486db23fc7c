// The tracer's float fast path (model/shading_fast.h, the default) against the exact double
// law (RenderOptions::exact_shading): the same scene rendered both ways, pixel by pixel. The
// bound is derived, not fitted: the fast path computes the cosine in float (about four
// roundings of 2^-24 ≈ 6e-8 each, so ≈ 2.4e-7 relative), x^n multiplies that by n and the level
// scales it: a pixel may differ by ≈ 2.4e-7·level·n in its highlight (bound: twice that,
// 5e-7·level·n) and by a few float ulps elsewhere (2e-6). Measured worst differences:
// 2.1e-4 for n = 512 at level 2.5 (bound 6.4e-4), 1.7e-6 for n = 8.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scene/default_view.h"
#include "tracer/render.h"

namespace p3ds {
namespace {

struct Variant {
  const char* name;
  Shader shader;
  float level, glossiness, soften;
  KMode k_mode;
  float k;
  float self_illum;
};

Scene twoObjectScene(const Variant& v) {
  Material m;
  m.name = v.name;
  m.shader = v.shader;
  m.ambient = {0.1f, 0.3f, 0.1f};
  m.diffuse = {0.2f, 0.55f, 0.1f};
  m.specular = {0.9f, 0.8f, 0.7f};
  m.specular_level = v.level;
  m.glossiness = v.glossiness;
  m.soften = v.soften;
  m.k_mode = v.k_mode;
  m.k = v.k;
  m.self_illum = v.self_illum;
  Scene s = swatchScene(m);  // the sample slot: key light and back light
  s.image.width = s.image.height = 96;
  s.image.spp = 4;
  s.ambient = glm::vec3(0.2f);
  s.shadows = true;
  ObjectDesc box;  // a box under the sphere: shadows and a second primitive
  box.type = ObjectDesc::Type::Box;
  box.material = 0;
  box.center = {0.0f, -1.4f, 0.0f};
  box.size = {3.0f, 0.5f, 3.0f};
  box.rotation_deg = {0.0f, 30.0f, 0.0f};
  s.objects.push_back(box);
  return s;
}

TEST(FastShading, MatchesTheExactLawPixelByPixel) {
  const Variant variants[] = {
      {"phong_default", Shader::Phong, 1.0f, 0.3f, 0.1f, KMode::Soften, 1.0f, 0.0f},
      {"phong_glossy", Shader::Phong, 2.5f, 0.9f, 0.0f, KMode::Soften, 1.0f, 0.0f},
      {"phong_soft", Shader::Phong, 1.0f, 0.2f, 1.0f, KMode::Soften, 1.0f, 0.0f},
      {"blinn", Shader::Blinn, 1.5f, 0.5f, 0.3f, KMode::Soften, 1.0f, 0.0f},
      {"inside_k", Shader::Phong, 1.0f, 0.4f, 0.0f, KMode::InsideConst, 0.8f, 0.0f},
      {"outside_k", Shader::Phong, 1.0f, 0.4f, 0.0f, KMode::OutsideConst, 0.5f, 0.0f},
      {"self_illum", Shader::Phong, 1.0f, 0.3f, 0.1f, KMode::Soften, 1.0f, 0.4f},
      {"no_highlight", Shader::Phong, 0.0f, 0.3f, 0.1f, KMode::Soften, 1.0f, 0.0f},
  };
  // Shadows on: the per-hit fast path (shadeHit); off: the packet path (shadePacket), which
  // also takes the power from model/shading_fast.h's polynomials.
  for (const bool shadows : {true, false})
    for (const Variant& v : variants) {
      Scene s = twoObjectScene(v);
      s.shadows = shadows;
      RenderOptions fast, exact;
      fast.terms = exact.terms = true;
      exact.exact_shading = true;
      RenderResult a, b;
      Diagnostics da, db;
      fast.terms = exact.terms = shadows;  // term images are made on the per-hit path only
      ASSERT_TRUE(render(s, fast, a, da)) << v.name;
      ASSERT_TRUE(render(s, exact, b, db)) << v.name;
      const double n =
          std::exp2(10.0 * static_cast<double>(v.glossiness)) * (v.shader == Shader::Blinn ? 4.0 : 1.0);
      const double bound = 2e-6 + 5e-7 * static_cast<double>(std::max(1.0f, v.level)) * n;
      double worst = 0.0;
      for (int j = 0; j < s.image.height; ++j)
        for (int i = 0; i < s.image.width; ++i)
          for (int c = 0; c < 3; ++c) {
            worst = std::max(worst, static_cast<double>(std::abs(a.image.at(i, j)[c] - b.image.at(i, j)[c])));
            if (!shadows) continue;
            worst = std::max(worst,
                             static_cast<double>(std::abs(a.specular.at(i, j)[c] - b.specular.at(i, j)[c])));
            worst =
                std::max(worst, static_cast<double>(std::abs(a.diffuse.at(i, j)[c] - b.diffuse.at(i, j)[c])));
          }
      EXPECT_LE(worst, bound) << v.name << (shadows ? " with shadows" : " without shadows") << " (n = " << n
                              << ")";
    }
}

}  // namespace
}  // namespace p3ds
