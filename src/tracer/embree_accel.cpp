// Embree 3 glue, after the Embree tutorials' minimal call sequence (tutorials/minimal/minimal.cpp,
// v3.13.5): rtcNewDevice → rtcNewScene → rtcNewGeometry(TRIANGLE) → shared vertex/index
// buffers → rtcCommitGeometry/rtcAttachGeometry → rtcCommitScene, one error callback per device.
//
// Embree is not linked: libembree3.so.3 (with TBB) is dlopen()ed the first time a MeshAccel
// builds meshes. Linking it costs every process ≈ 8 ms of start-up (relocating 43 MB of library
// and TBB's initialisers) although only scenes with triangle meshes use it: a swatch or a
// sphere-and-box figure never does (issue 7, "no library loaded that the run does not use").
// The header still gives every signature: each entry point is looked up by name into a pointer
// of the declared type (decltype), so a mismatch fails to compile.
#include "tracer/embree_accel.h"

#include <dlfcn.h>
#include <embree3/rtcore.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

namespace p3ds {

namespace {

#define P3DS_EMBREE_FUNCTIONS(X)                                                                       \
  X(rtcNewDevice) X(rtcGetDeviceError) X(rtcSetDeviceErrorFunction) X(rtcReleaseDevice) X(rtcNewScene) \
  X(rtcSetSceneBuildQuality) X(rtcReleaseScene) X(rtcNewGeometry) X(rtcSetSharedGeometryBuffer)        \
  X(rtcCommitGeometry) X(rtcAttachGeometryByID) X(rtcReleaseGeometry) X(rtcCommitScene)               \
  X(rtcIntersect1) X(rtcOccluded1) X(rtcIntersect16) X(rtcSetGeometryUserData)                        \
  X(rtcSetGeometryIntersectFilterFunction)

struct EmbreeApi {
#define P3DS_EMBREE_POINTER(name) decltype(&::name) name = nullptr;
  P3DS_EMBREE_FUNCTIONS(P3DS_EMBREE_POINTER)
#undef P3DS_EMBREE_POINTER
  std::string error;  // why loading failed ("" when loaded)
};

// The library name Debian's libembree3-3 installs (the soname the linker would have recorded).
constexpr const char* kEmbreeLibrary = "libembree3.so.3";

const EmbreeApi& embree() {
  static const EmbreeApi api = [] {
    EmbreeApi a;
    void* h = dlopen(kEmbreeLibrary, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
      const char* e = dlerror();
      a.error = std::string("cannot load ") + kEmbreeLibrary + " (Debian package libembree3-3): " + (e ? e : "dlopen failed");
      return a;
    }
#define P3DS_EMBREE_LOOKUP(name)                                                                  \
    a.name = reinterpret_cast<decltype(a.name)>(dlsym(h, #name));                                 \
    if (!a.name && a.error.empty()) a.error = std::string(kEmbreeLibrary) + " has no symbol " #name;
    P3DS_EMBREE_FUNCTIONS(P3DS_EMBREE_LOOKUP)
#undef P3DS_EMBREE_LOOKUP
    return a;  // the handle stays open for the life of the process
  }();
  return api;
}

struct ErrorSink {
  std::mutex mu;
  std::string first;
};

void onEmbreeError(void* user, RTCError code, const char* str) {
  auto* sink = static_cast<ErrorSink*>(user);
  std::lock_guard<std::mutex> lock(sink->mu);
  if (sink->first.empty()) sink->first = "Embree error " + std::to_string(static_cast<int>(code)) + ": " + (str ? str : "");
}

// The triangles of one mesh that are seen from the front only (MeshAccel::build).
struct OneSided {
  const TriMesh* mesh = nullptr;
  std::vector<uint8_t> flags;  // per triangle, a copy: the caller's may go
};

// Intersection filter: rejects a hit on a one-sided triangle seen from behind, so the ray goes
// on to whatever lies beyond it. The front normal comes from the positions (winding), not from
// the hit's Ng, whose orientation is Embree's convention and not the file's.
void skipBackFaces(const RTCFilterFunctionNArguments* args) {
  const auto* os = static_cast<const OneSided*>(args->geometryUserPtr);
  const TriMesh& m = *os->mesh;
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] == 0) continue;
    const unsigned tri = RTCHitN_primID(args->hit, args->N, i);
    if (!os->flags[tri]) continue;
    const glm::vec3& p0 = m.positions[m.indices[3 * size_t{tri}]];
    const glm::vec3& p1 = m.positions[m.indices[3 * size_t{tri} + 1]];
    const glm::vec3& p2 = m.positions[m.indices[3 * size_t{tri} + 2]];
    const glm::vec3 front = glm::cross(p1 - p0, p2 - p0);
    const glm::vec3 d(RTCRayN_dir_x(args->ray, args->N, i), RTCRayN_dir_y(args->ray, args->N, i),
                      RTCRayN_dir_z(args->ray, args->N, i));
    if (glm::dot(front, d) > 0.0f) args->valid[i] = 0;
  }
}

}  // namespace

struct MeshAccel::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ErrorSink errors;
  bool has_geometry = false;
  // Embree reads vertex buffers with 16-byte loads: the last vertex needs 4 bytes of padding
  // past its end (rtcSetSharedGeometryBuffer's contract), so positions are copied padded.
  std::vector<std::vector<float>> vertex_copies;
  std::vector<OneSided> one_sided;  // the filters' user data, one per mesh (addresses stay put)

  ~Impl() {
    if (scene) embree().rtcReleaseScene(scene);
    if (device) embree().rtcReleaseDevice(device);
  }
};

MeshAccel::MeshAccel() : impl_(std::make_unique<Impl>()) {}
MeshAccel::~MeshAccel() = default;

bool MeshAccel::empty() const { return !impl_->has_geometry; }

std::string MeshAccel::build(const std::vector<TriMesh>& meshes,
                             const std::vector<std::vector<uint8_t>>& one_sided) {
  Impl& m = *impl_;
  for (size_t i = 0; i < one_sided.size() && i < meshes.size(); ++i)
    if (!one_sided[i].empty() && one_sided[i].size() != meshes[i].indices.size() / 3)
      return "one-sided flags for " + std::to_string(one_sided[i].size()) + " triangles given for mesh " +
             std::to_string(i) + ", which has " + std::to_string(meshes[i].indices.size() / 3);
  const EmbreeApi& E = embree();
  if (!E.error.empty()) return "Embree: " + E.error;
  if (!m.device) {
    size_t triangles = 0;
    for (const auto& mesh : meshes) triangles += mesh.indices.size() / 3;
    // Below ~100k triangles a one-thread build is faster than starting Embree's thread pool.
    m.device = E.rtcNewDevice(triangles < 100000 ? "threads=1" : nullptr);
    if (!m.device) return "Embree: cannot create a device (error " + std::to_string(static_cast<int>(E.rtcGetDeviceError(nullptr))) + ")";
    E.rtcSetDeviceErrorFunction(m.device, onEmbreeError, &m.errors);
  }
  if (m.scene) E.rtcReleaseScene(m.scene);
  m.scene = E.rtcNewScene(m.device);
  E.rtcSetSceneBuildQuality(m.scene, RTC_BUILD_QUALITY_HIGH);
  m.vertex_copies.assign(meshes.size(), {});
  m.one_sided.assign(meshes.size(), {});
  m.has_geometry = false;
  for (size_t i = 0; i < meshes.size(); ++i) {
    const TriMesh& mesh = meshes[i];
    const size_t ntri = mesh.indices.size() / 3;
    if (ntri == 0 || mesh.positions.empty()) {
      continue;  // nothing to attach; geometry ids stay equal to mesh indices (attached by id)
    }
    RTCGeometry geom = E.rtcNewGeometry(m.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto& copy = m.vertex_copies[i];
    copy.resize(mesh.positions.size() * 3 + 1);
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
      copy[v * 3 + 0] = mesh.positions[v].x;
      copy[v * 3 + 1] = mesh.positions[v].y;
      copy[v * 3 + 2] = mesh.positions[v].z;
    }
    E.rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, copy.data(), 0, 3 * sizeof(float),
                               mesh.positions.size());
    E.rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, mesh.indices.data(), 0,
                               3 * sizeof(uint32_t), ntri);
    if (i < one_sided.size() &&
        std::any_of(one_sided[i].begin(), one_sided[i].end(), [](uint8_t f) { return f != 0; })) {
      m.one_sided[i] = OneSided{&mesh, one_sided[i]};
      E.rtcSetGeometryUserData(geom, &m.one_sided[i]);
      E.rtcSetGeometryIntersectFilterFunction(geom, skipBackFaces);
    }
    E.rtcCommitGeometry(geom);
    E.rtcAttachGeometryByID(m.scene, geom, static_cast<unsigned>(i));
    E.rtcReleaseGeometry(geom);
    m.has_geometry = true;
  }
  E.rtcCommitScene(m.scene);
  std::lock_guard<std::mutex> lock(m.errors.mu);
  return m.errors.first;
}

namespace {

// The ray (t in [t_min, t_max]) and an empty hit, as rtcIntersect1 takes them.
RTCRayHit rayHit(const Ray& ray, float t_min, float t_max) {
  RTCRayHit rh;
  rh.ray.org_x = ray.o.x;
  rh.ray.org_y = ray.o.y;
  rh.ray.org_z = ray.o.z;
  rh.ray.dir_x = ray.d.x;
  rh.ray.dir_y = ray.d.y;
  rh.ray.dir_z = ray.d.z;
  rh.ray.tnear = t_min;
  rh.ray.tfar = t_max;
  rh.ray.time = 0.0f;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

}  // namespace

bool MeshAccel::intersect(const Ray& ray, float t_min, float t_max, MeshHit& hit) const {
  const EmbreeApi& E = embree();  // loaded: a scene was built
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh = rayHit(ray, t_min, t_max);
  E.rtcIntersect1(impl_->scene, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  hit.t = rh.ray.tfar;
  hit.mesh = rh.hit.geomID;
  hit.triangle = rh.hit.primID;
  hit.u = rh.hit.u;
  hit.v = rh.hit.v;
  hit.Ng = glm::vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
  return true;
}

bool MeshAccel::occluded(const Ray& ray, float t_min, float t_max) const {
  const EmbreeApi& E = embree();  // loaded: a scene was built
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRay r;
  r.org_x = ray.o.x;
  r.org_y = ray.o.y;
  r.org_z = ray.o.z;
  r.dir_x = ray.d.x;
  r.dir_y = ray.d.y;
  r.dir_z = ray.d.z;
  r.tnear = t_min;
  r.tfar = t_max;
  r.time = 0.0f;
  r.mask = 0xFFFFFFFFu;
  r.id = 0;
  r.flags = 0;
  E.rtcOccluded1(impl_->scene, &ctx, &r);
  return r.tfar < 0.0f;  // Embree sets tfar to −inf on a hit
}

size_t MeshAccel::rawIntersect1(const Ray* rays, size_t n, float t_max) const {
  const EmbreeApi& E = embree();  // loaded: a scene was built
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  size_t hits = 0;
  for (size_t i = 0; i < n; ++i) {
    RTCRayHit rh = rayHit(rays[i], 0.0f, t_max);
    E.rtcIntersect1(impl_->scene, &ctx, &rh);
    hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID ? 1 : 0;
  }
  return hits;
}

int MeshAccel::intersect16(const int* valid, const float* ox, const float* oy, const float* oz, const float* dx,
                           const float* dy, const float* dz, float t_max, float* t_out) const {
  const EmbreeApi& E = embree();  // loaded: a scene was built
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  alignas(64) RTCRayHit16 rh;
  for (int i = 0; i < 16; ++i) {
    // Inactive lanes get finite data with tnear > tfar (Embree 3.13.5 with asserts traces
    // them on some CPUs: reference/performance_floors.md, "Pitfalls").
    const bool on = valid[i] != 0;
    rh.ray.org_x[i] = on ? ox[i] : 0.0f;
    rh.ray.org_y[i] = on ? oy[i] : 0.0f;
    rh.ray.org_z[i] = on ? oz[i] : 0.0f;
    rh.ray.dir_x[i] = on ? dx[i] : 0.0f;
    rh.ray.dir_y[i] = on ? dy[i] : 0.0f;
    rh.ray.dir_z[i] = on ? dz[i] : 1.0f;
    rh.ray.tnear[i] = on ? 0.0f : 1.0f;
    rh.ray.tfar[i] = on ? t_max : 0.0f;
    rh.ray.time[i] = 0.0f;
    rh.ray.mask[i] = 0xFFFFFFFFu;
    rh.ray.id[i] = static_cast<unsigned>(i);
    rh.ray.flags[i] = 0;
    rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
  }
  E.rtcIntersect16(valid, impl_->scene, &ctx, &rh);
  int hits = 0;
  for (int i = 0; i < 16; ++i) {
    const bool h = valid[i] != 0 && rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
    t_out[i] = h ? rh.ray.tfar[i] : std::numeric_limits<float>::infinity();
    hits += h ? 1 : 0;
  }
  return hits;
}

}  // namespace p3ds
