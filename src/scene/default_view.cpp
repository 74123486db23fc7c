#include "scene/default_view.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <numbers>

namespace p3ds {

float swatchCameraDistance() {
  const double half_fov = 15.0 * std::numbers::pi / 180.0;
  const double alpha = std::atan(0.9 * std::tan(half_fov));
  return static_cast<float>(1.0 / std::sin(alpha));
}

bool swatchPixelOnSphere(int size, int x, int y) {
  const double c = 0.5 * size, r = 0.45 * size;
  const double dx = std::max(std::abs(x - c), std::abs(x + 1 - c));
  const double dy = std::max(std::abs(y - c), std::abs(y + 1 - c));
  return dx * dx + dy * dy <= r * r;
}

Scene swatchScene(const Material& material, const SwatchOptions& o) {
  Scene s;
  s.camera.eye = glm::vec3(0.0f, 0.0f, swatchCameraDistance());
  s.camera.target = glm::vec3(0.0f);
  s.camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
  s.camera.fov_deg = 30.0f;
  s.image.width = s.image.height = o.size;
  s.image.spp = o.spp;
  s.image.background = glm::vec3(0.2f);
  s.image.checker = o.checker;
  s.ambient = glm::vec3(0.1f);
  s.shadows = false;
  LightDesc key;
  key.type = LightDesc::Type::Directional;
  key.direction = -glm::normalize(glm::vec3(-1.0f, 1.0f, 1.0f));
  key.color = glm::vec3(1.0f);
  s.lights.push_back(key);
  if (o.backlight) {
    LightDesc back;
    back.type = LightDesc::Type::Directional;
    back.direction = -glm::normalize(glm::vec3(1.0f, -1.0f, -1.0f));
    back.color = glm::vec3(0.6f);
    s.lights.push_back(back);
  }
  s.materials.push_back(material);
  ObjectDesc sphere;
  sphere.type = ObjectDesc::Type::Sphere;
  sphere.center = glm::vec3(0.0f);
  sphere.radius = 1.0f;
  sphere.material = 0;
  s.objects.push_back(sphere);
  return s;
}

void fitDefaultView(Scene& scene) {
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  bool any = false;
  for (const auto& m : scene.meshes)
    for (const auto& p : m.positions) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
      any = true;
    }
  for (const auto& o : scene.objects) {
    if (o.type == ObjectDesc::Type::Mesh) continue;
    const glm::vec3 e =
        o.type == ObjectDesc::Type::Sphere ? glm::vec3(o.radius) : glm::vec3(0.87f * glm::length(o.size));
    lo = glm::min(lo, o.center - e);
    hi = glm::max(hi, o.center + e);
    any = true;
  }
  if (!any) return;
  const glm::vec3 c = 0.5f * (lo + hi);
  const float r = std::max(0.5f * glm::length(hi - lo), 1e-6f);
  const bool zup = scene.up_axis == UpAxis::Z;
  const glm::vec3 up = zup ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  const glm::vec3 dir = glm::normalize(zup ? glm::vec3(1.0f, -1.25f, 0.9f) : glm::vec3(1.0f, 0.9f, 1.25f));
  if (!scene.has_camera) {
    scene.camera.fov_deg = 35.0f;
    const float half = 0.5f * scene.camera.fov_deg * std::numbers::pi_v<float> / 180.0f;
    const float dist = 1.05f * r / std::sin(half);
    scene.camera.eye = c + dist * dir;
    scene.camera.target = c;
    scene.camera.up = up;
    scene.has_camera = true;
  }
  if (scene.lights.empty()) {
    const glm::vec3 f = glm::normalize(scene.camera.target - scene.camera.eye);
    const glm::vec3 right = glm::normalize(glm::cross(f, scene.camera.up));
    const glm::vec3 cam_up = glm::cross(right, f);
    LightDesc key;
    key.type = LightDesc::Type::Point;
    key.position = c + 4.0f * r * glm::normalize(-f - 0.6f * right + 0.8f * cam_up);
    key.color = glm::vec3(1.0f);
    scene.lights.push_back(key);
    if (scene.ambient == glm::vec3(0.0f)) scene.ambient = glm::vec3(0.1f);
  }
}

}  // namespace p3ds
