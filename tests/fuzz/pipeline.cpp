// See pipeline.h. Invariants on the canonical scene come from scene/from3ds.h's contract
// (indices in range, unit finite normals, no NaN/Inf anywhere).
#include "pipeline.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "invariants.h"
#include "reader/reader.h"
#if P3DS_FUZZ_HAVE_SCENE
#include "scene/from3ds.h"
#endif

namespace p3ds::fuzz {
namespace {

#if P3DS_FUZZ_HAVE_SCENE
bool finite3(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void checkMaterial(const Material& m, const std::string& where, std::vector<std::string>& out) {
  const float scalars[] = {m.specular_level, m.glossiness, m.soften, m.k, m.self_illum, m.opacity};
  bool ok = finite3(m.ambient) && finite3(m.diffuse) && finite3(m.specular);
  for (float s : scalars) ok = ok && std::isfinite(s);
  if (m.exponent_override) ok = ok && std::isfinite(*m.exponent_override) && *m.exponent_override >= 1.0f;
  if (m.self_illum_color) ok = ok && finite3(*m.self_illum_color);
  for (const auto& t : m.maps)
    if (t) ok = ok && std::isfinite(t->amount) && std::isfinite(t->uv_scale.x) && std::isfinite(t->uv_scale.y) &&
                std::isfinite(t->uv_offset.x) && std::isfinite(t->uv_offset.y) && std::isfinite(t->uv_rotation_deg) &&
                std::isfinite(t->blur);
  if (!ok) out.push_back(where + ": a non-finite value in material '" + m.name.substr(0, 40) + "'");
}

void checkScene(const From3dsResult& r, std::vector<std::string>& out) {
  const Scene& s = r.scene;
  if (r.material_source.size() != s.materials.size()) out.push_back("scene: material_source size differs from materials");
  for (const auto& m : s.materials) checkMaterial(m, "scene", out);
  if (!finite3(s.ambient)) out.push_back("scene: non-finite ambient");
  if (!finite3(s.camera.eye) || !finite3(s.camera.target) || !finite3(s.camera.up) || !std::isfinite(s.camera.fov_deg))
    out.push_back("scene: non-finite camera");
  for (const auto& l : s.lights)
    if (!finite3(l.position) || !finite3(l.direction) || !finite3(l.color)) out.push_back("scene: non-finite light");
  for (size_t mi = 0; mi < s.meshes.size(); ++mi) {
    const TriMesh& m = s.meshes[mi];
    const std::string where = "mesh " + std::to_string(mi);
    const size_t nv = m.positions.size();
    if (m.normals.size() != nv) out.push_back(where + ": normals count differs from positions");
    if (!m.uvs.empty() && m.uvs.size() != nv) out.push_back(where + ": uvs count differs from positions");
    if (m.indices.size() % 3 != 0) out.push_back(where + ": index count not a multiple of 3");
    for (const auto& p : m.positions)
      if (!finite3(p)) { out.push_back(where + ": non-finite position"); break; }
    for (const auto& n : m.normals)
      if (!finite3(n) || std::fabs(glm::length(n) - 1.0f) > 1e-3f) { out.push_back(where + ": normal not unit/finite"); break; }
    for (const auto& uv : m.uvs)
      if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) { out.push_back(where + ": non-finite uv"); break; }
    for (uint32_t i : m.indices)
      if (i >= nv) { out.push_back(where + ": index " + std::to_string(i) + " >= " + std::to_string(nv) + " vertices"); break; }
    for (const auto& p : m.primitives) {
      if (p.material < 0 || static_cast<size_t>(p.material) >= s.materials.size()) out.push_back(where + ": primitive material out of range");
      if (uint64_t{p.first_index} + p.index_count > m.indices.size()) out.push_back(where + ": primitive range past the indices");
    }
  }
  for (const auto& o : s.objects) {
    if (o.type == ObjectDesc::Type::Mesh && (o.mesh < 0 || static_cast<size_t>(o.mesh) >= s.meshes.size()))
      out.push_back("object: mesh index out of range");
  }
}
#endif

void readerChecks(std::span<const uint8_t> bytes, const std::string& filename, ReadResult& full, Outcome& o) {
  full = read3ds(bytes, filename);
  o.ok = full.ok;
  o.diagnostics = full.diagnostics.items().size();
  for (auto& v : checkReadResult(full, bytes.size(), filename, false)) o.violations.push_back("read: " + v);
}

}  // namespace

std::string pipelineStages() {
  std::string s = "reader";
#if P3DS_FUZZ_HAVE_SCENE
  s += "+scene";
#endif
  return s;
}

Outcome dumpPipeline(std::span<const uint8_t> bytes, const std::string& filename) {
  Outcome o;
  ReadResult full;
  readerChecks(bytes, filename, full, o);
  ReadResult only = read3ds(bytes, filename, ReadOptions::materialsOnly());
  for (auto& v : checkReadResult(only, bytes.size(), filename, true)) o.violations.push_back("materialsOnly: " + v);
  for (auto& v : compareMaterials(full.file, only.file)) o.violations.push_back(v);
  return o;
}

Outcome gltfPipeline(std::span<const uint8_t> bytes, const std::string& filename) {
  Outcome o;
  ReadResult full;
  readerChecks(bytes, filename, full, o);
  if (!full.ok) return o;
#if P3DS_FUZZ_HAVE_SCENE
  Diagnostics diag(filename);
  From3dsResult r = sceneFrom3ds(full.file, diag);
  o.diagnostics += diag.items().size();
  checkScene(r, o.violations);
#endif
  return o;
}

}  // namespace p3ds::fuzz
