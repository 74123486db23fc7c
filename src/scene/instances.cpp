#include "scene/instances.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <numbers>

namespace p3ds {

glm::dmat4 nodeLocalMatrix(const SceneNode& node, double frame) {
  const Trs trs = NodeMotion(node.tracks).at(frame);
  if (node.kind == SceneNode::Kind::Mesh || node.kind == SceneNode::Kind::Group) return trs.matrix();
  return glm::translate(glm::dmat4(1.0), trs.translation);
}

std::vector<glm::dmat4> nodeWorldMatrices(const Scene& scene, double frame) {
  std::vector<int> parent;
  std::vector<glm::dmat4> local;
  parent.reserve(scene.nodes.size());
  local.reserve(scene.nodes.size());
  for (const SceneNode& n : scene.nodes) {
    parent.push_back(n.parent);
    local.push_back(nodeLocalMatrix(n, frame));
  }
  return worldMatrices(parent, local);
}

glm::dmat4 meshInverse(const TriMesh& mesh) {
  if (!mesh.matrix) return glm::dmat4(1.0);
  return invertMeshMatrix(meshMatrixFrom3ds(*mesh.matrix)).value_or(glm::dmat4(1.0));
}

glm::dmat4 instancePlacementOf(const Scene& scene, size_t node, const std::vector<glm::dmat4>& world) {
  const SceneNode& n = scene.nodes[node];
  return instancePlacement(world[node], n.pivot, meshInverse(scene.meshes[static_cast<size_t>(n.mesh)]));
}

glm::dvec3 cameraUp(const glm::dvec3& dir_in, double roll_deg) {
  const glm::dvec3 dir = glm::normalize(dir_in);
  glm::dvec3 up(0, 0, 1);
  if (std::abs(glm::dot(dir, up)) > 0.999) up = glm::dvec3(0, 1, 0);  // looking straight up/down
  const glm::dvec3 right = glm::normalize(glm::cross(dir, up));
  up = glm::cross(right, dir);
  const double roll = std::isfinite(roll_deg) ? roll_deg * std::numbers::pi / 180.0 : 0.0;
  return std::cos(roll) * up + std::sin(roll) * right;
}

CameraDesc cameraAtFrame(const Scene& scene, const std::vector<glm::dmat4>& world, double frame) {
  CameraDesc cam = scene.camera;
  if (!scene.has_camera || cam.name.empty()) return cam;
  int eye_node = -1, target_node = -1;
  for (size_t i = 0; i < scene.nodes.size(); ++i) {
    const SceneNode& n = scene.nodes[i];
    if (n.kind == SceneNode::Kind::Camera && n.name == cam.name && eye_node < 0)
      eye_node = static_cast<int>(i);
    if (n.kind == SceneNode::Kind::CameraTarget && n.name == cam.name + ".target" && target_node < 0)
      target_node = static_cast<int>(i);
  }
  const glm::dvec3 eye =
      eye_node >= 0 ? glm::dvec3(world[static_cast<size_t>(eye_node)][3]) : glm::dvec3(cam.eye);
  const glm::dvec3 target =
      target_node >= 0 ? glm::dvec3(world[static_cast<size_t>(target_node)][3]) : glm::dvec3(cam.target);
  const glm::dvec3 dir = target - eye;
  const double len = glm::length(dir);
  if (!(len > 0.0) || !std::isfinite(len)) return cam;
  if (eye_node >= 0) {
    const SceneNode& n = scene.nodes[static_cast<size_t>(eye_node)];
    if (!n.roll.keys.empty())
      cam.roll_deg = static_cast<float>(ScalarCurve(n.roll).at(frame, static_cast<double>(cam.roll_deg)));
  }
  cam.eye = glm::vec3(eye);
  cam.target = glm::vec3(target);
  cam.up = glm::vec3(cameraUp(dir, static_cast<double>(cam.roll_deg)));
  return cam;
}

Scene sceneAtFrame(const Scene& scene, double frame) {
  if (scene.nodes.empty()) return scene;
  Scene out = scene;
  out.meshes.clear();
  out.objects.clear();
  for (const ObjectDesc& o : scene.objects) {
    if (o.type != ObjectDesc::Type::Mesh) out.objects.push_back(o);
  }
  const std::vector<glm::dmat4> world = nodeWorldMatrices(scene, frame);
  out.camera = cameraAtFrame(scene, world, frame);
  // Each light at its keyframer node (the first light node of its name), when it has one.
  for (LightDesc& l : out.lights) {
    if (l.name.empty() || l.type != LightDesc::Type::Point) continue;
    for (size_t i = 0; i < scene.nodes.size(); ++i) {
      if (scene.nodes[i].kind != SceneNode::Kind::Light || scene.nodes[i].name != l.name) continue;
      const glm::dvec3 p(world[i][3]);
      if (std::isfinite(p.x + p.y + p.z)) l.position = glm::vec3(p);
      break;
    }
  }
  for (size_t i = 0; i < scene.nodes.size(); ++i) {
    const SceneNode& n = scene.nodes[i];
    if (n.kind != SceneNode::Kind::Mesh) continue;
    const glm::dmat4 p = instancePlacementOf(scene, i, world);
    const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(p)));
    TriMesh m = scene.meshes[static_cast<size_t>(n.mesh)];
    m.name = n.name;
    bool finite = true;
    for (glm::vec3& v : m.positions) {
      v = glm::vec3(p * glm::dvec4(glm::dvec3(v), 1.0));
      finite = finite && std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
    }
    for (glm::vec3& v : m.normals) {
      const glm::dvec3 t = normal_matrix * glm::dvec3(v);
      const double l = glm::length(t);
      v = l > 0.0 && std::isfinite(l) ? glm::vec3(t / l) : v;
    }
    if (!finite) continue;  // a placement that overflows: nothing sensible to draw
    if (glm::determinant(glm::dmat3(p)) < 0.0) {
      for (size_t t = 0; t + 2 < m.indices.size(); t += 3) std::swap(m.indices[t + 1], m.indices[t + 2]);
    }
    m.matrix.reset();
    ObjectDesc od;
    od.type = ObjectDesc::Type::Mesh;
    od.mesh = static_cast<int>(out.meshes.size());
    out.meshes.push_back(std::move(m));
    out.objects.push_back(od);
  }
  return out;
}

}  // namespace p3ds
