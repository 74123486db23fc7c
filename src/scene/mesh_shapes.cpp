#include "scene/mesh_shapes.h"

#include <cmath>
#include <numbers>

namespace p3ds {

TriMesh uvSphereMesh(glm::vec3 center, float radius, int rings, int segments) {
  TriMesh m;
  m.name = "sphere";
  for (int i = 0; i <= rings; ++i) {
    const double th = std::numbers::pi * i / rings;
    for (int j = 0; j <= segments; ++j) {
      const double ph = 2.0 * std::numbers::pi * j / segments;
      const glm::vec3 n(static_cast<float>(std::sin(th) * std::cos(ph)), static_cast<float>(std::cos(th)),
                        static_cast<float>(std::sin(th) * std::sin(ph)));
      m.positions.push_back(center + radius * n);
      m.normals.push_back(n);
      m.uvs.emplace_back(static_cast<float>(j) / static_cast<float>(segments),
                         1.0f - static_cast<float>(i) / static_cast<float>(rings));
    }
  }
  const auto idx = [&](int i, int j) { return static_cast<uint32_t>(i * (segments + 1) + j); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      // (i, j) → (i, j+1) runs along +φ, (i, j) → (i+1, j) along +θ (down): φ then θ is
      // counter-clockwise seen from outside.
      if (i > 0) m.indices.insert(m.indices.end(), {idx(i, j), idx(i, j + 1), idx(i + 1, j)});
      if (i < rings - 1) m.indices.insert(m.indices.end(), {idx(i, j + 1), idx(i + 1, j + 1), idx(i + 1, j)});
    }
  m.primitives.push_back({0, 0, static_cast<uint32_t>(m.indices.size())});
  return m;
}

TriMesh boxMesh(glm::vec3 center, glm::vec3 size) {
  TriMesh m;
  m.name = "box";
  const glm::vec3 h = 0.5f * size;
  for (int axis = 0; axis < 3; ++axis)
    for (int s = -1; s <= 1; s += 2) {
      // The face at sign s on `axis`; (u, v) its two other axes, ordered so that u × v points out.
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      glm::vec3 n(0.0f);
      n[axis] = static_cast<float>(s);
      const uint32_t base = static_cast<uint32_t>(m.positions.size());
      const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (const auto& c : corners) {
        glm::vec3 p(0.0f);
        p[axis] = static_cast<float>(s) * h[axis];
        p[u] = c[0] * h[u];
        p[v] = c[1] * h[v];
        m.positions.push_back(center + p);
        m.normals.push_back(n);
      }
      if (s > 0)
        m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
      else
        m.indices.insert(m.indices.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
    }
  m.primitives.push_back({0, 0, static_cast<uint32_t>(m.indices.size())});
  return m;
}

}  // namespace p3ds
