// Scene JSON reader (docs/SCENE.md) with nlohmann_json. Validation is a separate pass over the parsed
// document, key by key, so that every error names the key's path (cgltf's parse/validate split).
#include "scene/scene_json.h"

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "core/file.h"
#include "reader/reader.h"
#include "scene/from3ds.h"
#include "scene/mesh_shapes.h"
#include "schema/json_checks.h"
#include "schema/phong_json.h"

namespace p3ds {

namespace {

// The most triangles a scene file's tessellated spheres may hold together (16 of the largest).
constexpr uint64_t kMaxTessellatedTriangles = uint64_t{1} << 24;

using nlohmann::json;

class Checker : public JsonChecks {
 public:
  explicit Checker(Diagnostics& diag) : JsonChecks(diag) {}
  // Reports every key not in `allowed`.
  void keys(const json& obj, const std::string& where, std::initializer_list<const char*> allowed) {
    allowOnly(obj, where, allowed);
  }
  bool number(const json& v, const std::string& where, float& out, double lo, double hi,
              bool lo_open = false) {
    if (!v.is_number()) {
      error(where, "expected a number, got " + typeName(v));
      return false;
    }
    const double d = v.get<double>();
    if (!std::isfinite(d) || d < lo || d > hi || (lo_open && d <= lo)) {
      error(where,
            "value " + v.dump() + " out of range " + (lo_open ? "(" : "[") + fmt(lo) + ", " + fmt(hi) + "]");
      return false;
    }
    out = static_cast<float>(d);
    return true;
  }
  bool integer(const json& v, const std::string& where, int& out, long long lo, long long hi) {
    if (!v.is_number_integer() && !(v.is_number_float() && std::floor(v.get<double>()) == v.get<double>())) {
      error(where, "expected an integer, got " + (v.is_number() ? v.dump() : typeName(v)));
      return false;
    }
    const double d = v.get<double>();
    if (d < static_cast<double>(lo) || d > static_cast<double>(hi)) {
      error(where,
            "value " + v.dump() + " out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
      return false;
    }
    out = static_cast<int>(d);
    return true;
  }
  bool vec3(const json& v, const std::string& where, glm::vec3& out, double lo = -1e30, double hi = 1e30,
            bool lo_open = false) {
    if (!v.is_array() || v.size() != 3) {
      error(where, "expected an array of 3 numbers, got " +
                       (v.is_array() ? "an array of " + std::to_string(v.size()) : typeName(v)));
      return false;
    }
    glm::vec3 r;
    bool good = true;
    for (size_t i = 0; i < 3; ++i)
      good = number(v[i], where + "[" + std::to_string(i) + "]", r[static_cast<int>(i)], lo, hi, lo_open) &&
             good;
    if (good) out = r;
    return good;
  }

 private:
  static std::string fmt(double d) {
    if (d <= -1e29) return "-inf";
    if (d >= 1e29) return "inf";
    std::string s = std::to_string(d);
    while (s.size() > 1 && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  }
};

void readCamera(Checker& c, const json& j, CameraDesc& cam) {
  if (!c.object(j, "camera")) return;
  c.keys(j, "camera", {"eye", "target", "up", "fov_deg"});
  if (j.contains("eye")) c.vec3(j["eye"], "camera.eye", cam.eye);
  if (j.contains("target")) c.vec3(j["target"], "camera.target", cam.target);
  if (j.contains("up")) c.vec3(j["up"], "camera.up", cam.up);
  if (j.contains("fov_deg")) c.number(j["fov_deg"], "camera.fov_deg", cam.fov_deg, 0.0, 179.0, true);
  const glm::vec3 d = cam.target - cam.eye;
  if (!(glm::vec3(d.x * d.x, d.y * d.y, d.z * d.z) != glm::vec3(0.0f)))
    c.error("camera", "eye and target are the same point");
  else {
    const glm::vec3 cr(d.y * cam.up.z - d.z * cam.up.y, d.z * cam.up.x - d.x * cam.up.z,
                       d.x * cam.up.y - d.y * cam.up.x);
    if (cr.x == 0.0f && cr.y == 0.0f && cr.z == 0.0f)
      c.error("camera.up", "up is zero or parallel to the view direction");
  }
}

void readImage(Checker& c, const json& j, ImageDesc& img) {
  if (!c.object(j, "image")) return;
  c.keys(j, "image", {"width", "height", "spp", "background", "checker"});
  if (j.contains("width")) c.integer(j["width"], "image.width", img.width, 1, kMaxImageSide);
  if (j.contains("height")) c.integer(j["height"], "image.height", img.height, 1, kMaxImageSide);
  if (static_cast<long long>(img.width) * img.height > kMaxImagePixels)
    c.error("image", "width × height = " + std::to_string(static_cast<long long>(img.width) * img.height) +
                         " pixels exceeds the limit of " + std::to_string(kMaxImagePixels));
  if (j.contains("spp")) c.integer(j["spp"], "image.spp", img.spp, 1, kMaxSpp);
  if (j.contains("background")) c.vec3(j["background"], "image.background", img.background, 0.0, 1e6);
  if (j.contains("checker")) c.boolean(j["checker"], "image.checker", img.checker);
}

void readLights(Checker& c, const json& j, std::vector<LightDesc>& lights) {
  if (!j.is_array()) {
    c.error("lights", "expected an array, got " + Checker::typeName(j));
    return;
  }
  for (size_t i = 0; i < j.size(); ++i) {
    const std::string where = "lights[" + std::to_string(i) + "]";
    const json& l = j[i];
    if (!c.object(l, where)) continue;
    LightDesc d;
    std::string type;
    if (!l.contains("type")) {
      c.error(where + ".type", "missing (\"point\" or \"directional\")");
      continue;
    }
    if (!c.string(l["type"], where + ".type", type)) continue;
    if (type == "point") {
      d.type = LightDesc::Type::Point;
      c.keys(l, where, {"type", "position", "color", "multiplier"});
      if (l.contains("position"))
        c.vec3(l["position"], where + ".position", d.position);
      else
        c.error(where + ".position", "missing (a point light needs a position)");
    } else if (type == "directional") {
      d.type = LightDesc::Type::Directional;
      c.keys(l, where, {"type", "direction", "color", "multiplier"});
      if (l.contains("direction")) {
        if (c.vec3(l["direction"], where + ".direction", d.direction) && d.direction == glm::vec3(0.0f))
          c.error(where + ".direction", "zero vector");
      } else {
        c.error(where + ".direction", "missing (a directional light needs a direction)");
      }
    } else {
      c.error(where + ".type", "unknown light type \"" + type + "\" (expected \"point\" or \"directional\")");
      continue;
    }
    if (l.contains("color")) c.vec3(l["color"], where + ".color", d.color, 0.0, 1e6);
    float mult = 1.0f;
    if (l.contains("multiplier")) c.number(l["multiplier"], where + ".multiplier", mult, 0.0, 1e6);
    d.color *= mult;
    lights.push_back(d);
  }
}

// Merges a .3ds file's meshes and materials into `scene`.
void merge3ds(Checker& c, const json& o, const std::string& where, const std::filesystem::path& base_dir,
              Scene& scene, int material_override) {
  std::string file;
  if (!o.contains("file")) {
    c.error(where + ".file", "missing (a \"3ds\" object needs a file)");
    return;
  }
  if (!c.string(o["file"], where + ".file", file)) return;
  const std::filesystem::path rel(file);
  bool bad = rel.empty() || rel.is_absolute();
  for (const auto& part : rel)
    if (part == "..") bad = true;
  if (bad) {
    c.error(where + ".file", "\"" + file + "\" must be a relative path inside the scene's folder");
    return;
  }
  std::string up = "z";
  if (o.contains("up") && c.string(o["up"], where + ".up", up) && up != "z" && up != "y")
    c.error(where + ".up", "expected \"z\" or \"y\", got \"" + up + "\"");
  glm::vec3 offset(0.0f);
  float scale = 1.0f;
  if (o.contains("offset")) c.vec3(o["offset"], where + ".offset", offset);
  if (o.contains("scale")) c.number(o["scale"], where + ".scale", scale, 0.0, 1e6, true);
  if (!c.ok()) return;

  const std::filesystem::path path = base_dir / rel;
  ReadResult rr = read3dsFile(path);
  Diagnostics sub(path.string());
  if (!rr.ok) {
    std::string why =
        rr.diagnostics.items().empty() ? "not a .3ds file" : rr.diagnostics.items().back().str();
    c.error(where + ".file", "cannot read \"" + file + "\": " + why);
    return;
  }
  From3dsResult fr = sceneFrom3ds(rr.file, sub);
  for (const auto& d : rr.diagnostics.items())
    if (d.severity != Severity::Info)
      c.diag().add(Severity::Warning, d.offset, where + " (" + file + ") " + d.where, d.message);
  for (const auto& d : sub.items())
    if (d.severity != Severity::Info)
      c.diag().add(Severity::Warning, d.offset, where + " (" + file + ") " + d.where, d.message);
  const int mat_base = static_cast<int>(scene.materials.size());
  if (material_override < 0)
    for (auto& m : fr.scene.materials) scene.materials.push_back(std::move(m));
  for (auto& mesh : fr.scene.meshes) {
    for (auto& p : mesh.positions) {
      glm::vec3 q = up == "z" ? glm::vec3(p.x, p.z, -p.y) : p;
      p = q * scale + offset;
    }
    if (up == "z")
      for (auto& n : mesh.normals) n = glm::vec3(n.x, n.z, -n.y);
    for (auto& prim : mesh.primitives)
      prim.material =
          material_override >= 0 ? material_override : (prim.material >= 0 ? prim.material + mat_base : -1);
    ObjectDesc od;
    od.type = ObjectDesc::Type::Mesh;
    od.mesh = static_cast<int>(scene.meshes.size());
    scene.meshes.push_back(std::move(mesh));
    scene.objects.push_back(od);
  }
}

}  // namespace

bool sceneFromJsonText(const std::string& text, const std::filesystem::path& base_dir, Scene& out,
                       Diagnostics& diag) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {  // parse errors, and out_of_range for numbers such as 1e9990
    std::string msg = e.what();
    if (auto p = msg.find("] "); p != std::string::npos) msg = msg.substr(p + 2);
    diag.error("", "invalid JSON: " + msg);
    return false;
  }
  Checker c(diag);
  Scene scene;
  scene.up_axis = UpAxis::Y;
  scene.source_dir = base_dir.string();
  if (!c.object(doc, "(document)")) return false;
  c.keys(doc, "",
         {"camera", "image", "ambient", "shadows", "shading", "terms", "lights", "materials", "objects"});
  if (doc.contains("camera")) readCamera(c, doc["camera"], scene.camera);
  if (doc.contains("image")) readImage(c, doc["image"], scene.image);
  if (doc.contains("ambient")) c.vec3(doc["ambient"], "ambient", scene.ambient, 0.0, 1e6);
  if (doc.contains("shadows")) c.boolean(doc["shadows"], "shadows", scene.shadows);
  if (doc.contains("shading")) {
    std::string s;
    if (c.string(doc["shading"], "shading", s)) {
      if (s == "pixel")
        scene.shading = Shading::Pixel;
      else if (s == "vertex")
        scene.shading = Shading::Vertex;
      else
        c.error("shading", "unknown shading \"" + s + "\" (expected \"pixel\" or \"vertex\")");
    }
  }
  if (doc.contains("terms")) {
    const json& t = doc["terms"];
    if (!t.is_array() || t.empty()) {
      c.error("terms", "expected a non-empty array of \"ambient\", \"diffuse\", \"specular\"");
    } else {
      scene.term_ambient = scene.term_diffuse = scene.term_specular = false;
      for (size_t i = 0; i < t.size(); ++i) {
        std::string s;
        const std::string where = "terms[" + std::to_string(i) + "]";
        if (!c.string(t[i], where, s)) continue;
        if (s == "ambient")
          scene.term_ambient = true;
        else if (s == "diffuse")
          scene.term_diffuse = true;
        else if (s == "specular")
          scene.term_specular = true;
        else
          c.error(where, "unknown term \"" + s + "\" (expected ambient, diffuse or specular)");
      }
    }
  }
  if (doc.contains("lights")) readLights(c, doc["lights"], scene.lights);

  std::map<std::string, int> by_name;
  if (doc.contains("materials")) {
    const json& mats = doc["materials"];
    if (c.object(mats, "materials")) {
      for (auto it = mats.begin(); it != mats.end(); ++it) {
        const std::string where = "materials." + it.key();
        if (!c.object(it.value(), where)) continue;
        const size_t errors_before = diag.count(Severity::Error);
        Material m = materialFromJson(it.value(), diag, where);
        if (diag.count(Severity::Error) > errors_before) {
          c.error(where, "invalid material");
          continue;
        }
        m.name = it.key();
        by_name[it.key()] = static_cast<int>(scene.materials.size());
        scene.materials.push_back(std::move(m));
      }
    }
  }
  int default_material = -1;
  auto materialFor = [&](const json& o, const std::string& where) -> int {
    if (!o.contains("material")) {
      if (default_material < 0) {
        Material m;
        m.name = "3ds Max default";
        default_material = static_cast<int>(scene.materials.size());
        scene.materials.push_back(m);
      }
      return default_material;
    }
    std::string name;
    if (!c.string(o["material"], where + ".material", name)) return -1;
    auto f = by_name.find(name);
    if (f == by_name.end()) {
      c.error(where + ".material", "no material named \"" + name + "\" in \"materials\"");
      return -1;
    }
    return f->second;
  };

  if (doc.contains("objects")) {
    const json& objs = doc["objects"];
    if (!objs.is_array()) {
      c.error("objects", "expected an array, got " + Checker::typeName(objs));
    } else {
      uint64_t tessellated = 0;  // triangles of the tessellated spheres so far
      struct Tessellated {
        size_t mesh;
        ObjectDesc sphere;
        int rings, segments;
      };
      std::vector<Tessellated> spheres;
      for (size_t i = 0; i < objs.size(); ++i) {
        const std::string where = "objects[" + std::to_string(i) + "]";
        const json& o = objs[i];
        if (!c.object(o, where)) continue;
        std::string type;
        if (!o.contains("type")) {
          c.error(where + ".type", "missing (\"sphere\", \"box\" or \"3ds\")");
          continue;
        }
        if (!c.string(o["type"], where + ".type", type)) continue;
        ObjectDesc od;
        if (type == "sphere") {
          od.type = ObjectDesc::Type::Sphere;
          c.keys(o, where, {"type", "center", "radius", "material", "tessellation"});
          if (o.contains("center")) c.vec3(o["center"], where + ".center", od.center);
          if (o.contains("radius")) c.number(o["radius"], where + ".radius", od.radius, 0.0, 1e15, true);
          od.material = materialFor(o, where);
          if (!o.contains("tessellation")) {
            scene.objects.push_back(od);
            continue;
          }
          // A UV-sphere mesh in place of the analytic sphere.
          const json& t = o["tessellation"];
          int rings = 0, segments = 0;
          if (!t.is_array() || t.size() != 2) {
            c.error(where + ".tessellation",
                    "expected [rings, segments], got " +
                        (t.is_array() ? "an array of " + std::to_string(t.size()) : Checker::typeName(t)));
          } else if (c.integer(t[0], where + ".tessellation[0]", rings, 2, 512) &&
                     c.integer(t[1], where + ".tessellation[1]", segments, 3, 1024) && c.ok()) {
            // A bound on the whole file's tessellated triangles: one sphere is at most 1 M of
            // them (~30 MB), and a short file may list thousands of spheres. The meshes are
            // built once the whole file has passed its checks.
            tessellated += 2 * static_cast<uint64_t>(rings) * static_cast<uint64_t>(segments);
            if (tessellated > kMaxTessellatedTriangles) {
              c.error(where + ".tessellation", "the file's tessellated spheres pass " +
                                                   std::to_string(kMaxTessellatedTriangles) + " triangles");
              continue;
            }
            ObjectDesc mo;
            mo.type = ObjectDesc::Type::Mesh;
            mo.mesh = static_cast<int>(scene.meshes.size());
            scene.meshes.emplace_back();  // filled below
            spheres.push_back({static_cast<size_t>(mo.mesh), od, rings, segments});
            scene.objects.push_back(mo);
          }
        } else if (type == "box") {
          od.type = ObjectDesc::Type::Box;
          c.keys(o, where, {"type", "center", "size", "rotation_deg", "material"});
          if (o.contains("center")) c.vec3(o["center"], where + ".center", od.center);
          if (o.contains("size")) c.vec3(o["size"], where + ".size", od.size, 0.0, 1e15, true);
          if (o.contains("rotation_deg"))
            c.vec3(o["rotation_deg"], where + ".rotation_deg", od.rotation_deg, -1e6, 1e6);
          od.material = materialFor(o, where);
          scene.objects.push_back(od);
        } else if (type == "3ds") {
          c.keys(o, where, {"type", "file", "material", "up", "offset", "scale"});
          const int mat = o.contains("material") ? materialFor(o, where) : -1;
          merge3ds(c, o, where, base_dir, scene, mat);
        } else {
          c.error(where + ".type",
                  "unknown object type \"" + type + "\" (expected \"sphere\", \"box\" or \"3ds\")");
        }
      }
      for (const Tessellated& t : spheres) {
        if (!c.ok()) break;
        TriMesh mesh = uvSphereMesh(t.sphere.center, t.sphere.radius, t.rings, t.segments);
        mesh.primitives[0].material = t.sphere.material;
        scene.meshes[t.mesh] = std::move(mesh);
      }
    }
  }
  if (!c.ok()) return false;
  out = std::move(scene);
  return true;
}

bool readSceneJson(const std::filesystem::path& path, Scene& out, Diagnostics& diag) {
  std::vector<uint8_t> bytes;
  std::string err;
  if (!readFile(path, bytes, err, uint64_t{64} << 20)) {
    diag.error("", err);
    return false;
  }
  std::filesystem::path dir = path.parent_path();
  if (dir.empty()) dir = ".";
  return sceneFromJsonText(std::string(bytes.begin(), bytes.end()), dir, out, diag);
}

}  // namespace p3ds
