// The nodes: without a keyframer, the camera on its own root node (glTF cameras look down −Z
// with +Y up; the meshes' root nodes come from mesh.cpp); with one, a glTF node per keyframer
// node in its hierarchy, posed at the first frame (gltf/poses.h), each mesh node drawing the
// glTF mesh of its mesh in object space (shared by the instances with the same pivot), the
// camera on the lens node under its keyframer node, point lights on their nodes and spots on
// aimed nodes under theirs (gltf/light.cpp).
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <limits>
#include <map>
#include <numbers>
#include <tuple>

#include "gltf/builder.h"
#include "gltf/poses.h"
#include "scene/instances.h"

namespace p3ds::gltf {

const Builder::PointsBox& Builder::pointsBox() {
  if (!points_box_) {
    PointsBox b{glm::dvec3(std::numeric_limits<double>::infinity()),
                glm::dvec3(-std::numeric_limits<double>::infinity())};
    for (const TriMesh& tm : scene_.meshes)
      for (const glm::vec3& p : tm.positions)
        b.lo = glm::min(b.lo, glm::dvec3(p)), b.hi = glm::max(b.hi, glm::dvec3(p));
    points_box_ = b;
  }
  return *points_box_;
}

int Builder::addCameraObject(double far) {
  tinygltf::Camera cam;
  cam.type = "perspective";
  double fov = static_cast<double>(scene_.camera.fov_deg);
  if (!(fov > 0.0 && fov < 180.0)) fov = 35.0;
  cam.perspective.yfov = fov * std::numbers::pi / 180.0;
  // tinygltf 2.7 always writes zfar (0 = "infinite" is out of range for the validator): twice
  // `far`, the distance from the eye to the farthest vertex; znear = zfar / 10⁴.
  cam.perspective.zfar = far > 0.0 && std::isfinite(far) ? 2.0 * far : 1000.0;
  cam.perspective.znear = cam.perspective.zfar * 1e-4;
  cam.perspective.aspectRatio = static_cast<double>(scene_.image.width) / std::max(1, scene_.image.height);
  model_.cameras.push_back(cam);
  return static_cast<int>(model_.cameras.size() - 1);
}

void Builder::addCamera() {
  if (!scene_.has_camera) return;
  const bool zup = scene_.up_axis == UpAxis::Z;
  const Axes axes{zup};
  auto conv = [&](glm::vec3 p) { return axes.point(glm::dvec3(p)); };
  glm::dvec3 eye = conv(scene_.camera.eye), target = conv(scene_.camera.target), up = conv(scene_.camera.up);
  glm::dmat3 basis;
  if (!aimBasis(target - eye, up, basis)) return;
  const glm::dquat q = glm::normalize(glm::quat_cast(basis));
  tinygltf::Node node;
  node.name = "camera";
  double far = 0.0;
  for (const TriMesh& tm : scene_.meshes)
    for (const glm::vec3& p : tm.positions)
      far = std::max(far, glm::length(glm::dvec3(p) - glm::dvec3(scene_.camera.eye)));
  node.camera = addCameraObject(far);
  node.translation = {eye.x, eye.y, eye.z};
  node.rotation = {q.x, q.y, q.z, q.w};
  model_.nodes.push_back(node);
  root_nodes_.push_back(static_cast<int>(model_.nodes.size() - 1));
}

namespace {

// At most this many node poses (80 bytes each: 20 MB) and frames (36 minutes at 30 fps) are
// sampled for the animation; past either, every k-th frame. A hostile segment then costs little:
// the 6 KB file with a 150-million-frame segment in tests/fuzz/regressions converts in 0.03 s.
constexpr size_t kMaxAnimationPoses = size_t{1} << 18;
constexpr size_t kMaxAnimationFrames = size_t{1} << 16;

// A pose's non-default parts on a glTF node (glTF's defaults: no translation, the identity
// rotation, unit scale).
void setPose(tinygltf::Node& node, const Pose& p) {
  node.translation.clear();
  node.rotation.clear();
  node.scale.clear();
  if (p.t != glm::dvec3(0.0)) node.translation = {p.t.x + 0.0, p.t.y + 0.0, p.t.z + 0.0};
  const glm::dquat q = glm::normalize(p.r);
  if (!(q.x == 0.0 && q.y == 0.0 && q.z == 0.0)) node.rotation = {q.x + 0.0, q.y + 0.0, q.z + 0.0, q.w + 0.0};
  if (p.s != glm::dvec3(1.0)) node.scale = {p.s.x + 0.0, p.s.y + 0.0, p.s.z + 0.0};
}

}  // namespace

void Builder::addNodes() {
  const ScenePoses poses(scene_);
  bool thinned = false;
  const std::vector<int32_t> frames = poses.sampleFrames(kMaxAnimationPoses, kMaxAnimationFrames, &thinned);
  if (thinned)
    diag_.warn("KFDATA", "the animation has more frames than " + std::to_string(kMaxAnimationFrames) +
                             " or " + std::to_string(kMaxAnimationPoses) +
                             " node poses allow: sampled every few frames");
  std::vector<Pose> first;
  glm::dvec3 eye(0.0);
  poses.at(scene_.first_frame, first, &eye);
  const int base = static_cast<int>(model_.nodes.size());
  // One glTF mesh per (mesh, pivot): T(−pivot) · MESH_MATRIX⁻¹ is the object transform of its
  // points, so instances of a mesh with the same pivot share one.
  std::map<std::tuple<int, double, double, double>, int> mesh_of;
  for (size_t i = 0; i < scene_.nodes.size(); ++i) {
    const SceneNode& sn = scene_.nodes[i];
    tinygltf::Node node;
    node.name = utf8(sn.name);
    setPose(node, first[i]);
    if (sn.kind == SceneNode::Kind::Mesh && sn.mesh >= 0) {
      const auto key = std::make_tuple(sn.mesh, sn.pivot.x, sn.pivot.y, sn.pivot.z);
      auto it = mesh_of.find(key);
      if (it == mesh_of.end()) {
        const TriMesh& tm = scene_.meshes[static_cast<size_t>(sn.mesh)];
        const glm::dmat4 object = glm::translate(glm::dmat4(1.0), -sn.pivot) * meshInverse(tm);
        it = mesh_of
                 .emplace(key, addMeshData(static_cast<size_t>(sn.mesh),
                                           object == glm::dmat4(1.0) ? std::nullopt : std::optional(object)))
                 .first;
      }
      if (it->second >= 0) node.mesh = it->second;
    }
    model_.nodes.push_back(std::move(node));
    const int index = base + static_cast<int>(i);
    if (sn.parent < 0)
      root_nodes_.push_back(index);
    else
      model_.nodes[static_cast<size_t>(base + sn.parent)].children.push_back(index);
  }
  // Point lights on their keyframer nodes; the camera's lens and the spots on aimed children.
  for (const auto& [n, light] : poses.pointLights())
    attachLight(model_.nodes[static_cast<size_t>(base + n)], addLightObject(static_cast<size_t>(light)));
  std::vector<int> aimed;
  bool camera_aimed = false;
  for (size_t j = 0; j < poses.aims().size(); ++j) {
    const Aim& a = poses.aims()[j];
    tinygltf::Node node;
    node.name = utf8(a.name);
    setPose(node, first[scene_.nodes.size() + j]);
    if (a.light >= 0) {
      attachLight(node, addLightObject(static_cast<size_t>(a.light)));
    } else {
      camera_aimed = true;
      // The far plane: beyond the farthest corner of the stored points' box from every position
      // the camera takes.
      const glm::dvec3 lo = pointsBox().lo, hi = pointsBox().hi;
      double far = 0.0;
      std::vector<Pose> at;
      for (int32_t f : frames) {
        poses.at(f, at, &eye);
        for (int c = 0; c < 8 && !pointsBox().empty(); ++c) {
          const glm::dvec3 corner(c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z);
          far = std::max(far, glm::length(corner - eye));
        }
      }
      node.camera = addCameraObject(far);
    }
    model_.nodes.push_back(std::move(node));
    aimed.push_back(static_cast<int>(model_.nodes.size() - 1));
    model_.nodes[static_cast<size_t>(base + a.node)].children.push_back(aimed.back());
  }
  if (!camera_aimed) addCamera();  // the camera of a file whose keyframer does not move it
  addFreeLights(&poses);           // lights no keyframer node places
  addAnimation(poses, frames, base, aimed);
}

}  // namespace p3ds::gltf
