// The analytic swatch (pbrfit/swatch_eval.h) against the tracer's render of swatchScene at one
// sample per pixel (the pixel centre), for the Phong law and the glTF BRDF.
#include "pbrfit/swatch_eval.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/diag.h"
#include "core/srgb.h"
#include "scene/default_view.h"
#include "tracer/render.h"

namespace p3ds {
namespace {

Material testMaterial(Shader shader, float glossiness, float level, float soften) {
  Material m;
  m.name = "swatch";
  m.shader = shader;
  m.glossiness = glossiness;
  m.specular_level = level;
  m.soften = soften;
  m.diffuse = m.ambient = glm::vec3(0.7f, 0.3f, 0.2f);
  m.specular = glm::vec3(0.9f, 0.85f, 0.8f);
  return m;
}

// The tracer's swatch of m at 1 sample per pixel; with `linear_lights` the slot's lights and
// ambient as the glTF side sees them (writtenGltfScene: lin(1), lin(0.6), lin(0.1)).
ImageF renderSwatch(const Material& m, int size, bool linear_lights = false) {
  SwatchOptions so;
  so.size = size;
  so.spp = 1;
  RenderOptions ro;
  ro.threads = 1;
  RenderResult rr;
  Diagnostics diag("swatch");
  Scene s = swatchScene(m, so);
  if (linear_lights) {
    for (LightDesc& l : s.lights)
      l.color = glm::vec3(static_cast<float>(srgbDecode(static_cast<double>(l.color.r))));
    s.ambient = glm::vec3(static_cast<float>(srgbDecode(static_cast<double>(s.ambient.r))));
  }
  EXPECT_TRUE(render(s, ro, rr, diag));
  return rr.image;
}

// Largest channel difference over the evaluated pixels, and the pixel count.
double maxDiff(const ImageF& im, int size, const std::vector<SwatchPixel>& px,
               const std::vector<glm::dvec3>& c) {
  double worst = 0.0;
  for (size_t i = 0; i < px.size(); ++i) {
    const size_t k =
        3 * (static_cast<size_t>(px[i].y) * static_cast<size_t>(size) + static_cast<size_t>(px[i].x));
    for (int ch = 0; ch < 3; ++ch)
      worst =
          std::max(worst, std::abs(static_cast<double>(std::min(im.rgb[k + static_cast<size_t>(ch)], 1.0f)) -
                                   std::min(c[i][ch], 1.0)));
  }
  return worst;
}

TEST(SwatchEval, PixelsAreThoseWhollyOnTheSphere) {
  const int size = 40;
  const std::vector<SwatchPixel> px = swatchPixels(size);
  size_t expected = 0;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) expected += swatchPixelOnSphere(size, x, y) ? 1 : 0;
  EXPECT_EQ(px.size(), expected);
  for (const SwatchPixel& p : px) {
    EXPECT_NEAR(std::sqrt(p.N.x * p.N.x + p.N.y * p.N.y + p.N.z * p.N.z), 1.0, 1e-12);
    EXPECT_GT(p.N.z * p.V.z + p.N.x * p.V.x + p.N.y * p.V.y, 0.0);  // the visible side
  }
}

TEST(SwatchEval, PhongEqualsTheTracersSwatch) {
  const int size = 48;
  const std::vector<SwatchPixel> px = swatchPixels(size);
  for (const Material& m :
       {testMaterial(Shader::Phong, 0.3f, 1.0f, 0.1f), testMaterial(Shader::Blinn, 0.8f, 2.0f, 0.0f),
        testMaterial(Shader::Phong, 0.0f, 0.0f, 0.0f)}) {
    const ImageF im = renderSwatch(m, size);
    std::vector<glm::dvec3> c;
    for (const PhongPixel& p : phongSwatch(m, px, slotLighting())) c.push_back(p.display);
    // The tracer's float fast path and float ray: a few 1e-5 at the largest exponents.
    EXPECT_LT(maxDiff(im, size, px, c), 2e-4) << m.glossiness;
  }
}

TEST(SwatchEval, GltfEqualsTheTracersSwatch) {
  const int size = 48;
  const std::vector<SwatchPixel> px = swatchPixels(size);
  GltfPbr g;
  g.base_color = glm::vec3(0.4f, 0.1f, 0.05f);
  g.metallic = 0.0f;
  g.roughness = 0.35f;
  g.specular = 0.8f;
  g.specular_color = glm::vec3(3.0f, 2.5f, 2.0f);  // > 1: KHR_materials_specular allows it
  Material m = testMaterial(Shader::Phong, 0.3f, 1.0f, 0.1f);
  m.gltf = g;
  const ImageF im = renderSwatch(m, size, true);
  EXPECT_LT(maxDiff(im, size, px, gltfSwatch(g, px, slotLighting())), 2e-4);
}

TEST(SwatchEval, KeyLightingIsOneLightAtItsElevation) {
  const SwatchLighting l = keyLighting(45.0);
  ASSERT_EQ(l.lights.size(), 1u);
  const glm::vec3 L = l.lights[0].L;
  EXPECT_NEAR(L.z, std::cos(M_PI / 4.0), 1e-6);
  EXPECT_NEAR(-L.x, L.y, 1e-7);
  EXPECT_NEAR(L.x * L.x + L.y * L.y + L.z * L.z, 1.0, 1e-6);
  EXPECT_EQ(slotLighting().lights.size(), 2u);
}

}  // namespace
}  // namespace p3ds
