// Per-vertex lighting (Scene::shading = Vertex, tracer/vertex_lighting.h) against values derived
// here by hand or from the independent long-double law (shadeReference).
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "model/shading.h"
#include "render_ok.h"
#include "scene/mesh_shapes.h"
#include "tracer/prepared_scene.h"
#include "tracer/render.h"
#include "tracer/vertex_lighting.h"

namespace p3ds {
namespace {

// One triangle in the plane z = 0 seen head-on from (0, 0, 3), normals as given.
Scene triangleScene(glm::vec3 n0, glm::vec3 n1, glm::vec3 n2) {
  Scene s;
  s.camera.eye = {0, 0, 3};
  s.camera.fov_deg = 60;
  s.image.width = s.image.height = 32;
  s.image.spp = 1;
  s.shadows = false;
  TriMesh m;
  m.positions = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}};
  m.normals = {glm::normalize(n0), glm::normalize(n1), glm::normalize(n2)};
  m.indices = {0, 1, 2};
  m.primitives.push_back({0, 0, 3});
  s.meshes.push_back(m);
  ObjectDesc o;
  o.type = ObjectDesc::Type::Mesh;
  o.mesh = 0;
  s.objects.push_back(o);
  return s;
}

// A flat triangle with identical vertex normals under a directional light: N·L is the same at
// every point, so the ambient and diffuse terms are constant and per-vertex equals per-pixel
// everywhere. (The specular term is left out, level 0: R·V depends on the point through V.)
// By hand: N = (0, 0, 1), L = (0, 0.6, 0.8), N·L = 0.8; colour = 0.5·Ka + 0.8·Kd.
TEST(VertexShading, FlatTriangleEqualsPerPixelEverywhere) {
  Scene s = triangleScene({0, 0, 1}, {0, 0, 1}, {0, 0, 1});
  Material m;
  m.ambient = {0.2f, 0.4f, 0.6f};
  m.diffuse = {0.5f, 0.25f, 0.125f};
  m.specular_level = 0.0f;
  s.materials.push_back(m);
  s.ambient = glm::vec3(0.5f);
  LightDesc l;
  l.type = LightDesc::Type::Directional;
  l.direction = {0.0f, -0.6f, -0.8f};
  s.lights.push_back(l);
  const glm::dvec3 expect = 0.5 * glm::dvec3(m.ambient) + 0.8 * glm::dvec3(m.diffuse);
  const RenderResult px = renderOk(s, true);
  s.shading = Shading::Vertex;
  const RenderResult vx = renderOk(s, true);
  int inside = 0;
  for (int y = 0; y < s.image.height; ++y)
    for (int x = 0; x < s.image.width; ++x) {
      if (vx.coverage[static_cast<size_t>(y * s.image.width + x)] < 1.0f) continue;
      ++inside;
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(vx.image.at(x, y)[c], expect[c], 1e-6) << x << "," << y;
        EXPECT_NEAR(px.image.at(x, y)[c], expect[c], 1e-6) << x << "," << y;
      }
    }
  EXPECT_GT(inside, 100);
}

// At a corner of the triangle (barycentrics (0,0), (1,0), (0,1)) the interpolated sums are that
// vertex's, and finished with the material they equal the law evaluated independently at the
// vertex (shadeReference: long double, R built explicitly) with its normal, V = eye − P and the
// point light. At the centroid they are the mean of the three (linear interpolation).
TEST(VertexShading, CornerValueIsTheLawAtThatVertex) {
  Scene s = triangleScene({0.2f, 0.1f, 1}, {-0.2f, 0.15f, 1}, {0.0f, -0.25f, 1});
  Material m;
  m.ambient = {0.1f, 0.3f, 0.1f};
  m.diffuse = {0.2f, 0.55f, 0.1f};
  m.specular = glm::vec3(0.9f);
  m.specular_level = 1.5f;
  m.glossiness = 0.3f;
  m.soften = 0.1f;
  s.materials.push_back(m);
  s.ambient = glm::vec3(0.15f);
  LightDesc l;
  l.type = LightDesc::Type::Point;
  l.position = {0.3f, -0.2f, 2.5f};  // near the eye: the lobe reaches every corner
  l.color = {1.0f, 0.9f, 0.8f};
  s.lights.push_back(l);
  s.shading = Shading::Vertex;
  tracer::PreparedScene P;
  Diagnostics diag;
  ASSERT_TRUE(tracer::prepareScene(s, RenderOptions{}, P, diag));
  ASSERT_FALSE(P.vertex_light.empty());
  const float corners[3][2] = {{0, 0}, {1, 0}, {0, 1}};
  glm::dvec3 mean(0.0);
  for (int k = 0; k < 3; ++k) {
    const LightAccum acc = tracer::vertexLightAt(P.vertex_light, 0, 0, corners[k][0], corners[k][1], false);
    const ShadeResult r = finish(P.mats[0].pm, baseColors(P.mats[0].pm), acc, s.ambient);
    const glm::vec3 pos = s.meshes[0].positions[static_cast<size_t>(k)];
    const LightSample ls{l.position - pos, l.color};
    const ReferenceResult ref = shadeReference(m, s.meshes[0].normals[static_cast<size_t>(k)],
                                               s.camera.eye - pos, {&ls, 1}, s.ambient);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(r.total[c], static_cast<double>(ref.total[c]), 2e-6) << "corner " << k << " channel " << c;
      EXPECT_NEAR(r.specular[c], static_cast<double>(ref.specular[c]), 2e-6) << "corner " << k;
    }
    EXPECT_GT(r.specular.x, 0.0f) << "corner " << k;  // the highlight reaches every corner
    mean += glm::dvec3(r.total) / 3.0;
  }
  const LightAccum mid = tracer::vertexLightAt(P.vertex_light, 0, 0, 1.0f / 3.0f, 1.0f / 3.0f, false);
  const ShadeResult rm = finish(P.mats[0].pm, baseColors(P.mats[0].pm), mid, s.ambient);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(rm.total[c], mean[c], 1e-6);
}

// Shadows are tested per vertex: a box above vertex 0 only (the light straight down) leaves
// that vertex unlit (diffuse sum 0) and the other two fully lit (N·L = 1, C = 1).
TEST(VertexShading, ShadowIsTestedAtEachVertex) {
  Scene s = triangleScene({0, 0, 1}, {0, 0, 1}, {0, 0, 1});
  s.materials.push_back(Material{});
  s.shadows = true;
  LightDesc l;
  l.type = LightDesc::Type::Directional;
  l.direction = {0, 0, -1};
  s.lights.push_back(l);
  ObjectDesc box;
  box.type = ObjectDesc::Type::Box;
  box.center = {-1.0f, -1.0f, 0.5f};
  box.size = glm::vec3(0.2f);
  box.material = 0;
  s.objects.push_back(box);
  s.shading = Shading::Vertex;
  tracer::PreparedScene P;
  Diagnostics diag;
  ASSERT_TRUE(tracer::prepareScene(s, RenderOptions{}, P, diag));
  ASSERT_TRUE(P.shadows);
  const LightAccum a0 = tracer::vertexLightAt(P.vertex_light, 0, 0, 0, 0, false);
  const LightAccum a1 = tracer::vertexLightAt(P.vertex_light, 0, 0, 1, 0, false);
  const LightAccum a2 = tracer::vertexLightAt(P.vertex_light, 0, 0, 0, 1, false);
  EXPECT_EQ(a0.diffuse, glm::vec3(0.0f));
  EXPECT_NEAR(a1.diffuse.x, 1.0f, 1e-6f);
  EXPECT_NEAR(a2.diffuse.x, 1.0f, 1e-6f);
  const LightAccum mid = tracer::vertexLightAt(P.vertex_light, 0, 0, 0.25f, 0.25f, false);
  EXPECT_NEAR(mid.diffuse.x, 0.5f, 1e-6f);  // (1 − u − v)·0 + u·1 + v·1
}

// Spheres have no vertices: Shading::Vertex renders an analytic sphere exactly as per pixel.
TEST(VertexShading, AnalyticSphereStaysPerPixel) {
  Scene s;
  s.image.width = s.image.height = 24;
  s.image.spp = 4;
  Material m;
  m.specular_level = 1.0f;
  m.glossiness = 0.4f;
  s.materials.push_back(m);
  LightDesc l;
  l.type = LightDesc::Type::Directional;
  l.direction = {1, -1, -1};
  s.lights.push_back(l);
  ObjectDesc o;
  o.material = 0;
  s.objects.push_back(o);
  const RenderResult a = renderOk(s, true);
  s.shading = Shading::Vertex;
  const RenderResult b = renderOk(s, true);
  EXPECT_EQ(a.image.rgb, b.image.rgb);
  EXPECT_EQ(a.specular.rgb, b.specular.rgb);
}

// A two-sided mesh seen from behind takes the sums for −N: a triangle facing away from the
// camera, lit from the camera's side, is lit per vertex as per pixel would light its back.
TEST(VertexShading, BackOfATwoSidedTriangleUsesTheFlippedNormal) {
  Scene s = triangleScene({0, 0, -1}, {0, 0, -1}, {0, 0, -1});
  Material m;
  m.two_sided = true;
  m.specular_level = 0.0f;
  m.diffuse = glm::vec3(0.5f);
  s.materials.push_back(m);
  LightDesc l;
  l.type = LightDesc::Type::Directional;
  l.direction = {0, 0, -1};  // toward −z: lights the +z side, which the camera sees
  s.lights.push_back(l);
  s.shading = Shading::Vertex;
  const RenderResult r = renderOk(s, true);
  const glm::vec3 c = r.image.at(16, 16);
  EXPECT_NEAR(c.x, 0.5f, 1e-6f);  // N·L = 1 on the back, diffuse 0.5, no ambient
}

// A one-sided triangle seen from its front (its winding) whose stored normals point the other
// way: per pixel the tracer turns the normal to the viewer, and per vertex the −N sums give the
// same light. Light from the camera's side: N·L = 1, diffuse 0.5.
TEST(VertexShading, NormalsAgainstTheWindingAreTurnedToTheViewer) {
  Scene s = triangleScene({0, 0, -1}, {0, 0, -1}, {0, 0, -1});
  Material m;
  m.specular_level = 0.0f;
  m.diffuse = glm::vec3(0.5f);
  s.materials.push_back(m);
  LightDesc l;
  l.type = LightDesc::Type::Directional;
  l.direction = {0, 0, -1};
  s.lights.push_back(l);
  const glm::vec3 px = renderOk(s, true).image.at(16, 16);
  s.shading = Shading::Vertex;
  const glm::vec3 vx = renderOk(s, true).image.at(16, 16);
  EXPECT_NEAR(px.x, 0.5f, 1e-6f);
  EXPECT_NEAR(vx.x, 0.5f, 1e-6f);
}

}  // namespace
}  // namespace p3ds
