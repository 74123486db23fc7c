// raw::File → Scene. Sources: SPEC §3 (smoothing groups, world-space vertices, Z-up),
// reference/3ds_format.md §1.2 (chunk meanings) and §3.5 (the peers' smoothing and matrix bugs
// this avoids: Assimp smooths group 0 and shares normals by position; three.js ignores groups and
// assumes contiguous material groups; Assimp #3802 applied MESH_MATRIX twice).
// Corner-angle weighting: G. Thürmer, C. Wüthrich, "Computing vertex normals from polygonal
// facets", JGT 3(1), 1998.
#include "scene/from3ds.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <type_traits>
#include <unordered_map>

#include "core/paths.h"
#include "model/mapping.h"

namespace p3ds {
namespace {

using dvec3 = glm::dvec3;

bool finite3(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

uint32_t floatBits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

glm::vec3 toUnitFloat(const dvec3& n) {
  double len = glm::length(n);
  glm::vec3 r(static_cast<float>(n.x / len), static_cast<float>(n.y / len), static_cast<float>(n.z / len));
  // Re-normalise in float so |r| is 1 to float precision (the validator checks unit length).
  float l = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z);
  // + 0.0f turns −0 into +0, so equal normals have equal bits (the vertex key compares bits).
  return r / l + glm::vec3(0.0f);
}

// Angle at corner p0 of triangle (p0, p1, p2), in [0, π].
double cornerAngle(const dvec3& p0, const dvec3& p1, const dvec3& p2) {
  dvec3 a = p1 - p0, b = p2 - p0;
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

struct MaterialIndex {
  std::unordered_map<std::string, int> exact;   // first entry of each name
  std::vector<std::pair<std::string, int>> all;  // for the case-insensitive fallback
};

// Resolves a group's material name → scene material index (or -1: default).
int lookupMaterial(const MaterialIndex& idx, const std::string& name, const std::string& object, Diagnostics& diag) {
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

void buildMesh(const raw::Object& obj, const raw::Mesh& m, const MaterialIndex& midx, From3dsResult& out,
               int& default_material, Diagnostics& diag) {
  const std::string where = "NAMED_OBJECT '" + obj.name + "'";
  Scene& scene = out.scene;
  const size_t nf = m.faces.size();
  const size_t np = m.points.size();
  out.stats.faces_in += nf;
  if (nf == 0 || np == 0) return;

  // Material per face: -2 = none yet; last group listing a face wins.
  std::vector<int> face_mat(nf, -2);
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
    diag.info(where, std::to_string(no_group) + " face(s) in no material group get the default material");

  const bool use_uvs = !m.uvs.empty() && m.uvs.size() == np;
  if (!m.uvs.empty() && !use_uvs)
    diag.warn(where + "/TEX_VERTS", std::to_string(m.uvs.size()) + " texture vertices for " + std::to_string(np) +
                                        " points; texture coordinates dropped");
  if (!m.smoothing.empty() && m.smoothing.size() != nf)
    diag.warn(where + "/SMOOTH_GROUP", "smoothing list has " + std::to_string(m.smoothing.size()) + " entries for " +
                                           std::to_string(nf) + " faces; missing ones are faceted");

  // Face normals (double), degenerate test.
  std::vector<dvec3> fn(nf);
  std::vector<uint8_t> alive(nf, 0);
  size_t degenerate = 0;
  for (size_t f = 0; f < nf; ++f) {
    const raw::Face& F = m.faces[f];
    if (F.a >= np || F.b >= np || F.c >= np || F.a == F.b || F.b == F.c || F.a == F.c) {
      ++degenerate;
      continue;
    }
    const glm::vec3 &A = m.points[F.a], &B = m.points[F.b], &C = m.points[F.c];
    if (!finite3(A) || !finite3(B) || !finite3(C)) {
      ++degenerate;
      continue;
    }
    dvec3 a(A), b(B), c(C);
    dvec3 e1 = b - a, e2 = c - a, e3 = c - b;
    dvec3 n = glm::cross(e1, e2);
    double len = glm::length(n);
    double maxe2 = std::max({glm::dot(e1, e1), glm::dot(e2, e2), glm::dot(e3, e3)});
    if (!(len > 0.0) || !std::isfinite(len) || len < 1e-6 * maxe2) {
      ++degenerate;
      continue;
    }
    fn[f] = n / len;
    alive[f] = 1;
  }
  out.stats.faces_degenerate += degenerate;
  if (degenerate > 0) diag.info(where, std::to_string(degenerate) + " degenerate face(s) dropped");

  auto material_of = [&](size_t f) -> int {
    int mi = face_mat[f];
    return mi;
  };
  // Effective smoothing mask per face: 0 when absent or when the material is flat-shaded.
  std::vector<uint32_t> mask_of(nf, 0);
  for (size_t f = 0; f < nf && f < m.smoothing.size(); ++f) {
    int mi = material_of(f);
    mask_of[f] = (mi >= 0 && scene.materials[static_cast<size_t>(mi)].faceted) ? 0 : m.smoothing[f];
  }
  auto smooth_of = [&](size_t f) -> uint32_t { return mask_of[f]; };

  // Faces around each point (CSR), only live faces.
  std::vector<uint32_t> start(np + 1, 0);
  for (size_t f = 0; f < nf; ++f)
    if (alive[f]) {
      ++start[m.faces[f].a + 1];
      ++start[m.faces[f].b + 1];
      ++start[m.faces[f].c + 1];
    }
  for (size_t i = 0; i < np; ++i) start[i + 1] += start[i];
  std::vector<uint32_t> around(start[np]);
  {
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (size_t f = 0; f < nf; ++f)
      if (alive[f]) {
        around[fill[m.faces[f].a]++] = static_cast<uint32_t>(f);
        around[fill[m.faces[f].b]++] = static_cast<uint32_t>(f);
        around[fill[m.faces[f].c]++] = static_cast<uint32_t>(f);
      }
  }
  // Angle of face g at its corner p (a, b or c), computed where a sum needs it: each corner's
  // angle is used once per distinct smoothing mask at its point (usually exactly once), and
  // corners no smoothed sum reaches need none.
  auto corner_angle = [&](size_t g, uint32_t p) {
    const raw::Face& G = m.faces[g];
    const dvec3 a(m.points[G.a]), b(m.points[G.b]), c(m.points[G.c]);
    return p == G.a ? cornerAngle(a, b, c) : p == G.b ? cornerAngle(b, c, a) : cornerAngle(c, a, b);
  };

  // Material → primitive slot, in order of first use (by face index); the default material is
  // added to the scene at the first live face that needs it. Counting first lets each face's
  // indices go straight to their place in tm.indices.
  std::vector<int> prim_materials;
  std::vector<uint32_t> prim_count;
  std::vector<uint32_t> slot_of(nf, 0);
  size_t tris = 0;
  for (size_t f = 0; f < nf; ++f) {
    if (!alive[f]) continue;
    int mi = material_of(f);
    if (mi < 0) {
      if (default_material < 0) {
        Material d;
        d.name = kDefaultMaterialName;
        scene.materials.push_back(d);
        default_material = static_cast<int>(scene.materials.size() - 1);
        out.material_source.push_back(-1);
      }
      mi = default_material;
      ++out.stats.default_material_faces;
    }
    size_t s = 0;
    while (s < prim_materials.size() && prim_materials[s] != mi) ++s;
    if (s == prim_materials.size()) {
      prim_materials.push_back(mi);
      prim_count.push_back(0);
    }
    ++prim_count[s];
    slot_of[f] = static_cast<uint32_t>(s);
    ++tris;
  }
  if (tris == 0) return;

  TriMesh tm;
  tm.name = obj.name;
  tm.matrix = m.matrix;
  std::vector<uint32_t> cursor(prim_materials.size());
  {
    uint32_t first = 0;
    for (size_t i = 0; i < prim_materials.size(); ++i) {
      TriMesh::Primitive pr;
      pr.material = prim_materials[i];
      pr.first_index = first;
      pr.index_count = prim_count[i] * 3;
      cursor[i] = first;
      first += pr.index_count;
      tm.primitives.push_back(pr);
    }
  }
  tm.indices.resize(tris * 3);
  // Output vertices of each point, as a chain (head per point, next per vertex): a point has
  // only a few distinct normals, so a linear scan beats hashing and allocates nothing per vertex.
  constexpr uint32_t kNone = UINT32_MAX;
  std::vector<uint32_t> head(np, kNone), next;
  // Smoothed corners: the normal at (point p, face f) is the sum over the faces g around p with
  // mask_g & mask_f ≠ 0 — g = f included, as mask_f & mask_f ≠ 0 — so it depends on (p, mask_f)
  // only, and so does the vertex it maps to (one vertex per distinct normal at a point). Each
  // (p, mask) is summed once and its vertex remembered (a chain per point, like head/next): the
  // result is the vertex the per-corner sum would find, without summing the neighbourhood again
  // at every corner (a fan centre of valence k cost k² before). Not remembered: a zero sum, whose
  // fallback is the corner's own face normal.
  struct SmoothHit {
    uint32_t mask, vid, next;
  };
  std::vector<uint32_t> smooth_head(np, kNone);
  std::vector<SmoothHit> smooth_hits;
  // At most one vertex per corner: reserving that (address space; pages are only taken where
  // written) means no reallocation and copy as the arrays grow.
  next.reserve(tris * 3);
  tm.positions.reserve(tris * 3);
  tm.normals.reserve(tris * 3);
  if (use_uvs) tm.uvs.reserve(tris * 3);
  bool bad_uv = false;
  auto vertex_for = [&](uint32_t p, const glm::vec3& nf32) -> uint32_t {
    const uint32_t bx = floatBits(nf32.x), by = floatBits(nf32.y), bz = floatBits(nf32.z);
    for (uint32_t vid = head[p]; vid != kNone; vid = next[vid]) {
      const glm::vec3& o = tm.normals[vid];
      if (floatBits(o.x) == bx && floatBits(o.y) == by && floatBits(o.z) == bz) return vid;
    }
    const uint32_t vid = static_cast<uint32_t>(tm.positions.size());
    next.push_back(head[p]);
    head[p] = vid;
    tm.positions.push_back(m.points[p]);
    tm.normals.push_back(nf32);
    if (use_uvs) {
      glm::vec2 uv = m.uvs[p];
      if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) {
        uv = glm::vec2(0.0f);
        bad_uv = true;
      }
      tm.uvs.push_back(uv);
    }
    return vid;
  };
  for (size_t f = 0; f < nf; ++f) {
    if (!alive[f]) continue;
    const raw::Face& F = m.faces[f];
    const uint32_t mask = smooth_of(f);
    uint32_t* idx = tm.indices.data() + cursor[slot_of[f]];
    cursor[slot_of[f]] += 3;
    const uint32_t corners[3] = {F.a, F.b, F.c};
    if (mask == 0) {
      const glm::vec3 nf32 = toUnitFloat(fn[f]);
      for (int k = 0; k < 3; ++k) idx[k] = vertex_for(corners[k], nf32);
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      const uint32_t p = corners[k];
      uint32_t h = smooth_head[p];
      while (h != kNone && smooth_hits[h].mask != mask) h = smooth_hits[h].next;
      if (h != kNone) {
        idx[k] = smooth_hits[h].vid;
        continue;
      }
      dvec3 n(0.0);
      for (uint32_t j = start[p]; j < start[p + 1]; ++j) {
        const uint32_t g = around[j];
        if ((smooth_of(g) & mask) != 0) n += corner_angle(g, p) * fn[g];
      }
      const double l = glm::length(n);
      if (!(l > 1e-12) || !std::isfinite(l)) {
        idx[k] = vertex_for(p, toUnitFloat(fn[f]));
        continue;
      }
      idx[k] = vertex_for(p, toUnitFloat(n));
      smooth_hits.push_back({mask, idx[k], smooth_head[p]});
      smooth_head[p] = static_cast<uint32_t>(smooth_hits.size() - 1);
    }
  }
  if (bad_uv) diag.warn(where + "/TEX_VERTS", "non-finite texture coordinates replaced by 0");
  out.stats.triangles += tris;
  out.stats.vertices += tm.positions.size();
  ++out.stats.meshes;
  // The vertex arrays were reserved for the worst case (3 per triangle, ~3× a typical mesh's
  // count): give the rest back now, so the next mesh reuses it instead of the scene keeping it
  // (on huge pages the reserved tail is resident as soon as its first byte is written).
  tm.positions.shrink_to_fit();
  tm.normals.shrink_to_fit();
  tm.uvs.shrink_to_fit();
  scene.meshes.push_back(std::move(tm));
  ObjectDesc od;
  od.type = ObjectDesc::Type::Mesh;
  od.mesh = static_cast<int>(scene.meshes.size() - 1);
  scene.objects.push_back(od);
}

// Lossy steps visible only in the raw fields (the canonical material has no place for them).
void warnRawLossy(const raw::Material& rm, Diagnostics& diag) {
  const std::string where = "material '" + rm.name.value_or("") + "'";
  static const char* kSlot[] = {"diffuse", "texture 2", "opacity", "bump", "specular", "shininess", "self-illumination", "reflection"};
  if (rm.additive) diag.warn(where, "additive transparency (MAT_ADDITIVE) has no glTF equivalent: normal alpha blending used");
  for (size_t s = 0; s < raw::kMapSlotCount; ++s) {
    if (rm.masks[s]) diag.warn(where, std::string("mask on the ") + kSlot[s] + " map has no glTF equivalent: ignored");
    const auto& m = rm.maps[s];
    if (m && (m->col1 || m->col2 || m->rcol || m->gcol || m->bcol))
      diag.warn(where, std::string("tint colours of the ") + kSlot[s] + " map have no glTF equivalent: ignored");
  }
  if (rm.acubic) diag.warn(where, "automatic reflection map (MAT_ACUBIC) has no glTF equivalent: ignored");
}

glm::vec3 colorOf(const std::optional<raw::ColorChunk>& c, glm::vec3 fallback) {
  if (!c) return fallback;
  auto r = c->resolved();
  if (!r) return fallback;
  glm::vec3 v((*r)[0], (*r)[1], (*r)[2]);
  return finite3(v) ? v : fallback;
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
    if (std::isfinite(s) && s > 0.0f) scene.master_scale = s;
    else diag.warn("MASTER_SCALE", "invalid master scale " + std::to_string(s) + "; 1 used");
  }
  scene.ambient = glm::clamp(colorOf(file.ambient_light, glm::vec3(0.0f)), glm::vec3(0.0f), glm::vec3(1e6f));

  // Materials, all of them, in file order.
  MaterialIndex midx;
  for (size_t i = 0; i < file.materials.size(); ++i) {
    const raw::Material& rm = file.materials[i];
    Material mat = mapMaterial(rm, diag);
    warnRawLossy(rm, diag);
    std::string name = rm.name.value_or("");
    if (auto it = midx.exact.find(name); it != midx.exact.end()) {
      diag.warn("MAT_ENTRY '" + name + "'", "duplicate material name: kept, but meshes use the first entry of this name");
    } else {
      midx.exact.emplace(name, static_cast<int>(scene.materials.size()));
    }
    midx.all.emplace_back(name, static_cast<int>(scene.materials.size()));
    scene.materials.push_back(std::move(mat));
    out.material_source.push_back(static_cast<int>(i));
  }

  int default_material = -1;
  bool camera_done = false;
  for (auto& obj : file.objects) {
    ++out.stats.objects;
    if (obj.mesh) buildMesh(obj, *obj.mesh, midx, out, default_material, diag);
    if constexpr (!std::is_const_v<File>) obj.mesh.reset();
    if (obj.light && !obj.light->off) {
      const raw::Light& L = *obj.light;
      if (!finite3(L.position)) {
        diag.warn("NAMED_OBJECT '" + obj.name + "'/N_DIRECT_LIGHT", "non-finite position; light dropped");
      } else {
        LightDesc ld;
        ld.type = LightDesc::Type::Point;
        ld.position = L.position;
        float mult = L.multiplier.value_or(1.0f);
        if (!std::isfinite(mult)) mult = 1.0f;
        ld.color = glm::max(colorOf(L.color, glm::vec3(1.0f)) * mult, glm::vec3(0.0f));
        if (L.spot) diag.info("NAMED_OBJECT '" + obj.name + "'/DL_SPOTLIGHT", "spot light treated as a point light");
        scene.lights.push_back(ld);
      }
    }
    if (obj.camera && !camera_done) {
      const raw::Camera& C = *obj.camera;
      const std::string where = "NAMED_OBJECT '" + obj.name + "'/N_CAMERA";
      if (!finite3(C.position) || !finite3(C.target) || C.position == C.target) {
        diag.warn(where, "camera position/target invalid; camera ignored");
      } else {
        camera_done = true;
        scene.has_camera = true;
        scene.camera.eye = C.position;
        scene.camera.target = C.target;
        dvec3 dir = glm::normalize(dvec3(C.target) - dvec3(C.position));
        dvec3 up(0, 0, 1);
        if (std::abs(glm::dot(dir, up)) > 0.999) up = dvec3(0, 1, 0);  // looking straight up/down
        dvec3 right = glm::normalize(glm::cross(dir, up));
        up = glm::cross(right, dir);
        double roll = std::isfinite(C.roll_deg) ? static_cast<double>(C.roll_deg) * 3.14159265358979323846 / 180.0 : 0.0;
        dvec3 up_rolled = std::cos(roll) * up + std::sin(roll) * right;
        scene.camera.up = glm::vec3(up_rolled);
        if (std::isfinite(C.lens_mm) && C.lens_mm > 0.0f) {
          scene.camera.fov_deg = static_cast<float>(2.0 * std::atan(18.0 / static_cast<double>(C.lens_mm)) * 180.0 / 3.14159265358979323846);
        } else {
          diag.warn(where, "lens " + std::to_string(C.lens_mm) + " mm is not positive; 35° field of view used");
        }
      }
    }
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
