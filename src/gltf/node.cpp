// The camera: a perspective camera on its own node (glTF cameras look down −Z with +Y up).
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "gltf/builder.h"

namespace p3ds::gltf {

void Builder::addCamera() {
  if (!scene_.has_camera) return;
  const bool zup = scene_.up_axis == UpAxis::Z;
  auto conv = [&](glm::vec3 p) { return zup ? glm::dvec3(p.x, p.z, -p.y) : glm::dvec3(p); };
  glm::dvec3 eye = conv(scene_.camera.eye), target = conv(scene_.camera.target), up = conv(scene_.camera.up);
  glm::dvec3 f = target - eye;
  if (!(glm::length(f) > 0.0)) return;
  f = glm::normalize(f);
  glm::dvec3 r = glm::cross(f, up);
  if (!(glm::length(r) > 1e-9)) return;
  r = glm::normalize(r);
  glm::dvec3 u = glm::cross(r, f);
  // Camera looks down −Z with +Y up: columns (r, u, −f). Rotation matrix → quaternion.
  const double m00 = r.x, m01 = u.x, m02 = -f.x, m10 = r.y, m11 = u.y, m12 = -f.y, m20 = r.z, m21 = u.z,
               m22 = -f.z;
  double qw, qx, qy, qz;
  double tr = m00 + m11 + m22;
  if (tr > 0) {
    double s = std::sqrt(tr + 1.0) * 2;
    qw = 0.25 * s, qx = (m21 - m12) / s, qy = (m02 - m20) / s, qz = (m10 - m01) / s;
  } else if (m00 > m11 && m00 > m22) {
    double s = std::sqrt(1.0 + m00 - m11 - m22) * 2;
    qw = (m21 - m12) / s, qx = 0.25 * s, qy = (m01 + m10) / s, qz = (m02 + m20) / s;
  } else if (m11 > m22) {
    double s = std::sqrt(1.0 + m11 - m00 - m22) * 2;
    qw = (m02 - m20) / s, qx = (m01 + m10) / s, qy = 0.25 * s, qz = (m12 + m21) / s;
  } else {
    double s = std::sqrt(1.0 + m22 - m00 - m11) * 2;
    qw = (m10 - m01) / s, qx = (m02 + m20) / s, qy = (m12 + m21) / s, qz = 0.25 * s;
  }
  double ql = std::sqrt(qw * qw + qx * qx + qy * qy + qz * qz);
  tinygltf::Camera cam;
  cam.type = "perspective";
  double fov = static_cast<double>(scene_.camera.fov_deg);
  if (!(fov > 0.0 && fov < 180.0)) fov = 35.0;
  cam.perspective.yfov = fov * std::numbers::pi / 180.0;
  // tinygltf 2.7 always writes zfar (0 = "infinite" is out of range for the validator): use
  // twice the distance from the eye to the farthest vertex, znear = zfar / 10⁴.
  double far = 0.0;
  for (const TriMesh& tm : scene_.meshes)
    for (const glm::vec3& p : tm.positions)
      far = std::max(far, glm::length(glm::dvec3(p) - glm::dvec3(scene_.camera.eye)));
  cam.perspective.zfar = far > 0.0 && std::isfinite(far) ? 2.0 * far : 1000.0;
  cam.perspective.znear = cam.perspective.zfar * 1e-4;
  cam.perspective.aspectRatio = static_cast<double>(scene_.image.width) / std::max(1, scene_.image.height);
  model_.cameras.push_back(cam);
  tinygltf::Node node;
  node.name = "camera";
  node.camera = static_cast<int>(model_.cameras.size() - 1);
  node.translation = {eye.x, eye.y, eye.z};
  node.rotation = {qx / ql, qy / ql, qz / ql, qw / ql};
  model_.nodes.push_back(node);
}

}  // namespace p3ds::gltf
