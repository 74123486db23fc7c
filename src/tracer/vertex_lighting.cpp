#include "tracer/vertex_lighting.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <optional>
#include <string>

#include "tracer/intersect.h"
#include "tracer/prepared_scene.h"

namespace p3ds::tracer {

namespace {

// The material slot of each triangle, as surfaceAt() finds it: the first primitive holding the
// triangle, or −1 (the default material).
std::vector<int> triangleMaterials(const TriMesh& m) {
  const size_t tris = m.indices.size() / 3;
  std::vector<int> mat(tris, -1);
  std::vector<uint8_t> set(tris, 0);
  for (const auto& p : m.primitives) {
    const size_t end = std::min(tris, (size_t{p.first_index} + p.index_count + 2) / 3);
    for (size_t t = p.first_index / 3; t < end; ++t) {
      const size_t first = t * 3;
      if (set[t] || first < p.first_index || first >= size_t{p.first_index} + p.index_count) continue;
      mat[t] = p.material;
      set[t] = 1;
    }
  }
  return mat;
}

struct Slot {
  glm::vec3 P, N;
  glm::vec2 uv{0.0f};
  int material = -1;
};

// The law's light sums at one vertex with normal N.
VertexSums sumsAt(const PreparedScene& P, const MaterialRuntime& mr, const PreparedMaterial& pm,
                  glm::vec3 pos, glm::vec3 N, uint32_t& rejected) {
  VertexSums out;
  if (mr.gltf) return out;  // shaded per pixel by shadeHit()
  const glm::vec3 V = P.cam.eye - pos;
  const ShadingPoint sp = makeShadingPoint(N, V);
  LightAccum acc;
  const float mag = std::max({std::abs(pos.x), std::abs(pos.y), std::abs(pos.z)});
  const float eps = 1e-4f + mag * (1.0f / 131072.0f);
  for (const auto& light : P.lights) {
    const glm::vec3 L = light.point ? light.p - pos : light.p;
    if (!(glm::dot(L, N) > 0.0f)) continue;  // behind the vertex normal (docs/MODEL.md §2, step 1)
    if (P.shadows) {
      Ray sr;
      sr.o = pos + eps * N;
      float dist = std::numeric_limits<float>::max();
      if (light.point) {
        const glm::vec3 to = light.p - sr.o;
        dist = glm::length(to);
        if (!(dist > 0.0f)) continue;
        sr.d = to / dist;
      } else {
        sr.d = glm::normalize(L);
      }
      if (occluded(P, sr, dist, Kind::Mesh, -1)) continue;
    }
    accumulateLight(pm, sp, L, light.C, acc);
  }
  rejected += acc.rejected;
  out.diffuse = acc.diffuse;
  out.specular = acc.specular;
  return out;
}

}  // namespace

void buildVertexLighting(const PreparedScene& P, VertexLighting& out, Diagnostics& diag) {
  const Scene& scene = *P.scene;
  out.meshes.assign(scene.meshes.size(), {});
  uint32_t rejected = 0;
  for (size_t mi = 0; mi < scene.meshes.size(); ++mi) {
    const TriMesh& m = scene.meshes[mi];
    MeshVertexLight& ml = out.meshes[mi];
    const size_t tris = m.indices.size() / 3;
    const std::vector<int> tri_mat = triangleMaterials(m);
    const bool normals = m.normals.size() == m.positions.size() && !m.normals.empty();
    const bool uvs = m.uvs.size() == m.positions.size();
    std::vector<Slot> slots;
    std::vector<uint32_t> last_slot(normals ? m.positions.size() : 0, std::numeric_limits<uint32_t>::max());
    ml.corner_slot.resize(tris * 3);
    for (size_t t = 0; t < tris; ++t) {
      const int mat = tri_mat[t];
      glm::vec3 face(0.0f);
      if (!normals) {
        const glm::vec3 p0 = m.positions[m.indices[t * 3]], p1 = m.positions[m.indices[t * 3 + 1]],
                        p2 = m.positions[m.indices[t * 3 + 2]];
        const glm::vec3 c = glm::cross(p1 - p0, p2 - p0);
        const float len = glm::length(c);
        face = len > 0.0f ? c / len : glm::vec3(0.0f);
      }
      for (int k = 0; k < 3; ++k) {
        const uint32_t vi = m.indices[t * 3 + static_cast<size_t>(k)];
        if (normals && last_slot[vi] != std::numeric_limits<uint32_t>::max() &&
            slots[last_slot[vi]].material == mat) {
          ml.corner_slot[t * 3 + static_cast<size_t>(k)] = last_slot[vi];
          continue;
        }
        Slot s;
        s.P = m.positions[vi];
        s.N = normals ? m.normals[vi] : face;
        if (uvs) s.uv = m.uvs[vi];
        s.material = mat;
        const uint32_t id = static_cast<uint32_t>(slots.size());
        slots.push_back(s);
        if (normals) last_slot[vi] = id;
        ml.corner_slot[t * 3 + static_cast<size_t>(k)] = id;
      }
    }
    ml.front.resize(slots.size());
    ml.back.resize(slots.size());
    for (size_t i = 0; i < slots.size(); ++i) {
      const Slot& s = slots[i];
      const MaterialRuntime& mr = (s.material >= 0 && static_cast<size_t>(s.material) < P.mats.size())
                                      ? P.mats[static_cast<size_t>(s.material)]
                                      : P.default_mat;
      // A glossiness map: the exponent of the glossiness at the vertex's UV (finest level).
      const PreparedMaterial* pm = &mr.pm;
      PreparedMaterial pm_vertex;
      if (mr.maps.glossiness) {
        if (const std::optional<float> g = glossinessAt(mr.maps, s.uv, 0.0f, mr.glossiness)) {
          pm_vertex = mr.pm;
          pm_vertex.n = std::max(specularExponent(mr.shader, *g), 1.0);
          pm = &pm_vertex;
        }
      }
      ml.front[i] = sumsAt(P, mr, *pm, s.P, s.N, rejected);
      ml.back[i] = sumsAt(P, mr, *pm, s.P, -s.N, rejected);
    }
  }
  if (rejected > 0)
    diag.warn("shading", std::to_string(rejected) +
                             " non-finite per-vertex shading inputs were replaced by 0 (vertex lighting)");
}

LightAccum vertexLightAt(const VertexLighting& vl, unsigned mesh, unsigned tri, float u, float v, bool back) {
  LightAccum acc;
  const MeshVertexLight& ml = vl.meshes[mesh];
  const std::vector<VertexSums>& sums = back ? ml.back : ml.front;
  const size_t c = size_t{tri} * 3;
  const VertexSums &s0 = sums[ml.corner_slot[c]], &s1 = sums[ml.corner_slot[c + 1]],
                   &s2 = sums[ml.corner_slot[c + 2]];
  const float w = 1.0f - u - v;
  acc.diffuse = w * s0.diffuse + u * s1.diffuse + v * s2.diffuse;
  acc.specular = w * s0.specular + u * s1.specular + v * s2.specular;
  return acc;
}

bool seesBack(const TriMesh& m, unsigned tri, float u, float v, glm::vec3 N) {
  const size_t c = size_t{tri} * 3;
  const uint32_t i0 = m.indices[c], i1 = m.indices[c + 1], i2 = m.indices[c + 2];
  glm::vec3 front;
  if (m.normals.size() == m.positions.size() && !m.normals.empty())
    front = (1.0f - u - v) * m.normals[i0] + u * m.normals[i1] + v * m.normals[i2];
  else
    front = glm::cross(m.positions[i1] - m.positions[i0], m.positions[i2] - m.positions[i0]);
  return glm::dot(front, N) < 0.0f;
}

}  // namespace p3ds::tracer
