// glTF 2.0 → canonical Scene for the previewer (gltf/gltf_reader.h).
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <optional>

#include "core/file.h"
#include "gltf/accessor_reader.h"
#include "gltf/builder.h"
#include "gltf/gltf_reader.h"
#include "model/gltf_brdf.h"
#include "schema/phong_json.h"

namespace fs = std::filesystem;

namespace p3ds {
namespace {

// extras.color_3ds of a light this project wrote: three finite numbers ≥ 0, else none.
std::optional<glm::vec3> color3ds(const tinygltf::Value& extras) {
  if (!extras.IsObject() || !extras.Has("color_3ds")) return std::nullopt;
  const tinygltf::Value& a = extras.Get("color_3ds");
  if (!a.IsArray() || a.ArrayLen() != 3) return std::nullopt;
  glm::vec3 c;
  for (int k = 0; k < 3; ++k) {
    const tinygltf::Value& v = a.Get(k);
    if (!v.IsNumber()) return std::nullopt;
    const double x = v.GetNumberAsDouble();
    if (!(x >= 0.0 && x <= 1e6)) return std::nullopt;
    c[k] = static_cast<float>(x);
  }
  return c;
}

double extNumber(const tinygltf::Value& obj, const char* key, double fallback) {
  if (!obj.IsObject() || !obj.Has(key)) return fallback;
  const tinygltf::Value& v = obj.Get(key);
  return v.IsNumber() ? v.GetNumberAsDouble() : fallback;
}

glm::vec3 extVec3(const tinygltf::Value& obj, const char* key, glm::vec3 fallback) {
  if (!obj.IsObject() || !obj.Has(key)) return fallback;
  const tinygltf::Value& v = obj.Get(key);
  if (!v.IsArray() || v.ArrayLen() != 3) return fallback;
  glm::vec3 r;
  for (int i = 0; i < 3; ++i) {
    if (!v.Get(i).IsNumber()) return fallback;
    r[i] = static_cast<float>(v.Get(i).GetNumberAsDouble());
  }
  return r;
}

GltfPbr pbrOfMaterial(const tinygltf::Material& m) {
  GltfPbr g;
  const auto& pm = m.pbrMetallicRoughness;
  if (pm.baseColorFactor.size() == 4) {
    g.base_color = glm::vec3(pm.baseColorFactor[0], pm.baseColorFactor[1], pm.baseColorFactor[2]);
    g.alpha = static_cast<float>(pm.baseColorFactor[3]);
  }
  g.metallic = static_cast<float>(pm.metallicFactor);
  g.roughness = static_cast<float>(pm.roughnessFactor);
  g.blend = m.alphaMode == "BLEND";
  if (m.emissiveFactor.size() == 3)
    g.emissive = glm::vec3(m.emissiveFactor[0], m.emissiveFactor[1], m.emissiveFactor[2]);
  if (auto it = m.extensions.find("KHR_materials_specular"); it != m.extensions.end()) {
    g.specular = static_cast<float>(extNumber(it->second, "specularFactor", 1.0));
    g.specular_color = extVec3(it->second, "specularColorFactor", glm::vec3(1.0f));
  }
  if (auto it = m.extensions.find("KHR_materials_ior"); it != m.extensions.end())
    g.ior = static_cast<float>(extNumber(it->second, "ior", 1.5));
  if (auto it = m.extensions.find("KHR_materials_emissive_strength"); it != m.extensions.end())
    g.emissive *= static_cast<float>(extNumber(it->second, "emissiveStrength", 1.0));
  return g;
}

// A material's baseColorTexture as the reader uses it: the UV set and the KHR_texture_transform
// (glTF UV space, applied to the mesh's UVs at read time).
struct BaseTexture {
  bool present = false;
  int tex_coord = 0;
  glm::dvec2 offset{0.0}, scale{1.0};
  double rotation = 0.0;
};

std::string percentDecoded(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    auto hex = [](char c) {
      return std::isxdigit(static_cast<unsigned char>(c)) ? std::stoi(std::string(1, c), nullptr, 16) : -1;
    };
    if (s[i] == '%' && i + 2 < s.size() && hex(s[i + 1]) >= 0 && hex(s[i + 2]) >= 0) {
      out.push_back(static_cast<char>(hex(s[i + 1]) * 16 + hex(s[i + 2])));
      i += 2;
    } else {
      out.push_back(s[i]);
    }
  }
  return out;
}

// The base colour texture of `gm` into m.maps[Diffuse] (an image file beside the model; amount 1 and
// a white Phong diffuse, so the hit's diffuse colour is the texel) and `bt`. Embedded images
// (data URIs, buffer views) are not previewed: a warning, and the factor alone.
void baseTextureOf(const tinygltf::Model& model, const tinygltf::Material& gm, Material& m, BaseTexture& bt,
                   Diagnostics& diag, const std::string& where) {
  const tinygltf::TextureInfo& ti = gm.pbrMetallicRoughness.baseColorTexture;
  if (ti.index < 0) return;
  if (static_cast<size_t>(ti.index) >= model.textures.size()) {
    diag.warn(where, "baseColorTexture " + std::to_string(ti.index) + " does not exist: ignored");
    return;
  }
  const tinygltf::Texture& tx = model.textures[static_cast<size_t>(ti.index)];
  if (tx.source < 0 || static_cast<size_t>(tx.source) >= model.images.size()) {
    diag.warn(where, "baseColorTexture has no image: ignored");
    return;
  }
  const tinygltf::Image& img = model.images[static_cast<size_t>(tx.source)];
  if (img.uri.empty() || img.uri.rfind("data:", 0) == 0) {
    diag.warn(where, "embedded base colour image not previewed: the base colour factor alone is shaded");
    return;
  }
  TextureMap map;
  map.file = percentDecoded(img.uri);
  map.amount = 1.0f;
  if (tx.sampler >= 0 && static_cast<size_t>(tx.sampler) < model.samplers.size()) {
    const int wrap = model.samplers[static_cast<size_t>(tx.sampler)].wrapS;
    map.tiling = wrap == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT ? Tiling::Mirror
                 : wrap == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE ? Tiling::Clamp
                                                               : Tiling::Wrap;
  }
  m.map(MapChannel::Diffuse) = map;
  m.diffuse = glm::vec3(1.0f);
  bt.present = true;
  bt.tex_coord = std::max(ti.texCoord, 0);
  if (auto it = ti.extensions.find("KHR_texture_transform"); it != ti.extensions.end()) {
    const tinygltf::Value& t = it->second;
    if (t.Has("offset") && t.Get("offset").IsArray() && t.Get("offset").ArrayLen() == 2)
      bt.offset = {t.Get("offset").Get(0).GetNumberAsDouble(), t.Get("offset").Get(1).GetNumberAsDouble()};
    if (t.Has("scale") && t.Get("scale").IsArray() && t.Get("scale").ArrayLen() == 2)
      bt.scale = {t.Get("scale").Get(0).GetNumberAsDouble(), t.Get("scale").Get(1).GetNumberAsDouble()};
    bt.rotation = extNumber(t, "rotation", 0.0);
    const double tc = extNumber(t, "texCoord", -1.0);
    if (tc >= 0.0) bt.tex_coord = static_cast<int>(tc);
  }
}

glm::dmat4 nodeLocalMatrix(const tinygltf::Node& n) {
  if (n.matrix.size() == 16) {
    glm::dmat4 M;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) M[c][r] = n.matrix[static_cast<size_t>(c * 4 + r)];
    return M;
  }
  glm::dmat4 T(1.0), R(1.0), S(1.0);
  if (n.translation.size() == 3) T[3] = glm::dvec4(n.translation[0], n.translation[1], n.translation[2], 1.0);
  if (n.rotation.size() == 4) {
    const glm::dquat q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);  // (w, x, y, z)
    R = glm::dmat4(glm::mat3_cast(glm::normalize(q)));
  }
  if (n.scale.size() == 3)
    S = glm::dmat4(
        glm::dmat3(glm::dvec3(n.scale[0], 0, 0), glm::dvec3(0, n.scale[1], 0), glm::dvec3(0, 0, n.scale[2])));
  return T * R * S;
}

struct SceneReader {
  SceneReader(const tinygltf::Model& m, Scene& s, Diagnostics& d) : model(m), scene(s), diag(d) {}
  const tinygltf::Model& model;
  Scene& scene;
  Diagnostics& diag;
  std::string error;
  gltf::AccessorReader acc{model, error};
  int default_material = -1;  // index in scene.materials of glTF's default material, when needed
  std::vector<int> material_slot;
  std::vector<BaseTexture> base_texture;  // per glTF material
  bool warned_points = false, warned_point_light = false;
  std::vector<uint8_t> visited;  // per node: a node reached twice has two parents or is in a cycle
  int depth = 0;

  int materialFor(int gltf_index) {
    if (gltf_index >= 0 && static_cast<size_t>(gltf_index) < material_slot.size())
      return material_slot[static_cast<size_t>(gltf_index)];
    if (default_material < 0) {
      Material m;
      m.name = "glTF default";
      m.gltf = GltfPbr{};  // baseColor 1, metallic 1, roughness 1
      scene.materials.push_back(m);
      default_material = static_cast<int>(scene.materials.size() - 1);
    }
    return default_material;
  }

  bool mesh(const tinygltf::Mesh& gm, const glm::dmat4& W, const std::string& node_name) {
    TriMesh tm;
    tm.name = node_name.empty() ? gm.name : node_name;
    const glm::dmat3 W3(W);
    const glm::dmat3 Nm = glm::transpose(glm::inverse(W3));
    const bool mirror = glm::determinant(W3) < 0.0;
    bool any_uv = false;
    for (size_t pi = 0; pi < gm.primitives.size(); ++pi) {
      const tinygltf::Primitive& p = gm.primitives[pi];
      const std::string what = "mesh '" + gm.name + "' primitive " + std::to_string(pi);
      const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
      if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
          mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        if (!warned_points) diag.warn(what, "points and lines are not rendered");
        warned_points = true;
        continue;
      }
      auto pos_it = p.attributes.find("POSITION");
      if (pos_it == p.attributes.end()) {
        diag.warn(what, "no POSITION: skipped");
        continue;
      }
      std::vector<double> P, N, I;
      if (!acc.read(pos_it->second, 3, P, what + " POSITION")) return false;
      const size_t nv = P.size() / 3;
      auto n_it = p.attributes.find("NORMAL");
      if (n_it != p.attributes.end() && !acc.read(n_it->second, 3, N, what + " NORMAL")) return false;
      if (!N.empty() && N.size() != P.size()) {
        error = what + ": NORMAL and POSITION counts differ";
        return false;
      }
      // UVs (TEXCOORD of the material's base colour texture, else TEXCOORD_0), through the
      // texture's KHR_texture_transform, then into the 3ds convention (v = 1 − v_glTF).
      const BaseTexture* bt = p.material >= 0 && static_cast<size_t>(p.material) < base_texture.size() &&
                                      base_texture[static_cast<size_t>(p.material)].present
                                  ? &base_texture[static_cast<size_t>(p.material)]
                                  : nullptr;
      std::vector<double> T;
      auto t_it = p.attributes.find("TEXCOORD_" + std::to_string(bt ? bt->tex_coord : 0));
      if (t_it != p.attributes.end()) {
        if (!acc.read(t_it->second, 2, T, what + " " + t_it->first)) return false;
        if (T.size() / 2 != nv) {
          error = what + ": " + t_it->first + " and POSITION counts differ";
          return false;
        }
      }
      auto uvOf = [&](uint32_t v) {
        if (T.empty()) return glm::vec2(0.0f);
        glm::dvec2 uv(T[2 * v], T[2 * v + 1]);
        if (bt) {  // glTF: uv' = T(offset) · R(rotation) · S(scale) · uv
          const double c = std::cos(bt->rotation), sn = std::sin(bt->rotation);
          const glm::dvec2 q = uv * bt->scale;
          uv = glm::dvec2(c * q.x + sn * q.y, -sn * q.x + c * q.y) + bt->offset;
        }
        return glm::vec2(static_cast<float>(uv.x), static_cast<float>(1.0 - uv.y));
      };
      any_uv = any_uv || !T.empty();
      std::vector<uint32_t> seq;  // the primitive's vertex sequence
      if (p.indices >= 0) {
        if (!acc.read(p.indices, 1, I, what + " indices")) return false;
        seq.reserve(I.size());
        for (double v : I) {
          if (!(v >= 0.0 && v < static_cast<double>(nv))) {
            error = what + ": index " + std::to_string(static_cast<long long>(v)) + " past its " +
                    std::to_string(nv) + " vertices";
            return false;
          }
          seq.push_back(static_cast<uint32_t>(v));
        }
      } else {
        seq.resize(nv);
        for (size_t i = 0; i < nv; ++i) seq[i] = static_cast<uint32_t>(i);
      }
      std::vector<std::array<uint32_t, 3>> tris;
      if (mode == TINYGLTF_MODE_TRIANGLES) {
        for (size_t i = 0; i + 2 < seq.size(); i += 3) tris.push_back({seq[i], seq[i + 1], seq[i + 2]});
      } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        for (size_t i = 0; i + 2 < seq.size(); ++i)
          tris.push_back(i % 2 == 0 ? std::array<uint32_t, 3>{seq[i], seq[i + 1], seq[i + 2]}
                                    : std::array<uint32_t, 3>{seq[i + 1], seq[i], seq[i + 2]});
      } else {
        for (size_t i = 1; i + 1 < seq.size(); ++i) tris.push_back({seq[0], seq[i], seq[i + 1]});
      }
      auto worldP = [&](uint32_t v) {
        return glm::vec3(W * glm::dvec4(P[3 * v], P[3 * v + 1], P[3 * v + 2], 1.0));
      };
      TriMesh::Primitive prim;
      prim.material = materialFor(p.material);
      prim.first_index = static_cast<uint32_t>(tm.indices.size());
      if (!N.empty()) {
        const uint32_t base = static_cast<uint32_t>(tm.positions.size());
        for (uint32_t v = 0; v < nv; ++v) {
          tm.positions.push_back(worldP(v));
          glm::dvec3 n = Nm * glm::dvec3(N[3 * v], N[3 * v + 1], N[3 * v + 2]);
          const double l = glm::length(n);
          tm.normals.push_back(l > 0.0 && std::isfinite(l) ? glm::vec3(n / l) : glm::vec3(0, 0, 1));
          tm.uvs.push_back(uvOf(v));
        }
        for (const auto& t : tris) {
          tm.indices.push_back(base + t[0]);
          tm.indices.push_back(base + (mirror ? t[2] : t[1]));
          tm.indices.push_back(base + (mirror ? t[1] : t[2]));
        }
      } else {
        // Flat normals: three vertices of its own per triangle.
        for (const auto& t : tris) {
          const std::array<uint32_t, 3> k = {t[0], mirror ? t[2] : t[1], mirror ? t[1] : t[2]};
          const glm::vec3 q[3] = {worldP(k[0]), worldP(k[1]), worldP(k[2])};
          glm::vec3 n = glm::cross(q[1] - q[0], q[2] - q[0]);
          const float l = glm::length(n);
          n = l > 0.0f && std::isfinite(l) ? n / l : glm::vec3(0, 0, 1);
          for (int j = 0; j < 3; ++j) {
            tm.indices.push_back(static_cast<uint32_t>(tm.positions.size()));
            tm.positions.push_back(q[j]);
            tm.normals.push_back(n);
            tm.uvs.push_back(uvOf(k[static_cast<size_t>(j)]));
          }
        }
      }
      prim.index_count = static_cast<uint32_t>(tm.indices.size()) - prim.first_index;
      if (prim.index_count > 0) tm.primitives.push_back(prim);
    }
    if (tm.primitives.empty()) return true;
    if (!any_uv) tm.uvs.clear();
    scene.meshes.push_back(std::move(tm));
    ObjectDesc od;
    od.type = ObjectDesc::Type::Mesh;
    od.mesh = static_cast<int>(scene.meshes.size() - 1);
    scene.objects.push_back(od);
    return true;
  }

  bool node(int index, const glm::dmat4& parent) {
    if (index < 0 || static_cast<size_t>(index) >= model.nodes.size()) {
      error = "node " + std::to_string(index) + " does not exist";
      return false;
    }
    if (visited.empty()) visited.assign(model.nodes.size(), 0);
    if (visited[static_cast<size_t>(index)]) {
      error = "node " + std::to_string(index) + " has more than one parent or is its own ancestor";
      return false;
    }
    visited[static_cast<size_t>(index)] = 1;
    if (depth >= 1024) {
      error = "node hierarchy deeper than 1024 levels";
      return false;
    }
    const tinygltf::Node& n = model.nodes[static_cast<size_t>(index)];
    const glm::dmat4 W = parent * nodeLocalMatrix(n);
    if (n.mesh >= 0) {
      if (static_cast<size_t>(n.mesh) >= model.meshes.size()) {
        error = "node " + std::to_string(index) + ": mesh " + std::to_string(n.mesh) + " does not exist";
        return false;
      }
      if (!mesh(model.meshes[static_cast<size_t>(n.mesh)], W, n.name)) return false;
    }
    const glm::dvec3 origin(W[3]);
    const glm::dvec3 minusZ = glm::normalize(glm::dvec3(W * glm::dvec4(0, 0, -1, 0)));
    if (n.camera >= 0 && !scene.has_camera && static_cast<size_t>(n.camera) < model.cameras.size()) {
      const tinygltf::Camera& c = model.cameras[static_cast<size_t>(n.camera)];
      if (c.type == "perspective") {
        scene.has_camera = true;
        scene.camera.eye = glm::vec3(origin);
        scene.camera.target = glm::vec3(origin + minusZ);
        scene.camera.up = glm::normalize(glm::vec3(W * glm::dvec4(0, 1, 0, 0)));
        scene.camera.fov_deg = static_cast<float>(c.perspective.yfov * 180.0 / kPi);
        if (c.perspective.aspectRatio > 0.0) {
          scene.image.height = 512;
          scene.image.width =
              std::clamp(static_cast<int>(std::lround(512.0 * c.perspective.aspectRatio)), 1, 8192);
        }
      } else {
        diag.warn("cameras/" + c.name, "orthographic camera not supported: the default view is used");
      }
    }
    if (auto it = n.extensions.find("KHR_lights_punctual"); it != n.extensions.end()) {
      const int li = static_cast<int>(extNumber(it->second, "light", -1.0));
      if (li >= 0 && static_cast<size_t>(li) < model.lights.size()) {
        const tinygltf::Light& gl = model.lights[static_cast<size_t>(li)];
        glm::vec3 color(1.0f);
        if (gl.color.size() == 3) color = glm::vec3(gl.color[0], gl.color[1], gl.color[2]);
        if (gl.type == "directional") {
          LightDesc ld;
          ld.type = LightDesc::Type::Directional;
          ld.direction = glm::vec3(minusZ);
          ld.color = color * static_cast<float>(gl.intensity / kPi);
          scene.lights.push_back(ld);
        } else if (const std::optional<glm::vec3> c3 = color3ds(gl.extras);
                   c3 && std::isfinite(origin.x + origin.y + origin.z)) {
          // Our own point and spot lights carry 3ds Max's colour (gltf/light.cpp): the preview
          // lights them as 3ds Max did, without falloff (a spot as a point light).
          LightDesc ld;
          ld.type = LightDesc::Type::Point;
          ld.position = glm::vec3(origin);
          ld.color = *c3;
          ld.name = gl.name;
          scene.lights.push_back(ld);
        } else if (!warned_point_light) {
          warned_point_light = true;
          diag.warn("lights/" + gl.name,
                    gl.type + " lights are not rendered (no distance falloff in the tracer)");
        }
      }
    }
    ++depth;
    for (int child : n.children)
      if (!node(child, W)) return false;
    --depth;
    return true;
  }
};

}  // namespace

bool readGltfScene(const fs::path& file, GltfLaw law, Scene& out, Diagnostics& diag) {
  tinygltf::Model model;
  std::string error;
  if (!gltf::loadModel(file, model, error)) {
    diag.error("", error);
    return false;
  }
  Scene scene;
  scene.has_camera = false;
  scene.up_axis = UpAxis::Y;
  scene.image.width = scene.image.height = 512;
  scene.image.spp = 16;
  SceneReader r(model, scene, diag);
  for (size_t i = 0; i < model.materials.size(); ++i) {
    const tinygltf::Material& gm = model.materials[i];
    Material m;
    const std::string where = "materials[" + std::to_string(i) + "]";
    bool phong = false;
    if (law == GltfLaw::Phong && gm.extras.Has("phong")) {
      Diagnostics d(file.string());
      m = materialFromJson(gltf::fromValue(gm.extras.Get("phong")), d, where + ".extras.phong");
      diag.append(d);
      if (d.hasErrors()) return false;
      phong = true;
    }
    m.name = gm.name.empty() ? where : gm.name;
    r.base_texture.emplace_back();
    if (!phong) {
      baseTextureOf(model, gm, m, r.base_texture.back(), diag, where);
      m.gltf = pbrOfMaterial(gm);
      m.two_sided = gm.doubleSided;
      m.opacity = m.gltf->blend ? std::clamp(m.gltf->alpha, 0.0f, 1.0f) : 1.0f;
    }
    scene.materials.push_back(m);
    r.material_slot.push_back(static_cast<int>(scene.materials.size() - 1));
  }
  std::vector<int> roots;
  if (!model.scenes.empty()) {
    const size_t s = model.defaultScene >= 0 && static_cast<size_t>(model.defaultScene) < model.scenes.size()
                         ? static_cast<size_t>(model.defaultScene)
                         : 0;
    roots = model.scenes[s].nodes;
  } else {
    std::vector<bool> child(model.nodes.size(), false);
    for (const auto& n : model.nodes)
      for (int c : n.children)
        if (c >= 0 && static_cast<size_t>(c) < child.size()) child[static_cast<size_t>(c)] = true;
    for (size_t i = 0; i < model.nodes.size(); ++i)
      if (!child[i]) roots.push_back(static_cast<int>(i));
  }
  for (int root : roots)
    if (!r.node(root, glm::dmat4(1.0))) {
      diag.error("", "invalid glTF: " + r.error);
      return false;
    }
  const fs::path dir = file.parent_path();
  scene.source_dir = dir.empty() ? "." : dir.string();
  out = std::move(scene);
  return true;
}

}  // namespace p3ds
