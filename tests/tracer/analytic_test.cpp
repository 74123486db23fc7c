// The tracer against closed forms. Every expected value is computed here in double from the
// definitions (docs/SCENE.md: camera, sphere; docs/MODEL.md §2: the law), independently of the
// tracer's code.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <numbers>

#include "closed_form.h"
#include "image/image.h"
#include "render_ok.h"
#include "scene/default_view.h"
#include "scene/mesh_shapes.h"
#include "tracer/render.h"

namespace p3ds {
namespace {

using dvec3 = glm::dvec3;

using closed_form::camDir;
using closed_form::hitSphere;

struct Law {  // the material of these tests, evaluated from docs/MODEL.md §2
  dvec3 amb{0.1, 0.3, 0.1}, dif{0.2, 0.55, 0.1}, spe{0.9, 0.9, 0.9};
  double level = 1.0, n = 8.0, soften = 0.0;  // glossiness 0.3 → n = 2^3
  dvec3 sceneAmb{0.15, 0.15, 0.15};
  // Terms for one directional light of colour C arriving from toward-light direction L.
  void eval(dvec3 N, dvec3 V, dvec3 L, dvec3 C, dvec3& A, dvec3& D, dvec3& S) const {
    A = sceneAmb * amb;
    D = dvec3(0);
    S = dvec3(0);
    const double nl = glm::dot(N, L);
    if (nl <= 0) return;
    D = nl * C * dif;
    const dvec3 R = 2.0 * nl * N - L;
    double c = std::max(glm::dot(R, V), 0.0);
    if (c > 0 && soften > 0 && nl < soften) {
      const double r = nl / soften;
      c *= r * (2 - r);
    }
    S = level * std::pow(c, n) * C * spe;
  }
};

Material lawMaterial(const Law& law) {
  Material m;
  m.ambient = glm::vec3(law.amb);
  m.diffuse = glm::vec3(law.dif);
  m.specular = glm::vec3(law.spe);
  m.specular_level = static_cast<float>(law.level);
  m.glossiness = 0.3f;
  m.soften = static_cast<float>(law.soften);
  return m;
}

Scene sphereScene(const Law& law, glm::vec3 light_dir, int size = 65) {
  Scene s;
  s.camera.eye = {0, 0, 5};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 1, 0};
  s.camera.fov_deg = 30;
  s.image.width = s.image.height = size;
  s.image.spp = 1;
  s.image.background = glm::vec3(0.2f);
  s.ambient = glm::vec3(law.sceneAmb);
  s.shadows = true;
  LightDesc l;
  l.type = LightDesc::Type::Directional;
  l.direction = light_dir;
  l.color = glm::vec3(1.0f);
  s.lights.push_back(l);
  s.materials.push_back(lawMaterial(law));
  ObjectDesc o;
  o.type = ObjectDesc::Type::Sphere;
  o.material = 0;
  s.objects.push_back(o);
  return s;
}

TEST(Analytic, SphereHeadOnCentreAndRingMatchClosedForm) {
  Law law;
  Scene s = sphereScene(law, {0, 0, -1});  // light travels from the camera's side
  RenderResult r = renderOk(s, true);
  const int W = s.image.width;
  int checked = 0;
  auto check = [&](int i, int j) {
    const dvec3 d = camDir(s.camera, W, W, i + 0.5, j + 0.5);
    dvec3 P;
    ASSERT_TRUE(hitSphere(dvec3(s.camera.eye), d, dvec3(0), 1.0, P)) << i << "," << j;
    dvec3 A, D, S;
    law.eval(glm::normalize(P), -d, dvec3(0, 0, 1), dvec3(1), A, D, S);
    const dvec3 total = A + D + S;
    const glm::vec3 got = r.image.at(i, j);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(got[c], total[c], 2e-5 * std::max(1.0, total[c])) << "pixel " << i << "," << j;
    const glm::vec3 gs = r.specular.at(i, j);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(gs[c], S[c], 2e-5) << "specular " << i << "," << j;
    ++checked;
  };
  check(32, 32);  // the centre pixel: N = V = L, R·V = 1
  // The centre pixel's closed form by hand: A + D + S with N·L = R·V ≈ 1 (the pixel centre is
  // exactly on the axis for an odd image size): 0.15·amb + dif + 0.9.
  const glm::vec3 c = r.image.at(32, 32);
  EXPECT_NEAR(c.y, 0.15 * 0.3 + 0.55 + 0.9, 1e-5);
  for (int k = 0; k < 16; ++k) {  // a ring of radius 20 px (the sphere's silhouette is ~27 px)
    const double a = 2 * std::numbers::pi * k / 16;
    check(32 + static_cast<int>(std::lround(20 * std::cos(a))),
          32 + static_cast<int>(std::lround(20 * std::sin(a))));
  }
  EXPECT_EQ(checked, 17);
}

TEST(Analytic, NoDiffuseNoSpecularWhereNdotLIsNotPositive) {
  Law law;
  law.soften = 0.1;
  Scene s = sphereScene(law, {-1, 0, 0});  // light travels −x: it arrives from +x
  RenderResult r = renderOk(s, true);
  const int W = s.image.width;
  int dark = 0, lit = 0;
  for (int j = 0; j < W; ++j)
    for (int i = 0; i < W; ++i) {
      const dvec3 d = camDir(s.camera, W, W, i + 0.5, j + 0.5);
      dvec3 P;
      if (!hitSphere(dvec3(s.camera.eye), d, dvec3(0), 1.0, P)) continue;
      const double nl = glm::normalize(P).x;
      if (nl < -1e-3) {
        EXPECT_EQ(r.diffuse.at(i, j), glm::vec3(0.0f)) << i << "," << j;
        EXPECT_EQ(r.specular.at(i, j), glm::vec3(0.0f)) << i << "," << j;
        const glm::vec3 a = r.image.at(i, j);
        EXPECT_NEAR(a.y, 0.15 * 0.3, 1e-6);  // ambient only
        ++dark;
      } else if (nl > 1e-3) {
        EXPECT_GT(r.diffuse.at(i, j).y, 0.0f);
        ++lit;
      }
    }
  EXPECT_GT(dark, 500);
  EXPECT_GT(lit, 500);
}

// Pixel coordinates of a world point (inverse of the camera of docs/SCENE.md).
glm::dvec2 project(const CameraDesc& c, int W, int H, dvec3 P) {
  const dvec3 f = glm::normalize(dvec3(c.target) - dvec3(c.eye));
  const dvec3 r = glm::normalize(glm::cross(f, dvec3(c.up)));
  const dvec3 u = glm::cross(r, f);
  const dvec3 q = P - dvec3(c.eye);
  const double th = std::tan(static_cast<double>(c.fov_deg) * std::numbers::pi / 360.0);
  const double sx = glm::dot(q, r) / glm::dot(q, f), sy = glm::dot(q, u) / glm::dot(q, f);
  return {(sx / (th * W / H) + 1.0) * W / 2.0, (1.0 - sy / th) * H / 2.0};
}

TEST(Analytic, HighlightPeakIsWhereRequalsV) {
  Law law;
  const dvec3 Lw = glm::normalize(dvec3(-1, 1, 1));  // toward the light: upper left front
  Scene s = sphereScene(law, glm::vec3(-Lw), 129);
  s.materials[0].glossiness = 0.8f;  // n = 256: a sharp peak
  RenderResult r = renderOk(s, true);
  int bi = 0, bj = 0;
  float best = -1;
  for (int j = 0; j < 129; ++j)
    for (int i = 0; i < 129; ++i)
      if (r.specular.at(i, j).x > best) {
        best = r.specular.at(i, j).x;
        bi = i;
        bj = j;
      }
  // R = V ⇔ N bisects L and V: iterate P = normalize(L + V(P)) on the unit sphere.
  dvec3 P(0, 0, 1);
  for (int k = 0; k < 100; ++k) P = glm::normalize(Lw + glm::normalize(dvec3(s.camera.eye) - P));
  const glm::dvec2 px = project(s.camera, 129, 129, P);
  EXPECT_NEAR(bi + 0.5, px.x, 1.0);
  EXPECT_NEAR(bj + 0.5, px.y, 1.0);
  EXPECT_GT(best, 0.85f);  // R·V within a pixel of 1: 0.9·c^256 close to 0.9
}

TEST(Analytic, DoublingTheLevelDoublesTheSpecularBeforeTheClamp) {
  Law law;
  Scene s1 = sphereScene(law, glm::vec3(-glm::normalize(glm::vec3(-1, 1, 1))));
  Scene s2 = s1;
  s2.materials[0].specular_level = 2.0f;
  RenderResult r1 = renderOk(s1, true), r2 = renderOk(s2, true);
  int over = 0;
  for (int j = 0; j < 65; ++j)
    for (int i = 0; i < 65; ++i) {
      const glm::vec3 a = r1.specular.at(i, j), b = r2.specular.at(i, j);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(b[c], 2.0f * a[c], 1e-6f * std::max(1.0f, b[c]));
      // The unclamped totals differ by exactly the extra specular.
      const glm::vec3 t1 = r1.image.at(i, j), t2 = r2.image.at(i, j);
      EXPECT_NEAR(t2.x - t1.x, a.x, 1e-5f);
      if (t2.x > 1.0f) ++over;
    }
  EXPECT_GT(over, 0);  // the overloaded highlight really exceeds 1 before the clamp
}

TEST(Analytic, TermImagesAddUpToTheFullImageThroughExr) {
  Law law;
  Scene s = sphereScene(law, glm::vec3(-glm::normalize(glm::vec3(-1, 1, 1))));
  s.image.spp = 4;  // edges have partial coverage
  RenderResult r = renderOk(s, true);
  const auto dir = std::filesystem::temp_directory_path() / ("p3ds_terms_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  ASSERT_EQ(writeExr(dir / "full.exr", r.image), "") << oiioPluginStatus();
  ASSERT_EQ(writeExr(dir / "a.exr", r.ambient), "");
  ASSERT_EQ(writeExr(dir / "d.exr", r.diffuse), "");
  ASSERT_EQ(writeExr(dir / "s.exr", r.specular), "");
  ImageF full, a, d, sp;
  ASSERT_EQ(readExr(dir / "full.exr", full), "");
  ASSERT_EQ(readExr(dir / "a.exr", a), "");
  ASSERT_EQ(readExr(dir / "d.exr", d), "");
  ASSERT_EQ(readExr(dir / "s.exr", sp), "");
  std::filesystem::remove_all(dir);
  for (int j = 0; j < 65; ++j)
    for (int i = 0; i < 65; ++i) {
      const float cov = r.coverage[static_cast<size_t>(j * 65 + i)];
      const glm::vec3 sum = a.at(i, j) + d.at(i, j) + sp.at(i, j) + (1.0f - cov) * glm::vec3(0.2f);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(full.at(i, j)[c], sum[c], 2e-6f) << i << "," << j;
    }
}

// A sphere above a box floor, lit from straight above.
Scene twoObjects(bool shadows) {
  Law law;
  Scene s;
  s.camera.eye = {0, 3, 6};
  s.camera.target = {0, 0, 0};
  s.camera.fov_deg = 40;
  s.image.width = s.image.height = 96;
  s.image.spp = 1;
  s.ambient = glm::vec3(0.15f);
  s.shadows = shadows;
  LightDesc l;
  l.type = LightDesc::Type::Directional;
  l.direction = {0, -1, 0};
  s.lights.push_back(l);
  Material m = lawMaterial(law);
  m.specular_level = 0.0f;
  s.materials.push_back(m);
  ObjectDesc sphere;
  sphere.type = ObjectDesc::Type::Sphere;
  sphere.center = {0, 1.0f, 0};
  sphere.radius = 1.0f;
  sphere.material = 0;
  ObjectDesc box;
  box.type = ObjectDesc::Type::Box;
  box.center = {0, -0.25f, 0};
  box.size = {6, 0.5f, 6};
  box.material = 0;
  s.objects = {sphere, box};
  return s;
}

TEST(Analytic, ShadowsOnAndOffOnTwoObjects) {
  Scene on = twoObjects(true), off = twoObjects(false);
  RenderResult ron = renderOk(on, true), roff = renderOk(off, true);
  // Floor points (y = 0) classified in double: directly under the sphere (x² + z² < 1) they are
  // in its shadow; elsewhere lit with N·L = 1.
  int shadowed = 0, lit = 0;
  for (int j = 0; j < 96; ++j)
    for (int i = 0; i < 96; ++i) {
      const dvec3 d = camDir(on.camera, 96, 96, i + 0.5, j + 0.5);
      dvec3 P;
      if (hitSphere(dvec3(on.camera.eye), d, dvec3(0, 1, 0), 1.0, P)) continue;
      if (d.y >= 0) continue;
      const double t = -static_cast<double>(on.camera.eye.y) / d.y;
      const dvec3 F = dvec3(on.camera.eye) + t * d;
      if (std::abs(F.x) > 2.9 || std::abs(F.z) > 2.9) continue;
      const double rho = std::sqrt(F.x * F.x + F.z * F.z);
      const double ambient = 0.15 * 0.3, full = ambient + 0.55;
      EXPECT_NEAR(roff.image.at(i, j).y, full, 1e-5) << i << "," << j;
      if (rho < 0.97) {
        EXPECT_NEAR(ron.image.at(i, j).y, ambient, 1e-6) << i << "," << j;
        ++shadowed;
      } else if (rho > 1.03) {
        EXPECT_NEAR(ron.image.at(i, j).y, full, 1e-5) << i << "," << j;
        ++lit;
      }
    }
  EXPECT_GT(shadowed, 50);
  EXPECT_GT(lit, 1000);
  EXPECT_GT(ron.stats.shadow_rays, 0u);
  EXPECT_EQ(roff.stats.shadow_rays, 0u);
}

TEST(Analytic, SingleConvexObjectTracesNoShadowRays) {
  Law law;
  Scene s = sphereScene(law, {0, 0, -1});
  RenderResult r = renderOk(s, true);
  EXPECT_EQ(r.stats.shadow_rays, 0u);
}

// A UV sphere as a triangle mesh with smooth (exact) normals, for the mesh tests.
TEST(Analytic, NoShadowAcneOnSpheresRestingOnABox) {
  // An analytic sphere and a mesh sphere resting on a box, light from above-left: on the
  // spheres, every pixel with N·L > 0.2 (well away from the terminator, where a mesh may
  // legitimately shadow itself) must be unshadowed; speckles are counted.
  Scene s = twoObjects(true);
  s.objects[0].center = {-1.1f, 1.0f, 0};
  s.lights[0].direction = glm::normalize(glm::vec3(0.5f, -1.0f, -0.3f));
  s.meshes.push_back(uvSphereMesh({1.1f, 1.0f, 0}, 1.0f, 48, 96));
  ObjectDesc mo;
  mo.type = ObjectDesc::Type::Mesh;
  mo.mesh = 0;
  s.objects.push_back(mo);
  s.image.width = s.image.height = 160;
  Scene off = s;
  off.shadows = false;
  RenderResult ron = renderOk(s, true), roff = renderOk(off, true);
  const dvec3 L = -glm::normalize(dvec3(s.lights[0].direction));
  int speckles = 0, checked = 0;
  for (int j = 0; j < 160; ++j)
    for (int i = 0; i < 160; ++i) {
      const dvec3 d = camDir(s.camera, 160, 160, i + 0.5, j + 0.5);
      for (double cx : {-1.1, 1.1}) {
        dvec3 P;
        if (!hitSphere(dvec3(s.camera.eye), d, dvec3(cx, 1, 0), 1.0, P)) continue;
        const dvec3 N = glm::normalize(P - dvec3(cx, 1, 0));
        if (glm::dot(N, L) < 0.2) continue;
        ++checked;
        if (ron.diffuse.at(i, j).y < roff.diffuse.at(i, j).y - 1e-4f) ++speckles;
      }
    }
  EXPECT_GT(checked, 1500);
  EXPECT_EQ(speckles, 0);
}

TEST(Analytic, FarFromTheOriginRendersLikeAtTheOrigin) {
  Law law;
  Scene s0 = sphereScene(law, glm::vec3(-glm::normalize(glm::vec3(-1, 1, 1))), 96);
  s0.image.spp = 4;
  Scene s1 = s0;
  const glm::vec3 off(1e4f, -1e4f, 1e4f);
  s1.camera.eye += off;
  s1.camera.target += off;
  s1.objects[0].center += off;
  RenderResult r0 = renderOk(s0, true), r1 = renderOk(s1, true);
  // Tolerance: float positions near 1e4 have ulps of 1e-3, i.e. 1e-3 of the radius; the
  // shading of a few edge samples may flip. Metric: max abs difference over interior pixels
  // ≤ 4e-3 (one 8-bit step) and mean ≤ 2e-4.
  double sum = 0, mx = 0;
  int n = 0;
  for (int j = 0; j < 96; ++j)
    for (int i = 0; i < 96; ++i) {
      const float cov0 = r0.coverage[static_cast<size_t>(j * 96 + i)];
      if (cov0 < 1.0f) continue;
      const glm::vec3 a = r0.image.at(i, j), b = r1.image.at(i, j);
      for (int c = 0; c < 3; ++c) {
        const double e = std::abs(static_cast<double>(a[c]) - static_cast<double>(b[c]));
        sum += e;
        mx = std::max(mx, e);
        ++n;
      }
    }
  EXPECT_GT(n, 3000);
  EXPECT_LE(mx, 4e-3);
  EXPECT_LE(sum / n, 2e-4);
}

TEST(Analytic, BoxFaceAndRotatedBox) {
  Law law;
  Scene s = sphereScene(law, {0, 0, -1}, 33);
  s.objects[0].type = ObjectDesc::Type::Box;
  s.objects[0].size = {1.0f, 1.0f, 1.0f};
  s.materials[0].specular_level = 0.0f;
  // Rotated 90° about Y: the face seen from +Z is still a full face; N = (0,0,1) exactly.
  s.objects[0].rotation_deg = {0, 90, 0};
  RenderResult r = renderOk(s, true);
  EXPECT_NEAR(r.image.at(16, 16).y, 0.15 * 0.3 + 0.55, 1e-5);
  // Rotated 45° about Y: the visible faces have N = (±sin45, 0, cos45), N·L = cos 45°.
  s.objects[0].rotation_deg = {0, 45, 0};
  RenderResult r45 = renderOk(s, true);
  EXPECT_NEAR(r45.image.at(13, 16).y, 0.15 * 0.3 + 0.55 * std::sqrt(0.5), 1e-5);
  EXPECT_NEAR(r45.image.at(19, 16).y, 0.15 * 0.3 + 0.55 * std::sqrt(0.5), 1e-5);
  // The box's silhouette: corners at ±√2/2 ≈ 0.707 of the half-size… pixel 2 is background.
  EXPECT_EQ(r45.image.at(2, 16), glm::vec3(0.2f));
}

TEST(Analytic, MeshSphereMatchesTheAnalyticSphere) {
  // Golden comparison where no closed form exists for the faceted silhouette: a 96-segment
  // mesh sphere vs the exact sphere; metric mean abs difference over pixels covered in both ≤ 2e-3.
  Law law;
  Scene a = sphereScene(law, glm::vec3(-glm::normalize(glm::vec3(-1, 1, 1))), 96);
  Scene m = a;
  m.objects.clear();
  m.meshes.push_back(uvSphereMesh({0, 0, 0}, 1.0f, 96, 192));
  ObjectDesc mo;
  mo.type = ObjectDesc::Type::Mesh;
  mo.mesh = 0;
  m.objects.push_back(mo);
  for (auto& p : m.meshes[0].primitives) p.material = 0;
  RenderResult ra = renderOk(a, true), rm = renderOk(m, true);
  double sum = 0;
  int n = 0;
  for (int j = 0; j < 96; ++j)
    for (int i = 0; i < 96; ++i) {
      if (ra.coverage[static_cast<size_t>(j * 96 + i)] < 1.0f ||
          rm.coverage[static_cast<size_t>(j * 96 + i)] < 1.0f)
        continue;
      sum += std::abs(static_cast<double>(ra.image.at(i, j).y) - static_cast<double>(rm.image.at(i, j).y));
      ++n;
    }
  EXPECT_GT(n, 2000);
  EXPECT_LE(sum / n, 2e-3);
}

TEST(Sampling, SameImageForAnyThreadCountAndStratified) {
  Law law;
  Scene s = sphereScene(law, glm::vec3(-glm::normalize(glm::vec3(-1, 1, 1))), 40);
  s.image.spp = 9;
  RenderResult r1 = renderOk(s, false, 1), r2 = renderOk(s, false, 2);
  EXPECT_EQ(r1.image.rgb, r2.image.rgb);
  // A half-covered pixel is a mean of samples: strictly between background and the surface.
  s.image.spp = 5;  // not a square: the Latin-hypercube path
  RenderResult r5 = renderOk(s, true, 2);
  int partial = 0;
  for (float c : r5.coverage)
    if (c > 0.0f && c < 1.0f) ++partial;
  EXPECT_GT(partial, 20);
}

TEST(Swatch, SphereFillsNinetyPercentAndLightsComeFromTheRightPlaces) {
  Material m;
  m.specular_level = 1.0f;
  m.glossiness = 0.5f;
  SwatchOptions o;
  o.size = 200;
  o.spp = 1;
  Scene s = swatchScene(m, o);
  RenderResult r = renderOk(s, true, 2);
  // Silhouette width along the middle row: 90 % of 200 = 180 pixels (± 2).
  int covered = 0;
  for (int i = 0; i < 200; ++i)
    if (r.coverage[static_cast<size_t>(100 * 200 + i)] > 0.5f) ++covered;
  EXPECT_NEAR(covered, 180, 2);
  // Key light upper-left: the upper-left quadrant is brighter in diffuse than the lower-right.
  EXPECT_GT(r.diffuse.at(60, 60).x, r.diffuse.at(140, 140).x);
  // Back light from lower-right-behind: a lit rim at the lower right, where the key light is
  // behind the surface.
  const glm::vec3 rim = r.diffuse.at(100 + 62, 100 + 62);
  EXPECT_GT(rim.x, 0.0f);
  EXPECT_EQ(r.image.at(2, 2), glm::vec3(0.2f));  // grey 0.2 background
  // Without the back light, that rim is dark.
  o.backlight = false;
  RenderResult r2 = renderOk(swatchScene(m, o), true, 2);
  EXPECT_EQ(r2.diffuse.at(100 + 62, 100 + 62), glm::vec3(0.0f));
}

}  // namespace
}  // namespace p3ds
