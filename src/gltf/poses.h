#pragma once
// The keyframer's nodes as glTF nodes: each scene node's local translation, rotation and scale
// at a frame, in glTF space (gltf/axes.h), and the pose of the camera's lens node.
//
// A .3ds camera node is a position only (its local matrix is T(pos), and its children inherit no
// rotation: docs/MODEL.md §13), while a glTF camera looks down its node's −Z. So the scene's
// camera goes on a child node of its keyframer node, "<name>.camera", turned towards the target
// node with the camera's roll: world rotation R_w = [right, up, −forward], local rotation
// P⁻¹·R_w under a parent whose world 3×3 is P (a rotation: a scaled parent gives a lens node
// that is rotated only).
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "gltf/axes.h"
#include "model/keyframer.h"
#include "scene/scene.h"

namespace p3ds::gltf {

struct Pose {
  glm::dvec3 t{0.0};
  glm::dquat r{1.0, 0.0, 0.0, 0.0};
  glm::dvec3 s{1.0};
};

class ScenePoses {
 public:
  explicit ScenePoses(const Scene& scene);

  // The scene node that carries the camera's lens node (−1: the scene's camera has no node, or
  // the scene has none).
  int cameraNode() const { return camera_node_; }
  // Local poses at `frame`: out[i] for scene node i, then (when cameraNode() ≥ 0) the lens node's.
  // `eye` receives the camera's world position at that frame, in the scene's space (when it has a
  // node).
  void at(double frame, std::vector<Pose>& out, glm::dvec3* eye = nullptr) const;

  // The frames to sample the motion at: the segment's first frame, then every frame from the
  // first to the last key inside the segment (every frame of the segment when a track repeats);
  // only the first frame when nothing moves. When frames × poses would pass `max_poses`, every
  // k-th frame (and the last), k as small as keeps within it; *thinned says so.
  std::vector<int32_t> sampleFrames(size_t max_poses, bool* thinned) const;

 private:
  const Scene& scene_;
  Axes axes_;
  std::vector<NodeMotion> motion_;
  std::vector<int> parent_;
  int camera_node_ = -1, target_node_ = -1;
};

}  // namespace p3ds::gltf
