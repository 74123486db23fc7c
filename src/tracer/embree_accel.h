#pragma once
// Triangle meshes through Embree 3 (tracer/embree_scene.h, loaded at run time). One device per
// MeshAccel with one error callback; one triangle geometry per TriMesh, geometry id = index in
// the vector given.
#include <cstdint>
#include <glm/vec3.hpp>
#include <memory>
#include <string>
#include <vector>

#include "scene/scene.h"
#include "tracer/geometry.h"

namespace p3ds {

struct EmbreeScene;

struct MeshHit {
  float t = 0.0f;
  unsigned mesh = 0;         // index into the meshes given to build()
  unsigned triangle = 0;     // triangle index within the mesh (indices[3*triangle ..])
  float u = 0.0f, v = 0.0f;  // barycentrics: P = (1−u−v)·p0 + u·p1 + v·p2
  glm::vec3 Ng{0.0f};        // unnormalised geometric normal (Embree's: (p1−p0)×(p2−p0)... as returned)
};

class MeshAccel {
 public:
  MeshAccel();
  ~MeshAccel();
  MeshAccel(const MeshAccel&) = delete;
  MeshAccel& operator=(const MeshAccel&) = delete;

  // Builds the acceleration structure; the meshes must outlive this object (buffers are shared,
  // not copied). Returns "" on success, else the Embree error.
  // `one_sided[i][t]` nonzero: triangle t of mesh i is seen from its front only. intersect()
  // passes through it from behind, as 3ds Max renders a face whose material is not 2-sided (the
  // front is the side its vertices wind counter-clockwise around: (p1 − p0) × (p2 − p0)).
  // occluded() still counts both sides. A mesh without an entry, or with an empty one, is seen
  // from both sides. Checked in an Embree intersection filter on those meshes only.
  std::string build(const std::vector<TriMesh>& meshes,
                    const std::vector<std::vector<uint8_t>>& one_sided = {});
  bool empty() const;

  // Nearest hit with t in (t_min, t_max).
  bool intersect(const Ray& ray, float t_min, float t_max, MeshHit& hit) const;
  // Any hit with t in (t_min, t_max).
  bool occluded(const Ray& ray, float t_min, float t_max) const;

 private:
  std::unique_ptr<EmbreeScene> impl_;  // tracer/embree_scene.h
};

}  // namespace p3ds
