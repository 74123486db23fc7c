#pragma once
// The keyframer's nodes as glTF nodes: each scene node's local translation, rotation and scale
// at a frame, in glTF space (gltf/axes.h), and the poses of the aimed nodes under them.
//
// A .3ds camera or light node is a position only (its local matrix is T(pos), and its children
// inherit no rotation: docs/MODEL.md §13), while a glTF camera looks down its node's −Z, and so
// does a glTF spot light. So the scene's camera goes on a child node of its keyframer node,
// "<name>.camera", turned towards the target node with the camera's roll, and each spot light
// on a child "<name>.light" turned towards its target node (or its fixed target): world rotation
// R_w = [right, up, −forward], local rotation P⁻¹·R_w under a parent whose world 3×3 is P (a
// rotation: a scaled parent gives an aimed node that is rotated only).
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <utility>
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

// The rotation [right, up, −forward] that turns a glTF camera or spot (looking down −Z, +Y up)
// to look along `forward` with `up` as near its +Y as can be; false when forward is zero or
// parallel to up (or not finite).
bool aimBasis(const glm::dvec3& forward, const glm::dvec3& up, glm::dmat3& out);

// A child node that looks from its scene node towards a target: the camera's lens, or a spot.
struct Aim {
  int node = -1;  // the scene node it hangs under
  // A spot's target: a scene node, or (−1) the fixed point `fixed`, in the scene's space. The
  // camera's eye, target and roll come from scene/instances.h cameraAtFrame instead.
  int target = -1;
  glm::dvec3 fixed{0.0};
  int light = -1;    // the scene light (Scene::lights) it carries; −1: the scene's camera
  std::string name;  // "<name>.camera" or "<name>.light"
};

class ScenePoses {
 public:
  explicit ScenePoses(const Scene& scene);

  // The aimed nodes: the camera's lens first (when the scene's camera has a keyframer node), then
  // one per spot light with a keyframer node.
  const std::vector<Aim>& aims() const { return aims_; }
  // The scene light each light node carries directly (a point light, orientation irrelevant):
  // node index → light index.
  const std::vector<std::pair<int, int>>& pointLights() const { return point_lights_; }
  // Whether scene light i is placed by a keyframer node (else it needs a node of its own).
  bool lightOnNode(size_t i) const { return i < light_placed_.size() && light_placed_[i]; }
  // The poses at a frame: one per scene node, then one per aim.
  size_t poseCount() const { return scene_.nodes.size() + aims_.size(); }
  // Local poses at `frame`: out[i] for scene node i, then out[n + j] for aim j (poseCount() of
  // them). `eye` receives the camera's world position at that frame, in the scene's space (when
  // it has a node).
  void at(double frame, Pose* out, glm::dvec3* eye = nullptr) const;
  void at(double frame, std::vector<Pose>& out, glm::dvec3* eye = nullptr) const {
    out.resize(poseCount());
    at(frame, out.data(), eye);
  }

  // The frames to sample the motion at: the segment's first frame, then every frame from the
  // first to the last key inside the segment (every frame of the segment when a track repeats);
  // only the first frame when nothing moves. When there would be more than `max_frames`, or
  // frames × poseCount() would pass `max_poses`, every k-th frame (and the last), k as small as
  // keeps within both; *thinned says so.
  std::vector<int32_t> sampleFrames(size_t max_poses, size_t max_frames, bool* thinned) const;

 private:
  const Scene& scene_;
  Axes axes_;
  std::vector<NodeMotion> motion_;
  std::vector<int> parent_;
  std::vector<Aim> aims_;
  std::vector<std::pair<int, int>> point_lights_;
  std::vector<bool> light_placed_;
};

}  // namespace p3ds::gltf
