#pragma once
// The pinhole camera (docs/SCENE.md, the camera): a frame built once per render, the ray
// direction through an image point, and the same for a whole packet of points.
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace p3ds::tracer {

struct CameraFrame {
  glm::vec3 eye, f, r, u;  // position; unit view direction, right and up
  float tan_half = 0.0f, aspect = 1.0f;
  float inv_w = 1.0f, inv_h = 1.0f;
};

CameraFrame makeFrame(const CameraDesc& cam, int width, int height);

// The unit direction through image point (x, y), pixel units.
inline glm::vec3 rayDir(const CameraFrame& c, float x, float y) {
  const float sx = (2.0f * x * c.inv_w - 1.0f) * c.tan_half * c.aspect;
  const float sy = (1.0f - 2.0f * y * c.inv_h) * c.tan_half;
  return glm::normalize(c.f + sx * c.r + sy * c.u);
}

// rayDir() for kPacket points (tracer/simd.h), in structure-of-arrays form (vectorised; the
// same arithmetic and rounding as rayDir: GLM's normalize is v · (1/√(v·v))).
void packetDirections(const CameraFrame& c, const float* px, const float* py, float* dx, float* dy,
                      float* dz);

}  // namespace p3ds::tracer
