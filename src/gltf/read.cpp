// Reading glTF files: the module's one loader (tinygltf's, images neither kept nor decoded), and
// extras.phong read back from a written .gltf / .glb.
#include <algorithm>
#include <cstring>

#include "core/file.h"
#include "core/paths.h"
#include "gltf/builder.h"
#include "schema/phong_json.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace p3ds {
namespace {

// Image loader for reading back: keep nothing, decode nothing (we only want extras).
bool noImageLoad(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                 void*) {
  return true;
}

}  // namespace

namespace gltf {

bool loadModel(const fs::path& file, tinygltf::Model& model, std::string& error) {
  tinygltf::TinyGLTF tg;
  tg.SetImageLoader(noImageLoad, nullptr);
  std::string err, warn;
  std::vector<uint8_t> bytes;
  if (!readFile(file, bytes, error)) return false;
  const std::string base = file.parent_path().empty() ? "." : file.parent_path().string();
  bool ok;
  if (bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0)
    ok =
        tg.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), static_cast<unsigned>(bytes.size()), base);
  else
    ok = tg.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                static_cast<unsigned>(bytes.size()), base);
  if (!ok) {
    std::string e = err.empty() ? "not a glTF 2.0 file" : err;
    e.erase(std::remove(e.begin(), e.end(), '\r'), e.end());
    std::replace(e.begin(), e.end(), '\n', ' ');
    while (!e.empty() && e.back() == ' ') e.pop_back();
    error = "invalid glTF: " + e;
    return false;
  }
  return true;
}

}  // namespace gltf

bool readGltfPhongMaterials(const fs::path& file, std::vector<Material>& out, std::string& error) {
  tinygltf::Model model;
  if (!gltf::loadModel(file, model, error)) {
    error = file.string() + ": " + error;
    return false;
  }
  out.clear();
  for (const tinygltf::Material& m : model.materials) {
    if (!m.extras.Has("phong")) {
      error = file.string() + ": material '" + m.name + "' has no extras.phong";
      return false;
    }
    json j = gltf::fromValue(m.extras.Get("phong"));
    Diagnostics d(file.string());
    out.push_back(materialFromJson(j, d, "materials[" + std::to_string(out.size()) + "].extras.phong"));
    if (d.hasErrors()) {
      error = d.items().front().str();
      return false;
    }
  }
  return true;
}

}  // namespace p3ds
