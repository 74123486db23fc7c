#include "tracer/intersect.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <numbers>

#include "tracer/prepared_scene.h"

namespace p3ds {

glm::mat3 rotationXYZ(glm::vec3 deg) {
  const glm::vec3 r = glm::radians(deg);
  const float cx = std::cos(r.x), sx = std::sin(r.x);
  const float cy = std::cos(r.y), sy = std::sin(r.y);
  const float cz = std::cos(r.z), sz = std::sin(r.z);
  // glm is column-major: mat3(col0, col1, col2).
  const glm::mat3 Rx(glm::vec3(1, 0, 0), glm::vec3(0, cx, sx), glm::vec3(0, -sx, cx));
  const glm::mat3 Ry(glm::vec3(cy, 0, -sy), glm::vec3(0, 1, 0), glm::vec3(sy, 0, cy));
  const glm::mat3 Rz(glm::vec3(cz, sz, 0), glm::vec3(-sz, cz, 0), glm::vec3(0, 0, 1));
  return Rz * Ry * Rx;
}

namespace tracer {

bool nearest(const PreparedScene& P, const Ray& ray, float t_min, Hit& hit) {
  bool any = false;
  float t;
  glm::vec3 local;
  for (size_t i = 0; i < P.spheres.size(); ++i) {
    if (intersectSphere(P.spheres[i], ray, t_min, hit.t, t, local)) {
      if (P.sphere_one_sided[i] && glm::dot(local, ray.d) > 0.0f) continue;  // its inner side
      hit.t = t;
      hit.kind = Kind::Sphere;
      hit.index = static_cast<int>(i);
      hit.local = local;
      any = true;
    }
  }
  int axis;
  float sign;
  for (size_t i = 0; i < P.boxes.size(); ++i) {
    if (intersectBox(P.boxes[i], ray, t_min, hit.t, t, local, axis, sign)) {
      if (P.box_one_sided[i] && sign * (P.boxes[i].Rt * ray.d)[axis] > 0.0f) continue;  // its inner side
      hit.t = t;
      hit.kind = Kind::Box;
      hit.index = static_cast<int>(i);
      hit.local = local;
      hit.axis = axis;
      hit.sign = sign;
      any = true;
    }
  }
  if (P.has_meshes) {
    MeshHit mh;
    if (P.meshes.intersect(ray, t_min, hit.t, mh)) {
      hit.t = mh.t;
      hit.kind = Kind::Mesh;
      hit.index = static_cast<int>(mh.mesh);
      hit.mh = mh;
      any = true;
    }
  }
  return any;
}

// Any surface in (0, t_max) except the convex primitive `skip_kind/skip_index`.
bool occluded(const PreparedScene& P, const Ray& ray, float t_max, Kind skip_kind, int skip_index) {
  float t;
  glm::vec3 local;
  for (size_t i = 0; i < P.spheres.size(); ++i) {
    if (skip_kind == Kind::Sphere && static_cast<int>(i) == skip_index) continue;
    if (intersectSphere(P.spheres[i], ray, 0.0f, t_max, t, local)) return true;
  }
  int axis;
  float sign;
  for (size_t i = 0; i < P.boxes.size(); ++i) {
    if (skip_kind == Kind::Box && static_cast<int>(i) == skip_index) continue;
    if (intersectBox(P.boxes[i], ray, 0.0f, t_max, t, local, axis, sign)) return true;
  }
  return P.has_meshes && P.meshes.occluded(ray, 0.0f, t_max);
}

Surface surfaceAt(const PreparedScene& P, const Ray& ray, const Hit& h, bool want_uv) {
  constexpr float kPi = std::numbers::pi_v<float>;
  Surface s;
  switch (h.kind) {
    case Kind::Sphere: {
      const SphereGeom& g = P.spheres[static_cast<size_t>(h.index)];
      s.P = g.center + h.local;
      s.Ng = s.N = h.local / g.radius;
      s.material = P.sphere_mat[static_cast<size_t>(h.index)];
      if (want_uv) {
        const glm::vec3 d = glm::normalize(h.local);
        s.uv = glm::vec2(0.5f + std::atan2(d.x, d.z) / (2.0f * kPi),
                         0.5f + std::asin(std::clamp(d.y, -1.0f, 1.0f)) / kPi);
        s.uv_per_world = 1.0f / (kPi * g.radius);
      }
      break;
    }
    case Kind::Box: {
      const BoxGeom& g = P.boxes[static_cast<size_t>(h.index)];
      glm::vec3 nl(0.0f);
      nl[h.axis] = h.sign;
      s.P = g.center + g.R * h.local;
      s.Ng = s.N = g.R * nl;
      s.material = P.box_mat[static_cast<size_t>(h.index)];
      if (want_uv) {
        // The face's two other axes, in a right-handed order seen from outside.
        const int a = (h.axis + 1) % 3, b = (h.axis + 2) % 3;
        const float ua = h.local[a] / (2.0f * g.half[a]) + 0.5f;
        const float vb = h.local[b] / (2.0f * g.half[b]) + 0.5f;
        s.uv = glm::vec2(h.sign > 0.0f ? ua : 1.0f - ua, vb);
        s.uv_per_world = 1.0f / (2.0f * std::max(g.half[a], g.half[b]));
      }
      break;
    }
    case Kind::Mesh: {
      const TriMesh& m = P.scene->meshes[static_cast<size_t>(h.index)];
      const size_t tri = h.mh.triangle;
      const uint32_t i0 = m.indices[tri * 3], i1 = m.indices[tri * 3 + 1], i2 = m.indices[tri * 3 + 2];
      const float u = h.mh.u, v = h.mh.v, w = 1.0f - u - v;
      s.P = ray.o + h.t * ray.d;
      glm::vec3 ng = h.mh.Ng;
      const float len = glm::length(ng);
      s.Ng = len > 0.0f ? ng / len : -ray.d;
      if (!m.normals.empty()) {
        glm::vec3 n = w * m.normals[i0] + u * m.normals[i1] + v * m.normals[i2];
        const float nl = glm::length(n);
        s.N = nl > 0.0f ? n / nl : s.Ng;
        // Interpolated normals point to the side the smoothing-group normals chose; keep the
        // geometric normal on the same side.
        if (glm::dot(s.N, s.Ng) < 0.0f) s.Ng = -s.Ng;
      } else {
        s.N = s.Ng;
      }
      // The primitive containing this triangle gives the material.
      const uint32_t first = static_cast<uint32_t>(tri * 3);
      s.material = -1;
      for (const auto& p : m.primitives)
        if (first >= p.first_index && first < p.first_index + p.index_count) {
          s.material = p.material;
          break;
        }
      if (want_uv && m.uvs.size() == m.positions.size()) {
        const glm::vec2 t0 = m.uvs[i0], t1 = m.uvs[i1], t2 = m.uvs[i2];
        s.uv = w * t0 + u * t1 + v * t2;
        const float uv_area = std::abs((t1.x - t0.x) * (t2.y - t0.y) - (t2.x - t0.x) * (t1.y - t0.y));
        const float world_area = len;  // |e1 × e2|, both twice the triangle's area
        s.uv_per_world = world_area > 0.0f ? std::sqrt(uv_area / world_area) : 0.0f;
      }
      break;
    }
  }
  // Face the viewer: both sides are shaded.
  if (glm::dot(s.Ng, ray.d) > 0.0f) {
    s.Ng = -s.Ng;
    s.N = -s.N;
  }
  return s;
}

}  // namespace tracer

}  // namespace p3ds
