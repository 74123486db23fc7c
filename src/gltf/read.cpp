// extras.phong read back from a written .gltf / .glb (tinygltf's loader; images neither kept nor
// decoded).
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

bool readGltfPhongMaterials(const fs::path& file, std::vector<Material>& out, std::string& error) {
  tinygltf::TinyGLTF tg;
  tg.SetImageLoader(noImageLoad, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  std::vector<uint8_t> bytes;
  if (!readFile(file, bytes, error)) return false;
  bool ok;
  const std::string base = file.parent_path().string();
  if (bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0)
    ok =
        tg.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), static_cast<unsigned>(bytes.size()), base);
  else
    ok = tg.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                static_cast<unsigned>(bytes.size()), base);
  if (!ok) {
    error = file.string() + ": " + err;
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
