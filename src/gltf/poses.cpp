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

bool aimBasis(const glm::dvec3& forward, const glm::dvec3& up, glm::dmat3& out) {
  const double lf = glm::length(forward);
  if (!(lf > 0.0) || !std::isfinite(lf)) return false;
  const glm::dvec3 f = forward / lf;
  const glm::dvec3 r = glm::cross(f, up);
  const double lr = glm::length(r);
  if (!(lr > 1e-9 * std::max(glm::length(up), 1e-300)) || !std::isfinite(lr)) return false;
  const glm::dvec3 rn = r / lr;
  out = glm::dmat3(rn, glm::cross(rn, f), -f);
  return true;
}

ScenePoses::ScenePoses(const Scene& scene) : scene_(scene), axes_{scene.up_axis == UpAxis::Z} {
  motion_.reserve(scene.nodes.size());
  parent_.reserve(scene.nodes.size());
  // The first node of a kind and name (the names are the objects' names, and a second node of
  // the same name is an instance that cannot carry the object's single camera or light).
  auto find = [&](SceneNode::Kind kind, const std::string& name) {
    for (size_t i = 0; i < scene.nodes.size(); ++i)
      if (scene.nodes[i].kind == kind && scene.nodes[i].name == name) return static_cast<int>(i);
    return -1;
  };
  for (const SceneNode& n : scene.nodes) {
    motion_.emplace_back(n.tracks);
    parent_.push_back(n.parent);
  }
  if (scene.has_camera && !scene.camera.name.empty()) {
    Aim a;
    a.node = find(SceneNode::Kind::Camera, scene.camera.name);
    a.name = scene.camera.name + ".camera";
    if (a.node >= 0) aims_.push_back(a);
  }
  light_placed_.assign(scene.lights.size(), false);
  for (size_t li = 0; li < scene.lights.size(); ++li) {
    const LightDesc& L = scene.lights[li];
    if (L.name.empty() || L.type != LightDesc::Type::Point) continue;
    const int node = find(SceneNode::Kind::Light, L.name);
    if (node < 0) continue;
    light_placed_[li] = true;
    if (!L.spot) {
      point_lights_.emplace_back(node, static_cast<int>(li));
      continue;
    }
    Aim a;
    a.node = node;
    a.target = find(SceneNode::Kind::LightTarget, L.name + ".target");
    a.fixed = glm::dvec3(L.spot->target);
    a.light = static_cast<int>(li);
    a.name = L.name + ".light";
    aims_.push_back(a);
  }
}

std::vector<int32_t> ScenePoses::sampleFrames(size_t max_poses, size_t max_frames, bool* thinned) const {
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
  const uint64_t count = static_cast<uint64_t>(std::max<int64_t>(to - from, 0)) + 1;
  const uint64_t budget =
      std::max<uint64_t>(std::min<uint64_t>(max_poses / std::max<size_t>(poseCount(), 1), max_frames), 2);
  const uint64_t step = count <= budget ? 1 : (count + budget - 2) / (budget - 1);
  *thinned = step > 1;
  for (int64_t f = from; f <= to; f += static_cast<int64_t>(step))
    if (f != lo) frames.push_back(static_cast<int32_t>(f));
  if (frames.back() != to) frames.push_back(static_cast<int32_t>(to));
  return frames;
}

void ScenePoses::at(double frame, Pose* out, glm::dvec3* eye) const {
  const size_t n = scene_.nodes.size();
  std::fill(out, out + poseCount(), Pose{});
  // The local matrices are needed only for the aimed nodes' world orientations.
  const bool aimed = !aims_.empty();
  std::vector<glm::dmat4> local(aimed ? n : 0);
  for (size_t i = 0; i < n; ++i) {
    const Trs trs = motion_[i].at(frame);
    const SceneNode::Kind kind = scene_.nodes[i].kind;
    out[i].t = axes_.point(trs.translation);
    const bool turns = kind == SceneNode::Kind::Mesh || kind == SceneNode::Kind::Group;
    if (turns) {
      out[i].r = axes_.rotation(trs.rotation);
      out[i].s = axes_.scale(trs.scale);
    }
    if (aimed) local[i] = turns ? trs.matrix() : glm::translate(glm::dmat4(1.0), trs.translation);
  }
  if (!aimed) return;
  const std::vector<glm::dmat4> world = worldMatrices(parent_, local);
  // C: the aimed nodes sit under nodes already in glTF space (gltf/axes.h).
  const glm::dquat c =
      axes_.zup ? glm::dquat(std::sqrt(0.5), -std::sqrt(0.5), 0.0, 0.0) : glm::dquat(1, 0, 0, 0);
  for (size_t j = 0; j < aims_.size(); ++j) {
    const Aim& a = aims_[j];
    glm::dvec3 from, to, up;
    if (a.light < 0) {  // the camera, with its roll
      const CameraDesc cam = cameraAtFrame(scene_, world, frame);
      from = glm::dvec3(cam.eye), to = glm::dvec3(cam.target), up = glm::dvec3(cam.up);
      if (eye) *eye = from;
    } else {  // a spot: a round cone, so any up
      from = glm::dvec3(world[static_cast<size_t>(a.node)][3]);
      to = a.target >= 0 ? glm::dvec3(world[static_cast<size_t>(a.target)][3]) : a.fixed;
      up = cameraUp(to - from, 0.0);
    }
    glm::dmat3 rw;
    if (!aimBasis(to - from, up, rw)) continue;  // nowhere to look: the identity
    const glm::dmat3 p = glm::dmat3(world[static_cast<size_t>(a.node)]);
    glm::dquat q;
    glm::dvec3 s;
    if (!rotationScale(glm::inverse(p) * rw, q, s) || s.x < 0.0) q = glm::quat_cast(rw);
    out[n + j].r = glm::normalize(c * q);
  }
}

}  // namespace p3ds::gltf
