// scene/from3ds: raw::File → Scene. Expected values worked out by hand in the comments.
#include "scene/from3ds.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <numbers>

using namespace p3ds;

namespace {

raw::Material mat(const std::string& name, raw::Rgb8 d) {
  raw::Material m;
  m.name = name;
  raw::ColorChunk c;
  c.color_24 = d;
  m.diffuse = c;
  m.ambient = c;
  return m;
}

raw::Object meshObj(const std::string& name, raw::Mesh m) {
  raw::Object o;
  o.name = name;
  o.mesh = std::move(m);
  return o;
}

// Two triangles sharing the edge (0,0,0)–(1,0,0): one in z = 0, one in y = 0 (a 90° fold).
raw::Mesh fold(uint32_t mask_a, uint32_t mask_b) {
  raw::Mesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.faces = {{0, 1, 2, 0}, {1, 0, 3, 0}};
  m.smoothing = {mask_a, mask_b};
  return m;
}

void expectSane(const Scene& s) {
  for (const TriMesh& tm : s.meshes) {
    ASSERT_EQ(tm.positions.size(), tm.normals.size());
    for (size_t i = 0; i < tm.positions.size(); ++i) {
      for (int k = 0; k < 3; ++k) {
        EXPECT_TRUE(std::isfinite(tm.positions[i][k]));
        EXPECT_TRUE(std::isfinite(tm.normals[i][k]));
      }
      EXPECT_NEAR(glm::length(tm.normals[i]), 1.0f, 1e-6f);
    }
    for (uint32_t ix : tm.indices) EXPECT_LT(ix, tm.positions.size());
  }
}

TEST(From3ds, EmptyFileDefaults) {
  raw::File f;
  Diagnostics d;
  From3dsResult r = sceneFrom3ds(f, d);
  EXPECT_EQ(r.scene.up_axis, UpAxis::Z);
  EXPECT_FALSE(r.scene.has_camera);
  EXPECT_EQ(r.scene.master_scale, 1.0f);
  EXPECT_TRUE(r.scene.materials.empty());  // the default material only when a face needs it
  EXPECT_TRUE(r.scene.meshes.empty());
}

TEST(From3ds, FoldWithDisjointMasksIsSplitSharedBitIsSmooth) {
  raw::File f;
  {
    f.objects = {meshObj("a", fold(1, 2))};
    Diagnostics d;
    From3dsResult r = sceneFrom3ds(f, d);
    ASSERT_EQ(r.scene.meshes.size(), 1u);
    EXPECT_EQ(r.scene.meshes[0].positions.size(), 6u);  // no shared bit: the edge is hard
    expectSane(r.scene);
  }
  {
    f.objects = {meshObj("b", fold(1, 3))};  // share bit 1
    Diagnostics d;
    From3dsResult r = sceneFrom3ds(f, d);
    const TriMesh& tm = r.scene.meshes[0];
    EXPECT_EQ(tm.positions.size(), 4u);
    // At (0,0,0) both faces have a 90° corner: normal = normalise((0,0,1) + (0,−1,0)).
    // Face 0 normal: (1,0,0)×(0,1,0) = +z; face 1: (−1,0,0)×(−1,0,1) = (0,1,0)·… let us compute:
    // e1 = p0 − p1 = (−1,0,0), e2 = p3 − p1 = (−1,0,1): e1×e2 = (0·1−0·0, 0·(−1)−(−1)·1, 0) = (0,1,0).
    // So the shared normal is (0, 1, 1)/√2 at both points of the edge.
    for (size_t v = 0; v < 4; ++v) {
      if (tm.positions[v].y == 0.0f && tm.positions[v].z == 0.0f) {
        EXPECT_NEAR(tm.normals[v].x, 0.0f, 1e-6f);
        EXPECT_NEAR(tm.normals[v].y, 1.0f / std::sqrt(2.0f), 1e-6f);
        EXPECT_NEAR(tm.normals[v].z, 1.0f / std::sqrt(2.0f), 1e-6f);
      }
    }
  }
  {
    f.objects = {meshObj("c", fold(0, 0))};  // faceted
    Diagnostics d;
    EXPECT_EQ(sceneFrom3ds(f, d).scene.meshes[0].positions.size(), 6u);
  }
}

TEST(From3ds, FlatShadedMaterialIgnoresSmoothing) {
  raw::File f;
  raw::Material m = mat("flat", {100, 100, 100});
  m.shading = 1;  // MAT_SHADING flat → Material::faceted
  f.materials = {m};
  raw::Mesh msh = fold(1, 1);
  msh.groups = {{"flat", {0, 1}}};
  f.objects = {meshObj("a", msh)};
  Diagnostics d;
  From3dsResult r = sceneFrom3ds(f, d);
  ASSERT_TRUE(r.scene.materials[0].faceted);
  EXPECT_EQ(r.scene.meshes[0].positions.size(), 6u);
}

TEST(From3ds, DuplicateNamesFirstWinsAllKeptCaseFallback) {
  raw::File f;
  f.materials = {mat("M", {255, 0, 0}), mat("M", {0, 255, 0}), mat("RED", {10, 0, 0})};
  raw::Mesh a = fold(0, 0);
  a.groups = {{"M", {0}}, {"red", {1}}};
  f.objects = {meshObj("a", a)};
  Diagnostics d;
  From3dsResult r = sceneFrom3ds(f, d);
  ASSERT_EQ(r.scene.materials.size(), 3u);  // both "M" kept, no default needed
  EXPECT_EQ(r.material_source, (std::vector<int>{0, 1, 2}));
  const auto& prims = r.scene.meshes[0].primitives;
  ASSERT_EQ(prims.size(), 2u);
  EXPECT_EQ(prims[0].material, 0);  // first "M"
  EXPECT_EQ(prims[1].material, 2);  // "red" → "RED"
  EXPECT_GE(d.count(Severity::Warning), 2u);
}

TEST(From3ds, UnknownMaterialAndUngroupedFacesGetTheDefault) {
  raw::File f;
  f.materials = {mat("A", {1, 2, 3})};
  raw::Mesh a = fold(0, 0);
  a.groups = {{"nope", {0}}};  // face 1 in no group
  f.objects = {meshObj("a", a)};
  Diagnostics d;
  From3dsResult r = sceneFrom3ds(f, d);
  ASSERT_EQ(r.scene.materials.size(), 2u);
  EXPECT_EQ(r.scene.materials[1].name, kDefaultMaterialName);
  EXPECT_EQ(r.material_source[1], -1);
  ASSERT_EQ(r.scene.meshes[0].primitives.size(), 1u);
  EXPECT_EQ(r.scene.meshes[0].primitives[0].material, 1);
  EXPECT_EQ(r.scene.meshes[0].primitives[0].index_count, 6u);
  EXPECT_EQ(r.stats.default_material_faces, 2u);
  // The default is a new 3ds Max Standard material: 0.588 grey diffuse.
  EXPECT_FLOAT_EQ(r.scene.materials[1].diffuse.x, 150.0f / 255.0f);
}

TEST(From3ds, HostileValuesNeverReachTheScene) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  raw::File f;
  raw::Mesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {nan, 0, 0}, {1e30f, 1e30f, 0}};
  m.faces = {{0, 1, 2, 0}, {0, 1, 3, 0}, {0, 0, 2, 0}, {0, 1, 4, 0}};
  m.uvs = {{0, 0}, {1, 0}};  // wrong count: dropped
  m.smoothing = {1, 1, 1, 1};
  f.objects = {meshObj("h", m)};
  f.master_scale = -3.0f;
  Diagnostics d;
  From3dsResult r = sceneFrom3ds(f, d);
  // Dropped: the NaN face, the repeated index, and (0,1,4) — height 1/√2 against a 1.4·10³⁰
  // edge: |e1×e2| = 10³⁰ < 10⁻⁶·max|e|² = 2·10⁵⁴, flatter than float precision can tell.
  EXPECT_EQ(r.stats.faces_degenerate, 3u);
  EXPECT_EQ(r.scene.master_scale, 1.0f);  // invalid → 1, warned
  ASSERT_EQ(r.scene.meshes.size(), 1u);
  EXPECT_TRUE(r.scene.meshes[0].uvs.empty());
  EXPECT_EQ(r.scene.meshes[0].indices.size(), 3u);
  expectSane(r.scene);
}

TEST(From3ds, MeshMatrixIsRecordedNotApplied) {
  raw::File f;
  raw::Mesh m = fold(0, 0);
  m.matrix = std::array<float, 12>{0, 1, 0, -1, 0, 0, 0, 0, 1, 5, 6, 7};
  f.objects = {meshObj("m", m)};
  Diagnostics d;
  From3dsResult r = sceneFrom3ds(f, d);
  const TriMesh& tm = r.scene.meshes[0];
  ASSERT_TRUE(tm.matrix.has_value());
  EXPECT_EQ((*tm.matrix)[9], 5.0f);
  for (const glm::vec3& p : tm.positions)
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(p[k] == 0.0f || p[k] == 1.0f);  // as in POINT_ARRAY
}

TEST(From3ds, LightsAndCamera) {
  raw::File f;
  raw::Object l;
  l.name = "key";
  l.light = raw::Light{};
  l.light->position = {1, 2, 3};
  raw::ColorChunk c;
  c.color_f = raw::RgbF{1.0f, 0.5f, 0.0f};
  l.light->color = c;
  l.light->multiplier = 2.0f;
  raw::Object off = l;
  off.name = "off";
  off.light->off = true;
  raw::Object cam;
  cam.name = "cam";
  cam.camera = raw::Camera{};
  cam.camera->position = {0, -10, 0};
  cam.camera->target = {0, 0, 0};
  cam.camera->lens_mm = 50.0f;
  f.objects = {l, off, cam};
  raw::ColorChunk amb;
  amb.color_f = raw::RgbF{0.1f, 0.2f, 0.3f};
  f.ambient_light = amb;
  Diagnostics d;
  From3dsResult r = sceneFrom3ds(f, d);
  ASSERT_EQ(r.scene.lights.size(), 1u);
  EXPECT_EQ(r.scene.lights[0].position, glm::vec3(1, 2, 3));
  EXPECT_EQ(r.scene.lights[0].color, glm::vec3(2.0f, 1.0f, 0.0f));
  EXPECT_EQ(r.scene.ambient, glm::vec3(0.1f, 0.2f, 0.3f));
  ASSERT_TRUE(r.scene.has_camera);
  EXPECT_EQ(r.scene.camera.eye, glm::vec3(0, -10, 0));
  // 2·atan(18/50) = 39.5978°; looking along +y with roll 0, up is +z.
  EXPECT_NEAR(r.scene.camera.fov_deg, 2.0 * std::atan(18.0 / 50.0) * 180.0 / std::numbers::pi, 1e-4);
  EXPECT_NEAR(r.scene.camera.up.z, 1.0f, 1e-6f);
  EXPECT_NEAR(r.scene.camera.up.x, 0.0f, 1e-6f);
}

}  // namespace
