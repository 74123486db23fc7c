#pragma once
// Everything a render reads, built once per Renderer::prepare(): the camera frame, the analytic
// primitives, Embree's meshes, each material prepared for the exact and the fast law with its
// texture maps, the lights, and which paths the scene may take (packet, fast, shadows).
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "core/diag.h"
#include "model/gltf_brdf.h"
#include "model/shading.h"
#include "model/shading_fast.h"
#include "scene/scene.h"
#include "tracer/camera.h"
#include "tracer/embree_accel.h"
#include "tracer/geometry.h"
#include "tracer/render.h"
#include "tracer/surface_maps.h"
#include "tracer/vertex_lighting.h"

namespace p3ds::tracer {

struct MaterialRuntime {
  PreparedMaterial pm;
  FastMaterial fm;        // the same choices for the float fast path (model/shading_fast.h)
  UntexturedTerms terms;  // the packet path's pixel: K0 + Kd·Σ(N·L)C + Ks·Σ lobe·C (shading_fast.h)
  SurfaceMaps maps;       // texture maps resolved to loaded textures
  Shader shader = Shader::Phong;  // with a glossiness map: n = specularExponent(shader, g at the hit)
  float glossiness = 0.0f;
  // A material with Material::gltf: shaded with the glTF BRDF (model/gltf_brdf.h) instead.
  bool gltf = false;
  GltfPbr pbr;  // with a base colour texture (maps.diffuse), the parameters are made per hit
  GltfBrdfParams gp;
  GltfFast gf;
  glm::vec3 emissive{0.0f};
};

struct PreparedScene {
  const Scene* scene = nullptr;
  CameraFrame cam;
  std::vector<SphereGeom> spheres;
  std::vector<int> sphere_mat;
  std::vector<BoxGeom> boxes;
  std::vector<int> box_mat;
  // Per sphere / box: its material is not 2-sided (and no force_two_sided), so a ray that meets
  // it from inside (a transparency ray, a camera inside) passes through, as 3ds Max renders.
  std::vector<uint8_t> sphere_one_sided, box_one_sided;
  bool eye_in_one_sided = false;  // the camera is inside one: camera rays take nearest(), not packets
  MeshAccel meshes;
  bool has_meshes = false;
  std::vector<MaterialRuntime> mats;
  MaterialRuntime default_mat;
  TermMask terms;
  bool light_loop = true;  // some of diffuse/specular is asked
  bool shadows = false;    // shadow rays are traced
  bool fast = true;        // shade with model/shading_fast.h (every light colour meets its precondition)
  bool packet = false;     // shade analytic hits a packet at a time (shadePacket): fast, no maps, no
                           // shadows, opaque materials, no term images
  struct Light {
    bool point;
    glm::vec3 p;  // position (point) or direction TO the light, unit (directional)
    glm::vec3 C;
  };
  std::vector<Light> lights;
  glm::vec3 ambient{0.0f};
  float footprint_per_t = 0.0f;  // world size of one sample's footprint per unit distance
  TextureCache textures;
  bool any_maps = false;  // some material has a bound map: UVs are computed
  // Scene::shading = Vertex with meshes and lights: the light sums at every vertex
  // (tracer/vertex_lighting.h), which shadeHit() interpolates on mesh hits.
  VertexLighting vertex_light;
};

// The material of slot `material` (the default material for a slot that is not one of the
// scene's, as surfaceAt() shades it) is seen from the front only.
bool oneSidedMaterial(const Scene& scene, int material);

// Builds P for `scene` (which must outlive it) with `options`' threads-independent choices.
// False, with an error in diag, when Embree cannot build the meshes; bad objects and lights are
// skipped with a warning.
bool prepareScene(const Scene& scene, const RenderOptions& options, PreparedScene& P, Diagnostics& diag);

}  // namespace p3ds::tracer
