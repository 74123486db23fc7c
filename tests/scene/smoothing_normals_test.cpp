// smoothingGroupNormals on closed-form cases: a cube faceted, with one group per side, with one
// group for all, and shared points between groups; degenerate triangles; vertex order.
#include "scene/smoothing_normals.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <set>
#include <tuple>

namespace p3ds {
namespace {

// The cube [−1, 1]³: points indexed by bits (x, y, z) = (i & 1, i & 2, i & 4); two triangles
// per side, counter-clockwise seen from outside; side s (0..5: −x, +x, −y, +y, −z, +z) holds
// triangles 2s and 2s + 1.
struct Cube {
  std::vector<glm::vec3> points;
  std::vector<TriangleIndices> tris;
  Cube() {
    for (uint32_t i = 0; i < 8; ++i)
      points.push_back({i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f});
    const uint32_t quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                  {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
    for (const auto& q : quads) {
      tris.push_back({q[0], q[1], q[2]});
      tris.push_back({q[0], q[2], q[3]});
    }
  }
};

glm::vec3 sideNormal(int s) {
  glm::vec3 n(0.0f);
  n[s / 2] = s % 2 ? 1.0f : -1.0f;
  return n;
}

void expectNear(glm::vec3 a, glm::vec3 b) {
  EXPECT_NEAR(a.x, b.x, 1e-6f);
  EXPECT_NEAR(a.y, b.y, 1e-6f);
  EXPECT_NEAR(a.z, b.z, 1e-6f);
}

// Every corner's vertex copies its own point, and every normal is unit length.
void expectConsistent(const Cube& c, const SmoothNormals& sn) {
  ASSERT_EQ(sn.corners.size(), c.tris.size());
  ASSERT_EQ(sn.positions.size(), sn.normals.size());
  ASSERT_EQ(sn.point.size(), sn.normals.size());
  for (size_t f = 0; f < c.tris.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = sn.corners[f][k];
      ASSERT_LT(v, sn.positions.size());
      EXPECT_EQ(sn.point[v], c.tris[f][k]);
      EXPECT_EQ(sn.positions[v], c.points[c.tris[f][k]]);
    }
  for (const glm::vec3& n : sn.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
}

TEST(SmoothingNormals, CubeFacetedHasTheSideNormals) {
  const Cube c;
  const SmoothNormals sn = smoothingGroupNormals(c.points, c.tris, std::vector<uint32_t>(12, 0));
  expectConsistent(c, sn);
  EXPECT_EQ(sn.degenerate, 0u);
  EXPECT_EQ(sn.positions.size(), 24u);  // 4 corners per side, shared by its two triangles
  for (size_t f = 0; f < 12; ++f)
    for (int k = 0; k < 3; ++k) expectNear(sn.normals[sn.corners[f][k]], sideNormal(static_cast<int>(f / 2)));
}

TEST(SmoothingNormals, CubeOneGroupPerSideIsFacetedToo) {
  const Cube c;
  std::vector<uint32_t> masks;
  for (uint32_t s = 0; s < 6; ++s) masks.insert(masks.end(), 2, 1u << s);
  const SmoothNormals sn = smoothingGroupNormals(c.points, c.tris, masks);
  expectConsistent(c, sn);
  EXPECT_EQ(sn.positions.size(), 24u);
  for (size_t f = 0; f < 12; ++f)
    for (int k = 0; k < 3; ++k) expectNear(sn.normals[sn.corners[f][k]], sideNormal(static_cast<int>(f / 2)));
}

// All sides in one group: at each corner three sides meet, each with a total angle of π/2
// (one right angle, or two 45° angles on its diagonal), so the normal is (±1, ±1, ±1)/√3.
TEST(SmoothingNormals, CubeInOneGroupPointsAlongTheDiagonals) {
  const Cube c;
  const SmoothNormals sn = smoothingGroupNormals(c.points, c.tris, std::vector<uint32_t>(12, 0x80000000u));
  expectConsistent(c, sn);
  ASSERT_EQ(sn.positions.size(), 8u);  // one vertex per point
  for (size_t v = 0; v < 8; ++v) expectNear(sn.normals[v], sn.positions[v] / std::sqrt(3.0f));
}

// Two groups that share points: the sides −x (group 1) and −y (group 2) meet along the edge of
// points 0 and 4; those points get one vertex per group, each with its own side's normal.
TEST(SmoothingNormals, SharedPointsSplitBetweenGroups) {
  const Cube c;
  const std::vector<TriangleIndices> two(c.tris.begin(), c.tris.begin() + 2);
  std::vector<TriangleIndices> tris = two;
  tris.push_back(c.tris[4]);
  tris.push_back(c.tris[5]);
  const SmoothNormals sn = smoothingGroupNormals(c.points, tris, std::vector<uint32_t>{1, 1, 2, 2});
  EXPECT_EQ(sn.positions.size(), 8u);  // 4 + 4: points 0 and 4 twice
  std::set<std::tuple<uint32_t, float, float, float>> seen;
  for (size_t f = 0; f < 4; ++f)
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = sn.corners[f][k];
      expectNear(sn.normals[v], sideNormal(f < 2 ? 0 : 2));
      seen.insert({sn.point[v], sn.normals[v].x, sn.normals[v].y, sn.normals[v].z});
    }
  EXPECT_EQ(seen.size(), 8u);
  // A mask sharing a bit with both joins them: 3 = 1 | 2 smooths across the edge.
  const SmoothNormals joined = smoothingGroupNormals(c.points, tris, std::vector<uint32_t>{3, 3, 3, 3});
  EXPECT_EQ(joined.positions.size(), 6u);
  for (size_t v = 0; v < joined.positions.size(); ++v) {
    const uint32_t p = joined.point[v];
    if (p == 0 || p == 4) expectNear(joined.normals[v], glm::normalize(glm::vec3(-1, -1, 0)));
  }
}

TEST(SmoothingNormals, DegenerateTrianglesAreDropped) {
  const std::vector<glm::vec3> points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}, {NAN, 0, 0}};
  const std::vector<TriangleIndices> tris = {{0, 1, 2}, {0, 0, 1}, {0, 1, 3}, {0, 1, 4}, {0, 1, 9}};
  const SmoothNormals sn = smoothingGroupNormals(points, tris, std::vector<uint32_t>(5, 1));
  EXPECT_EQ(sn.degenerate, 4u);  // repeated index, collinear, non-finite point, out of range
  ASSERT_EQ(sn.positions.size(), 3u);
  for (size_t f = 1; f < 5; ++f) EXPECT_EQ(sn.corners[f][0], SmoothNormals::kDropped);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(sn.corners[0][k], static_cast<uint32_t>(k));  // numbered in corner order
    expectNear(sn.normals[sn.corners[0][k]], glm::vec3(0, 0, 1));
  }
}

TEST(SmoothingNormals, MissingMasksAreFaceted) {
  const Cube c;
  const SmoothNormals sn = smoothingGroupNormals(c.points, c.tris, std::vector<uint32_t>{});
  EXPECT_EQ(sn.positions.size(), 24u);
}

}  // namespace
}  // namespace p3ds
