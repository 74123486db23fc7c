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
#include <limits>
#include <map>
#include <memory>
#include <thread>

#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#define P3DS_HAVE_MXCSR 1
#endif

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "model/shading.h"
#include "model/shading_fast.h"
#include "tracer/embree_accel.h"
#include "tracer/geometry.h"
#include "tracer/simd.h"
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

// SplitMix64 (Steele, Lea & Flood 2014) as a hash; floats from the top 24 bits.
inline uint64_t mix64(uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
// SplitMix64 as a generator: the state advances by the golden gamma and each output is the
// mix of the state, so successive outputs do not wait on each other; one output gives two
// 24-bit floats.
struct Rng {
  uint64_t s;
  uint64_t next64() {
    s += 0x9E3779B97F4A7C15ull;
    uint64_t z = s;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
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
};

struct Prepared {
  const Scene* scene = nullptr;
  CameraFrame cam;
  std::vector<SphereGeom> spheres;
  std::vector<int> sphere_mat;
  std::vector<BoxGeom> boxes;
  std::vector<int> box_mat;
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

bool nearest(const Prepared& P, const Ray& ray, float t_min, Hit& hit) {
  bool any = false;
  float t;
  glm::vec3 local;
  for (size_t i = 0; i < P.spheres.size(); ++i) {
    if (intersectSphere(P.spheres[i], ray, t_min, hit.t, t, local)) {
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

// Nearest hits of up to kPacket rays sharing the origin o (a pixel's camera samples), with
// t_min = 0: the analytic primitives in structure-of-arrays loops the compiler vectorises
// (the same formulas as geometry.h), Embree per ray. hits[k].index < 0 means a miss.
// All kPacket lanes are intersected (a fixed trip count vectorises at full width), so the
// callers give kPacket finite directions; lanes past n are not reported.
P3DS_SIMD_CLONES void nearestPacket(const Prepared& P, glm::vec3 o, const float* dx, const float* dy, const float* dz, int n, Hit* hits) {
  alignas(64) float tb[kPacket];
  alignas(64) int idx[kPacket];
  alignas(64) int kind[kPacket];
  for (int k = 0; k < kPacket; ++k) {
    tb[k] = std::numeric_limits<float>::infinity();
    idx[k] = -1;
    kind[k] = 0;
  }
  for (size_t i = 0; i < P.spheres.size(); ++i) {
    const SphereGeom& g = P.spheres[i];
    const glm::vec3 f = o - g.center;
    const float c = glm::dot(f, f) - g.r2;
    const int id = static_cast<int>(i);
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
      kind[k] = hit ? 0 : kind[k];
    }
  }
  for (size_t i = 0; i < P.boxes.size(); ++i) {
    const BoxGeom& g = P.boxes[i];
    const glm::vec3 ol = g.Rt * (o - g.center);
    const glm::mat3& R = g.Rt;
    const int id = static_cast<int>(i);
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
      kind[k] = hit ? 1 : kind[k];
    }
  }
  for (int k = 0; k < n; ++k) {
    Hit& h = hits[k];
    h.index = -1;
    h.t = std::numeric_limits<float>::infinity();
    const Ray ray{o, glm::vec3(dx[k], dy[k], dz[k])};
    if (idx[k] >= 0) {
      h.t = tb[k];
      h.index = idx[k];
      if (kind[k] == 0) {
        h.kind = Kind::Sphere;
        h.local = (o - P.spheres[static_cast<size_t>(idx[k])].center) + h.t * ray.d;
      } else {
        h.kind = Kind::Box;
        const BoxGeom& g = P.boxes[static_cast<size_t>(idx[k])];
        h.local = g.Rt * (o - g.center) + h.t * (g.Rt * ray.d);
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
      }
    }
    if (P.has_meshes) {
      MeshHit mh;
      if (P.meshes.intersect(ray, 0.0f, h.t, mh)) {
        h.t = mh.t;
        h.kind = Kind::Mesh;
        h.index = static_cast<int>(mh.mesh);
        h.mh = mh;
      }
    }
  }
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
  if (!mr.maps.empty()) {
    const float footprint = P.footprint_per_t * h.t / std::max(std::abs(NV), 0.2f);
    ts.lookups += applySurfaceMaps(mr.maps, s.uv, footprint * s.uv_per_world, hc);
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
      if (!P.fast || !accumulateLightFast(mr.fm, N, V, NV, L, light.C, acc)) accumulateLight(mr.pm, exactPoint(), L, light.C, acc);
    }
    ts.rejected += acc.rejected;
  }
  const ShadeResult r = !P.fast           ? finish(mr.pm, hc, acc, P.ambient, P.terms)
                        : mr.maps.empty() ? finishFastUntextured(mr.pm, acc, P.ambient, P.terms)
                                          : finishFast(mr.pm, hc, acc, P.ambient, P.terms);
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

// Shades the analytic hits of one packet (Prepared::packet holds): the light loop runs over the
// lanes in structure-of-arrays form, which the compiler vectorises, with the branch-free power
// of model/shading_fast.h. Lanes that hit a mesh are left to shadeHit(). A light that a lane's
// fast path would hand back (N·L ≈ 0, Blinn with L ≈ −V) is evaluated for that lane by the
// exact accumulateLight(). Writes each shaded lane's colour to colour[k], sets done[k], and
// returns their count.
P3DS_SIMD_CLONES int shadePacket(const Prepared& P, const float* dx, const float* dy, const float* dz, int np, const Hit* hits,
                bool* done, glm::vec3* colour, ThreadStats& ts) {
  alignas(64) float nx[kPacket], ny[kPacket], nz[kPacket], qx[kPacket], qy[kPacket], qz[kPacket];
  alignas(64) float vx[kPacket], vy[kPacket], vz[kPacket], on[kPacket];
  alignas(64) float n_[kPacket], kin[kPacket], kout[kPacket], soft[kPacket], isoft[kPacket], blinn[kPacket];
  alignas(64) float dr[kPacket], dg[kPacket], db[kPacket], sr[kPacket], sg[kPacket], sb[kPacket];
  alignas(64) int32_t hand_back[kPacket];
  alignas(64) float base[kPacket], wspec[kPacket];
  const MaterialRuntime* mat[kPacket];
  int shaded = 0;
  for (int k = 0; k < kPacket; ++k) {
    const bool use = k < np && hits[k].index >= 0 && hits[k].kind != Kind::Mesh;
    done[k] = use;
    on[k] = use ? 1.0f : 0.0f;
    glm::vec3 N(0.0f, 0.0f, 1.0f), Q(0.0f);
    int material = -1;
    if (use) {
      const Hit& h = hits[k];
      if (h.kind == Kind::Sphere) {
        const SphereGeom& g = P.spheres[static_cast<size_t>(h.index)];
        Q = g.center + h.local;
        N = glm::normalize(h.local);
        material = P.sphere_mat[static_cast<size_t>(h.index)];
      } else {
        const BoxGeom& g = P.boxes[static_cast<size_t>(h.index)];
        glm::vec3 nl(0.0f);
        nl[h.axis] = h.sign;
        Q = g.center + g.R * h.local;
        N = g.R * nl;
        material = P.box_mat[static_cast<size_t>(h.index)];
      }
      // Face the viewer (both sides are shaded, as in shadeHit).
      if (N.x * dx[k] + N.y * dy[k] + N.z * dz[k] > 0.0f) N = -N;
      ++shaded;
    }
    const MaterialRuntime& mr =
        (material >= 0 && static_cast<size_t>(material) < P.mats.size()) ? P.mats[static_cast<size_t>(material)] : P.default_mat;
    mat[k] = &mr;
    nx[k] = N.x, ny[k] = N.y, nz[k] = N.z;
    qx[k] = Q.x, qy[k] = Q.y, qz[k] = Q.z;
    vx[k] = use ? -dx[k] : 0.0f, vy[k] = use ? -dy[k] : 0.0f, vz[k] = use ? -dz[k] : 1.0f;
    n_[k] = mr.fm.n, kin[k] = mr.fm.kin, kout[k] = mr.fm.kout;
    soft[k] = mr.fm.soften, isoft[k] = mr.fm.inv_soften, blinn[k] = mr.fm.blinn ? 1.0f : 0.0f;
    dr[k] = dg[k] = db[k] = sr[k] = sg[k] = sb[k] = 0.0f;
  }
  ts.shaded += static_cast<uint64_t>(shaded);
  if (P.light_loop) {
    for (size_t j = 0; j < P.lights.size(); ++j) {
      const Prepared::Light& light = P.lights[j];
      const float point = light.point ? 1.0f : 0.0f;
      const float Cr = light.C.x, Cg = light.C.y, Cb = light.C.z;
      for (int k = 0; k < kPacket; ++k) {
        // point is 1 or 0 (a multiplication, not a branch: the loop stays vectorisable).
        const float Lx = light.p.x - point * qx[k], Ly = light.p.y - point * qy[k], Lz = light.p.z - point * qz[k];
        const float len2 = Lx * Lx + Ly * Ly + Lz * Lz;
        const bool len_ok = (len2 > 0.0f) & (len2 < FLT_MAX);  // & and |: no short-circuit branches
        const float inv = 1.0f / std::sqrt(len_ok ? len2 : 1.0f);
        const float lx = Lx * inv, ly = Ly * inv, lz = Lz * inv;
        const float NL = nx[k] * lx + ny[k] * ly + nz[k] * lz;
        const float NV = nx[k] * vx[k] + ny[k] * vy[k] + nz[k] * vz[k];
        const float hx = lx + vx[k], hy = ly + vy[k], hz = lz + vz[k];
        const float hl2 = hx * hx + hy * hy + hz * hz;
        const float c_phong = 2.0f * NL * NV - (lx * vx[k] + ly * vy[k] + lz * vz[k]);
        const float c_blinn = (NL + NV) / std::sqrt(std::max(hl2, 1e-30f));
        const bool is_blinn = blinn[k] != 0.0f;
        const bool back = (on[k] != 0.0f) & (!len_ok | (std::abs(NL) < 1e-4f) | (is_blinn & (hl2 < 1e-4f)));
        const bool lit = (on[k] != 0.0f) & !back & (NL > 0.0f);
        const float nl = std::min(NL, 1.0f);
        // Selections as multiplications by 0/1 where an operand is costly: GCC would otherwise
        // compute it under a branch, which stops vectorisation at AVX2/AVX-512 widths.
        const float c = std::min(blinn[k] * c_blinn + (1.0f - blinn[k]) * c_phong, 1.0f);
        const float r = std::min(nl * isoft[k], 1.0f);
        const float sf = nl < soft[k] ? r * (2.0f - r) : 1.0f;
        const float mlit = lit ? 1.0f : 0.0f;
        const float wd = nl * mlit;
        dr[k] += wd * Cr, dg[k] += wd * Cg, db[k] += wd * Cb;
        // The lobe's base and weight; the power is taken below, only if some lane needs it.
        base[k] = kin[k] * c * sf;
        wspec[k] = kout[k] * (mlit * (c > 0.0f ? 1.0f : 0.0f));
        hand_back[k] = back ? 1 : 0;
      }
      // Skipped when no lane has a lit highlight: level 0 (kout 0), the specular term not
      // asked, or the light behind every surface of the packet.
      float any = 0.0f;
      for (int k = 0; k < kPacket; ++k) any = std::max(any, wspec[k]);
      if (any > 0.0f) {
        for (int k = 0; k < kPacket; ++k) {
          const float ws = wspec[k] * safePowPoly(base[k], n_[k]);
          sr[k] += ws * Cr, sg[k] += ws * Cg, sb[k] += ws * Cb;
        }
      }
      // The lanes handed back for this light: the exact law (model/shading.h).
      for (int k = 0; k < kPacket; ++k) {
        if (!hand_back[k]) continue;
        const glm::vec3 N(nx[k], ny[k], nz[k]), V(vx[k], vy[k], vz[k]);
        const glm::vec3 L = light.point ? light.p - glm::vec3(qx[k], qy[k], qz[k]) : light.p;
        LightAccum acc;
        accumulateLight(mat[k]->pm, makeShadingPoint(N, V), L, light.C, acc);
        dr[k] += acc.diffuse.x, dg[k] += acc.diffuse.y, db[k] += acc.diffuse.z;
        sr[k] += acc.specular.x, sg[k] += acc.specular.y, sb[k] += acc.specular.z;
        ts.rejected += acc.rejected;
      }
    }
  }
  for (int k = 0; k < kPacket; ++k) {
    if (!done[k]) continue;
    const UntexturedTerms& f = mat[k]->terms;
    colour[k] = f.K0 + f.Kd * glm::vec3(dr[k], dg[k], db[k]) + f.Ks * glm::vec3(sr[k], sg[k], sb[k]);
  }
  return shaded;
}

// rayDir() for a whole packet, in structure-of-arrays form (vectorised; the same arithmetic
// and rounding as rayDir: GLM's normalize is v · (1/√(v·v))).
P3DS_SIMD_CLONES void packetDirections(const CameraFrame& c, const float* px, const float* py, float* dx, float* dy, float* dz) {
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

// Sample positions inside a pixel, in [0,1)².
void samplePattern(int spp, uint64_t seed, int x, int y, std::vector<glm::vec2>& pts) {
  pts.resize(static_cast<size_t>(spp));
  if (spp == 1) {
    pts[0] = glm::vec2(0.5f);
    return;
  }
  Rng rng{mix64(seed ^ mix64((static_cast<uint64_t>(static_cast<uint32_t>(y)) << 32) | static_cast<uint32_t>(x)))};
  const int m = static_cast<int>(std::sqrt(static_cast<double>(spp)) + 0.5);  // spp ≥ 2: rounds
  if (m * m == spp) {
    const float inv = 1.0f / static_cast<float>(m);
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        const glm::vec2 u = rng.next2();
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
    mr.maps = resolveSurfaceMaps(m, dirs, P.textures, diag, where);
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
    std::string e = P.meshes.build(scene.meshes);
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
  return true;
}

}  // namespace

CameraRay cameraRay(const CameraDesc& cam, int width, int height, float x, float y) {
  const CameraFrame f = makeFrame(cam, width, height);
  return {f.eye, rayDir(f, x, y)};
}

bool render(const Scene& scene, const RenderOptions& options, RenderResult& out, Diagnostics& diag) {
  using Clock = std::chrono::steady_clock;
  const auto t_prep = Clock::now();
  const int W = scene.image.width, H = scene.image.height, spp = scene.image.spp;
  if (W <= 0 || H <= 0 || static_cast<long long>(W) * H > (1LL << 26)) {
    diag.error("image", "image size " + std::to_string(W) + "×" + std::to_string(H) + " out of range");
    return false;
  }
  if (spp < 1 || spp > 4096) {
    diag.error("image.spp", "samples per pixel " + std::to_string(spp) + " out of range [1, 4096]");
    return false;
  }
  const std::vector<uint16_t>* pixel_spp = options.pixel_spp;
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
  const glm::vec3 view = scene.camera.target - scene.camera.eye;
  if (!(glm::length(view) > 0.0f) || !(glm::length(glm::cross(view, scene.camera.up)) > 0.0f)) {
    diag.error("camera", "degenerate camera (eye = target, or up parallel to the view)");
    return false;
  }
  auto P = std::make_unique<Prepared>();
  if (!prepareScene(scene, options, *P, diag)) return false;

  out = RenderResult{};
  out.image = ImageF(W, H);
  if (options.terms) {
    out.ambient = ImageF(W, H);
    out.diffuse = ImageF(W, H);
    out.specular = ImageF(W, H);
    out.coverage.assign(static_cast<size_t>(W) * static_cast<size_t>(H), 0.0f);
  }
  int threads = options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::clamp(threads, 1, 256);
  threads = std::min(threads, H);
  out.stats.threads = threads;
  out.stats.prepare_seconds = std::chrono::duration<double>(Clock::now() - t_prep).count();
  out.stats.textures_loaded = P->textures.size();
  out.textures_read = P->textures.paths();

  const auto t0 = Clock::now();
  std::atomic<int> next_row{0};
  std::vector<ThreadStats> tstats(static_cast<size_t>(threads));
  const Prepared& PR = *P;
  struct PixelSum {
    SampleOut sum;
    int hits = 0;
  };
  // Every worker's buffers come from this thread's heap: a worker that allocated would make
  // glibc create an arena for its thread (a 64 MB mapping and fresh page faults) on every render.
  int max_spp = spp;
  if (pixel_spp && !pixel_spp->empty()) max_spp = *std::max_element(pixel_spp->begin(), pixel_spp->end());
  std::vector<std::vector<glm::vec2>> pts_buf(static_cast<size_t>(threads));
  std::vector<std::vector<PixelSum>> row_buf(static_cast<size_t>(threads), std::vector<PixelSum>(static_cast<size_t>(W)));
  for (auto& b : pts_buf) b.reserve(static_cast<size_t>(std::max(max_spp, 1)));
  auto worker = [&](int tid) {
#ifdef P3DS_HAVE_MXCSR
    const unsigned saved = _mm_getcsr();
    _mm_setcsr(saved | 0x8040u);  // FTZ (bit 15) | DAZ (bit 6)
#endif
    ThreadStats& ts = tstats[static_cast<size_t>(tid)];
    std::vector<glm::vec2>& pts = pts_buf[static_cast<size_t>(tid)];
    alignas(64) float px[kPacket], py[kPacket], dx[kPacket], dy[kPacket], dz[kPacket];
    int lane_x[kPacket];
    Hit packet_hits[kPacket];
    std::vector<PixelSum>& row = row_buf[static_cast<size_t>(tid)];
    int nl = 0;  // lanes filled
    // Traces and shades the lanes gathered so far. A packet holds consecutive samples of the
    // row, across pixels: at 1 or 4 samples per pixel (adaptive batches) it is as full as at 16.
    auto flush = [&]() {
      if (nl == 0) return;
      for (int k = nl; k < kPacket; ++k) px[k] = px[0], py[k] = py[0];  // defined values in unused lanes
      packetDirections(PR.cam, px, py, dx, dy, dz);
      nearestPacket(PR, PR.cam.eye, dx, dy, dz, nl, packet_hits);
      bool done[kPacket] = {};
      glm::vec3 colour[kPacket];
      if (PR.packet) shadePacket(PR, dx, dy, dz, nl, packet_hits, done, colour, ts);
      for (int k = 0; k < nl; ++k) {
        PixelSum& ps = row[static_cast<size_t>(lane_x[k])];
        if (done[k]) {
          ps.sum.total += colour[k];
          ++ps.hits;
          continue;
        }
        if (packet_hits[k].index < 0) {
          ps.sum.total += background(PR, px[k], py[k]);
          continue;
        }
        const Ray ray{PR.cam.eye, glm::vec3(dx[k], dy[k], dz[k])};
        const SampleOut s = shadeHit(PR, ray, packet_hits[k], px[k], py[k], 0, ts);
        ps.sum.total += s.total;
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
      for (int x = 0; x < W; ++x) {
        const int n = pixel_spp ? (*pixel_spp)[row0 + static_cast<size_t>(x)] : spp;
        if (n == 0) continue;
        row[static_cast<size_t>(x)] = PixelSum{};  // only the pixels sampled (adaptive passes touch few)
        samplePattern(n, options.seed, x, y, pts);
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
      if (options.progress) options.progress->advance(1);
    }
#ifdef P3DS_HAVE_MXCSR
    _mm_setcsr(saved);
#endif
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (auto& th : pool) th.join();
  out.stats.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  out.stats.primary_rays = static_cast<uint64_t>(W) * static_cast<uint64_t>(H) * static_cast<uint64_t>(spp);
  if (pixel_spp) {
    out.stats.primary_rays = 0;
    for (uint16_t n : *pixel_spp) out.stats.primary_rays += n;
  }
  for (const auto& ts : tstats) {
    out.stats.shadow_rays += ts.shadow_rays;
    out.stats.shaded_samples += ts.shaded;
    out.stats.texture_lookups += ts.lookups;
    out.stats.rejected += ts.rejected;
  }
  if (out.stats.rejected > 0)
    diag.warn("shading", std::to_string(out.stats.rejected) + " non-finite shading inputs were replaced by 0");
  return true;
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
    Hit hs[kPacket];
    for (size_t i = begin; i < end; i += kPacket) {
      const int np = static_cast<int>(std::min<size_t>(kPacket, end - i));
      for (int k = 0; k < kPacket; ++k) {
        const size_t r = i + static_cast<size_t>(k < np ? k : 0);  // lanes past np repeat the first ray
        dx[k] = rays[r].d.x;
        dy[k] = rays[r].d.y;
        dz[k] = rays[r].d.z;
      }
      nearestPacket(*P, rays[i].o, dx, dy, dz, np, hs);
      for (int k = 0; k < np; ++k) count += hs[k].index >= 0 ? 1 : 0;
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
