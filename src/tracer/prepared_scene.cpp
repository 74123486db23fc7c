#include "tracer/prepared_scene.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <string>

namespace p3ds {

namespace tracer {

bool oneSidedMaterial(const Scene& scene, int material) {
  const bool known = material >= 0 && static_cast<size_t>(material) < scene.materials.size();
  return !(known ? scene.materials[static_cast<size_t>(material)].two_sided : Material{}.two_sided);
}

namespace {

// True when some object could cast a shadow on another point of the scene: more than one
// object, or any mesh (a mesh can shadow itself).
bool anythingCanOcclude(const Scene& scene) {
  if (scene.objects.size() > 1) return true;
  for (const auto& o : scene.objects)
    if (o.type == ObjectDesc::Type::Mesh) return true;
  return false;
}

}  // namespace

bool prepareScene(const Scene& scene, const RenderOptions& options, PreparedScene& P, Diagnostics& diag) {
  const int W = scene.image.width, H = scene.image.height, spp = scene.image.spp;
  P.scene = &scene;
  P.cam = makeFrame(scene.camera, W, H);
  P.terms.ambient = scene.term_ambient;
  P.terms.diffuse = scene.term_diffuse;
  P.terms.specular = scene.term_specular;
  P.light_loop = (scene.term_diffuse || scene.term_specular) && !scene.lights.empty();
  P.ambient = scene.ambient;
  P.footprint_per_t = 2.0f * P.cam.tan_half / static_cast<float>(H) / std::sqrt(static_cast<float>(spp));

  std::vector<std::filesystem::path> dirs = options.texture_dirs;
  if (dirs.empty() && !scene.source_dir.empty()) dirs.emplace_back(scene.source_dir);
  auto prepMat = [&](const Material& m, const std::string& where) {
    MaterialRuntime mr;
    mr.pm = prepare(m);
    if (!scene.term_specular) mr.pm.path = SpecularPath::None;  // not asked: never computed
    mr.fm = makeFastMaterial(mr.pm);
    mr.terms = untexturedTerms(mr.pm, scene.ambient,
                               TermMask{scene.term_ambient, scene.term_diffuse, scene.term_specular});
    mr.maps = resolveSurfaceMaps(m, dirs, P.textures, diag, where, mr.pm.path != SpecularPath::None);
    mr.shader = m.shader;
    mr.glossiness = m.glossiness;
    if (m.gltf) {
      mr.gltf = true;
      mr.pbr = *m.gltf;
      mr.gp = gltfBrdfParams(*m.gltf);
      mr.gf = makeGltfFast(mr.gp);
      mr.emissive = glm::max(m.gltf->emissive, glm::vec3(0.0f));
      if (!std::isfinite(mr.emissive.x + mr.emissive.y + mr.emissive.z)) mr.emissive = glm::vec3(0.0f);
    }
    return mr;
  };
  for (size_t i = 0; i < scene.materials.size(); ++i)
    P.mats.push_back(prepMat(scene.materials[i], "materials/" + scene.materials[i].name));
  P.default_mat = prepMat(Material{}, "default material");
  for (const auto& m : P.mats)
    if (!m.maps.empty()) P.any_maps = true;

  for (const auto& l : scene.lights) {
    PreparedScene::Light pl;
    pl.point = l.type == LightDesc::Type::Point;
    if (pl.point) {
      pl.p = l.position;
    } else {
      const float len = glm::length(l.direction);
      if (!(len > 0.0f) || !std::isfinite(len)) {
        diag.warn("lights", "directional light with a zero or non-finite direction ignored");
        continue;
      }
      pl.p = -l.direction / len;
    }
    pl.C = glm::max(l.color, glm::vec3(0.0f));
    if (!(pl.C.x > 0.0f || pl.C.y > 0.0f || pl.C.z > 0.0f)) continue;  // black: nothing to add
    if (!fastLightOk(pl.C)) P.fast = false;
    P.lights.push_back(pl);
  }
  if (P.lights.empty()) P.light_loop = false;
  if (options.exact_shading || P.lights.size() > 1000000) P.fast = false;
  for (int i = 0; i < 3; ++i)
    if (!(P.ambient[i] >= 0.0f && P.ambient[i] <= 1e30f))
      P.fast = false;  // finishFastUntextured's precondition

  for (const auto& o : scene.objects) {
    switch (o.type) {
      case ObjectDesc::Type::Sphere: {
        if (!(o.radius > 0.0f)) {
          diag.warn("objects", "sphere with radius <= 0 ignored");
          break;
        }
        SphereGeom g;
        g.center = o.center;
        g.radius = o.radius;
        g.r2 = o.radius * o.radius;
        P.spheres.push_back(g);
        P.sphere_mat.push_back(o.material);
        break;
      }
      case ObjectDesc::Type::Box: {
        BoxGeom g;
        g.center = o.center;
        g.half = 0.5f * glm::abs(o.size);
        g.R = rotationXYZ(o.rotation_deg);
        g.Rt = glm::transpose(g.R);
        P.boxes.push_back(g);
        P.box_mat.push_back(o.material);
        break;
      }
      case ObjectDesc::Type::Mesh:
        break;  // all of scene.meshes go to Embree below
    }
  }
  bool any_mesh_object = false;
  for (const auto& o : scene.objects)
    if (o.type == ObjectDesc::Type::Mesh) any_mesh_object = true;
  if (any_mesh_object && !scene.meshes.empty()) {
    std::string e = P.meshes.build(scene.meshes, options.force_two_sided ? std::vector<std::vector<uint8_t>>{}
                                                                         : oneSidedTriangles(scene));
    if (!e.empty()) {
      diag.error("meshes", e);
      return false;
    }
    P.has_meshes = !P.meshes.empty();
  }
  P.shadows = scene.shadows && P.light_loop && anythingCanOcclude(scene);
  if (scene.shading == Shading::Vertex && P.has_meshes && P.light_loop)
    buildVertexLighting(P, P.vertex_light, diag);
  P.packet = P.fast && !P.any_maps && !P.shadows && !options.terms;
  for (const auto& m : P.mats)
    if (m.pm.opacity < 1.0f || m.gltf) P.packet = false;  // the packet path shades the Phong law only
  if (P.default_mat.pm.opacity < 1.0f) P.packet = false;
  // One-sided spheres and boxes. The packet intersection takes whatever a camera ray meets
  // first, so a camera inside one of them traces its rays one by one (nearest()).
  auto oneSided = [&](int material) { return !options.force_two_sided && oneSidedMaterial(scene, material); };
  const glm::vec3 eye = scene.camera.eye;
  P.sphere_one_sided.assign(P.spheres.size(), 0);
  for (size_t i = 0; i < P.spheres.size(); ++i) {
    P.sphere_one_sided[i] = oneSided(P.sphere_mat[i]) ? 1 : 0;
    const glm::vec3 e = eye - P.spheres[i].center;
    if (P.sphere_one_sided[i] && glm::dot(e, e) <= P.spheres[i].r2) P.eye_in_one_sided = true;
  }
  P.box_one_sided.assign(P.boxes.size(), 0);
  for (size_t i = 0; i < P.boxes.size(); ++i) {
    P.box_one_sided[i] = oneSided(P.box_mat[i]) ? 1 : 0;
    const glm::vec3 e = glm::abs(P.boxes[i].Rt * (eye - P.boxes[i].center));
    if (P.box_one_sided[i] && e.x <= P.boxes[i].half.x && e.y <= P.boxes[i].half.y &&
        e.z <= P.boxes[i].half.z)
      P.eye_in_one_sided = true;
  }
  if (P.eye_in_one_sided) P.packet = false;
  return true;
}

}  // namespace tracer

std::vector<std::vector<uint8_t>> oneSidedTriangles(const Scene& scene) {
  std::vector<std::vector<uint8_t>> out(scene.meshes.size());
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    const TriMesh& m = scene.meshes[i];
    std::vector<uint8_t> f(m.indices.size() / 3, tracer::oneSidedMaterial(scene, -1) ? 1 : 0);
    for (const auto& p : m.primitives) {
      const uint8_t one = tracer::oneSidedMaterial(scene, p.material) ? 1 : 0;
      const size_t end = std::min(f.size(), (size_t{p.first_index} + p.index_count) / 3);
      for (size_t t = p.first_index / 3; t < end; ++t) f[t] = one;
    }
    if (std::find(f.begin(), f.end(), uint8_t{1}) != f.end()) out[i] = std::move(f);
  }
  return out;
}

}  // namespace p3ds
