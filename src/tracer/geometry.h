#pragma once
// Rays and the analytic primitives (spheres, boxes), intersected exactly in float.
//
// Sphere: the numerically stable quadratic of Haines et al., "Precision Improvements for
// Ray/Sphere Intersection" (Ray Tracing Gems, ch. 7, 2019): everything is computed relative to
// the centre (f = o − c), the discriminant as r² − |f − (f·d)d|² (no catastrophic cancellation
// of b² − c far from the sphere), and the near root as c/q with q = −b − sign(b)·√Δ. The hit
// point is returned relative to the centre too, so a sphere at 1e4 shades like one at 0.
// Box: slab test (Kay & Kajiya 1986) in the box's own frame, rotations X then Y then Z
// (ObjectDesc::rotation_deg), the ray brought into that frame relative to the centre.
// Contract: d is unit length; a hit has t in (t_min, t_max); misses return false.
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace p3ds {

struct Ray {
  glm::vec3 o{0.0f};
  glm::vec3 d{0.0f, 0.0f, -1.0f};  // unit
};

struct SphereGeom {
  glm::vec3 center{0.0f};
  float radius = 1.0f;
  float r2 = 1.0f;
};

struct BoxGeom {
  glm::vec3 center{0.0f};
  glm::vec3 half{0.5f};
  glm::mat3 R{1.0f};   // local → world rotation (columns are the box's axes in world space)
  glm::mat3 Rt{1.0f};  // world → local
};

// Rotation of ObjectDesc::rotation_deg: about X, then Y, then Z (R = Rz·Ry·Rx).
glm::mat3 rotationXYZ(glm::vec3 deg);

// Near intersection in (t_min, t_max). On a hit, t and `local` (hit point minus centre).
inline bool intersectSphere(const SphereGeom& s, const Ray& ray, float t_min, float t_max, float& t,
                            glm::vec3& local) {
  const glm::vec3 f = ray.o - s.center;
  const float b = glm::dot(f, ray.d);  // d unit: a = 1, half-b form
  const glm::vec3 g = f - b * ray.d;
  const float disc = s.r2 - glm::dot(g, g);
  if (disc < 0.0f) return false;
  const float c = glm::dot(f, f) - s.r2;
  const float sq = std::sqrt(disc);
  const float q = b > 0.0f ? -b - sq : -b + sq;  // same sign as −b: no cancellation
  float t0 = c / q, t1 = q;                      // roots of t² + 2bt + c (product c, sum −2b)
  if (q == 0.0f) t0 = t1 = 0.0f;
  if (t0 > t1) std::swap(t0, t1);
  float th = t0;
  if (!(th > t_min && th < t_max)) {
    th = t1;
    if (!(th > t_min && th < t_max)) return false;
  }
  t = th;
  local = f + th * ray.d;
  return true;
}

// On a hit: t, the local hit point and the outward face axis (0..2) and sign (±1).
inline bool intersectBox(const BoxGeom& b, const Ray& ray, float t_min, float t_max, float& t,
                         glm::vec3& local, int& axis, float& sign) {
  const glm::vec3 o = b.Rt * (ray.o - b.center);
  const glm::vec3 d = b.Rt * ray.d;
  float t_near = t_min, t_far = t_max;
  int near_axis = -1, far_axis = -1;
  float near_sign = 1.0f, far_sign = 1.0f;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0.0f) {
      if (o[k] < -b.half[k] || o[k] > b.half[k]) return false;
      continue;
    }
    const float inv = 1.0f / d[k];
    float ta = (-b.half[k] - o[k]) * inv, tb = (b.half[k] - o[k]) * inv;
    float sa = -1.0f, sb = 1.0f;  // face sign hit at ta / tb
    if (ta > tb) {
      std::swap(ta, tb);
      std::swap(sa, sb);
    }
    if (ta > t_near) {
      t_near = ta;
      near_axis = k;
      near_sign = sa;
    }
    if (tb < t_far) {
      t_far = tb;
      far_axis = k;
      far_sign = sb;
    }
    if (t_near > t_far) return false;
  }
  if (near_axis >= 0 && t_near > t_min) {
    t = t_near;
    axis = near_axis;
    sign = near_sign;
  } else if (far_axis >= 0 && t_far < t_max) {  // origin inside the box
    t = t_far;
    axis = far_axis;
    sign = far_sign;
  } else {
    return false;
  }
  local = o + t * d;
  return true;
}

}  // namespace p3ds
