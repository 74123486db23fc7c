#include "scene/smoothing_normals.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>

namespace p3ds {
namespace {

using dvec3 = glm::dvec3;

bool finite3(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

uint32_t floatBits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

glm::vec3 toUnitFloat(const dvec3& n) {
  double len = glm::length(n);
  glm::vec3 r(static_cast<float>(n.x / len), static_cast<float>(n.y / len), static_cast<float>(n.z / len));
  // Re-normalise in float so |r| is 1 to float precision (the glTF validator checks unit length).
  float l = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z);
  // + 0.0f turns −0 into +0, so equal normals have equal bits (the vertex key compares bits).
  return r / l + glm::vec3(0.0f);
}

// Angle at corner p0 of triangle (p0, p1, p2), in [0, π].
double cornerAngle(const dvec3& p0, const dvec3& p1, const dvec3& p2) {
  dvec3 a = p1 - p0, b = p2 - p0;
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

}  // namespace

SmoothNormals smoothingGroupNormals(std::span<const glm::vec3> points, std::span<const TriangleIndices> tris,
                                    std::span<const uint32_t> masks) {
  SmoothNormals out;
  const size_t nf = tris.size(), np = points.size();
  out.corners.assign(nf, {SmoothNormals::kDropped, SmoothNormals::kDropped, SmoothNormals::kDropped});

  // Face normals (double), degenerate test.
  std::vector<dvec3> fn(nf);
  std::vector<uint8_t> alive(nf, 0);
  size_t live = 0;
  for (size_t f = 0; f < nf; ++f) {
    const TriangleIndices& F = tris[f];
    if (F[0] >= np || F[1] >= np || F[2] >= np || F[0] == F[1] || F[1] == F[2] || F[0] == F[2]) {
      ++out.degenerate;
      continue;
    }
    const glm::vec3 &A = points[F[0]], &B = points[F[1]], &C = points[F[2]];
    if (!finite3(A) || !finite3(B) || !finite3(C)) {
      ++out.degenerate;
      continue;
    }
    dvec3 a(A), b(B), c(C);
    dvec3 e1 = b - a, e2 = c - a, e3 = c - b;
    dvec3 n = glm::cross(e1, e2);
    double len = glm::length(n);
    double maxe2 = std::max({glm::dot(e1, e1), glm::dot(e2, e2), glm::dot(e3, e3)});
    if (!(len > 0.0) || !std::isfinite(len) || len < 1e-6 * maxe2) {
      ++out.degenerate;
      continue;
    }
    fn[f] = n / len;
    alive[f] = 1;
    ++live;
  }
  if (live == 0) return out;
  auto mask_of = [&](size_t f) -> uint32_t { return f < masks.size() ? masks[f] : 0; };

  // Triangles around each point (CSR), only live ones.
  std::vector<uint32_t> start(np + 1, 0);
  for (size_t f = 0; f < nf; ++f)
    if (alive[f])
      for (uint32_t p : tris[f]) ++start[p + 1];
  for (size_t i = 0; i < np; ++i) start[i + 1] += start[i];
  std::vector<uint32_t> around(start[np]);
  {
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (size_t f = 0; f < nf; ++f)
      if (alive[f])
        for (uint32_t p : tris[f]) around[fill[p]++] = static_cast<uint32_t>(f);
  }
  // Angle of triangle g at its corner p, computed where a sum needs it: each corner's angle is
  // used once per distinct smoothing mask at its point (usually exactly once), and corners no
  // smoothed sum reaches need none.
  auto corner_angle = [&](size_t g, uint32_t p) {
    const TriangleIndices& G = tris[g];
    const dvec3 a(points[G[0]]), b(points[G[1]]), c(points[G[2]]);
    return p == G[0] ? cornerAngle(a, b, c) : p == G[1] ? cornerAngle(b, c, a) : cornerAngle(c, a, b);
  };

  // Output vertices of each point, as a chain (head per point, next per vertex): a point has
  // only a few distinct normals, so a linear scan beats hashing and allocates nothing per vertex.
  constexpr uint32_t kNone = UINT32_MAX;
  std::vector<uint32_t> head(np, kNone), next;
  // Smoothed corners: the normal at (point p, triangle f) is the sum over the triangles g around
  // p with mask_g & mask_f ≠ 0 — g = f included, as mask_f & mask_f ≠ 0 — so it depends on
  // (p, mask_f) only, and so does the vertex it maps to. Each (p, mask) is summed once and its
  // vertex remembered (a chain per point, like head/next), so a fan centre of valence k costs k
  // sums, not k². Not remembered: a zero sum, whose fallback is the corner's own face normal.
  struct SmoothHit {
    uint32_t mask, vid, next;
  };
  std::vector<uint32_t> smooth_head(np, kNone);
  std::vector<SmoothHit> smooth_hits;
  // At most one vertex per corner: reserving that (address space; pages are only taken where
  // written) means no reallocation and copy as the arrays grow.
  next.reserve(live * 3);
  out.positions.reserve(live * 3);
  out.normals.reserve(live * 3);
  out.point.reserve(live * 3);
  auto vertex_for = [&](uint32_t p, const glm::vec3& nf32) -> uint32_t {
    const uint32_t bx = floatBits(nf32.x), by = floatBits(nf32.y), bz = floatBits(nf32.z);
    for (uint32_t vid = head[p]; vid != kNone; vid = next[vid]) {
      const glm::vec3& o = out.normals[vid];
      if (floatBits(o.x) == bx && floatBits(o.y) == by && floatBits(o.z) == bz) return vid;
    }
    const uint32_t vid = static_cast<uint32_t>(out.positions.size());
    next.push_back(head[p]);
    head[p] = vid;
    out.positions.push_back(points[p]);
    out.normals.push_back(nf32);
    out.point.push_back(p);
    return vid;
  };
  for (size_t f = 0; f < nf; ++f) {
    if (!alive[f]) continue;
    const uint32_t mask = mask_of(f);
    TriangleIndices& idx = out.corners[f];
    if (mask == 0) {
      const glm::vec3 nf32 = toUnitFloat(fn[f]);
      for (int k = 0; k < 3; ++k) idx[k] = vertex_for(tris[f][k], nf32);
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      const uint32_t p = tris[f][k];
      uint32_t h = smooth_head[p];
      while (h != kNone && smooth_hits[h].mask != mask) h = smooth_hits[h].next;
      if (h != kNone) {
        idx[k] = smooth_hits[h].vid;
        continue;
      }
      dvec3 n(0.0);
      for (uint32_t j = start[p]; j < start[p + 1]; ++j) {
        const uint32_t g = around[j];
        if ((mask_of(g) & mask) != 0) n += corner_angle(g, p) * fn[g];
      }
      const double l = glm::length(n);
      if (!(l > 1e-12) || !std::isfinite(l)) {
        idx[k] = vertex_for(p, toUnitFloat(fn[f]));
        continue;
      }
      idx[k] = vertex_for(p, toUnitFloat(n));
      smooth_hits.push_back({mask, idx[k], smooth_head[p]});
      smooth_head[p] = static_cast<uint32_t>(smooth_hits.size() - 1);
    }
  }
  return out;
}

}  // namespace p3ds
