#pragma once
// Nearest hits and shadow rays over the prepared scene's analytic primitives
// (tracer/geometry.h) and Embree meshes (tracer/embree_accel.h), and the surface at a hit:
// position, normals facing the viewer, UVs and their footprint, material slot.
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <limits>

#include "tracer/embree_accel.h"
#include "tracer/geometry.h"

namespace p3ds::tracer {

struct PreparedScene;

enum class Kind : uint8_t { Sphere, Box, Mesh };

struct Hit {
  float t = std::numeric_limits<float>::infinity();
  Kind kind = Kind::Sphere;
  int index = -1;         // sphere / box index, or mesh index
  glm::vec3 local{0.0f};  // sphere: hit point − centre; box: the hit point in the box's frame
  int axis = 0;           // box: the face's axis (0..2) and outward sign
  float sign = 1.0f;
  MeshHit mh;  // mesh: Embree's hit
};

// The nearest hit with t in (t_min, hit.t) (hit.t = ∞ on entry for any hit); a one-sided
// sphere or box met from inside is passed through.
bool nearest(const PreparedScene& P, const Ray& ray, float t_min, Hit& hit);

// Any surface in (0, t_max) except the convex primitive `skip_kind/skip_index`.
bool occluded(const PreparedScene& P, const Ray& ray, float t_max, Kind skip_kind, int skip_index);

struct Surface {
  glm::vec3 P, Ng, N;  // world position; unit geometric and shading normals, facing the viewer
  glm::vec2 uv{0.0f};
  float uv_per_world = 1.0f;  // UV units per world unit (for the mip level)
  int material = -1;
};

// The surface at hit h of `ray`, normals turned to the viewer; UVs only with want_uv. Spheres:
// u = 0.5 + atan2(x, z)/2π, v = 0.5 + asin(y/r)/π in the sphere's frame; a box face maps its
// extent to [0,1]²; meshes interpolate their UVs (docs/SCENE.md).
Surface surfaceAt(const PreparedScene& P, const Ray& ray, const Hit& h, bool want_uv);

}  // namespace p3ds::tracer
