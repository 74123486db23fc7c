// Node transforms and instance placement (docs/MODEL.md §13). Source: lib3ds 1.3 node.c
// (lib3ds_node_eval: object nodes T·R·S after the parent; camera, target and light nodes a
// translation) and its 3dsplay example (a mesh drawn by node matrix · T(−pivot) · inverse
// MESH_MATRIX); Assimp's 3DS importer places meshes the same way.
#include "model/keyframer.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

namespace p3ds {

glm::dmat4 Trs::matrix() const {
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), translation);
  m = m * glm::dmat4(glm::mat3_cast(rotation));
  return glm::scale(m, scale);
}

NodeMotion::NodeMotion(const NodeTracks& tracks)
    : position_(tracks.position), scale_(tracks.scale), rotation_(tracks.rotation) {}

Trs NodeMotion::at(double frame) const {
  Trs trs;
  trs.translation = position_.at(frame, glm::dvec3(0.0));
  trs.rotation = rotation_.at(frame);
  trs.scale = scale_.at(frame, glm::dvec3(1.0));
  return trs;
}

std::vector<glm::dmat4> worldMatrices(const std::vector<int>& parent, const std::vector<glm::dmat4>& local) {
  const size_t n = local.size();
  std::vector<glm::dmat4> world(n);
  std::vector<char> done(n, 0);
  std::vector<size_t> chain;
  for (size_t i = 0; i < n; ++i) {
    // Walk up to the first node already known (or a root), then come back down.
    chain.clear();
    size_t j = i;
    while (!done[j]) {
      chain.push_back(j);
      const int p = parent[j];
      if (p < 0 || static_cast<size_t>(p) >= n || chain.size() > n) break;
      j = static_cast<size_t>(p);
    }
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      const int p = parent[*it];
      const bool has_parent = p >= 0 && static_cast<size_t>(p) < n && done[static_cast<size_t>(p)];
      world[*it] = has_parent ? world[static_cast<size_t>(p)] * local[*it] : local[*it];
      done[*it] = 1;
    }
  }
  return world;
}

glm::dmat4 meshMatrixFrom3ds(const std::array<float, 12>& m) {
  glm::dmat4 r(1.0);
  for (int c = 0; c < 4; ++c) {
    for (int k = 0; k < 3; ++k) r[c][k] = double(m[size_t(3 * c + k)]);
  }
  return r;
}

std::optional<glm::dmat4> invertMeshMatrix(const glm::dmat4& mesh_matrix) {
  const glm::dmat3 a(mesh_matrix);
  double largest = 0.0;
  for (int c = 0; c < 3; ++c) largest = std::max(largest, glm::length(a[c]));
  const double det = glm::determinant(a);
  if (!std::isfinite(det) || !(largest > 0.0) || !(std::fabs(det) > 1e-12 * largest * largest * largest)) {
    return std::nullopt;
  }
  for (int c = 0; c < 4; ++c) {
    for (int k = 0; k < 4; ++k) {
      if (!std::isfinite(mesh_matrix[c][k])) return std::nullopt;
    }
  }
  return glm::inverse(mesh_matrix);
}

glm::dmat4 instancePlacement(const glm::dmat4& node_world, const glm::dvec3& pivot,
                             const glm::dmat4& mesh_inverse) {
  return node_world * glm::translate(glm::dmat4(1.0), -pivot) * mesh_inverse;
}

bool rotationScale(const glm::dmat3& l, glm::dquat& r, glm::dvec3& s) {
  for (int c = 0; c < 3; ++c) s[c] = glm::length(l[c]);
  if (!(s.x > 0.0 && s.y > 0.0 && s.z > 0.0)) return false;
  if (glm::determinant(l) < 0.0) s.x = -s.x;
  glm::dmat3 rot(l[0] / s.x, l[1] / s.y, l[2] / s.z);
  rot[0] = glm::normalize(rot[0]);
  rot[1] = glm::normalize(rot[1] - glm::dot(rot[1], rot[0]) * rot[0]);
  rot[2] = glm::cross(rot[0], rot[1]);
  r = glm::quat_cast(rot);
  return true;
}

}  // namespace p3ds
