#include "tracer/camera.h"

#include <cmath>
#include <glm/trigonometric.hpp>

#include "tracer/render.h"
#include "tracer/simd.h"

namespace p3ds {

namespace tracer {

CameraFrame makeFrame(const CameraDesc& cam, int width, int height) {
  CameraFrame c;
  c.eye = cam.eye;
  c.f = glm::normalize(cam.target - cam.eye);
  c.r = glm::normalize(glm::cross(c.f, cam.up));
  c.u = glm::cross(c.r, c.f);
  c.tan_half = std::tan(glm::radians(cam.fov_deg) * 0.5f);
  c.aspect = static_cast<float>(width) / static_cast<float>(height);
  c.inv_w = 1.0f / static_cast<float>(width);
  c.inv_h = 1.0f / static_cast<float>(height);
  return c;
}

P3DS_SIMD_CLONES void packetDirections(const CameraFrame& c, const float* __restrict px,
                                       const float* __restrict py, float* __restrict dx, float* __restrict dy,
                                       float* __restrict dz) {
  for (int k = 0; k < kPacket; ++k) {
    const float sx = (2.0f * px[k] * c.inv_w - 1.0f) * c.tan_half * c.aspect;
    const float sy = (1.0f - 2.0f * py[k] * c.inv_h) * c.tan_half;
    const float vx = c.f.x + sx * c.r.x + sy * c.u.x;
    const float vy = c.f.y + sx * c.r.y + sy * c.u.y;
    const float vz = c.f.z + sx * c.r.z + sy * c.u.z;
    const float inv = 1.0f / std::sqrt(vx * vx + vy * vy + vz * vz);
    dx[k] = vx * inv, dy[k] = vy * inv, dz[k] = vz * inv;
  }
}

}  // namespace tracer

CameraRay cameraRay(const CameraDesc& cam, int width, int height, float x, float y) {
  const tracer::CameraFrame f = tracer::makeFrame(cam, width, height);
  return {f.eye, tracer::rayDir(f, x, y)};
}

}  // namespace p3ds
