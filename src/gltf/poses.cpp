#include "gltf/poses.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include "scene/instances.h"

namespace p3ds::gltf {

ScenePoses::ScenePoses(const Scene& scene) : scene_(scene), axes_{scene.up_axis == UpAxis::Z} {
  motion_.reserve(scene.nodes.size());
  parent_.reserve(scene.nodes.size());
  for (size_t i = 0; i < scene.nodes.size(); ++i) {
    const SceneNode& n = scene.nodes[i];
    motion_.emplace_back(n.tracks);
    parent_.push_back(n.parent);
    if (!scene.has_camera || scene.camera.name.empty()) continue;
    if (n.kind == SceneNode::Kind::Camera && n.name == scene.camera.name && camera_node_ < 0)
      camera_node_ = static_cast<int>(i);
    if (n.kind == SceneNode::Kind::CameraTarget && n.name == scene.camera.name + ".target" &&
        target_node_ < 0)
      target_node_ = static_cast<int>(i);
  }
}

std::vector<int32_t> ScenePoses::sampleFrames(size_t max_poses, bool* thinned) const {
  const int64_t lo = scene_.first_frame, hi = scene_.last_frame;
  *thinned = false;
  int64_t klo = INT64_MAX, khi = INT64_MIN;
  bool moves = false, repeats = false;
  auto span = [&](const auto& track) {
    if (track.keys.size() < 2) return;
    moves = true;
    repeats = repeats || track.mode.repeat;
    for (const auto& k : track.keys) {
      klo = std::min<int64_t>(klo, k.spline.frame);
      khi = std::max<int64_t>(khi, k.spline.frame);
    }
  };
  for (const SceneNode& n : scene_.nodes) {
    span(n.tracks.position);
    span(n.tracks.rotation);
    span(n.tracks.scale);
    span(n.roll);
  }
  std::vector<int32_t> frames{static_cast<int32_t>(lo)};
  if (!moves || hi <= lo) return frames;
  const int64_t from = repeats ? lo : std::max(lo, klo), to = repeats ? hi : std::min(hi, khi);
  if (to <= from && from == lo) return frames;
  const size_t poses = scene_.nodes.size() + (camera_node_ >= 0 ? 1 : 0);
  const uint64_t count = static_cast<uint64_t>(std::max<int64_t>(to - from, 0)) + 1;
  const uint64_t budget = std::max<uint64_t>(max_poses / std::max<size_t>(poses, 1), 2);
  const uint64_t step = count <= budget ? 1 : (count + budget - 2) / (budget - 1);
  *thinned = step > 1;
  for (int64_t f = from; f <= to; f += static_cast<int64_t>(step))
    if (f != lo) frames.push_back(static_cast<int32_t>(f));
  if (frames.back() != to) frames.push_back(static_cast<int32_t>(to));
  return frames;
}

void ScenePoses::at(double frame, std::vector<Pose>& out, glm::dvec3* eye) const {
  const size_t n = scene_.nodes.size();
  out.assign(n + (camera_node_ >= 0 ? 1 : 0), Pose{});
  // The local matrices are needed only for the lens node's world orientation.
  const bool lens = camera_node_ >= 0;
  std::vector<glm::dmat4> local(lens ? n : 0);
  for (size_t i = 0; i < n; ++i) {
    const Trs trs = motion_[i].at(frame);
    const SceneNode::Kind kind = scene_.nodes[i].kind;
    out[i].t = axes_.point(trs.translation);
    const bool turns = kind == SceneNode::Kind::Mesh || kind == SceneNode::Kind::Group;
    if (turns) {
      out[i].r = axes_.rotation(trs.rotation);
      out[i].s = axes_.scale(trs.scale);
    }
    if (lens) local[i] = turns ? trs.matrix() : glm::translate(glm::dmat4(1.0), trs.translation);
  }
  if (camera_node_ < 0) return;
  // The lens node: the camera's world orientation, in the camera node's frame.
  const std::vector<glm::dmat4> world = worldMatrices(parent_, local);
  const CameraDesc cam = cameraAtFrame(scene_, world, frame);
  const glm::dvec3 f = glm::normalize(glm::dvec3(cam.target) - glm::dvec3(cam.eye));
  const glm::dvec3 u = glm::normalize(glm::dvec3(cam.up));
  const glm::dvec3 r = glm::normalize(glm::cross(f, u));
  const glm::dmat3 rw(r, glm::cross(r, f), -f);
  const glm::dmat3 p = glm::dmat3(world[static_cast<size_t>(camera_node_)]);
  glm::dquat q;
  glm::dvec3 s;
  if (!rotationScale(glm::inverse(p) * rw, q, s) || s.x < 0.0) q = glm::quat_cast(rw);
  // C·P⁻¹·R_w: the lens sits under nodes already in glTF space (gltf/axes.h).
  const glm::dquat c =
      axes_.zup ? glm::dquat(std::sqrt(0.5), -std::sqrt(0.5), 0.0, 0.0) : glm::dquat(1, 0, 0, 0);
  out[n].r = glm::normalize(c * q);
  if (eye) *eye = glm::dvec3(cam.eye);
}

}  // namespace p3ds::gltf
