#pragma once
// A keyframer node's transform and a mesh instance's placement (docs/MODEL.md §13):
//   node world matrix   W = W_parent · T(pos) · R(rot) · S(scl)       (object nodes)
//                       W = W_parent · T(pos)                          (camera, target, light nodes)
//   instance placement  P = W · T(−pivot) · MESH_MATRIX⁻¹
// P maps a mesh's stored points (the .3ds convention: world space at the time of saving) to
// where that instance draws them at the evaluated frame. Missing tracks: position 0, rotation
// identity, scale 1. Canonical types only; double precision.
#include <array>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <vector>

#include "model/tracks.h"

namespace p3ds {

// The tracks that move a node (an object node has all three; camera, target and light nodes
// only a position, their local matrix being T(pos)).
struct NodeTracks {
  VectorTrack position;
  RotationTrack rotation;
  VectorTrack scale;
};

// A node's position, rotation and scale at a frame.
struct Trs {
  glm::dvec3 translation{0.0};
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};
  glm::dvec3 scale{1.0};
  glm::dmat4 matrix() const;  // T · R · S
};

// A node's tracks prepared for evaluation.
class NodeMotion {
 public:
  NodeMotion() = default;
  explicit NodeMotion(const NodeTracks& tracks);
  Trs at(double frame) const;
  const VectorCurve& position() const { return position_; }
  const RotationCurve& rotation() const { return rotation_; }
  const VectorCurve& scale() const { return scale_; }

 private:
  VectorCurve position_, scale_;
  RotationCurve rotation_;
};

// World matrices of a forest: parent[i] is the index of node i's parent, or −1 for a root.
// Every chain of parents must end at a root (the importer breaks loops before); a node's
// world matrix is its parent's times its local matrix.
std::vector<glm::dmat4> worldMatrices(const std::vector<int>& parent, const std::vector<glm::dmat4>& local);

// MESH_MATRIX as stored (four rows of three: the object's X, Y, Z axes and its origin, in
// world space) → the 4×4 object-to-world matrix (column vectors).
glm::dmat4 meshMatrixFrom3ds(const std::array<float, 12>& m);

// MESH_MATRIX⁻¹, or nothing when the matrix is singular or not finite (|det| below 1e-12 of
// the cube of its largest axis, so the test does not depend on the model's units).
std::optional<glm::dmat4> invertMeshMatrix(const glm::dmat4& mesh_matrix);

// Split of a 3×3 matrix with orthogonal columns into R · S (S = the column lengths, the first one
// negative when the matrix mirrors; R orthonormalised by Gram–Schmidt, so a slightly skewed
// matrix still gives a rotation). Returns false when a column is 0.
bool rotationScale(const glm::dmat3& m, glm::dquat& r, glm::dvec3& s);

// P = node_world · T(−pivot) · mesh_inverse.
glm::dmat4 instancePlacement(const glm::dmat4& node_world, const glm::dvec3& pivot,
                             const glm::dmat4& mesh_inverse);

}  // namespace p3ds
