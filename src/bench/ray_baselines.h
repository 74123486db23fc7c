#pragma once
// What part "rays" times against the tracer (bench/part_rays.cpp): the tracer's own nearest-hit
// code without shading, and Embree called directly on the scene MeshAccel builds (no
// conversion of hits). Bench code only: the product never calls these.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "scene/scene.h"
#include "tracer/geometry.h"

namespace p3ds::bench {

// The scene's camera rays (W·H·spp, stratified as render() samples them, row by row).
std::vector<Ray> tracerCameraRays(const Scene& scene, uint64_t seed);

// Traces `rays` through the tracer's nearest-hit packet code (tracer/packet.h: analytic
// primitives + Embree), no shading, on `threads` threads. Returns the number of hits
// (UINT64_MAX if the scene cannot be prepared); `seconds` is the tracing time only.
uint64_t tracePrimaryRays(const Scene& scene, const std::vector<Ray>& rays, int threads, double& seconds);

// Embree's scene of `meshes` with the tracer's one-sided faces (tracer/embree_scene.h), for
// the raw loops below. Build errors are returned by build().
class RawEmbree {
 public:
  RawEmbree();
  ~RawEmbree();
  RawEmbree(const RawEmbree&) = delete;
  RawEmbree& operator=(const RawEmbree&) = delete;
  // "" or Embree's error.
  std::string build(const std::vector<TriMesh>& meshes, const std::vector<std::vector<uint8_t>>& one_sided);
  // rtcIntersect1 over n rays in a tight loop; the number of hits.
  size_t intersect1(const Ray* rays, size_t n, float t_max) const;
  // rtcIntersect16 on one packet (SoA, `valid` lanes −1 / 0); t of each lane (∞ on a miss) in
  // t_out; the number of lanes that hit.
  int intersect16(const int* valid, const float* ox, const float* oy, const float* oz, const float* dx,
                  const float* dy, const float* dz, float t_max, float* t_out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace p3ds::bench
