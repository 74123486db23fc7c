#pragma once
// Triangle meshes of simple shapes, for the benchmarks and tests that trace the same sphere and
// box as analytic primitives and as meshes (Embree). Material 0, one primitive each.
#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace p3ds {

// A UV sphere: (rings + 1) × (segments + 1) vertices on latitude θ = π·i/rings (from +Y) and
// longitude φ = 2π·j/segments, with unit normals and UVs (u = j/segments, v = 1 − i/rings);
// 2·rings·segments − 2·segments triangles (none at the poles), counter-clockwise seen from
// outside. rings ≥ 2, segments ≥ 3. Angles are computed in double.
TriMesh uvSphereMesh(glm::vec3 center, float radius, int rings, int segments);

// An axis-aligned box: 24 vertices (4 per face, with the face's normal), 12 triangles,
// counter-clockwise seen from outside.
TriMesh boxMesh(glm::vec3 center, glm::vec3 size);

}  // namespace p3ds
