// raw::File → Scene, as scene/from3ds.h states. It avoids the peer readers' known mistakes with
// smoothing groups and matrices (docs/FORMAT_3DS.md, meshes): Assimp smooths group 0 and shares
// normals by position, three.js ignores groups and assumes contiguous material groups, and
// Assimp once applied MESH_MATRIX twice.
#include "scene/from3ds.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <numbers>
#include <string>
#include <type_traits>
#include <unordered_map>

#include "core/name_match.h"
#include "import/material.h"
#include "scene/instances.h"
#include "scene/smoothing_normals.h"

namespace p3ds {
namespace {

using dvec3 = glm::dvec3;

bool finite3(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

struct MaterialIndex {
  std::unordered_map<std::string, int> exact;    // first entry of each name
  std::vector<std::pair<std::string, int>> all;  // for the case-insensitive fallback
};

// Resolves a group's material name → scene material index (or -1: default).
int lookupMaterial(const MaterialIndex& idx, const std::string& name, const std::string& object,
                   Diagnostics& diag) {
  if (auto it = idx.exact.find(name); it != idx.exact.end()) return it->second;
  for (const auto& [n, i] : idx.all) {
    if (equalsNoCase(n, name)) {
      diag.warn("NAMED_OBJECT '" + object + "'/MSH_MAT_GROUP",
                "material '" + name + "' not found; using '" + n + "' (same name ignoring case)");
      return i;
    }
  }
  diag.warn("NAMED_OBJECT '" + object + "'/MSH_MAT_GROUP",
            "material '" + name + "' is not defined in the file; its faces get the default material");
  return -1;
}

// Scene material per face (-1: the default material); the last group listing a face wins.
std::vector<int> faceMaterials(const raw::Object& obj, const raw::Mesh& m, const MaterialIndex& midx,
                               Diagnostics& diag) {
  const size_t nf = m.faces.size();
  std::vector<int> face_mat(nf, -2);  // -2: in no group yet
  for (const raw::MaterialGroup& g : m.groups) {
    int mi = lookupMaterial(midx, g.material, obj.name, diag);
    for (uint16_t f : g.faces)
      if (f < nf) face_mat[f] = mi;
  }
  size_t no_group = 0;
  for (int& fm : face_mat) {
    if (fm == -2) {
      fm = -1;
      ++no_group;
    }
  }
  if (no_group > 0 && !m.groups.empty())
    diag.info("NAMED_OBJECT '" + obj.name + "'",
              std::to_string(no_group) + " face(s) in no material group get the default material");
  return face_mat;
}

// The smoothing mask each face is shaded with: 0 (faceted) when the list has no entry for it or
// its material is flat-shaded (MAT_SHADING 1).
std::vector<uint32_t> effectiveMasks(const raw::Mesh& m, const std::vector<int>& face_mat,
                                     const Scene& scene) {
  std::vector<uint32_t> masks(m.faces.size(), 0);
  for (size_t f = 0; f < masks.size() && f < m.smoothing.size(); ++f) {
    const int mi = face_mat[f];
    masks[f] = (mi >= 0 && scene.materials[static_cast<size_t>(mi)].faceted) ? 0 : m.smoothing[f];
  }
  return masks;
}

// Primitives of one mesh: one per material, in order of first use by face index.
struct PrimitivePlan {
  std::vector<int> materials;     // scene material of each primitive
  std::vector<uint32_t> counts;   // triangles of each primitive
  std::vector<uint32_t> slot_of;  // primitive of each face
  size_t triangles = 0;
};

// Assigns the live faces to primitives; the default material is added to the scene at the first
// live face that needs it.
PrimitivePlan planPrimitives(const std::vector<int>& face_mat, const SmoothNormals& sn, From3dsResult& out,
                             int& default_material) {
  PrimitivePlan plan;
  plan.slot_of.assign(face_mat.size(), 0);
  for (size_t f = 0; f < face_mat.size(); ++f) {
    if (sn.corners[f][0] == SmoothNormals::kDropped) continue;
    int mi = face_mat[f];
    if (mi < 0) {
      if (default_material < 0) {
        Material d;
        d.name = kDefaultMaterialName;
        out.scene.materials.push_back(d);
        default_material = static_cast<int>(out.scene.materials.size() - 1);
        out.material_source.push_back(-1);
      }
      mi = default_material;
      ++out.stats.default_material_faces;
    }
    size_t s = 0;
    while (s < plan.materials.size() && plan.materials[s] != mi) ++s;
    if (s == plan.materials.size()) {
      plan.materials.push_back(mi);
      plan.counts.push_back(0);
    }
    ++plan.counts[s];
    plan.slot_of[f] = static_cast<uint32_t>(s);
    ++plan.triangles;
  }
  return plan;
}

void buildMesh(const raw::Object& obj, const raw::Mesh& m, const MaterialIndex& midx, From3dsResult& out,
               int& default_material, Diagnostics& diag) {
  const std::string where = "NAMED_OBJECT '" + obj.name + "'";
  const size_t nf = m.faces.size();
  const size_t np = m.points.size();
  out.stats.faces_in += nf;
  if (nf == 0 || np == 0) return;

  const std::vector<int> face_mat = faceMaterials(obj, m, midx, diag);
  const bool use_uvs = !m.uvs.empty() && m.uvs.size() == np;
  if (!m.uvs.empty() && !use_uvs)
    diag.warn(where + "/TEX_VERTS", std::to_string(m.uvs.size()) + " texture vertices for " +
                                        std::to_string(np) + " points; texture coordinates dropped");
  if (!m.smoothing.empty() && m.smoothing.size() != nf)
    diag.warn(where + "/SMOOTH_GROUP", "smoothing list has " + std::to_string(m.smoothing.size()) +
                                           " entries for " + std::to_string(nf) +
                                           " faces; missing ones are faceted");

  std::vector<TriangleIndices> tris(nf);
  for (size_t f = 0; f < nf; ++f) tris[f] = {m.faces[f].a, m.faces[f].b, m.faces[f].c};
  SmoothNormals sn = smoothingGroupNormals(m.points, tris, effectiveMasks(m, face_mat, out.scene));
  out.stats.faces_degenerate += sn.degenerate;
  if (sn.degenerate > 0) diag.info(where, std::to_string(sn.degenerate) + " degenerate face(s) dropped");

  const PrimitivePlan plan = planPrimitives(face_mat, sn, out, default_material);
  if (plan.triangles == 0) return;

  TriMesh tm;
  tm.name = obj.name;
  tm.matrix = m.matrix;
  std::vector<uint32_t> cursor(plan.materials.size());
  uint32_t first = 0;
  for (size_t i = 0; i < plan.materials.size(); ++i) {
    TriMesh::Primitive pr;
    pr.material = plan.materials[i];
    pr.first_index = first;
    pr.index_count = plan.counts[i] * 3;
    cursor[i] = first;
    first += pr.index_count;
    tm.primitives.push_back(pr);
  }
  // Faces in file order within each primitive.
  tm.indices.resize(plan.triangles * 3);
  for (size_t f = 0; f < nf; ++f) {
    if (sn.corners[f][0] == SmoothNormals::kDropped) continue;
    uint32_t* idx = tm.indices.data() + cursor[plan.slot_of[f]];
    cursor[plan.slot_of[f]] += 3;
    for (int k = 0; k < 3; ++k) idx[k] = sn.corners[f][k];
  }
  if (use_uvs) {
    bool bad_uv = false;
    tm.uvs.reserve(sn.point.size());
    for (uint32_t p : sn.point) {
      glm::vec2 uv = m.uvs[p];
      if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) {
        uv = glm::vec2(0.0f);
        bad_uv = true;
      }
      tm.uvs.push_back(uv);
    }
    if (bad_uv) diag.warn(where + "/TEX_VERTS", "non-finite texture coordinates replaced by 0");
  }
  tm.positions = std::move(sn.positions);
  tm.normals = std::move(sn.normals);
  out.stats.triangles += plan.triangles;
  out.stats.vertices += tm.positions.size();
  ++out.stats.meshes;
  // The vertex arrays were reserved for the worst case (3 per triangle, ~3× a typical mesh's
  // count): give the rest back now, so the next mesh reuses it instead of the scene keeping it
  // (on huge pages the reserved tail is resident as soon as its first byte is written).
  tm.positions.shrink_to_fit();
  tm.normals.shrink_to_fit();
  tm.uvs.shrink_to_fit();
  out.scene.meshes.push_back(std::move(tm));
  ObjectDesc od;
  od.type = ObjectDesc::Type::Mesh;
  od.mesh = static_cast<int>(out.scene.meshes.size() - 1);
  out.scene.objects.push_back(od);
}

glm::vec3 colorOf(const std::optional<raw::ColorChunk>& c, glm::vec3 fallback) {
  if (!c) return fallback;
  auto r = resolvedColor(*c);
  if (!r) return fallback;
  glm::vec3 v((*r)[0], (*r)[1], (*r)[2]);
  return finite3(v) ? v : fallback;
}

// Every MAT_ENTRY, in file order, indexed by name for the material groups.
void addMaterials(const raw::File& file, From3dsResult& out, MaterialIndex& midx, Diagnostics& diag) {
  Scene& scene = out.scene;
  for (size_t i = 0; i < file.materials.size(); ++i) {
    const raw::Material& rm = file.materials[i];
    Material mat = mapMaterial(rm, diag);
    std::string name = rm.name.value_or("");
    if (auto it = midx.exact.find(name); it != midx.exact.end()) {
      diag.warn("MAT_ENTRY '" + name + "'",
                "duplicate material name: kept, but meshes use the first entry of this name");
    } else {
      midx.exact.emplace(name, static_cast<int>(scene.materials.size()));
    }
    midx.all.emplace_back(name, static_cast<int>(scene.materials.size()));
    scene.materials.push_back(std::move(mat));
    out.material_source.push_back(static_cast<int>(i));
  }
}

// A light that is on → a point light (a spot keeps its cone and target for the glTF).
void addLight(const raw::Object& obj, const raw::Light& L, Scene& scene, Diagnostics& diag) {
  if (!finite3(L.position)) {
    diag.warn("NAMED_OBJECT '" + obj.name + "'/N_DIRECT_LIGHT", "non-finite position; light dropped");
    return;
  }
  LightDesc ld;
  ld.type = LightDesc::Type::Point;
  ld.position = L.position;
  float mult = L.multiplier.value_or(1.0f);
  if (!std::isfinite(mult)) mult = 1.0f;
  ld.color = glm::max(colorOf(L.color, glm::vec3(1.0f)) * mult, glm::vec3(0.0f));
  ld.name = obj.name;
  if (L.spot) {
    const raw::Light::Spot& s = *L.spot;
    if (finite3(s.target) && s.target != L.position && std::isfinite(s.hotspot_deg) &&
        std::isfinite(s.falloff_deg))
      ld.spot = LightDesc::Spot{s.target, s.hotspot_deg, s.falloff_deg};
    else
      diag.warn("NAMED_OBJECT '" + obj.name + "'/DL_SPOTLIGHT", "unusable target or cone: a point light");
    diag.info("NAMED_OBJECT '" + obj.name + "'/DL_SPOTLIGHT",
              "the preview lights a spot light as a point light (the glTF keeps its cone)");
  }
  scene.lights.push_back(ld);
}

// The scene's camera from N_CAMERA; false (warned) when its position or target is unusable.
bool setCamera(const raw::Object& obj, const raw::Camera& C, Scene& scene, Diagnostics& diag) {
  const std::string where = "NAMED_OBJECT '" + obj.name + "'/N_CAMERA";
  if (!finite3(C.position) || !finite3(C.target) || C.position == C.target) {
    diag.warn(where, "camera position/target invalid; camera ignored");
    return false;
  }
  scene.has_camera = true;
  scene.camera.eye = C.position;
  scene.camera.target = C.target;
  scene.camera.name = obj.name;
  scene.camera.roll_deg = std::isfinite(C.roll_deg) ? C.roll_deg : 0.0f;
  scene.camera.up =
      glm::vec3(cameraUp(dvec3(C.target) - dvec3(C.position), static_cast<double>(scene.camera.roll_deg)));
  if (std::isfinite(C.lens_mm) && C.lens_mm > 0.0f) {
    scene.camera.fov_deg =
        static_cast<float>(2.0 * std::atan(18.0 / static_cast<double>(C.lens_mm)) * 180.0 / std::numbers::pi);
  } else {
    diag.warn(where, "lens " + std::to_string(C.lens_mm) + " mm is not positive; 35° field of view used");
  }
  return true;
}

}  // namespace

namespace {

// File is raw::File or const raw::File; from a non-const one each object's mesh is released as
// soon as its TriMesh is built.
template <class File>
From3dsResult build(File& file, Diagnostics& diag) {
  From3dsResult out;
  Scene& scene = out.scene;
  scene.up_axis = UpAxis::Z;
  scene.has_camera = false;
  if (file.master_scale) {
    float s = *file.master_scale;
    if (std::isfinite(s) && s > 0.0f)
      scene.master_scale = s;
    else
      diag.warn("MASTER_SCALE", "invalid master scale " + std::to_string(s) + "; 1 used");
  }
  scene.ambient = glm::clamp(colorOf(file.ambient_light, glm::vec3(0.0f)), glm::vec3(0.0f), glm::vec3(1e6f));

  MaterialIndex midx;
  addMaterials(file, out, midx, diag);
  int default_material = -1;
  bool camera_done = false;
  for (auto& obj : file.objects) {
    ++out.stats.objects;
    if (obj.mesh) buildMesh(obj, *obj.mesh, midx, out, default_material, diag);
    if constexpr (!std::is_const_v<File>) obj.mesh.reset();
    if (obj.light && !obj.light->off) addLight(obj, *obj.light, scene, diag);
    if (obj.camera && !camera_done) camera_done = setCamera(obj, *obj.camera, scene, diag);
  }
  nodesFrom3ds(file, scene, diag);
  return out;
}

}  // namespace

From3dsResult sceneFrom3ds(const raw::File& file, Diagnostics& diag) { return build(file, diag); }

From3dsResult sceneFrom3ds(raw::File&& file, Diagnostics& diag) {
  raw::File f = std::move(file);
  return build(f, diag);
}

}  // namespace p3ds
