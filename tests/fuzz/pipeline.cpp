// See pipeline.h. Invariants on the canonical scene come from scene/from3ds.h's contract
// (indices in range, unit finite normals, no NaN/Inf anywhere).
#include "pipeline.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>
#include <sstream>

#include "converters/3ds2gltf/convert.h"
#include "import/material.h"
#include "invariants.h"
#include "reader/reader.h"
#include "scene/from3ds.h"
#include "schema/phong_json.h"
#include "schema/raw_json.h"

namespace p3ds::fuzz {
namespace {

bool finite3(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool in01(float v) { return v >= 0.0f && v <= 1.0f; }
bool in01(const glm::vec3& v) { return in01(v.x) && in01(v.y) && in01(v.z); }

// The ranges model/material.h states for a canonical material (mapMaterial's output).
void checkCanonical(const Material& m, const std::string& where, std::vector<std::string>& out) {
  const std::string w = where + " '" + m.name.substr(0, 40) + "': ";
  if (!in01(m.ambient) || !in01(m.diffuse) || !in01(m.specular))
    out.push_back(w + "a colour outside [0,1] (or NaN)");
  if (!(m.specular_level >= 0.0f && m.specular_level <= 9.99f + 1e-4f))
    out.push_back(w + "specular_level " + std::to_string(m.specular_level) + " outside [0, 9.99]");
  if (!in01(m.glossiness)) out.push_back(w + "glossiness " + std::to_string(m.glossiness) + " outside [0,1]");
  if (!in01(m.soften)) out.push_back(w + "soften " + std::to_string(m.soften) + " outside [0,1]");
  if (!in01(m.self_illum)) out.push_back(w + "self_illum " + std::to_string(m.self_illum) + " outside [0,1]");
  if (!in01(m.opacity)) out.push_back(w + "opacity " + std::to_string(m.opacity) + " outside [0,1]");
  if (m.self_illum_color && !in01(*m.self_illum_color)) out.push_back(w + "self_illum_color outside [0,1]");
  if (m.exponent_override && !(std::isfinite(*m.exponent_override) && *m.exponent_override >= 1.0f))
    out.push_back(w + "exponent_override < 1 or non-finite");
  for (const auto& t : m.maps) {
    if (!t) continue;
    if (!in01(t->amount)) out.push_back(w + "map amount outside [0,1]");
    if (!std::isfinite(t->uv_scale.x) || !std::isfinite(t->uv_scale.y) || !std::isfinite(t->uv_offset.x) ||
        !std::isfinite(t->uv_offset.y) || !std::isfinite(t->uv_rotation_deg) || !std::isfinite(t->blur))
      out.push_back(w + "a non-finite map transform");
  }
}

void checkScene(const From3dsResult& r, std::vector<std::string>& out) {
  const Scene& s = r.scene;
  if (r.material_source.size() != s.materials.size())
    out.push_back("scene: material_source size differs from materials");
  for (const auto& m : s.materials) checkCanonical(m, "scene material", out);
  if (!finite3(s.ambient)) out.push_back("scene: non-finite ambient");
  if (!finite3(s.camera.eye) || !finite3(s.camera.target) || !finite3(s.camera.up) ||
      !std::isfinite(s.camera.fov_deg))
    out.push_back("scene: non-finite camera");
  for (const auto& l : s.lights)
    if (!finite3(l.position) || !finite3(l.direction) || !finite3(l.color))
      out.push_back("scene: non-finite light");
  for (size_t mi = 0; mi < s.meshes.size(); ++mi) {
    const TriMesh& m = s.meshes[mi];
    const std::string where = "mesh " + std::to_string(mi);
    const size_t nv = m.positions.size();
    if (m.normals.size() != nv) out.push_back(where + ": normals count differs from positions");
    if (!m.uvs.empty() && m.uvs.size() != nv) out.push_back(where + ": uvs count differs from positions");
    if (m.indices.size() % 3 != 0) out.push_back(where + ": index count not a multiple of 3");
    for (const auto& p : m.positions)
      if (!finite3(p)) {
        out.push_back(where + ": non-finite position");
        break;
      }
    for (const auto& n : m.normals)
      if (!finite3(n) || std::fabs(glm::length(n) - 1.0f) > 1e-3f) {
        out.push_back(where + ": normal not unit/finite");
        break;
      }
    for (const auto& uv : m.uvs)
      if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) {
        out.push_back(where + ": non-finite uv");
        break;
      }
    for (uint32_t i : m.indices)
      if (i >= nv) {
        out.push_back(where + ": index " + std::to_string(i) + " >= " + std::to_string(nv) + " vertices");
        break;
      }
    for (const auto& p : m.primitives) {
      if (p.material < 0 || static_cast<size_t>(p.material) >= s.materials.size())
        out.push_back(where + ": primitive material out of range");
      if (uint64_t{p.first_index} + p.index_count > m.indices.size())
        out.push_back(where + ": primitive range past the indices");
    }
  }
  for (const auto& o : s.objects) {
    if (o.type == ObjectDesc::Type::Mesh && (o.mesh < 0 || static_cast<size_t>(o.mesh) >= s.meshes.size()))
      out.push_back("object: mesh index out of range");
  }
}

namespace fs = std::filesystem;

// A private folder for this process: in/ holds the input, out/ must be empty after a failure.
const fs::path& workDir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("p3ds_fuzz_pipeline_" + std::to_string(::getpid()));
    fs::create_directories(d / "in");
    fs::create_directories(d / "out");
    return d;
  }();
  return dir;
}

// The JSON pointer of the first null in j ("" when none). The writer never means null: a NaN or
// an infinity (an accessor's min or max of a value past the float range, say) is what the JSON
// library writes as null, and glTF wants a number there.
std::string firstNull(const nlohmann::json& j, const std::string& at) {
  if (j.is_null()) return at.empty() ? "/" : at;
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      if (std::string f = firstNull(it.value(), at + "/" + it.key()); !f.empty()) return f;
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i)
      if (std::string f = firstNull(j[i], at + "/" + std::to_string(i)); !f.empty()) return f;
  }
  return "";
}

// convertFile — the whole of `3ds2gltf IN -o OUT` but the argument parsing — on the bytes, to
// .gltf and .glb in turn: it must return ok or bad input (never throw), leave the output only on
// success (parseable JSON for .gltf), and nothing at all on failure.
void convertChecks(std::span<const uint8_t> bytes, Outcome& o) {
  static unsigned n = 0;
  const fs::path in = workDir() / "in" / "mutant.3ds";
  {
    std::ofstream f(in, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  }
  const bool glb = (n++ % 4) == 3;
  const fs::path out = workDir() / "out" / (glb ? "mutant.glb" : "mutant.gltf");
  try {
    ConvertResult r = convertFile(in, out, ConvertOptions{});
    o.diagnostics += r.diagnostics.items().size();
    if (r.code != kExitOk && r.code != kExitBadInput)
      o.violations.push_back("convertFile returned exit code " + std::to_string(static_cast<int>(r.code)) +
                             ": " + r.error);
    if (r.code == kExitOk) {
      std::error_code ec;
      if (!fs::is_regular_file(out, ec))
        o.violations.push_back("convertFile ok without the output");
      else if (!glb) {
        std::ifstream f(out, std::ios::binary);
        std::ostringstream ss;
        ss << f.rdbuf();
        const std::string text = ss.str();
        const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
        if (doc.is_discarded())
          o.violations.push_back("convertFile wrote a .gltf that is not JSON");
        else if (const std::string at = firstNull(doc, ""); !at.empty())
          o.violations.push_back("convertFile wrote null (a NaN or an infinity) at " + at);
        else
          o.output += text.substr(0, 64);
      }
    } else if (r.error.empty() || r.error.find('\n') != std::string::npos) {
      o.violations.push_back("convertFile failed without a one-line error");
    }
    size_t left = 0;
    for (const auto& e : fs::directory_iterator(workDir() / "out")) {
      ++left;
      (void)e;
    }
    if (r.code != kExitOk && left)
      o.violations.push_back("convertFile failed but left " + std::to_string(left) + " file(s)");
  } catch (const std::exception& e) {
    o.violations.push_back(std::string("convertFile threw: ") + e.what());
  }
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(workDir() / "out", ec)) fs::remove_all(e.path(), ec);
}

void readerChecks(std::span<const uint8_t> bytes, const std::string& filename, ReadResult& full, Outcome& o) {
  full = read3ds(bytes, filename);
  o.ok = full.ok;
  o.diagnostics = full.diagnostics.items().size();
  for (auto& v : checkReadResult(full, bytes.size(), filename, false)) o.violations.push_back("read: " + v);
}

}  // namespace

std::string pipelineStages() {
  std::string s = "reader";
  s += "+model";
  s += "+schema";
  s += "+scene";
  s += "+gltf";
  return s;
}

Outcome dumpPipeline(std::span<const uint8_t> bytes, const std::string& filename) {
  Outcome o;
  ReadResult full;
  readerChecks(bytes, filename, full, o);
  ReadResult only = read3ds(bytes, filename, ReadOptions::materialsOnly());
  for (auto& v : checkReadResult(only, bytes.size(), filename, true))
    o.violations.push_back("materialsOnly: " + v);
  for (auto& v : compareMaterials(full.file, only.file)) o.violations.push_back(v);
  if (!full.ok) return o;
  Diagnostics diag(filename);
  for (size_t i = 0; i < full.file.materials.size(); ++i) {
    const raw::Material& rm = full.file.materials[i];
    Material m = mapMaterial(rm, diag);
    checkCanonical(m, "mapMaterial #" + std::to_string(i), o.violations);
    try {
      nlohmann::json j = rawMaterialToJson(rm);
      o.output += j.dump();  // strict UTF-8, as nlohmann's default; names are arbitrary bytes
      raw::Material back;
      std::string err;
      if (!rawMaterialFromJson(j, back, err))
        o.violations.push_back("source_3ds JSON of material #" + std::to_string(i) +
                               " does not read back: " + err);
      else if (rawMaterialToJson(back) != j)
        o.violations.push_back("source_3ds JSON of material #" + std::to_string(i) +
                               " changes on a round trip");
    } catch (const std::exception& e) {
      o.violations.push_back("source_3ds JSON of material #" + std::to_string(i) + " threw: " + e.what());
    }
    try {  // extras.phong: reading it back gives the same material (docs/GLTF.md §3)
      nlohmann::json pj = materialToJson(m);
      o.output += pj.dump();
      Diagnostics back_diag;
      Material back = materialFromJson(pj, back_diag, "phong");
      if (materialToJson(back) != pj)
        o.violations.push_back("extras.phong JSON of material #" + std::to_string(i) +
                               " changes on a round trip");
    } catch (const std::exception& e) {
      o.violations.push_back("extras.phong JSON of material #" + std::to_string(i) + " threw: " + e.what());
    }
  }
  o.diagnostics += diag.items().size();
  for (const auto& d : diag.items())
    if (d.message.empty() || d.str().find('\n') != std::string::npos)
      o.violations.push_back("mapMaterial: empty or multi-line diagnostic");
  try {
    o.output += rawFileSummaryToJson(full.file).dump();
    o.output += writerHint(full.file);
  } catch (const std::exception& e) {
    o.violations.push_back(std::string("file summary JSON threw: ") + e.what());
  }
  return o;
}

Outcome gltfPipeline(std::span<const uint8_t> bytes, const std::string& filename, bool convert) {
  Outcome o;
  ReadResult full;
  readerChecks(bytes, filename, full, o);
  if (!full.ok) return o;
  Diagnostics diag(filename);
  From3dsResult r = sceneFrom3ds(full.file, diag);
  o.diagnostics += diag.items().size();
  checkScene(r, o.violations);
  if (convert) convertChecks(bytes, o);
  return o;
}

}  // namespace p3ds::fuzz
