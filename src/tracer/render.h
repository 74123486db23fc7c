#pragma once
// The previewer: renders a canonical Scene with direct lighting and the canonical 3ds Max Phong
// law (model/shading.h). Spheres and boxes are intersected analytically (tracer/geometry.h),
// triangle meshes through Embree (tracer/embree_accel.h).
//
// Camera (docs/SCENE.md): pinhole at eye looking at target, vertical field of view fov_deg, image y
// down; pixel (i, j) covers [i, i+1) × [j, j+1); the ray through image point (x, y) has
// direction f + (2x/W − 1)·tan(fov/2)·(W/H)·r + (1 − 2y/H)·tan(fov/2)·u with f the view
// direction, r = normalize(f × up), u = r × f. Samples: spp = m² → an m×m jittered grid;
// otherwise spp strata along x with a shuffled y stratum each (Latin hypercube); spp = 1 → the
// pixel's centre exactly. Jitter comes from a hash of (seed, pixel, sample): the image is the
// same for any thread count. A pixel is the mean of its samples (unclamped: EXR keeps it, PNG
// clamps it). A sample that hits nothing takes the background (colour, or checker: 8 squares
// across the image height, greys 0.1 and 0.3 — our choice for the sample slot's Background).
//
// Surfaces: spheres have spherical UVs (u = 0.5 + atan2(x, z)/2π, v = 0.5 + asin(y/r)/π in
// the sphere's frame, Y up); each box face maps its full extent to [0,1]²; meshes interpolate
// their UVs. Sides, as 3ds Max renders them: a surface whose material is not 2-sided is seen
// from its front only — a mesh triangle from the side its vertices wind counter-clockwise
// around, a sphere or box from outside; from behind a ray passes through it, so a flipped or
// open mesh shows the holes 3ds Max (and a glTF viewer, doubleSided false) would show, and a
// transparent one-sided sphere shows no inner wall. A 2-sided material, or
// RenderOptions::force_two_sided (3ds Max's "Force 2-Sided"), shades both sides, the normal
// turned to the viewer. Shadows are cast by both sides.
// Lights: point (L = position − P) and directional (L = −direction), no attenuation. With
// scene.shadows, a light is blocked by any surface between the point and the light (hard
// shadows); shadow rays start off the surface along the geometric normal (offset
// 1e-4 + 2^-17·max|P|), and a convex primitive (sphere, box) never shadows itself on its lit side.
// Opacity < 1 lets what is behind show through: colour = own + (1 − opacity)·behind
// (up to 4 layers); the term images hold the front surface only. Shadows are opaque: a
// transparent surface casts a full shadow (our choice: the preview has no coloured shadows).
// Texture maps (diffuse, specular, specular_level, opacity, mono self-illum, glossiness: the
// hit's own exponent): the map's UV transform (model/mapping.h), tiling, bilinear filtering and
// mip-maps (image/texture.h) with the level of detail from the sample's footprint. Bump,
// reflection and texture2 maps are ignored with a warning.
// Shading: the float fast path of the law (model/shading_fast.h), or with
// RenderOptions::exact_shading the double path (model/shading.h); docs/MODEL.md §7.1.
// Cost is paid only where needed: no specular work when the level is 0 or the specular term is
// off; no light loop when only ambient is asked; lights behind the surface (N·L ≤ 0) cost one
// dot product; no shadow rays when shadows are off or nothing can occlude (a single convex
// object); no texture lookups without maps; background samples are never shaded.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/diag.h"
#include "core/progress.h"
#include "image/image.h"
#include "scene/scene.h"

namespace p3ds {

inline constexpr uint64_t kDefaultSeed = 0x3D5u;

struct RenderOptions {
  int threads = 0;               // 0: every core (std::thread::hardware_concurrency)
  uint64_t seed = kDefaultSeed;  // sample jitter
  bool terms = false;            // also fill RenderResult::ambient/diffuse/specular/coverage
  Progress* progress = nullptr;  // advanced once per image row
  // Where texture maps are looked for (core/paths.h resolveTexture: the first is the model's
  // folder, the others --texture-path folders); empty → scene.source_dir alone.
  std::vector<std::filesystem::path> texture_dirs;
  // Per-pixel sample counts (the adaptive sampler, tracer/adaptive.h): when set, width·height
  // entries, row-major; pixel (x, y) takes (*pixel_spp)[y·width + x] samples (≤ 4096) in place of
  // image.spp, from the same stratified pattern as a uniform render with that count; 0 skips the
  // pixel (left 0 in every output). A size mismatch or a count > 4096 is an error.
  const std::vector<uint16_t>* pixel_spp = nullptr;
  // Shade with the exact double-precision law (model/shading.h) instead of its float fast path
  // (model/shading_fast.h, the default; it agrees to ~1e-6 relative, more for large exponents:
  // docs/MODEL.md). For accuracy comparisons and the benchmark.
  bool exact_shading = false;
  // Both sides of every surface are seen, whatever the material's two_sided says (3ds Max's
  // "Force 2-Sided" render option).
  bool force_two_sided = false;
};

struct RenderStats {
  uint64_t primary_rays = 0, shadow_rays = 0, shaded_samples = 0, texture_lookups = 0;
  uint64_t packet_samples = 0;  // of shaded_samples, those shaded a packet at a time (tracer/packet.h)
  int threads = 0;
  size_t textures_loaded = 0;
  double seconds = 0.0;          // rendering only (after preparation)
  double prepare_seconds = 0.0;  // building Embree, loading textures
  uint32_t rejected = 0;         // shading inputs replaced by 0 (model/shading.h)
};

struct RenderResult {
  ImageF image;                       // total, mean of samples, unclamped
  ImageF ambient, diffuse, specular;  // with RenderOptions::terms: opacity·ambient,
                                      // opacity·(diffuse + self-illum), specular; 0 on background
  std::vector<float> coverage;        // with terms: fraction of samples that hit a surface
  RenderStats stats;
  std::vector<std::filesystem::path> textures_read;  // resolved paths of the textures loaded
};

// Renders. Returns false (with an error in diag) when the scene cannot be rendered (invalid
// image size, Embree failure); texture problems are warnings.
bool render(const Scene& scene, const RenderOptions& options, RenderResult& out, Diagnostics& diag);

// A scene prepared once for any number of renders of it — the adaptive sampler's passes: the
// geometry, Embree's structure, the materials and their textures are built by prepare(), the
// worker threads are started by the first run() and live as long as the Renderer, and each
// run() renders with its own seed and per-pixel sample counts. render() is prepare() + run().
class Renderer {
 public:
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Checks and prepares `scene` with `options` (threads, terms, texture folders, exact shading;
  // its seed, pixel_spp and progress are run()'s). The scene is kept by reference: it must
  // outlive the Renderer and not change. False, with an error in diag, as render().
  bool prepare(const Scene& scene, const RenderOptions& options, Diagnostics& diag);
  // One render, as render() with RenderOptions::seed, ::pixel_spp and ::progress given here.
  // out.image is reused when it has the image's size already: then only the pixels sampled are
  // written (with pixel_spp, pixels of count 0 keep what they held). The term images, with
  // options.terms, are always fresh.
  bool run(uint64_t seed, const std::vector<uint16_t>* pixel_spp, Progress* progress, RenderResult& out,
           Diagnostics& diag);
  // body(begin, end) over disjoint chunks covering [0, n), on the worker threads and the caller
  // (the adaptive sampler's per-pixel loops, between runs); returns when all are done. After
  // a successful prepare() only.
  void parallelFor(size_t n, const std::function<void(size_t begin, size_t end)>& body);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Per mesh of `scene`, per triangle: 1 where the triangle is seen from its front only (its
// material, or the default material for a triangle in no primitive, is not two-sided), as
// MeshAccel::build takes it; an empty entry for a mesh with no such triangle.
std::vector<std::vector<uint8_t>> oneSidedTriangles(const Scene& scene);

// The camera ray through image point (x, y) (pixel units, docs/SCENE.md), for tests and tools.
struct CameraRay {
  glm::vec3 origin, direction;  // direction unit
};
CameraRay cameraRay(const CameraDesc& cam, int width, int height, float x, float y);

}  // namespace p3ds
