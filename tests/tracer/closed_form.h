#pragma once
// Closed forms the tracer tests compare against, in double, from the definitions
// (docs/SCENE.md: the pinhole camera, the sphere), independently of the tracer's code.
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <numbers>

#include "scene/scene.h"

namespace p3ds::closed_form {

using dvec3 = glm::dvec3;

// The camera's unit direction through image point (x, y) of a W×H image.
inline dvec3 camDir(const CameraDesc& c, int W, int H, double x, double y) {
  const dvec3 f = glm::normalize(dvec3(c.target) - dvec3(c.eye));
  const dvec3 r = glm::normalize(glm::cross(f, dvec3(c.up)));
  const dvec3 u = glm::cross(r, f);
  const double th = std::tan(static_cast<double>(c.fov_deg) * std::numbers::pi / 360.0);
  const double sx = (2.0 * x / W - 1.0) * th * W / H, sy = (1.0 - 2.0 * y / H) * th;
  return glm::normalize(f + sx * r + sy * u);
}

// The nearest hit P of the ray o + t·d (d unit, t > 0) with a sphere; false on a miss, or for a
// ray whose discriminant is below `margin` (margin > 0 leaves out the rays near the silhouette,
// where float and double may disagree on hit or miss).
inline bool hitSphere(dvec3 o, dvec3 d, dvec3 c, double rad, dvec3& P, double margin = 0.0) {
  const dvec3 f = o - c;
  const double b = glm::dot(f, d), cc = glm::dot(f, f) - rad * rad, disc = b * b - cc;
  if (disc < margin) return false;
  const double t = -b - std::sqrt(disc);
  if (t <= 0) return false;
  P = o + t * d;
  return true;
}

}  // namespace p3ds::closed_form
