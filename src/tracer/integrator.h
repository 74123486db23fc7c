#pragma once
// Per-hit shading (the scalar path): direct lighting with hard shadows and the canonical law
// (model/shading_fast.h, or model/shading.h when the fast path's preconditions fail or
// RenderOptions::exact_shading), texture maps, and what lies behind a transparent surface.
#include <cstdint>
#include <glm/vec3.hpp>

#include "tracer/geometry.h"
#include "tracer/intersect.h"

namespace p3ds::tracer {

struct PreparedScene;

struct SampleOut {
  glm::vec3 total{0.0f}, ambient{0.0f}, diffuse{0.0f}, specular{0.0f};
  bool hit = false;
};

struct ThreadStats {
  uint64_t shadow_rays = 0, shaded = 0, lookups = 0, packet = 0;  // packet: shaded by shadePacket()
  uint32_t rejected = 0;
  char pad[64];  // keep threads' counters on separate cache lines
};

// The background at image point (x, y): the scene's colour, or the checker (8 squares across the
// image height, greys 0.1 and 0.3).
glm::vec3 background(const PreparedScene& P, float x, float y);

// The sample of `ray` from image point (px, py): the background if it hits nothing, else
// shadeHit(). depth counts the transparency layers above (up to 4).
SampleOut traceSample(const PreparedScene& P, Ray ray, float px, float py, int depth, ThreadStats& ts);

// The colour (and term values) of hit h of `ray`.
SampleOut shadeHit(const PreparedScene& P, const Ray& ray, const Hit& h, float px, float py, int depth,
                   ThreadStats& ts);

}  // namespace p3ds::tracer
