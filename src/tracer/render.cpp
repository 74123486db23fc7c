// The render loop: camera rays, nearest hits over analytic primitives and Embree meshes,
// direct lighting with hard shadows, the canonical shading law, stratified supersampling.
// Threads take image rows from an atomic counter; each sets FTZ/DAZ first, because x^n at
// large n produces denormals that slow SSE/AVX arithmetic ~100× (reference/performance_floors.md).
#include "tracer/render.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <thread>

#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#define P3DS_HAVE_MXCSR 1
#endif

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "core/parallel.h"
#include "model/shading.h"
#include "model/shading_fast.h"
#include "tracer/embree_accel.h"
#include "tracer/geometry.h"
#include "tracer/simd.h"
#include "tracer/splitmix.h"
#include "tracer/surface_maps.h"

namespace p3ds {

glm::mat3 rotationXYZ(glm::vec3 deg) {
  const glm::vec3 r = glm::radians(deg);
  const float cx = std::cos(r.x), sx = std::sin(r.x);
  const float cy = std::cos(r.y), sy = std::sin(r.y);
  const float cz = std::cos(r.z), sz = std::sin(r.z);
  // glm is column-major: mat3(col0, col1, col2).
  const glm::mat3 Rx(glm::vec3(1, 0, 0), glm::vec3(0, cx, sx), glm::vec3(0, -sx, cx));
  const glm::mat3 Ry(glm::vec3(cy, 0, -sy), glm::vec3(0, 1, 0), glm::vec3(sy, 0, cy));
  const glm::mat3 Rz(glm::vec3(cz, sz, 0), glm::vec3(-sz, cz, 0), glm::vec3(0, 0, 1));
  return Rz * Ry * Rx;
}

namespace {

struct CameraFrame {
  glm::vec3 eye, f, r, u;
  float tan_half = 0.0f, aspect = 1.0f;
  float inv_w = 1.0f, inv_h = 1.0f;
};

CameraFrame makeFrame(const CameraDesc& cam, int width, int height) {
  CameraFrame c;
  c.eye = cam.eye;
  c.f = glm::normalize(cam.target - cam.eye);
  c.r = glm::normalize(glm::cross(c.f, cam.up));
  c.u = glm::cross(c.r, c.f);
  c.tan_half = std::tan(glm::radians(cam.fov_deg) * 0.5f);
  c.aspect = static_cast<float>(width) / static_cast<float>(height);
  c.inv_w = 1.0f / static_cast<float>(width);
  c.inv_h = 1.0f / static_cast<float>(height);
  return c;
}

inline glm::vec3 rayDir(const CameraFrame& c, float x, float y) {
  const float sx = (2.0f * x * c.inv_w - 1.0f) * c.tan_half * c.aspect;
  const float sy = (1.0f - 2.0f * y * c.inv_h) * c.tan_half;
  return glm::normalize(c.f + sx * c.r + sy * c.u);
}

// SplitMix64 (tracer/splitmix.h) as a generator: the state advances by the golden gamma and each output is the
// mix of the state, so successive outputs do not wait on each other; one output gives two
// 24-bit floats.
struct Rng {
  uint64_t s;
  uint64_t next64() {
    const uint64_t z = splitMix64(s);
    s += kSplitMixGamma;
    return z;
  }
  float next() { return static_cast<float>(next64() >> 40) * (1.0f / 16777216.0f); }
  glm::vec2 next2() {
    const uint64_t z = next64();
    return {static_cast<float>(z >> 40) * (1.0f / 16777216.0f), static_cast<float>((z >> 16) & 0xFFFFFFu) * (1.0f / 16777216.0f)};
  }
};

enum class Kind : uint8_t { Sphere, Box, Mesh };

struct Hit {
  float t = std::numeric_limits<float>::infinity();
  Kind kind = Kind::Sphere;
  int index = -1;  // sphere / box index, or mesh index
  glm::vec3 local{0.0f};
  int axis = 0;
  float sign = 1.0f;
  MeshHit mh;
};

struct MaterialRuntime {
  PreparedMaterial pm;
  FastMaterial fm;      // the same choices for the float fast path (model/shading_fast.h)
  UntexturedTerms terms;  // the packet path's pixel: K0 + Kd·Σ(N·L)C + Ks·Σ lobe·C (shading_fast.h)
  SurfaceMaps maps;     // texture maps resolved to loaded textures
  Shader shader = Shader::Phong;  // with a glossiness map: n = specularExponent(shader, g at the hit)
  float glossiness = 0.0f;
};

struct Prepared {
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
};

// The material of slot `material` (the default material for a slot that is not one of the
// scene's, as surfaceAt() shades it) is seen from the front only.
bool oneSidedMaterial(const Scene& scene, int material) {
  const bool known = material >= 0 && static_cast<size_t>(material) < scene.materials.size();
  return !(known ? scene.materials[static_cast<size_t>(material)].two_sided : Material{}.two_sided);
}

bool nearest(const Prepared& P, const Ray& ray, float t_min, Hit& hit) {
  bool any = false;
  float t;
  glm::vec3 local;
  for (size_t i = 0; i < P.spheres.size(); ++i) {
    if (intersectSphere(P.spheres[i], ray, t_min, hit.t, t, local)) {
      if (P.sphere_one_sided[i] && glm::dot(local, ray.d) > 0.0f) continue;  // its inner side
      hit.t = t;
      hit.kind = Kind::Sphere;
      hit.index = static_cast<int>(i);
      hit.local = local;
      any = true;
    }
  }
  int axis;
  float sign;
  for (size_t i = 0; i < P.boxes.size(); ++i) {
    if (intersectBox(P.boxes[i], ray, t_min, hit.t, t, local, axis, sign)) {
      if (P.box_one_sided[i] && sign * (P.boxes[i].Rt * ray.d)[axis] > 0.0f) continue;  // its inner side
      hit.t = t;
      hit.kind = Kind::Box;
      hit.index = static_cast<int>(i);
      hit.local = local;
      hit.axis = axis;
      hit.sign = sign;
      any = true;
    }
  }
  if (P.has_meshes) {
    MeshHit mh;
    if (P.meshes.intersect(ray, t_min, hit.t, mh)) {
      hit.t = mh.t;
      hit.kind = Kind::Mesh;
      hit.index = static_cast<int>(mh.mesh);
      hit.mh = mh;
      any = true;
    }
  }
  return any;
}

constexpr int kPacket = 16;
constexpr int32_t kLaneSphere = 0, kLaneBox = 1, kLaneMesh = 2;

// The nearest hits of one packet, in structure-of-arrays form: what the vector loops of
// nearestPacket() and shadePacket() read and write. index < 0 is a miss.
struct PacketHits {
  alignas(64) float t[kPacket];
  alignas(64) int32_t index[kPacket];  // sphere / box / mesh index
  alignas(64) int32_t kind[kPacket];   // kLaneSphere, kLaneBox, kLaneMesh
  MeshHit mesh[kPacket];               // Embree's hit, for the lanes of kind kLaneMesh
};

// Nearest hits of up to kPacket rays sharing the origin o (a pixel's camera samples), with
// t_min = 0: the analytic primitives in structure-of-arrays loops the compiler vectorises
// (the same formulas as geometry.h), Embree per ray. All kPacket lanes are intersected (a
// fixed trip count vectorises at full width), so the callers give kPacket finite directions;
// lanes past n are not reported.
P3DS_SIMD_CLONES void nearestPacket(const Prepared& P, glm::vec3 o, const float* __restrict dx, const float* __restrict dy,
                                    const float* __restrict dz, int n, PacketHits& __restrict ph) {
  // Local arrays, copied out at the end: GCC if-converts (and so vectorises) the conditional
  // updates below only on storage it knows it may read and write unconditionally.
  alignas(64) float tb[kPacket];
  alignas(64) int32_t idx[kPacket];
  alignas(64) int32_t kind[kPacket];
  for (int k = 0; k < kPacket; ++k) {
    tb[k] = std::numeric_limits<float>::infinity();
    idx[k] = -1;
    kind[k] = kLaneSphere;
  }
  for (size_t i = 0; i < P.spheres.size(); ++i) {
    const SphereGeom& g = P.spheres[i];
    const glm::vec3 f = o - g.center;
    const float c = glm::dot(f, f) - g.r2;
    const int32_t id = static_cast<int32_t>(i);
    for (int k = 0; k < kPacket; ++k) {
      const float b = f.x * dx[k] + f.y * dy[k] + f.z * dz[k];
      const float gx = f.x - b * dx[k], gy = f.y - b * dy[k], gz = f.z - b * dz[k];
      const float disc = g.r2 - (gx * gx + gy * gy + gz * gz);
      const float sq = std::sqrt(std::max(disc, 0.0f));
      const float q = b > 0.0f ? -b - sq : -b + sq;
      const float t0 = c / q, t1 = q;
      const float lo = std::min(t0, t1), hi = std::max(t0, t1);
      const float t = lo > 0.0f ? lo : hi;
      const bool hit = disc >= 0.0f && q != 0.0f && t > 0.0f && t < tb[k];
      tb[k] = hit ? t : tb[k];
      idx[k] = hit ? id : idx[k];
      kind[k] = hit ? kLaneSphere : kind[k];
    }
  }
  for (size_t i = 0; i < P.boxes.size(); ++i) {
    const BoxGeom& g = P.boxes[i];
    const glm::vec3 ol = g.Rt * (o - g.center);
    const glm::mat3& R = g.Rt;
    const int32_t id = static_cast<int32_t>(i);
    for (int k = 0; k < kPacket; ++k) {
      // d' = Rt·d (glm: R[col][row]).
      const float lx = R[0][0] * dx[k] + R[1][0] * dy[k] + R[2][0] * dz[k];
      const float ly = R[0][1] * dx[k] + R[1][1] * dy[k] + R[2][1] * dz[k];
      const float lz = R[0][2] * dx[k] + R[1][2] * dy[k] + R[2][2] * dz[k];
      const float ix = 1.0f / lx, iy = 1.0f / ly, iz = 1.0f / lz;
      const float ax = (-g.half.x - ol.x) * ix, bx = (g.half.x - ol.x) * ix;
      const float ay = (-g.half.y - ol.y) * iy, by = (g.half.y - ol.y) * iy;
      const float az = (-g.half.z - ol.z) * iz, bz = (g.half.z - ol.z) * iz;
      const float tn = std::max(std::max(std::min(ax, bx), std::min(ay, by)), std::min(az, bz));
      const float tf = std::min(std::min(std::max(ax, bx), std::max(ay, by)), std::max(az, bz));
      const float t = tn > 0.0f ? tn : tf;
      const bool hit = tn <= tf && t > 0.0f && t < tb[k];
      tb[k] = hit ? t : tb[k];
      idx[k] = hit ? id : idx[k];
      kind[k] = hit ? kLaneBox : kind[k];
    }
  }
  for (int k = 0; k < kPacket; ++k) {
    ph.t[k] = tb[k];
    ph.index[k] = idx[k];
    ph.kind[k] = kind[k];
  }
  if (P.has_meshes) {
    for (int k = 0; k < n; ++k) {
      const Ray ray{o, glm::vec3(dx[k], dy[k], dz[k])};
      MeshHit& mh = ph.mesh[k];
      if (P.meshes.intersect(ray, 0.0f, ph.t[k], mh)) {
        ph.t[k] = mh.t;
        ph.index[k] = static_cast<int32_t>(mh.mesh);
        ph.kind[k] = kLaneMesh;
      }
    }
  }
}

// Lane k of a packet as the Hit that shadeHit() reads (a hit lane: ph.index[k] ≥ 0).
Hit laneHit(const Prepared& P, glm::vec3 o, const float* dx, const float* dy, const float* dz, const PacketHits& ph, int k) {
  Hit h;
  h.t = ph.t[k];
  h.index = ph.index[k];
  const glm::vec3 d(dx[k], dy[k], dz[k]);
  if (ph.kind[k] == kLaneSphere) {
    h.kind = Kind::Sphere;
    h.local = (o - P.spheres[static_cast<size_t>(h.index)].center) + h.t * d;
  } else if (ph.kind[k] == kLaneBox) {
    h.kind = Kind::Box;
    const BoxGeom& g = P.boxes[static_cast<size_t>(h.index)];
    h.local = g.Rt * (o - g.center) + h.t * (g.Rt * d);
    // The face hit: the axis where the point is closest to the slab, relative to its size.
    float best = -1.0f;
    for (int a = 0; a < 3; ++a) {
      const float r = std::abs(h.local[a]) / g.half[a];
      if (r > best) {
        best = r;
        h.axis = a;
      }
    }
    h.sign = h.local[h.axis] >= 0.0f ? 1.0f : -1.0f;
  } else {
    h.kind = Kind::Mesh;
    h.mh = ph.mesh[k];
  }
  return h;
}

// Any surface in (0, t_max) except the convex primitive `skip_kind/skip_index`.
bool occluded(const Prepared& P, const Ray& ray, float t_max, Kind skip_kind, int skip_index) {
  float t;
  glm::vec3 local;
  for (size_t i = 0; i < P.spheres.size(); ++i) {
    if (skip_kind == Kind::Sphere && static_cast<int>(i) == skip_index) continue;
    if (intersectSphere(P.spheres[i], ray, 0.0f, t_max, t, local)) return true;
  }
  int axis;
  float sign;
  for (size_t i = 0; i < P.boxes.size(); ++i) {
    if (skip_kind == Kind::Box && static_cast<int>(i) == skip_index) continue;
    if (intersectBox(P.boxes[i], ray, 0.0f, t_max, t, local, axis, sign)) return true;
  }
  return P.has_meshes && P.meshes.occluded(ray, 0.0f, t_max);
}

struct Surface {
  glm::vec3 P, Ng, N;  // world position; unit geometric and shading normals, facing the viewer
  glm::vec2 uv{0.0f};
  float uv_per_world = 1.0f;  // UV units per world unit (for the mip level)
  int material = -1;
};

constexpr float kPi = 3.14159265358979323846f;

Surface surfaceAt(const Prepared& P, const Ray& ray, const Hit& h, bool want_uv) {
  Surface s;
  switch (h.kind) {
    case Kind::Sphere: {
      const SphereGeom& g = P.spheres[static_cast<size_t>(h.index)];
      s.P = g.center + h.local;
      s.Ng = s.N = h.local / g.radius;
      s.material = P.sphere_mat[static_cast<size_t>(h.index)];
      if (want_uv) {
        const glm::vec3 d = glm::normalize(h.local);
        s.uv = glm::vec2(0.5f + std::atan2(d.x, d.z) / (2.0f * kPi), 0.5f + std::asin(std::clamp(d.y, -1.0f, 1.0f)) / kPi);
        s.uv_per_world = 1.0f / (kPi * g.radius);
      }
      break;
    }
    case Kind::Box: {
      const BoxGeom& g = P.boxes[static_cast<size_t>(h.index)];
      glm::vec3 nl(0.0f);
      nl[h.axis] = h.sign;
      s.P = g.center + g.R * h.local;
      s.Ng = s.N = g.R * nl;
      s.material = P.box_mat[static_cast<size_t>(h.index)];
      if (want_uv) {
        // The face's two other axes, in a right-handed order seen from outside.
        const int a = (h.axis + 1) % 3, b = (h.axis + 2) % 3;
        const float ua = h.local[a] / (2.0f * g.half[a]) + 0.5f;
        const float vb = h.local[b] / (2.0f * g.half[b]) + 0.5f;
        s.uv = glm::vec2(h.sign > 0.0f ? ua : 1.0f - ua, vb);
        s.uv_per_world = 1.0f / (2.0f * std::max(g.half[a], g.half[b]));
      }
      break;
    }
    case Kind::Mesh: {
      const TriMesh& m = P.scene->meshes[static_cast<size_t>(h.index)];
      const size_t tri = h.mh.triangle;
      const uint32_t i0 = m.indices[tri * 3], i1 = m.indices[tri * 3 + 1], i2 = m.indices[tri * 3 + 2];
      const float u = h.mh.u, v = h.mh.v, w = 1.0f - u - v;
      s.P = ray.o + h.t * ray.d;
      glm::vec3 ng = h.mh.Ng;
      const float len = glm::length(ng);
      s.Ng = len > 0.0f ? ng / len : -ray.d;
      if (!m.normals.empty()) {
        glm::vec3 n = w * m.normals[i0] + u * m.normals[i1] + v * m.normals[i2];
        const float nl = glm::length(n);
        s.N = nl > 0.0f ? n / nl : s.Ng;
        // Interpolated normals point to the side the smoothing-group normals chose; keep the
        // geometric normal on the same side.
        if (glm::dot(s.N, s.Ng) < 0.0f) s.Ng = -s.Ng;
      } else {
        s.N = s.Ng;
      }
      // The primitive containing this triangle gives the material.
      const uint32_t first = static_cast<uint32_t>(tri * 3);
      s.material = -1;
      for (const auto& p : m.primitives)
        if (first >= p.first_index && first < p.first_index + p.index_count) {
          s.material = p.material;
          break;
        }
      if (want_uv && m.uvs.size() == m.positions.size()) {
        const glm::vec2 t0 = m.uvs[i0], t1 = m.uvs[i1], t2 = m.uvs[i2];
        s.uv = w * t0 + u * t1 + v * t2;
        const float uv_area = std::abs((t1.x - t0.x) * (t2.y - t0.y) - (t2.x - t0.x) * (t1.y - t0.y));
        const float world_area = len;  // |e1 × e2|, both twice the triangle's area
        s.uv_per_world = world_area > 0.0f ? std::sqrt(uv_area / world_area) : 0.0f;
      }
      break;
    }
  }
  // Face the viewer: both sides are shaded.
  if (glm::dot(s.Ng, ray.d) > 0.0f) {
    s.Ng = -s.Ng;
    s.N = -s.N;
  }
  return s;
}

struct SampleOut {
  glm::vec3 total{0.0f}, ambient{0.0f}, diffuse{0.0f}, specular{0.0f};
  bool hit = false;
};

glm::vec3 background(const Prepared& P, float x, float y) {
  const ImageDesc& im = P.scene->image;
  if (!im.checker) return im.background;
  const float cell = static_cast<float>(im.height) / 8.0f;
  const int cx = static_cast<int>(std::floor(x / cell)), cy = static_cast<int>(std::floor(y / cell));
  return ((cx + cy) & 1) ? glm::vec3(0.3f) : glm::vec3(0.1f);
}

struct ThreadStats {
  uint64_t shadow_rays = 0, shaded = 0, lookups = 0;
  uint32_t rejected = 0;
  char pad[64];  // keep threads' counters on separate cache lines
};

SampleOut shadeHit(const Prepared& P, const Ray& ray, const Hit& h, float px, float py, int depth, ThreadStats& ts);

SampleOut traceSample(const Prepared& P, Ray ray, float px, float py, int depth, ThreadStats& ts) {
  Hit h;
  if (!nearest(P, ray, 0.0f, h)) {
    SampleOut out;
    out.total = background(P, px, py);
    return out;
  }
  return shadeHit(P, ray, h, px, py, depth, ts);
}

SampleOut shadeHit(const Prepared& P, const Ray& ray, const Hit& h, float px, float py, int depth, ThreadStats& ts) {
  SampleOut out;
  out.hit = true;
  ++ts.shaded;
  const Surface s = surfaceAt(P, ray, h, P.any_maps);
  const MaterialRuntime& mr =
      (s.material >= 0 && static_cast<size_t>(s.material) < P.mats.size()) ? P.mats[static_cast<size_t>(s.material)] : P.default_mat;
  const glm::vec3 V = -ray.d;
  // The fast path wants unit vectors: the normal is renormalised (a sphere's local/radius is
  // unit only to a few ulps), V is a camera or transparency ray's unit direction.
  const glm::vec3 N = P.fast ? glm::normalize(s.N) : s.N;
  const float NV = glm::dot(N, V);
  // The exact law's shading point (double, model/shading.h): always on the exact path, and on
  // the fast path only for a light it hands back (N·L ≈ 0, or Blinn with L ≈ −V).
  ShadingPoint sp;
  bool have_sp = false;
  auto exactPoint = [&]() -> const ShadingPoint& {
    if (!have_sp) sp = makeShadingPoint(s.N, V), have_sp = true;
    return sp;
  };
  if (!P.fast) exactPoint();
  HitColors hc = baseColors(mr.pm);
  // The material as shaded here: the prepared one, or with a glossiness map a copy with this
  // hit's exponent (docs/MODEL.md §5.1).
  const PreparedMaterial* pm = &mr.pm;
  const FastMaterial* fm = &mr.fm;
  PreparedMaterial pm_hit;
  FastMaterial fm_hit;
  if (!mr.maps.empty()) {
    const float footprint = P.footprint_per_t * h.t / std::max(std::abs(NV), 0.2f);
    ts.lookups += applySurfaceMaps(mr.maps, s.uv, footprint * s.uv_per_world, hc);
    if (mr.maps.glossiness) {
      ++ts.lookups;
      if (const std::optional<float> g =
              glossinessAt(mr.maps, s.uv, footprint * s.uv_per_world, mr.glossiness)) {
        pm_hit = mr.pm;
        pm_hit.n = std::max(specularExponent(mr.shader, *g), 1.0);
        fm_hit = makeFastMaterial(pm_hit);
        pm = &pm_hit;
        fm = &fm_hit;
      }
    }
  }
  LightAccum acc;
  if (P.light_loop) {
    const bool convex = h.kind != Kind::Mesh;
    const float mag = std::max({std::abs(s.P.x), std::abs(s.P.y), std::abs(s.P.z)});
    const float eps = 1e-4f + mag * (1.0f / 131072.0f);
    for (const auto& light : P.lights) {
      glm::vec3 L;
      float dist = std::numeric_limits<float>::max();
      if (light.point) {
        L = light.p - s.P;
      } else {
        L = light.p;
      }
      // Lights behind the shading normal contribute nothing (SPEC §2 step 1): no shadow ray.
      if (glm::dot(L, s.N) <= 0.0f) continue;
      if (P.shadows) {
        const float gl = glm::dot(L, s.Ng);
        Ray sr;
        sr.o = s.P + (gl >= 0.0f ? eps : -eps) * s.Ng;
        if (light.point) {
          const glm::vec3 to = light.p - sr.o;
          dist = glm::length(to);
          if (!(dist > 0.0f)) continue;
          sr.d = to / dist;
        } else {
          sr.d = glm::normalize(L);
        }
        ++ts.shadow_rays;
        // A convex primitive cannot shadow itself where the light is on the outer side.
        const bool self_skip = convex && gl > 0.0f;
        if (occluded(P, sr, dist, h.kind, self_skip ? h.index : -1)) continue;
      }
      if (!P.fast || !accumulateLightFast(*fm, N, V, NV, L, light.C, acc))
        accumulateLight(*pm, exactPoint(), L, light.C, acc);
    }
    ts.rejected += acc.rejected;
  }
  const ShadeResult r = !P.fast           ? finish(*pm, hc, acc, P.ambient, P.terms)
                        : mr.maps.empty() ? finishFastUntextured(*pm, acc, P.ambient, P.terms)
                                          : finishFast(*pm, hc, acc, P.ambient, P.terms);
  ts.rejected += r.rejected;
  const float op = std::clamp(hc.opacity, 0.0f, 1.0f);
  out.total = r.total;
  if (P.terms.ambient) out.ambient = op * r.ambient;
  if (P.terms.diffuse) out.diffuse = op * (r.diffuse + r.self_illum);
  if (P.terms.specular) out.specular = r.specular;
  if (op < 1.0f && depth < 4) {
    Ray next;
    next.d = ray.d;
    const float mag = std::max({std::abs(s.P.x), std::abs(s.P.y), std::abs(s.P.z)});
    next.o = s.P - (1e-4f + mag * (1.0f / 131072.0f)) * s.Ng;  // just behind the surface
    const SampleOut behind = traceSample(P, next, px, py, depth + 1, ts);
    out.total += (1.0f - op) * behind.total;
  }
  return out;
}

// The per-lane state of shadePacket(), in structure-of-arrays form.
struct PacketLanes {
  alignas(64) float nx[kPacket], ny[kPacket], nz[kPacket], qx[kPacket], qy[kPacket], qz[kPacket];
  alignas(64) float vx[kPacket], vy[kPacket], vz[kPacket], on[kPacket];
  alignas(64) float n[kPacket], kin[kPacket], kout[kPacket], soft[kPacket], isoft[kPacket], blinn[kPacket];
  alignas(64) float dr[kPacket], dg[kPacket], db[kPacket], sr[kPacket], sg[kPacket], sb[kPacket];
  alignas(64) float base[kPacket], wspec[kPacket];
  alignas(64) int32_t hand_back[kPacket], mi[kPacket];
};

// One light over the lanes: the diffuse sum, and each lane's lobe base and weight (the power
// is taken by the caller, only if some lane needs it). kPoint: L = p − Q per lane, else the
// light's direction, normalised once (the same operations, so the same value, as per lane).
// kBlinn: some lane's material is Blinn; without one, the half-vector cosine is not computed
// (it would be multiplied by 0). Returns nonzero when some lane must be handed back to the
// exact law. Inlined into each SIMD clone of shadePacket (a call would lose the clone's ISA).
template <bool kPoint, bool kBlinn>
[[gnu::always_inline]] inline int32_t lightLanes(PacketLanes& S, const Prepared::Light& light) {
  const float Cr = light.C.x, Cg = light.C.y, Cb = light.C.z;
  float dlx = 0.0f, dly = 0.0f, dlz = 0.0f;
  bool dir_ok = true;
  if (!kPoint) {
    const float len2 = light.p.x * light.p.x + light.p.y * light.p.y + light.p.z * light.p.z;
    dir_ok = (len2 > 0.0f) & (len2 < FLT_MAX);
    const float inv = 1.0f / std::sqrt(dir_ok ? len2 : 1.0f);
    dlx = light.p.x * inv, dly = light.p.y * inv, dlz = light.p.z * inv;
  }
  int32_t any_back = 0;
  for (int k = 0; k < kPacket; ++k) {
    float lx = dlx, ly = dly, lz = dlz;
    bool len_ok = dir_ok;
    if (kPoint) {
      const float Lx = light.p.x - S.qx[k], Ly = light.p.y - S.qy[k], Lz = light.p.z - S.qz[k];
      const float len2 = Lx * Lx + Ly * Ly + Lz * Lz;
      len_ok = (len2 > 0.0f) & (len2 < FLT_MAX);  // & and |: no short-circuit branches
      const float inv = 1.0f / std::sqrt(len_ok ? len2 : 1.0f);
      lx = Lx * inv, ly = Ly * inv, lz = Lz * inv;
    }
    const float vx = S.vx[k], vy = S.vy[k], vz = S.vz[k];
    const float NL = S.nx[k] * lx + S.ny[k] * ly + S.nz[k] * lz;
    const float NV = S.nx[k] * vx + S.ny[k] * vy + S.nz[k] * vz;
    const float c_phong = 2.0f * NL * NV - (lx * vx + ly * vy + lz * vz);
    float c = std::min(c_phong, 1.0f);
    bool blinn_bad = false;
    if (kBlinn) {
      const float hx = lx + vx, hy = ly + vy, hz = lz + vz;
      const float hl2 = hx * hx + hy * hy + hz * hz;
      const float c_blinn = (NL + NV) / std::sqrt(std::max(hl2, 1e-30f));
      // Selections as multiplications by 0/1 where an operand is costly: GCC would otherwise
      // compute it under a branch, which stops vectorisation at AVX2/AVX-512 widths.
      c = std::min(S.blinn[k] * c_blinn + (1.0f - S.blinn[k]) * c_phong, 1.0f);
      blinn_bad = (S.blinn[k] != 0.0f) & (hl2 < 1e-4f);
    }
    const bool on = S.on[k] != 0.0f;
    const bool back = on & (!len_ok | (std::abs(NL) < 1e-4f) | blinn_bad);
    const bool lit = on & !back & (NL > 0.0f);
    const float nl = std::min(NL, 1.0f);
    const float r = std::min(nl * S.isoft[k], 1.0f);
    const float sf = nl < S.soft[k] ? r * (2.0f - r) : 1.0f;
    const float mlit = lit ? 1.0f : 0.0f;
    const float wd = nl * mlit;
    S.dr[k] += wd * Cr, S.dg[k] += wd * Cg, S.db[k] += wd * Cb;
    S.base[k] = S.kin[k] * c * sf;
    S.wspec[k] = S.kout[k] * (mlit * (c > 0.0f ? 1.0f : 0.0f));
    S.hand_back[k] = back ? 1 : 0;
    any_back |= S.hand_back[k];
  }
  return any_back;
}

// Shades the analytic hits of one packet (Prepared::packet holds): the normals, hit points and
// per-lane material constants are set up object by object in vector loops (a lane takes an
// object's values where it hit that object), and the light loop runs over the lanes in
// structure-of-arrays form with the branch-free power of model/shading_fast.h. The arithmetic
// is laneHit() + surfaceAt() + accumulateLightFast()'s, operation for operation, so a lane
// shades as the per-hit path would. Lanes that hit a mesh are left to shadeHit(). A light that
// a lane's fast path would hand back (N·L ≈ 0, Blinn with L ≈ −V) is evaluated for that lane by
// the exact accumulateLight(). Writes each shaded lane's colour to (cr, cg, cb)[k], sets
// done[k], and returns their count.
P3DS_SIMD_CLONES int shadePacket(const Prepared& P, glm::vec3 o, const float* __restrict dx, const float* __restrict dy,
                                 const float* __restrict dz, int np, const PacketHits& __restrict ph, bool* __restrict done,
                                 float* __restrict cr, float* __restrict cg, float* __restrict cb, ThreadStats& ts) {
  PacketLanes S;
  alignas(64) float k0r[kPacket], k0g[kPacket], k0b[kPacket], kdr[kPacket], kdg[kPacket], kdb[kPacket];
  alignas(64) float ksr[kPacket], ksg[kPacket], ksb[kPacket];
  const float* __restrict t = ph.t;
  const int32_t* __restrict index = ph.index;
  const int32_t* __restrict kind = ph.kind;
  const int nmat = static_cast<int>(P.mats.size());
  // A material slot that is not one of the scene's gives the default material (index −1).
  auto slot = [nmat](int m) { return (m >= 0 && m < nmat) ? m : -1; };
  int shaded = 0;
  for (int k = 0; k < kPacket; ++k) {
    const bool use = (k < np) & (index[k] >= 0) & (kind[k] != kLaneMesh);
    S.on[k] = use ? 1.0f : 0.0f;
    shaded += use ? 1 : 0;
    S.nx[k] = 0.0f, S.ny[k] = 0.0f, S.nz[k] = 1.0f;
    S.qx[k] = 0.0f, S.qy[k] = 0.0f, S.qz[k] = 0.0f;
    S.mi[k] = -1;
  }
  for (size_t i = 0; i < P.spheres.size(); ++i) {
    const SphereGeom& g = P.spheres[i];
    const glm::vec3 f = o - g.center;
    const int32_t id = static_cast<int32_t>(i), m = slot(P.sphere_mat[i]);
    for (int k = 0; k < kPacket; ++k) {
      const bool sel = (S.on[k] != 0.0f) & (kind[k] == kLaneSphere) & (index[k] == id);
      // local = (o − c) + t·d; Q = c + local; N = normalize(local).
      const float lx = f.x + t[k] * dx[k], ly = f.y + t[k] * dy[k], lz = f.z + t[k] * dz[k];
      const float inv = 1.0f / std::sqrt(lx * lx + ly * ly + lz * lz);
      S.nx[k] = sel ? lx * inv : S.nx[k], S.ny[k] = sel ? ly * inv : S.ny[k], S.nz[k] = sel ? lz * inv : S.nz[k];
      S.qx[k] = sel ? g.center.x + lx : S.qx[k], S.qy[k] = sel ? g.center.y + ly : S.qy[k];
      S.qz[k] = sel ? g.center.z + lz : S.qz[k];
      S.mi[k] = sel ? m : S.mi[k];
    }
  }
  for (size_t i = 0; i < P.boxes.size(); ++i) {
    const BoxGeom& g = P.boxes[i];
    const glm::vec3 ol = g.Rt * (o - g.center);
    const glm::mat3& Rt = g.Rt;
    const glm::mat3& R = g.R;
    const int32_t id = static_cast<int32_t>(i), m = slot(P.box_mat[i]);
    for (int k = 0; k < kPacket; ++k) {
      const bool sel = (S.on[k] != 0.0f) & (kind[k] == kLaneBox) & (index[k] == id);
      // local = Rt·(o − c) + t·(Rt·d)
      const float ldx = Rt[0][0] * dx[k] + Rt[1][0] * dy[k] + Rt[2][0] * dz[k];
      const float ldy = Rt[0][1] * dx[k] + Rt[1][1] * dy[k] + Rt[2][1] * dz[k];
      const float ldz = Rt[0][2] * dx[k] + Rt[1][2] * dy[k] + Rt[2][2] * dz[k];
      const float lx = ol.x + t[k] * ldx, ly = ol.y + t[k] * ldy, lz = ol.z + t[k] * ldz;
      // The face: the axis where |local| / half is largest (the first of equals).
      const float r0 = std::abs(lx) / g.half.x, r1 = std::abs(ly) / g.half.y, r2 = std::abs(lz) / g.half.z;
      float best = -1.0f;
      int32_t axis = 0;
      axis = r0 > best ? 0 : axis, best = r0 > best ? r0 : best;
      axis = r1 > best ? 1 : axis, best = r1 > best ? r1 : best;
      axis = r2 > best ? 2 : axis;
      const float la = axis == 0 ? lx : (axis == 1 ? ly : lz);
      const float sign = la >= 0.0f ? 1.0f : -1.0f;
      const float ex = axis == 0 ? sign : 0.0f, ey = axis == 1 ? sign : 0.0f, ez = axis == 2 ? sign : 0.0f;
      // Q = c + R·local; N = R·(sign · e_axis)
      const float Qx = g.center.x + (R[0][0] * lx + R[1][0] * ly + R[2][0] * lz);
      const float Qy = g.center.y + (R[0][1] * lx + R[1][1] * ly + R[2][1] * lz);
      const float Qz = g.center.z + (R[0][2] * lx + R[1][2] * ly + R[2][2] * lz);
      const float Nx = R[0][0] * ex + R[1][0] * ey + R[2][0] * ez;
      const float Ny = R[0][1] * ex + R[1][1] * ey + R[2][1] * ez;
      const float Nz = R[0][2] * ex + R[1][2] * ey + R[2][2] * ez;
      S.nx[k] = sel ? Nx : S.nx[k], S.ny[k] = sel ? Ny : S.ny[k], S.nz[k] = sel ? Nz : S.nz[k];
      S.qx[k] = sel ? Qx : S.qx[k], S.qy[k] = sel ? Qy : S.qy[k], S.qz[k] = sel ? Qz : S.qz[k];
      S.mi[k] = sel ? m : S.mi[k];
    }
  }
  for (int k = 0; k < kPacket; ++k) {
    // Face the viewer (both sides are shaded, as in shadeHit).
    const bool use = S.on[k] != 0.0f;
    const bool flip = use & (S.nx[k] * dx[k] + S.ny[k] * dy[k] + S.nz[k] * dz[k] > 0.0f);
    S.nx[k] = flip ? -S.nx[k] : S.nx[k], S.ny[k] = flip ? -S.ny[k] : S.ny[k], S.nz[k] = flip ? -S.nz[k] : S.nz[k];
    S.vx[k] = use ? -dx[k] : 0.0f, S.vy[k] = use ? -dy[k] : 0.0f, S.vz[k] = use ? -dz[k] : 1.0f;
    S.dr[k] = S.dg[k] = S.db[k] = S.sr[k] = S.sg[k] = S.sb[k] = 0.0f;
  }
  // The lanes' lobe and pixel constants (a gather from the materials).
  float any_blinn = 0.0f;
  for (int k = 0; k < kPacket; ++k) {
    const MaterialRuntime& mr = S.mi[k] >= 0 ? P.mats[static_cast<size_t>(S.mi[k])] : P.default_mat;
    const FastMaterial& fm = mr.fm;
    S.n[k] = fm.n, S.kin[k] = fm.kin, S.kout[k] = fm.kout;
    S.soft[k] = fm.soften, S.isoft[k] = fm.inv_soften, S.blinn[k] = fm.blinn ? 1.0f : 0.0f;
    any_blinn = std::max(any_blinn, S.blinn[k] * S.on[k]);
    const UntexturedTerms& f = mr.terms;
    k0r[k] = f.K0.x, k0g[k] = f.K0.y, k0b[k] = f.K0.z;
    kdr[k] = f.Kd.x, kdg[k] = f.Kd.y, kdb[k] = f.Kd.z;
    ksr[k] = f.Ks.x, ksg[k] = f.Ks.y, ksb[k] = f.Ks.z;
  }
  ts.shaded += static_cast<uint64_t>(shaded);
  if (P.light_loop) {
    for (size_t j = 0; j < P.lights.size(); ++j) {
      const Prepared::Light& light = P.lights[j];
      const int32_t any_back = light.point ? (any_blinn != 0.0f ? lightLanes<true, true>(S, light) : lightLanes<true, false>(S, light))
                                           : (any_blinn != 0.0f ? lightLanes<false, true>(S, light) : lightLanes<false, false>(S, light));
      const float Cr = light.C.x, Cg = light.C.y, Cb = light.C.z;
      // Skipped when no lane has a lit highlight: level 0 (kout 0), the specular term not
      // asked, or the light behind every surface of the packet.
      float any = 0.0f;
      for (int k = 0; k < kPacket; ++k) any = std::max(any, S.wspec[k]);
      if (any > 0.0f) {
        for (int k = 0; k < kPacket; ++k) {
          const float ws = S.wspec[k] * safePowPoly(S.base[k], S.n[k]);
          S.sr[k] += ws * Cr, S.sg[k] += ws * Cg, S.sb[k] += ws * Cb;
        }
      }
      // The lanes handed back for this light: the exact law (model/shading.h).
      for (int k = 0; any_back != 0 && k < kPacket; ++k) {
        if (!S.hand_back[k]) continue;
        const glm::vec3 N(S.nx[k], S.ny[k], S.nz[k]), V(S.vx[k], S.vy[k], S.vz[k]);
        const glm::vec3 L = light.point ? light.p - glm::vec3(S.qx[k], S.qy[k], S.qz[k]) : light.p;
        LightAccum acc;
        const MaterialRuntime& mr = S.mi[k] >= 0 ? P.mats[static_cast<size_t>(S.mi[k])] : P.default_mat;
        accumulateLight(mr.pm, makeShadingPoint(N, V), L, light.C, acc);
        S.dr[k] += acc.diffuse.x, S.dg[k] += acc.diffuse.y, S.db[k] += acc.diffuse.z;
        S.sr[k] += acc.specular.x, S.sg[k] += acc.specular.y, S.sb[k] += acc.specular.z;
        ts.rejected += acc.rejected;
      }
    }
  }
  // The pixel: (K0 + Kd·D) + Ks·S with the material's UntexturedTerms.
  for (int k = 0; k < kPacket; ++k) {
    done[k] = S.on[k] != 0.0f;
    cr[k] = (k0r[k] + kdr[k] * S.dr[k]) + ksr[k] * S.sr[k];
    cg[k] = (k0g[k] + kdg[k] * S.dg[k]) + ksg[k] * S.sg[k];
    cb[k] = (k0b[k] + kdb[k] * S.db[k]) + ksb[k] * S.sb[k];
  }
  return shaded;
}

// rayDir() for a whole packet, in structure-of-arrays form (vectorised; the same arithmetic
// and rounding as rayDir: GLM's normalize is v · (1/√(v·v))).
P3DS_SIMD_CLONES void packetDirections(const CameraFrame& c, const float* __restrict px, const float* __restrict py,
                                       float* __restrict dx, float* __restrict dy, float* __restrict dz) {
  for (int k = 0; k < kPacket; ++k) {
    const float sx = (2.0f * px[k] * c.inv_w - 1.0f) * c.tan_half * c.aspect;
    const float sy = (1.0f - 2.0f * py[k] * c.inv_h) * c.tan_half;
    const float vx = c.f.x + sx * c.r.x + sy * c.u.x;
    const float vy = c.f.y + sx * c.r.y + sy * c.u.y;
    const float vz = c.f.z + sx * c.r.z + sy * c.u.z;
    const float inv = 1.0f / std::sqrt(vx * vx + vy * vy + vz * vz);
    dx[k] = vx * inv, dy[k] = vy * inv, dz[k] = vz * inv;
  }
}

// The m×m jittered grid of samplePattern(): sample k = j·m + i in cell (i, j), jittered by
// Rng{s0}'s k-th output (SplitMix64 is a counter hash, output k = mix(s0 + (k+1)·γ), so the
// outputs are computed independently — in vector lanes — and equal the sequential ones).
P3DS_SIMD_CLONES void jitteredGrid(uint64_t s0, int m, glm::vec2* pts) {
  const int n = m * m;  // ≤ 4096
  alignas(64) float ux[4096], uy[4096];
  for (int k = 0; k < n; ++k) {
    const uint64_t z = splitMix64(s0 + static_cast<uint64_t>(k) * kSplitMixGamma);
    // Both values are below 2^24: exact as int32, whose conversion vectorises.
    ux[k] = static_cast<float>(static_cast<int32_t>(z >> 40)) * (1.0f / 16777216.0f);
    uy[k] = static_cast<float>(static_cast<int32_t>((z >> 16) & 0xFFFFFFu)) * (1.0f / 16777216.0f);
  }
  const float inv = 1.0f / static_cast<float>(m);
  for (int j = 0, k = 0; j < m; ++j)
    for (int i = 0; i < m; ++i, ++k) pts[k] = glm::vec2((static_cast<float>(i) + ux[k]) * inv, (static_cast<float>(j) + uy[k]) * inv);
}

// Sample positions inside a pixel, in [0,1)².
void samplePattern(int spp, uint64_t seed, int x, int y, std::vector<glm::vec2>& pts) {
  pts.resize(static_cast<size_t>(spp));
  if (spp == 1) {
    pts[0] = glm::vec2(0.5f);
    return;
  }
  Rng rng{splitMix64(seed ^ splitMix64((static_cast<uint64_t>(static_cast<uint32_t>(y)) << 32) | static_cast<uint32_t>(x)))};
  const int m = static_cast<int>(std::sqrt(static_cast<double>(spp)) + 0.5);  // spp ≥ 2: rounds
  if (m * m == spp) {
    if (spp >= 16) {  // vector lanes pay from 16 samples on; below, the loop set-up costs more
      jitteredGrid(rng.s, m, pts.data());
      return;
    }
    const float inv = 1.0f / static_cast<float>(m);
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        const glm::vec2 u = rng.next2();  // the same values as jitteredGrid's
        pts[static_cast<size_t>(j * m + i)] = glm::vec2((static_cast<float>(i) + u.x) * inv, (static_cast<float>(j) + u.y) * inv);
      }
    return;
  }
  // Latin hypercube: stratum k in x, a shuffled stratum in y. (The permutation lives on the
  // stack, spp ≤ 4096: no allocation in a worker thread.)
  std::array<int16_t, 4096> perm;
  for (int k = 0; k < spp; ++k) perm[static_cast<size_t>(k)] = static_cast<int16_t>(k);
  for (int k = spp - 1; k > 0; --k) {
    const int r = static_cast<int>(rng.next() * static_cast<float>(k + 1));
    std::swap(perm[static_cast<size_t>(k)], perm[static_cast<size_t>(std::min(r, k))]);
  }
  const float inv = 1.0f / static_cast<float>(spp);
  for (int k = 0; k < spp; ++k)
    pts[static_cast<size_t>(k)] = glm::vec2((static_cast<float>(k) + rng.next()) * inv,
                                            (static_cast<float>(perm[static_cast<size_t>(k)]) + rng.next()) * inv);
}

// True when some object could cast a shadow on another point of the scene: more than one
// object, or any mesh (a mesh can shadow itself).
bool anythingCanOcclude(const Scene& scene) {
  if (scene.objects.size() > 1) return true;
  for (const auto& o : scene.objects)
    if (o.type == ObjectDesc::Type::Mesh) return true;
  return false;
}

// Everything the render loop reads, built once: geometry, Embree, prepared materials, textures.
bool prepareScene(const Scene& scene, const RenderOptions& options, Prepared& P, Diagnostics& diag) {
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
    mr.terms = untexturedTerms(mr.pm, scene.ambient, TermMask{scene.term_ambient, scene.term_diffuse, scene.term_specular});
    mr.maps = resolveSurfaceMaps(m, dirs, P.textures, diag, where, mr.pm.path != SpecularPath::None);
    mr.shader = m.shader;
    mr.glossiness = m.glossiness;
    return mr;
  };
  for (size_t i = 0; i < scene.materials.size(); ++i)
    P.mats.push_back(prepMat(scene.materials[i], "materials/" + scene.materials[i].name));
  P.default_mat = prepMat(Material{}, "default material");
  for (const auto& m : P.mats)
    if (!m.maps.empty()) P.any_maps = true;

  for (const auto& l : scene.lights) {
    Prepared::Light pl;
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
    if (!(P.ambient[i] >= 0.0f && P.ambient[i] <= 1e30f)) P.fast = false;  // finishFastUntextured's precondition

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
      case ObjectDesc::Type::Mesh: break;  // all of scene.meshes go to Embree below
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
  P.packet = P.fast && !P.any_maps && !P.shadows && !options.terms;
  for (const auto& m : P.mats)
    if (m.pm.opacity < 1.0f) P.packet = false;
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

}  // namespace

CameraRay cameraRay(const CameraDesc& cam, int width, int height, float x, float y) {
  const CameraFrame f = makeFrame(cam, width, height);
  return {f.eye, rayDir(f, x, y)};
}

namespace {

struct PixelSum {
  SampleOut sum;
  int hits = 0;
};

}  // namespace

struct Renderer::Impl {
  const Scene* scene = nullptr;
  RenderOptions options;  // as prepared (threads, terms, texture folders, exact shading)
  Prepared P;
  int threads = 1;
  double prepare_seconds = 0.0;
  // Every worker's buffers, allocated here by the preparing thread: a worker that allocated
  // would make glibc create an arena for its thread (a 64 MB mapping and fresh page faults).
  std::vector<std::vector<glm::vec2>> pts_buf;
  std::vector<std::vector<PixelSum>> row_buf;
  std::vector<ThreadStats> tstats;
  std::unique_ptr<WorkerPool> pool_;  // created by the first parallel job (core/parallel.h)

  WorkerPool& pool() {
    if (!pool_) pool_ = std::make_unique<WorkerPool>(threads);
    return *pool_;
  }
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;

bool Renderer::prepare(const Scene& scene, const RenderOptions& options, Diagnostics& diag) {
  using Clock = std::chrono::steady_clock;
  const auto t_prep = Clock::now();
  impl_ = std::make_unique<Impl>();
  Impl& I = *impl_;
  const int W = scene.image.width, H = scene.image.height, spp = scene.image.spp;
  if (W <= 0 || H <= 0 || static_cast<long long>(W) * H > (1LL << 26)) {
    diag.error("image", "image size " + std::to_string(W) + "×" + std::to_string(H) + " out of range");
    return false;
  }
  if (spp < 1 || spp > 4096) {
    diag.error("image.spp", "samples per pixel " + std::to_string(spp) + " out of range [1, 4096]");
    return false;
  }
  const glm::vec3 view = scene.camera.target - scene.camera.eye;
  if (!(glm::length(view) > 0.0f) || !(glm::length(glm::cross(view, scene.camera.up)) > 0.0f)) {
    diag.error("camera", "degenerate camera (eye = target, or up parallel to the view)");
    return false;
  }
  if (!prepareScene(scene, options, I.P, diag)) return false;
  I.scene = &scene;
  I.options = options;
  I.threads = std::min(resolveThreads(options.threads), H);
  I.pts_buf.assign(static_cast<size_t>(I.threads), {});
  for (auto& b : I.pts_buf) b.reserve(4096);
  I.row_buf.assign(static_cast<size_t>(I.threads), std::vector<PixelSum>(static_cast<size_t>(W)));
  I.tstats.assign(static_cast<size_t>(I.threads), ThreadStats{});
  I.prepare_seconds = std::chrono::duration<double>(Clock::now() - t_prep).count();
  return true;
}

bool Renderer::run(uint64_t seed, const std::vector<uint16_t>* pixel_spp, Progress* progress, RenderResult& out,
                   Diagnostics& diag) {
  using Clock = std::chrono::steady_clock;
  Impl& I = *impl_;
  if (!I.scene) {
    diag.error("render", "Renderer::run() before a successful prepare()");
    return false;
  }
  const Scene& scene = *I.scene;
  const RenderOptions& options = I.options;
  const int W = scene.image.width, H = scene.image.height, spp = scene.image.spp;
  if (pixel_spp) {
    if (pixel_spp->size() != static_cast<size_t>(W) * static_cast<size_t>(H)) {
      diag.error("pixel_spp", "per-pixel sample counts do not match the image size");
      return false;
    }
    if (!pixel_spp->empty() && *std::max_element(pixel_spp->begin(), pixel_spp->end()) > 4096) {
      diag.error("pixel_spp", "per-pixel sample count out of range [0, 4096]");
      return false;
    }
  }
  // The image is reused when it has the size already (adaptive passes): only the pixels sampled
  // are written.
  if (out.image.width != W || out.image.height != H) out.image = ImageF(W, H);
  if (options.terms) {
    out.ambient = ImageF(W, H);
    out.diffuse = ImageF(W, H);
    out.specular = ImageF(W, H);
    out.coverage.assign(static_cast<size_t>(W) * static_cast<size_t>(H), 0.0f);
  }
  out.stats = RenderStats{};
  out.stats.threads = I.threads;
  out.stats.prepare_seconds = I.prepare_seconds;
  out.stats.textures_loaded = I.P.textures.size();
  out.textures_read = I.P.textures.paths();
  for (auto& ts : I.tstats) ts = ThreadStats{};

  const auto t0 = Clock::now();
  std::atomic<int> next_row{0};
  const Prepared& PR = I.P;
  std::function<void(int)> worker = [&](int tid) {
#ifdef P3DS_HAVE_MXCSR
    const unsigned saved = _mm_getcsr();
    _mm_setcsr(saved | 0x8040u);  // FTZ (bit 15) | DAZ (bit 6)
#endif
    ThreadStats& ts = I.tstats[static_cast<size_t>(tid)];
    std::vector<glm::vec2>& pts = I.pts_buf[static_cast<size_t>(tid)];
    alignas(64) float px[kPacket], py[kPacket], dx[kPacket], dy[kPacket], dz[kPacket];
    int lane_x[kPacket];
    PacketHits ph;
    std::vector<PixelSum>& row = I.row_buf[static_cast<size_t>(tid)];
    int nl = 0;  // lanes filled
    // Traces and shades the lanes gathered so far. A packet holds consecutive samples of the
    // row, across pixels: at 1 or 4 samples per pixel (adaptive batches) it is as full as at 16.
    auto flush = [&]() {
      if (nl == 0) return;
      for (int k = nl; k < kPacket; ++k) px[k] = px[0], py[k] = py[0];  // defined values in unused lanes
      packetDirections(PR.cam, px, py, dx, dy, dz);
      // A camera inside a one-sided primitive traces each ray with nearest(), which passes
      // through that primitive from inside; the packet intersection would not.
      if (!PR.eye_in_one_sided) nearestPacket(PR, PR.cam.eye, dx, dy, dz, nl, ph);
      bool done[kPacket] = {};
      alignas(64) float cr[kPacket], cg[kPacket], cb[kPacket];
      if (PR.packet) shadePacket(PR, PR.cam.eye, dx, dy, dz, nl, ph, done, cr, cg, cb, ts);
      for (int k = 0; k < nl; ++k) {
        PixelSum& ps = row[static_cast<size_t>(lane_x[k])];
        if (done[k]) {
          ps.sum.total += glm::vec3(cr[k], cg[k], cb[k]);
          ++ps.hits;
          continue;
        }
        const Ray ray{PR.cam.eye, glm::vec3(dx[k], dy[k], dz[k])};
        SampleOut s;
        if (PR.eye_in_one_sided) {
          s = traceSample(PR, ray, px[k], py[k], 0, ts);
        } else if (ph.index[k] >= 0) {
          s = shadeHit(PR, ray, laneHit(PR, PR.cam.eye, dx, dy, dz, ph, k), px[k], py[k], 0, ts);
        } else {
          s.total = background(PR, px[k], py[k]);
        }
        ps.sum.total += s.total;
        if (!s.hit) continue;
        ++ps.hits;
        ps.sum.ambient += s.ambient;
        ps.sum.diffuse += s.diffuse;
        ps.sum.specular += s.specular;
      }
      nl = 0;
    };
    for (;;) {
      const int y = next_row.fetch_add(1, std::memory_order_relaxed);
      if (y >= H) break;
      const size_t row0 = static_cast<size_t>(y) * static_cast<size_t>(W);
      if (pixel_spp) {
        // A row without samples (most rows of a late adaptive pass) is skipped after one
        // vectorised pass over its counts.
        const uint16_t* c = pixel_spp->data() + row0;
        uint16_t any = 0;
        for (int x = 0; x < W; ++x) any |= c[x];
        if (any == 0) {
          if (progress) progress->advance(1);
          continue;
        }
      }
      for (int x = 0; x < W; ++x) {
        const int n = pixel_spp ? (*pixel_spp)[row0 + static_cast<size_t>(x)] : spp;
        if (n == 0) continue;
        row[static_cast<size_t>(x)] = PixelSum{};  // only the pixels sampled (adaptive passes touch few)
        samplePattern(n, seed, x, y, pts);
        for (const glm::vec2& p : pts) {
          px[nl] = static_cast<float>(x) + p.x;
          py[nl] = static_cast<float>(y) + p.y;
          lane_x[nl] = x;
          if (++nl == kPacket) flush();
        }
      }
      flush();
      for (int x = 0; x < W; ++x) {
        const int n = pixel_spp ? (*pixel_spp)[row0 + static_cast<size_t>(x)] : spp;
        if (n == 0) continue;
        const float inv_spp = 1.0f / static_cast<float>(n);
        const PixelSum& ps = row[static_cast<size_t>(x)];
        out.image.set(x, y, ps.sum.total * inv_spp);
        if (options.terms) {
          out.ambient.set(x, y, ps.sum.ambient * inv_spp);
          out.diffuse.set(x, y, ps.sum.diffuse * inv_spp);
          out.specular.set(x, y, ps.sum.specular * inv_spp);
          out.coverage[row0 + static_cast<size_t>(x)] = static_cast<float>(ps.hits) * inv_spp;
        }
      }
      if (progress) progress->advance(1);
    }
#ifdef P3DS_HAVE_MXCSR
    _mm_setcsr(saved);
#endif
  };
  if (I.threads == 1) {
    worker(0);
  } else {
    I.pool().run(worker);
  }
  out.stats.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  out.stats.primary_rays = static_cast<uint64_t>(W) * static_cast<uint64_t>(H) * static_cast<uint64_t>(spp);
  if (pixel_spp) {
    out.stats.primary_rays = 0;
    for (uint16_t n : *pixel_spp) out.stats.primary_rays += n;
  }
  for (const auto& ts : I.tstats) {
    out.stats.shadow_rays += ts.shadow_rays;
    out.stats.shaded_samples += ts.shaded;
    out.stats.texture_lookups += ts.lookups;
    out.stats.rejected += ts.rejected;
  }
  if (out.stats.rejected > 0)
    diag.warn("shading", std::to_string(out.stats.rejected) + " non-finite shading inputs were replaced by 0");
  return true;
}

void Renderer::parallelFor(size_t n, const std::function<void(size_t, size_t)>& body) {
  Impl& I = *impl_;
  // ~4 chunks per thread keep all busy to the end; below 1024 items a chunk costs more to hand
  // out than to do.
  const size_t threads = static_cast<size_t>(std::max(I.threads, 1));
  const size_t chunk = std::max<size_t>(1024, n / (4 * threads) + 1);
  if (threads == 1 || n <= chunk) {
    if (n > 0) body(0, n);
    return;
  }
  I.pool().parallelFor(n, chunk, body);
}

std::vector<std::vector<uint8_t>> oneSidedTriangles(const Scene& scene) {
  std::vector<std::vector<uint8_t>> out(scene.meshes.size());
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    const TriMesh& m = scene.meshes[i];
    std::vector<uint8_t> f(m.indices.size() / 3, oneSidedMaterial(scene, -1) ? 1 : 0);
    for (const auto& p : m.primitives) {
      const uint8_t one = oneSidedMaterial(scene, p.material) ? 1 : 0;
      const size_t end = std::min(f.size(), (size_t{p.first_index} + p.index_count) / 3);
      for (size_t t = p.first_index / 3; t < end; ++t) f[t] = one;
    }
    if (std::find(f.begin(), f.end(), uint8_t{1}) != f.end()) out[i] = std::move(f);
  }
  return out;
}

bool render(const Scene& scene, const RenderOptions& options, RenderResult& out, Diagnostics& diag) {
  Renderer r;
  if (!r.prepare(scene, options, diag)) return false;
  out = RenderResult{};
  return r.run(options.seed, options.pixel_spp, options.progress, out, diag);
}

std::vector<Ray> cameraRays(const Scene& scene, uint64_t seed) {
  const int W = scene.image.width, H = scene.image.height, spp = scene.image.spp;
  const CameraFrame cam = makeFrame(scene.camera, W, H);
  std::vector<Ray> rays;
  rays.reserve(static_cast<size_t>(W) * static_cast<size_t>(H) * static_cast<size_t>(spp));
  std::vector<glm::vec2> pts;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      samplePattern(spp, seed, x, y, pts);
      for (const glm::vec2& p : pts)
        rays.push_back(Ray{cam.eye, rayDir(cam, static_cast<float>(x) + p.x, static_cast<float>(y) + p.y)});
    }
  return rays;
}

uint64_t tracePrimaryRays(const Scene& scene, const std::vector<Ray>& rays, int threads, double& seconds) {
  auto P = std::make_unique<Prepared>();
  Diagnostics diag;
  if (!prepareScene(scene, RenderOptions{}, *P, diag)) return UINT64_MAX;
  threads = std::max(1, threads);
  std::vector<uint64_t> hits(static_cast<size_t>(threads) * 8, 0);  // 64 bytes apart
  const auto t0 = std::chrono::steady_clock::now();
  auto worker = [&](int tid) {
    const size_t n = rays.size(), begin = n * static_cast<size_t>(tid) / static_cast<size_t>(threads),
                 end = n * static_cast<size_t>(tid + 1) / static_cast<size_t>(threads);
    uint64_t count = 0;
    // Packets of rays with a common origin, as render() traces a pixel's samples.
    alignas(64) float dx[kPacket], dy[kPacket], dz[kPacket];
    PacketHits ph;
    for (size_t i = begin; i < end; i += kPacket) {
      const int np = static_cast<int>(std::min<size_t>(kPacket, end - i));
      for (int k = 0; k < kPacket; ++k) {
        const size_t r = i + static_cast<size_t>(k < np ? k : 0);  // lanes past np repeat the first ray
        dx[k] = rays[r].d.x;
        dy[k] = rays[r].d.y;
        dz[k] = rays[r].d.z;
      }
      nearestPacket(*P, rays[i].o, dx, dy, dz, np, ph);
      for (int k = 0; k < np; ++k) count += ph.index[k] >= 0 ? 1 : 0;
    }
    hits[static_cast<size_t>(tid) * 8] = count;
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (auto& th : pool) th.join();
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  uint64_t total = 0;
  for (int t = 0; t < threads; ++t) total += hits[static_cast<size_t>(t) * 8];
  return total;
}

}  // namespace p3ds
