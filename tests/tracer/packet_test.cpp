// The packet path (tracer/packet.h) against closed forms. It is the default path — no term
// images, no texture maps, no shadow rays, opaque materials — so these renders ask for no term
// images, and every test asserts from RenderStats that its samples were shaded there (or, for
// the scenes that must leave it, that none were). Expected values are computed here in double
// from the definitions (docs/SCENE.md: the camera and the sphere; docs/MODEL.md §2: the law),
// independently of the tracer's code, as in analytic_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <string>
#include <vector>

#include "closed_form.h"
#include "render_ok.h"
#include "tracer/render.h"

namespace p3ds {
namespace {

using dvec3 = glm::dvec3;

using closed_form::camDir;
using closed_form::hitSphere;

struct Law {  // docs/MODEL.md §2, per light
  dvec3 amb{0.1, 0.3, 0.1}, dif{0.2, 0.55, 0.1}, spe{0.9, 0.8, 0.7};
  double level = 1.0, g = 0.3, soften = 0.0;
  bool blinn = false;
  dvec3 scene_amb{0.15, 0.15, 0.15};
  double n() const { return (blinn ? 4.0 : 1.0) * std::pow(2.0, 10.0 * g); }
  // Diffuse and specular of one light of colour C from unit toward-light L.
  void light(dvec3 N, dvec3 V, dvec3 L, dvec3 C, dvec3& D, dvec3& S) const {
    const double nl = glm::dot(N, L);
    if (nl <= 0) return;
    D += nl * C;
    double c = blinn ? glm::dot(N, glm::normalize(L + V)) : glm::dot(2.0 * nl * N - L, V);
    if (!(c > 0) || level <= 0) return;
    if (soften > 0 && nl < soften) {
      const double r = nl / soften;
      c *= r * (2 - r);
    }
    S += level * std::pow(c, n()) * C;
  }
  dvec3 total(const dvec3& D, const dvec3& S) const { return scene_amb * amb + D * dif + S * spe; }
};

Material lawMaterial(const Law& law) {
  Material m;
  m.ambient = glm::vec3(law.amb);
  m.diffuse = glm::vec3(law.dif);
  m.specular = glm::vec3(law.spe);
  m.specular_level = static_cast<float>(law.level);
  m.glossiness = static_cast<float>(law.g);
  m.soften = static_cast<float>(law.soften);
  m.shader = law.blinn ? Shader::Blinn : Shader::Phong;
  return m;
}

struct TestLight {
  bool point = false;
  dvec3 v;  // directional: direction of travel; point: position
  dvec3 C{1.0};
};

// A unit sphere at the origin seen from +z, 65² at one sample per pixel (the pixel centre).
Scene sphereScene(const Law& law, const std::vector<TestLight>& lights, bool shadows) {
  Scene s;
  s.camera.eye = {0, 0, 5};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 1, 0};
  s.camera.fov_deg = 30;
  s.image.width = s.image.height = 65;
  s.image.spp = 1;
  s.image.background = glm::vec3(0.2f);
  s.ambient = glm::vec3(law.scene_amb);
  s.shadows = shadows;
  for (const TestLight& tl : lights) {
    LightDesc l;
    l.type = tl.point ? LightDesc::Type::Point : LightDesc::Type::Directional;
    (tl.point ? l.position : l.direction) = glm::vec3(tl.v);
    l.color = glm::vec3(tl.C);
    s.lights.push_back(l);
  }
  s.materials.push_back(lawMaterial(law));
  ObjectDesc o;
  o.type = ObjectDesc::Type::Sphere;
  o.material = 0;
  s.objects.push_back(o);
  return s;
}

// Every sample that hit a surface was shaded by the packet path.
void expectAllPacket(const RenderResult& r) {
  EXPECT_GT(r.stats.shaded_samples, 0u);
  EXPECT_EQ(r.stats.packet_samples, r.stats.shaded_samples);
}

// Checks every pixel whose centre ray hits the sphere clear of its silhouette against the law;
// returns how many pixels were checked, and in lit / dark how many had a highlight / no light.
int checkSphere(const Scene& s, const RenderResult& r, const Law& law, const std::vector<TestLight>& lights,
                int* highlit = nullptr, int* unlit = nullptr) {
  const int W = s.image.width, H = s.image.height;
  int checked = 0;
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      const dvec3 d = camDir(s.camera, W, H, i + 0.5, j + 0.5);
      dvec3 P;
      if (!hitSphere(dvec3(s.camera.eye), d, dvec3(0), 1.0, P, 0.05)) continue;
      const dvec3 N = glm::normalize(P), V = -d;
      dvec3 D(0), S(0);
      bool any_light = false;
      for (const TestLight& tl : lights) {
        const dvec3 L = tl.point ? glm::normalize(tl.v - P) : glm::normalize(-tl.v);
        any_light = any_light || glm::dot(N, L) > 0;
        law.light(N, V, L, tl.C, D, S);
      }
      if (highlit && S.x > 1e-3) ++*highlit;
      if (unlit && !any_light) ++*unlit;
      const dvec3 want = law.total(D, S);
      const glm::vec3 got = r.image.at(i, j);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(got[c], want[c], 2e-5 * std::max(1.0, want[c]))
            << "pixel " << i << "," << j << " channel " << c;
      ++checked;
    }
  return checked;
}

TEST(PacketPath, PhongSphereOneDirectionalLightShadowsOn) {
  // Shadows on, but a single convex object cannot shadow itself: no shadow rays, packet path.
  Law law;
  const std::vector<TestLight> lights = {{false, {1.0, 0.0, -0.4}}};
  const Scene s = sphereScene(law, lights, true);
  const RenderResult r = renderOk(s, false);
  expectAllPacket(r);
  EXPECT_EQ(r.stats.shadow_rays, 0u);
  int highlit = 0, unlit = 0;
  EXPECT_GT(checkSphere(s, r, law, lights, &highlit, &unlit), 1500);
  EXPECT_GT(highlit, 50);
  EXPECT_GT(unlit, 100);  // N·L ≤ 0: ambient only
}

TEST(PacketPath, PhongSphereShadowsOff) {
  Law law;
  const std::vector<TestLight> lights = {{false, {0.3, 0.6, -1.0}}};
  const Scene s = sphereScene(law, lights, false);
  const RenderResult r = renderOk(s, false);
  expectAllPacket(r);
  EXPECT_GT(checkSphere(s, r, law, lights), 1500);
}

TEST(PacketPath, BlinnSphere) {
  Law law;
  law.blinn = true;  // n = 4·2^3 = 32, c = N·H
  const std::vector<TestLight> lights = {{false, {-0.4, -0.5, -1.0}}};
  const Scene s = sphereScene(law, lights, false);
  const RenderResult r = renderOk(s, false);
  expectAllPacket(r);
  int highlit = 0;
  EXPECT_GT(checkSphere(s, r, law, lights, &highlit), 1500);
  EXPECT_GT(highlit, 50);
}

TEST(PacketPath, SoftenAttenuatesTheHighlightWhereNdotLIsBelowIt) {
  // A light from the side: the highlight sits where N·L is small, inside the soften band.
  for (bool blinn : {false, true}) {
    Law law;
    law.soften = 0.6;
    law.g = 0.1;  // a wide lobe, so much of it lies in the band
    law.blinn = blinn;
    const std::vector<TestLight> lights = {{false, {-1.0, 0.0, -0.3}}};
    const Scene s = sphereScene(law, lights, false);
    const RenderResult r = renderOk(s, false);
    expectAllPacket(r);
    // Pixels where soften changes the value by more than the tolerance: the test sees it.
    int softened = 0;
    Law hard = law;
    hard.soften = 0.0;
    for (int j = 0; j < 65; ++j)
      for (int i = 0; i < 65; ++i) {
        const dvec3 d = camDir(s.camera, 65, 65, i + 0.5, j + 0.5);
        dvec3 P;
        if (!hitSphere(dvec3(s.camera.eye), d, dvec3(0), 1.0, P, 0.05)) continue;
        dvec3 D1(0), S1(0), D2(0), S2(0);
        const dvec3 L = glm::normalize(-lights[0].v);
        law.light(glm::normalize(P), -d, L, dvec3(1), D1, S1);
        hard.light(glm::normalize(P), -d, L, dvec3(1), D2, S2);
        if (std::abs(S1.x - S2.x) > 1e-3) ++softened;
      }
    EXPECT_GT(softened, 100) << (blinn ? "blinn" : "phong");
    EXPECT_GT(checkSphere(s, r, law, lights), 1500) << (blinn ? "blinn" : "phong");
  }
}

TEST(PacketPath, LevelAboveOneScalesTheHighlightUnclamped) {
  Law law;
  law.level = 2.5;
  const std::vector<TestLight> lights = {{false, {0.0, 0.0, -1.0}}};
  const Scene s = sphereScene(law, lights, false);
  const RenderResult r = renderOk(s, false);
  expectAllPacket(r);
  EXPECT_GT(checkSphere(s, r, law, lights), 1500);
  // The centre: N = V = L, c = 1: green = 0.15·0.3 + 0.55 + 2.5·0.8, far above 1 (not clamped).
  EXPECT_NEAR(r.image.at(32, 32).y, 0.15 * 0.3 + 0.55 + 2.5 * 0.8, 2e-5 * 2.6);
}

TEST(PacketPath, PointAndDirectionalLightsTogether) {
  for (bool blinn : {false, true}) {
    Law law;
    law.blinn = blinn;
    const std::vector<TestLight> lights = {{true, {2.0, 2.5, 4.0}, {0.9, 0.8, 0.7}},
                                           {false, {0.5, 0.2, -1.0}, {0.3, 0.4, 0.5}}};
    const Scene s = sphereScene(law, lights, false);
    const RenderResult r = renderOk(s, false);
    expectAllPacket(r);
    EXPECT_GT(checkSphere(s, r, law, lights), 1500) << (blinn ? "blinn" : "phong");
  }
}

// A sphere above a box floor, lit from straight above, with a highlight on both.
Scene twoObjects(const Law& law, bool shadows) {
  Scene s;
  s.camera.eye = {0, 3, 6};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 1, 0};
  s.camera.fov_deg = 40;
  s.image.width = s.image.height = 96;
  s.image.spp = 1;
  s.ambient = glm::vec3(law.scene_amb);
  s.shadows = shadows;
  LightDesc l;
  l.type = LightDesc::Type::Directional;
  l.direction = {0, -1, 0};
  s.lights.push_back(l);
  s.materials.push_back(lawMaterial(law));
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

TEST(PacketPath, BoxFloorAndSphereShadowsOffLitAsUnshadowed) {
  Law law;
  law.g = 0.1;  // a wide highlight reaches the floor's pixels
  const Scene s = twoObjects(law, false);
  const RenderResult r = renderOk(s, false);
  expectAllPacket(r);
  const dvec3 L(0, 1, 0), eye(s.camera.eye);
  int floor = 0, under = 0, sphere = 0;
  for (int j = 0; j < 96; ++j)
    for (int i = 0; i < 96; ++i) {
      const dvec3 d = camDir(s.camera, 96, 96, i + 0.5, j + 0.5);
      dvec3 P, N;
      if (hitSphere(eye, d, dvec3(0, 1, 0), 1.0, P, 0.05)) {
        N = glm::normalize(P - dvec3(0, 1, 0));
        ++sphere;
      } else {
        dvec3 Q;
        if (hitSphere(eye, d, dvec3(0, 1, 0), 1.0, Q, -0.05)) continue;  // near the silhouette
        if (d.y >= 0) continue;
        const double t = -eye.y / d.y;
        P = eye + t * d;
        if (std::abs(P.x) > 2.9 || std::abs(P.z) > 2.9) continue;  // the floor's top face only
        N = dvec3(0, 1, 0);
        ++floor;
        if (P.x * P.x + P.z * P.z < 0.9) ++under;  // would be in the sphere's shadow
      }
      dvec3 D(0), S(0);
      law.light(N, -d, L, dvec3(1), D, S);
      const dvec3 want = law.total(D, S);
      const glm::vec3 got = r.image.at(i, j);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(got[c], want[c], 2e-5 * std::max(1.0, want[c])) << "pixel " << i << "," << j;
    }
  EXPECT_GT(floor, 1500);
  EXPECT_GT(under, 50);
  EXPECT_GT(sphere, 500);
}

TEST(PacketPath, ScenesThatNeedShadowRaysOrTermsLeaveIt) {
  Law law;
  law.level = 0.0;
  // Shadows on and two objects: shadow rays, so every hit is shaded per hit; the floor under
  // the sphere is in its shadow (ambient only).
  const Scene s = twoObjects(law, true);
  const RenderResult r = renderOk(s, false);
  EXPECT_GT(r.stats.shaded_samples, 0u);
  EXPECT_EQ(r.stats.packet_samples, 0u);
  EXPECT_GT(r.stats.shadow_rays, 0u);
  const dvec3 eye(s.camera.eye);
  int shadowed = 0;
  for (int j = 0; j < 96; ++j)
    for (int i = 0; i < 96; ++i) {
      const dvec3 d = camDir(s.camera, 96, 96, i + 0.5, j + 0.5);
      dvec3 Q;
      if (d.y >= 0 || hitSphere(eye, d, dvec3(0, 1, 0), 1.0, Q, -0.05)) continue;
      const dvec3 F = eye + (-eye.y / d.y) * d;
      if (F.x * F.x + F.z * F.z > 0.9) continue;  // floor points under the sphere only
      EXPECT_NEAR(r.image.at(i, j).y, 0.15 * 0.3, 1e-6) << i << "," << j;
      ++shadowed;
    }
  EXPECT_GT(shadowed, 50);
  // Term images asked: per hit, the packet path's image to float rounding (the two paths sum
  // the same terms in a different order).
  Law lit;
  const std::vector<TestLight> lights = {{false, {-0.4, -0.5, -1.0}}};
  const Scene sp = sphereScene(lit, lights, false);
  const RenderResult rt = renderOk(sp, true), rp = renderOk(sp, false);
  EXPECT_EQ(rt.stats.packet_samples, 0u);
  expectAllPacket(rp);
  for (int j = 0; j < 65; ++j)
    for (int i = 0; i < 65; ++i)
      for (int c = 0; c < 3; ++c)
        ASSERT_NEAR(rt.image.at(i, j)[c], rp.image.at(i, j)[c], 1e-6f) << i << "," << j;
}

}  // namespace
}  // namespace p3ds
