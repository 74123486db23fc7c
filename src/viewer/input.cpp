// The model and the view a page shows (viewer.h loadModel). A .3ds or scene file goes through
// the canonical Scene: the glTF writer turns it into a .glb (written to a private temporary
// folder and read back: the writer's contract is files, whole or absent), and the camera,
// lights, ambient and background the tracer would use go into the view JSON, turned into
// glTF's Y-up frame the same way the writer turns the geometry ((x, y, z) → (x, z, −y)).
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <glm/geometric.hpp>
#include <string>

#include "core/file.h"
#include "gltf/gltf_writer.h"
#include "reader/reader.h"
#include "scene/default_view.h"
#include "scene/from3ds.h"
#include "scene/instances.h"
#include "scene/mesh_shapes.h"
#include "scene/scene_json.h"
#include "schema/phong_json.h"
#include "schema/raw_json.h"
#include "tracer/geometry.h"
#include "viewer/viewer.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace p3ds::viewer {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

json vec(glm::vec3 v) { return json::array({v.x, v.y, v.z}); }

// Sphere tessellation for scene files: only the silhouette uses it (the shader intersects the
// sphere itself, assets/phong.frag), 1/128 of a turn per segment.
constexpr int kSphereRings = 64, kSphereSegments = 128;

// A temporary folder removed with everything in it when the object goes.
struct TempDir {
  fs::path path;
  TempDir() {
    std::error_code ec;
    fs::path base = fs::temp_directory_path(ec);
    if (ec) base = "/tmp";
    std::string templ = (base / "p3ds-view-XXXXXX").string();
    if (::mkdtemp(templ.data())) path = templ;
  }
  ~TempDir() {
    std::error_code ec;
    if (!path.empty()) fs::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

// The view JSON of a canonical scene (viewer.h; docs/VIEWER.md).
json viewOf(const Scene& scene, bool fitted_camera, bool fitted_lights, const json& spheres) {
  const bool zup = scene.up_axis == UpAxis::Z;
  auto conv = [zup](glm::vec3 v) { return zup ? glm::vec3(v.x, v.z, -v.y) : v; };
  json v;
  v["camera"] = {{"eye", vec(conv(scene.camera.eye))},
                 {"target", vec(conv(scene.camera.target))},
                 {"up", vec(conv(scene.camera.up))},
                 {"fov_deg", scene.camera.fov_deg},
                 {"fitted", fitted_camera}};
  json lights = json::array();
  for (const LightDesc& l : scene.lights) {
    if (l.type == LightDesc::Type::Point)
      lights.push_back({{"type", "point"}, {"position", vec(conv(l.position))}, {"color", vec(l.color)}});
    else
      lights.push_back(
          {{"type", "directional"}, {"direction", vec(conv(l.direction))}, {"color", vec(l.color)}});
  }
  v["lights"] = lights;
  v["lights_fitted"] = fitted_lights;
  v["ambient"] = vec(scene.ambient);
  v["background"] = vec(scene.image.background);
  v["image"] = {{"width", scene.image.width}, {"height", scene.image.height}};
  v["terms"] = {
      {"ambient", scene.term_ambient}, {"diffuse", scene.term_diffuse}, {"specular", scene.term_specular}};
  v["shadows"] = scene.shadows;
  v["spheres"] = spheres;
  return v;
}

// Scene → .glb bytes through the glTF writer.
bool toGlb(const Scene& scene, const std::vector<json>& source, const fs::path& in,
           const LoadOptions& options, std::vector<uint8_t>& out, Diagnostics& diag) {
  TempDir tmp;
  if (tmp.path.empty()) {
    diag.error("", "cannot create a temporary folder for the glTF conversion");
    return false;
  }
  GltfOptions go;
  go.binary = true;
  go.texture_folders.push_back(in.parent_path().empty() ? fs::path(".") : in.parent_path());
  for (const fs::path& p : options.texture_paths) go.texture_folders.push_back(p);
  go.inputs.push_back(in);
  const fs::path glb = tmp.path / "model.glb";
  GltfWriteResult wr = writeGltf(scene, source, glb, go, diag);
  if (!wr.ok) {
    diag.error("", "glTF conversion failed: " + wr.error);
    return false;
  }
  std::string err;
  if (!readFile(glb, out, err)) {
    diag.error("", "cannot read the converted model back: " + err);
    return false;
  }
  return true;
}

ExitCode load3ds(const fs::path& in, const LoadOptions& options, ViewerModel& out, Diagnostics& diag) {
  ReadResult rr = read3dsFile(in);
  diag.append(rr.diagnostics);
  if (!rr.ok) {
    if (!diag.hasErrors()) diag.error("", "not a .3ds/.mli file");
    return kExitBadInput;
  }
  From3dsResult fr = sceneFrom3ds(rr.file, diag);
  Scene& scene = fr.scene;
  scene.source_dir = in.parent_path().empty() ? "." : in.parent_path().string();
  const bool fitted_camera = !scene.has_camera, fitted_lights = scene.lights.empty();
  // The tracer's defaults for a .3ds (cmd_render.cpp): 512², and the view and key light fitted
  // to the scene as drawn at its first frame (every keyframer instance placed); the glTF keeps
  // the nodes and their animation.
  scene.image.width = scene.image.height = 512;
  Scene first = sceneAtFrame(scene, scene.first_frame);
  fitDefaultView(first);
  scene.camera = first.camera;
  scene.has_camera = first.has_camera;
  scene.lights = first.lights;
  scene.ambient = first.ambient;
  std::vector<json> source;
  for (int i : fr.material_source)
    source.push_back(i >= 0 ? rawMaterialToJson(rr.file.materials[static_cast<size_t>(i)]) : json());
  if (!toGlb(scene, source, in, options, out.gltf, diag)) return kExitBadInput;
  out.binary = true;
  out.view = viewOf(scene, fitted_camera, fitted_lights, json::array());
  if (scene.last_frame > scene.first_frame && !scene.nodes.empty())
    out.view["frames"] = {
        {"first", scene.first_frame}, {"last", scene.last_frame}, {"fps", GltfOptions{}.fps}};
  return kExitOk;
}

ExitCode loadSceneJson(const fs::path& in, const LoadOptions& options, ViewerModel& out, Diagnostics& diag) {
  Scene scene;
  if (!readSceneJson(in, scene, diag)) return kExitBadInput;
  json spheres = json::array();
  int index = 0;
  for (const ObjectDesc& o : scene.objects) {
    ++index;
    if (o.type == ObjectDesc::Type::Mesh) continue;  // already in scene.meshes
    TriMesh m;
    if (o.type == ObjectDesc::Type::Sphere) {
      m = uvSphereMesh(o.center, o.radius, kSphereRings, kSphereSegments);
      m.name = "p3ds_sphere_" + std::to_string(index);
      spheres.push_back({{"node", m.name}, {"center", vec(o.center)}, {"radius", o.radius}});
    } else {
      m = boxMesh(glm::vec3(0.0f), glm::abs(o.size));
      const glm::mat3 R = rotationXYZ(o.rotation_deg);
      for (auto& p : m.positions) p = o.center + R * p;
      for (auto& n : m.normals) n = glm::normalize(R * n);
      m.name = "p3ds_box_" + std::to_string(index);
    }
    for (auto& p : m.primitives) p.material = o.material;
    scene.meshes.push_back(std::move(m));
  }
  scene.objects.clear();
  if (!toGlb(scene, {}, in, options, out.gltf, diag)) return kExitBadInput;
  out.binary = true;
  out.view = viewOf(scene, false, false, spheres);
  return kExitOk;
}

// A .gltf's external buffers and images (relative URIs inside its folder) as data: URIs.
ExitCode loadGltf(const fs::path& in, ViewerModel& out, Diagnostics& diag) {
  std::vector<uint8_t> bytes;
  std::string err;
  if (!readFile(in, bytes, err)) {
    diag.error("", err);
    return kExitBadInput;
  }
  if (bytes.size() >= 4 && bytes[0] == 'g' && bytes[1] == 'l' && bytes[2] == 'T' && bytes[3] == 'F') {
    out.gltf = std::move(bytes);
    out.binary = true;
    out.view = json::object();
    return kExitOk;
  }
  json j = json::parse(bytes.begin(), bytes.end(), nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("asset")) {
    diag.error("", "not a glTF file (neither a .glb nor glTF JSON with an \"asset\")");
    return kExitBadInput;
  }
  const fs::path dir = in.parent_path().empty() ? fs::path(".") : in.parent_path();
  std::error_code ec;
  const fs::path dir_abs = fs::weakly_canonical(dir, ec);
  for (const char* key : {"buffers", "images"}) {
    if (!j.contains(key) || !j[key].is_array()) continue;
    for (size_t i = 0; i < j[key].size(); ++i) {
      json& e = j[key][i];
      if (!e.is_object() || !e.contains("uri") || !e["uri"].is_string()) continue;
      const std::string uri = e["uri"].get<std::string>();
      if (uri.rfind("data:", 0) == 0) continue;
      const std::string where = std::string(key) + "[" + std::to_string(i) + "].uri";
      // Percent-decoding: glTF URIs are RFC 3986 references.
      std::string name;
      for (size_t k = 0; k < uri.size(); ++k) {
        if (uri[k] == '%' && k + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[k + 1])) &&
            std::isxdigit(static_cast<unsigned char>(uri[k + 2]))) {
          name += static_cast<char>(std::stoi(uri.substr(k + 1, 2), nullptr, 16));
          k += 2;
        } else {
          name += uri[k];
        }
      }
      const fs::path p = fs::weakly_canonical(dir / name, ec);
      const std::string rel = p.lexically_relative(dir_abs).string();
      if (ec || name.find("://") != std::string::npos || rel.empty() || rel.rfind("..", 0) == 0) {
        diag.error(where,
                   "\"" + uri + "\" is outside the model's folder; the viewer embeds only files beside it");
        return kExitUnsupported;
      }
      std::vector<uint8_t> data;
      if (!readFile(p, data, err)) {
        diag.error(where, "\"" + uri + "\": " + err);
        return kExitBadInput;
      }
      std::string mime = "application/octet-stream";
      if (e.contains("mimeType") && e["mimeType"].is_string()) mime = e["mimeType"].get<std::string>();
      const std::string ext = lower(p.extension().string());
      if (ext == ".png") mime = "image/png";
      if (ext == ".jpg" || ext == ".jpeg") mime = "image/jpeg";
      e["uri"] = "data:" + mime + ";base64," +
                 base64(std::string_view(reinterpret_cast<const char*>(data.data()), data.size()));
    }
  }
  const std::string text = j.dump();
  out.gltf.assign(text.begin(), text.end());
  out.binary = false;
  out.view = json::object();
  return kExitOk;
}

}  // namespace

std::string livePanelHtml(const Scene& scene, const std::string& title, const std::string& parameter) {
  json spheres = json::array();
  json material = json::object();
  for (const ObjectDesc& o : scene.objects) {
    if (o.type != ObjectDesc::Type::Sphere) continue;
    spheres.push_back({{"center", vec(o.center)}, {"radius", o.radius}});
    if (material.empty() && o.material >= 0 && static_cast<size_t>(o.material) < scene.materials.size())
      material = materialToJson(scene.materials[static_cast<size_t>(o.material)]);
  }
  json spec = viewOf(scene, false, false, spheres);
  spec["image"]["background"] = vec(scene.image.background);
  spec["title"] = title;
  spec["parameter"] = parameter;
  spec["material"] = material;
  return "<div class=\"p3ds-live\"><script type=\"application/json\">" + scriptSafeJson(spec) +
         "</script></div>\n";
}

std::string liveScripts() { return styleBlock() + moduleBlocks("p3ds/gallery.js"); }

ExitCode loadModel(const fs::path& in, const LoadOptions& options, ViewerModel& out, Diagnostics& diag) {
  out.title = in.filename().string();
  const std::string ext = lower(in.extension().string());
  if (ext == ".gltf" || ext == ".glb") return loadGltf(in, out, diag);
  if (ext == ".json") return loadSceneJson(in, options, out, diag);
  return load3ds(in, options, out, diag);
}

}  // namespace p3ds::viewer
