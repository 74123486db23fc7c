#pragma once
// Z-up (.3ds) → Y-up (glTF): the rotation C: (x, y, z) → (x, z, −y), proper (det +1), so
// handedness is kept. A point or direction becomes C·v; a node's local matrix L becomes C·L·C⁻¹,
// which keeps each of its factors of the same kind: T(t) → T(C·t), a rotation about axis a →
// the same angle about C·a, S(sx, sy, sz) → S(sx, sz, sy). So the nodes of a hierarchy convert
// one by one and world matrices convert like their parts (C·W·C⁻¹), and the vertices under them
// become C·(object-space point).
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace p3ds::gltf {

struct Axes {
  bool zup = false;  // false: the scene is already Y-up, every conversion is the identity

  glm::dvec3 point(const glm::dvec3& v) const { return zup ? glm::dvec3(v.x, v.z, -v.y) : v; }
  glm::dquat rotation(const glm::dquat& q) const {  // C·R·C⁻¹
    return zup ? glm::dquat(q.w, q.x, q.z, -q.y) : q;
  }
  glm::dvec3 scale(const glm::dvec3& s) const { return zup ? glm::dvec3(s.x, s.z, s.y) : s; }
};

}  // namespace p3ds::gltf
