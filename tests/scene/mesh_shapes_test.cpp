// scene/mesh_shapes.h: the benchmark and test meshes have the shape they claim — every vertex
// on the surface, normals unit and radial (sphere) or the face's (box), every triangle facing
// out, and the triangle counts and areas of the closed forms.
#include "scene/mesh_shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace p3ds {
namespace {

glm::dvec3 dv(glm::vec3 v) { return {v.x, v.y, v.z}; }

// Σ area and the count of triangles whose (p1−p0)×(p2−p0) points away from `inside`.
void outward(const TriMesh& m, glm::dvec3 inside, double& area, int& out, int& tris) {
  area = 0.0, out = 0, tris = static_cast<int>(m.indices.size() / 3);
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::dvec3 a = dv(m.positions[m.indices[t]]), b = dv(m.positions[m.indices[t + 1]]),
                     c = dv(m.positions[m.indices[t + 2]]);
    const glm::dvec3 n = glm::cross(b - a, c - a);
    area += 0.5 * glm::length(n);
    if (glm::dot(n, (a + b + c) / 3.0 - inside) > 0.0) ++out;
  }
}

TEST(MeshShapes, UvSphereLiesOnTheSphereAndFacesOut) {
  const glm::vec3 c(1.0f, -2.0f, 0.5f);
  const int rings = 24, segments = 48;
  const TriMesh m = uvSphereMesh(c, 2.0f, rings, segments);
  ASSERT_EQ(m.positions.size(), static_cast<size_t>((rings + 1) * (segments + 1)));
  ASSERT_EQ(m.normals.size(), m.positions.size());
  ASSERT_EQ(m.uvs.size(), m.positions.size());
  for (size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_NEAR(glm::length(dv(m.positions[i]) - dv(c)), 2.0, 1e-5);
    EXPECT_NEAR(glm::length(dv(m.normals[i])), 1.0, 1e-6);
    EXPECT_NEAR(glm::dot(dv(m.normals[i]), (dv(m.positions[i]) - dv(c)) / 2.0), 1.0, 1e-5);
    EXPECT_GE(m.uvs[i].x, 0.0f);
    EXPECT_LE(m.uvs[i].x, 1.0f);
  }
  double area = 0.0;
  int out = 0, tris = 0;
  outward(m, dv(c), area, out, tris);
  EXPECT_EQ(tris, 2 * rings * segments - 2 * segments);  // no triangle at either pole
  EXPECT_EQ(out, tris);
  // Inscribed in the sphere: a little less than 4πr², converging as 1 − O(1/rings²).
  EXPECT_LT(area, 4.0 * std::numbers::pi * 4.0);
  EXPECT_GT(area, 0.99 * 4.0 * std::numbers::pi * 4.0);
  ASSERT_EQ(m.primitives.size(), 1u);
  EXPECT_EQ(m.primitives[0].material, 0);
  EXPECT_EQ(m.primitives[0].index_count, m.indices.size());
}

TEST(MeshShapes, BoxHasSixOutwardFacesOfTheRightArea) {
  const glm::vec3 c(0.0f, -0.25f, 3.0f), size(5.0f, 0.5f, 2.0f);
  const TriMesh m = boxMesh(c, size);
  ASSERT_EQ(m.positions.size(), 24u);
  double area = 0.0;
  int out = 0, tris = 0;
  outward(m, dv(c), area, out, tris);
  EXPECT_EQ(tris, 12);
  EXPECT_EQ(out, 12);
  EXPECT_NEAR(area, 2.0 * (5.0 * 0.5 + 0.5 * 2.0 + 2.0 * 5.0), 1e-5);
  for (size_t i = 0; i < m.positions.size(); ++i) {
    // On the face its normal names: |p − c| along the normal is half the size there.
    const glm::dvec3 n = dv(m.normals[i]), d = dv(m.positions[i]) - dv(c);
    EXPECT_NEAR(glm::length(n), 1.0, 0.0);
    EXPECT_NEAR(glm::dot(n, d), 0.5 * glm::dot(glm::abs(n), dv(size)), 1e-6);
    EXPECT_LE(std::abs(d.x), 2.5 + 1e-6);
    EXPECT_LE(std::abs(d.y), 0.25 + 1e-6);
    EXPECT_LE(std::abs(d.z), 1.0 + 1e-6);
  }
}

}  // namespace
}  // namespace p3ds
