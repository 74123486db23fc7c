// TriMesh → glTF mesh: one primitive per TriMesh::Primitive; positions and normals Z-up → Y-up
// when the scene is Z-up (gltf/axes.h), optionally through an object transform first (the
// keyframer's T(−pivot) · MESH_MATRIX⁻¹: the points in the space of the node that draws them),
// TEXCOORD_0 with V flipped, and the baked UV sets of transforms without a KHR_texture_transform
// form. Without a keyframer each mesh gets a root node of its own (addMesh).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "gltf/axes.h"
#include "gltf/builder.h"
#include "gltf/uv_transform.h"

namespace p3ds::gltf {

void Builder::addMesh(size_t mi) {
  const int mesh = addMeshData(mi, std::nullopt);
  if (mesh < 0) return;
  tinygltf::Node node;
  node.name = utf8(scene_.meshes[mi].name);
  node.mesh = mesh;
  model_.nodes.push_back(node);
  root_nodes_.push_back(static_cast<int>(model_.nodes.size() - 1));
}

int Builder::addMeshData(size_t mi, const std::optional<glm::dmat4>& object) {
  const TriMesh& tm = scene_.meshes[mi];
  const size_t nv = tm.positions.size();
  if (nv == 0 || tm.indices.empty()) return -1;
  const bool zup = scene_.up_axis == UpAxis::Z;
  // The object transform: points by it, normals by its inverse transpose, and the triangles'
  // order reversed when it mirrors (so that their front stays in front).
  const bool transform = object.has_value();
  const glm::dmat4 om = object.value_or(glm::dmat4(1.0));
  const glm::dmat3 nm = glm::transpose(glm::inverse(glm::dmat3(om)));
  const bool mirror = transform && glm::determinant(glm::dmat3(om)) < 0.0;
  const Axes axes{zup};
  // Attributes are converted from the scene into the staging block as each view is written
  // (addView): the scene's arrays outlive the Builder, so the fills may run again for .glb.
  auto emit3 = [&](const std::vector<glm::vec3>& src, bool normals) -> int {
    const glm::vec3* s = src.data();
    const uint8_t* bytes = nullptr;
    size_t view = addView(
        nv * 12, TINYGLTF_TARGET_ARRAY_BUFFER, nullptr,
        [s, nv, zup, transform, om, nm, normals, axes](uint8_t* out) {
          float* dst = reinterpret_cast<float*>(out);
          if (transform) {
            for (size_t v = 0; v < nv; ++v) {
              glm::dvec3 a(s[v]);
              if (normals) {
                const glm::dvec3 t = nm * a;
                const double l = glm::length(t);
                a = l > 0.0 && std::isfinite(l) ? t / l : a;
              } else {
                a = glm::dvec3(om * glm::dvec4(a, 1.0));
              }
              glm::vec3 f(axes.point(a));
              if (normals) f /= std::sqrt(f.x * f.x + f.y * f.y + f.z * f.z);  // unit in float
              dst[v * 3] = f.x + 0.0f;
              dst[v * 3 + 1] = f.y + 0.0f;
              dst[v * 3 + 2] = f.z + 0.0f;
            }
            return;
          }
          if (!zup) {
            static_assert(sizeof(glm::vec3) == 12, "glm::vec3 is three packed floats");
            std::memcpy(dst, s, nv * 12);
            return;
          }
          for (size_t v = 0; v < nv; ++v) {
            const glm::vec3& a = s[v];
            dst[v * 3] = a.x;
            dst[v * 3 + 1] = a.z;
            dst[v * 3 + 2] = -a.y + 0.0f;
          }
        },
        true, &bytes);
    return addAccessorVec(view, TINYGLTF_TYPE_VEC3, nv, reinterpret_cast<const float*>(bytes), 3);
  };
  bool need_uv = !tm.uvs.empty();
  bool zero_uv = false;
  if (!need_uv) {
    for (const auto& pr : tm.primitives)
      if (pr.material >= 0 && static_cast<size_t>(pr.material) < mat_has_texture_.size() &&
          mat_has_texture_[static_cast<size_t>(pr.material)])
        need_uv = zero_uv = true;
  }
  if (zero_uv)
    diag_.warn("mesh '" + tm.name + "'",
               "textured material on a mesh without texture coordinates: UVs set to 0");
  // TEXCOORD_0 in glTF's convention: V up (3ds) → V down (glTF); all 0 without source UVs.
  const glm::vec2* src_uv = zero_uv ? nullptr : tm.uvs.data();
  auto uv_fill = [src_uv, nv](uint8_t* out) {
    float* dst = reinterpret_cast<float*>(out);
    if (!src_uv) {
      std::fill(dst, dst + nv * 2, 0.0f);
      return;
    }
    for (size_t v = 0; v < nv; ++v) {
      const glm::vec2 g = toGltfUv(src_uv[v]);
      dst[v * 2] = g.x;
      dst[v * 2 + 1] = g.y;
    }
  };

  tinygltf::Mesh mesh;
  mesh.name = utf8(tm.name);
  const int pa = emit3(tm.positions, false);
  const int na = emit3(tm.normals, true);
  int ua = -1;
  if (need_uv) {
    const uint8_t* bytes = nullptr;
    size_t view = addView(nv * 8, TINYGLTF_TARGET_ARRAY_BUFFER, nullptr, uv_fill, true, &bytes);
    ua = addAccessorVec(view, TINYGLTF_TYPE_VEC2, nv, reinterpret_cast<const float*>(bytes), 2);
  }
  const bool small = nv <= 65535;
  size_t iview;
  if (small) {
    const uint32_t* s = tm.indices.data();
    const size_t ni = tm.indices.size();
    iview = addView(ni * 2, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, nullptr, [s, ni, mirror](uint8_t* out) {
      uint16_t* dst = reinterpret_cast<uint16_t*>(out);
      for (size_t k = 0; k < ni; ++k) dst[k] = static_cast<uint16_t>(s[k]);
      if (mirror)
        for (size_t k = 0; k + 2 < ni; k += 3) std::swap(dst[k + 1], dst[k + 2]);
    });
  } else if (mirror) {
    const uint32_t* s = tm.indices.data();
    const size_t ni = tm.indices.size();
    iview = addView(ni * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, nullptr, [s, ni](uint8_t* out) {
      uint32_t* dst = reinterpret_cast<uint32_t*>(out);
      std::memcpy(dst, s, ni * 4);
      for (size_t k = 0; k + 2 < ni; k += 3) std::swap(dst[k + 1], dst[k + 2]);
    });
  } else {
    iview = addView(tm.indices.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER,
                    reinterpret_cast<const uint8_t*>(tm.indices.data()), nullptr);
  }
  for (const TriMesh::Primitive& pr : tm.primitives) {
    if (pr.index_count == 0) continue;
    tinygltf::Accessor a;
    a.bufferView = static_cast<int>(iview);
    a.byteOffset = static_cast<size_t>(pr.first_index) * (small ? 2 : 4);
    a.componentType = small ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT : TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    a.count = pr.index_count;
    a.type = TINYGLTF_TYPE_SCALAR;
    model_.accessors.push_back(a);
    tinygltf::Primitive p;
    p.indices = static_cast<int>(model_.accessors.size() - 1);
    p.attributes["POSITION"] = pa;
    p.attributes["NORMAL"] = na;
    if (ua >= 0) p.attributes["TEXCOORD_0"] = ua;
    p.material = pr.material;
    p.mode = TINYGLTF_MODE_TRIANGLES;
    if (auto bk = bakes_.find(static_cast<size_t>(pr.material)); pr.material >= 0 && bk != bakes_.end()) {
      for (size_t k = 0; k < bk->second.size(); ++k) {
        const std::string attr = "TEXCOORD_" + std::to_string(k + 1);
        const std::string key = std::to_string(mi) + "/" + std::to_string(pr.material) + "/" + attr;
        auto cached = baked_accessor_.find(key);
        if (cached == baked_accessor_.end()) {
          // TEXCOORD_0 (glTF convention) through the baked affine; 0 without source UVs.
          const UvAffine aff = bk->second[k];
          const glm::vec2* suv = tm.uvs.empty() ? nullptr : tm.uvs.data();
          const uint8_t* bytes = nullptr;
          size_t view = addView(
              nv * 8, TINYGLTF_TARGET_ARRAY_BUFFER, nullptr,
              [aff, suv, nv](uint8_t* out) {
                float* dst = reinterpret_cast<float*>(out);
                for (size_t v = 0; v < nv; ++v) {
                  if (!suv) {
                    dst[v * 2] = dst[v * 2 + 1] = 0.0f;
                    continue;
                  }
                  glm::dvec2 t = aff.apply(glm::dvec2(toGltfUv(suv[v])));
                  dst[v * 2] = static_cast<float>(t.x);
                  dst[v * 2 + 1] = static_cast<float>(t.y);
                }
              },
              true, &bytes);
          int acc = addAccessorVec(view, TINYGLTF_TYPE_VEC2, nv, reinterpret_cast<const float*>(bytes), 2);
          cached = baked_accessor_.emplace(key, acc).first;
        }
        p.attributes[attr] = cached->second;
      }
    }
    mesh.primitives.push_back(p);
    ++result_.stats.primitives;
    result_.stats.triangles += pr.index_count / 3;
  }
  if (mesh.primitives.empty()) return -1;
  result_.stats.vertices += nv;
  ++result_.stats.meshes;
  model_.meshes.push_back(std::move(mesh));
  return static_cast<int>(model_.meshes.size() - 1);
}

}  // namespace p3ds::gltf
