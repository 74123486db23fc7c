// libFuzzer target: the scene JSON reader (scene/scene_json.h, docs/SCENE.md) on arbitrary text.
// Invariants: a rejected scene has an error diagnostic; an accepted one has its image size and
// sample count inside the stated limits, finite camera/lights/materials, and object indices in
// range. File names in the scene resolve inside an empty temporary folder, so a fuzzed
// "3ds" object can read nothing.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "scene/scene_json.h"

namespace {

const std::filesystem::path& baseDir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / "p3ds_fuzz_scene_json";
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

bool finite3(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "invariant violated: %s\n", what.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  p3ds::Scene scene;
  p3ds::Diagnostics diag("fuzz.json");
  bool ok = p3ds::sceneFromJsonText(text, baseDir(), scene, diag);
  for (const auto& d : diag.items()) {
    if (d.message.empty()) fail("a diagnostic without a message");
    if (d.str().find('\n') != std::string::npos) fail("a multi-line diagnostic: " + d.str());
  }
  if (!ok) {
    if (!diag.hasErrors()) fail("rejected without an error diagnostic");
    return 0;
  }
  const auto& im = scene.image;
  if (im.width < 1 || im.height < 1 || im.width > p3ds::kMaxImageSide || im.height > p3ds::kMaxImageSide ||
      static_cast<long long>(im.width) * im.height > p3ds::kMaxImagePixels)
    fail("image size " + std::to_string(im.width) + "x" + std::to_string(im.height) + " accepted");
  if (im.spp < 1 || im.spp > p3ds::kMaxSpp) fail("spp " + std::to_string(im.spp) + " accepted");
  if (!finite3(scene.camera.eye) || !finite3(scene.camera.target) || !finite3(scene.camera.up) ||
      !(scene.camera.fov_deg > 0 && scene.camera.fov_deg < 180))
    fail("non-finite camera or fov out of (0, 180)");
  if (!finite3(scene.ambient) || !finite3(im.background)) fail("non-finite ambient/background");
  for (const auto& l : scene.lights)
    if (!finite3(l.position) || !finite3(l.direction) || !finite3(l.color)) fail("non-finite light");
  for (const auto& m : scene.materials)
    if (!finite3(m.diffuse) || !finite3(m.ambient) || !finite3(m.specular) ||
        !std::isfinite(m.specular_level) || !std::isfinite(m.glossiness) || !std::isfinite(m.opacity) ||
        !std::isfinite(m.soften))
      fail("non-finite material '" + m.name + "'");
  for (const auto& o : scene.objects) {
    if (o.type != p3ds::ObjectDesc::Type::Mesh &&
        (o.material < 0 || static_cast<size_t>(o.material) >= scene.materials.size()))
      fail("object material index out of range");
    if (o.type == p3ds::ObjectDesc::Type::Sphere && !(o.radius > 0 && std::isfinite(o.radius)))
      fail("bad radius accepted");
    if (o.type == p3ds::ObjectDesc::Type::Mesh &&
        (o.mesh < 0 || static_cast<size_t>(o.mesh) >= scene.meshes.size()))
      fail("object mesh index out of range");
  }
  return 0;
}
