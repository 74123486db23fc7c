#pragma once
// Vertex normals from smoothing groups: a pure function of points, triangles and one 32-bit
// smoothing mask per triangle (the meaning of SMOOTH_GROUP, docs/FORMAT_3DS.md).
//
//  - A triangle is degenerate (dropped: no vertices) when it repeats an index, names a point
//    out of range, has a non-finite vertex, or |e1×e2| < 1e-6·max|e|² (flatter than float
//    precision can tell).
//  - A triangle with mask 0 uses its face normal at its three corners (faceted).
//  - Otherwise the normal of triangle f at corner p is the normalised sum, over the live
//    triangles g using point p with mask_g & mask_f ≠ 0, of angle(g, p) · n_g (corner-angle
//    weighting, independent of how a surface is tessellated: G. Thürmer, C. Wüthrich,
//    "Computing vertex normals from polygonal facets", JGT 3(1), 1998). A zero sum (opposite
//    faces) falls back to the face normal.
//  - Vertices are split so that each output vertex has one (point, normal) pair: corners of
//    one point with bit-identical normals share a vertex. Vertices are numbered in the order
//    the triangles' corners first need them (triangle order, then a, b, c).
//  - Every normal is unit length to float precision, finite, and has no −0 component.
#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace p3ds {

using TriangleIndices = std::array<uint32_t, 3>;

struct SmoothNormals {
  static constexpr uint32_t kDropped = UINT32_MAX;
  std::vector<glm::vec3> positions;      // per output vertex: the point it copies
  std::vector<glm::vec3> normals;        // per output vertex
  std::vector<uint32_t> point;           // per output vertex: index of that point
  std::vector<TriangleIndices> corners;  // per input triangle: its output vertices, or kDropped ×3
  size_t degenerate = 0;                 // triangles dropped
};

// masks: one per triangle (a shorter list leaves the remaining triangles faceted).
SmoothNormals smoothingGroupNormals(std::span<const glm::vec3> points,
                                    std::span<const TriangleIndices> triangles,
                                    std::span<const uint32_t> masks);

}  // namespace p3ds
