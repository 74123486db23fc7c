// Embree 3 glue, after the Embree tutorials' minimal call sequence (tutorials/minimal/minimal.cpp,
// v3.13.5): rtcNewDevice → rtcNewScene → rtcNewGeometry(TRIANGLE) → shared vertex/index
// buffers → rtcCommitGeometry/rtcAttachGeometry → rtcCommitScene, one error callback per device.
// Loaded at run time: tracer/embree_scene.h.
#include "tracer/embree_accel.h"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <mutex>

#include "tracer/embree_scene.h"

namespace p3ds {

namespace {

// The library name Debian's libembree3-3 installs (the soname the linker would have recorded).
constexpr const char* kEmbreeLibrary = "libembree3.so.3";

}  // namespace

const EmbreeApi& embreeApi() {
  static const EmbreeApi api = [] {
    EmbreeApi a;
    void* h = dlopen(kEmbreeLibrary, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
      const char* e = dlerror();
      a.error = std::string("cannot load ") + kEmbreeLibrary +
                " (Debian package libembree3-3): " + (e ? e : "dlopen failed");
      return a;
    }
#define P3DS_EMBREE_LOOKUP(name)                                \
  a.name = reinterpret_cast<decltype(a.name)>(dlsym(h, #name)); \
  if (!a.name && a.error.empty()) a.error = std::string(kEmbreeLibrary) + " has no symbol " #name;
    P3DS_EMBREE_FUNCTIONS(P3DS_EMBREE_LOOKUP)
#undef P3DS_EMBREE_LOOKUP
    return a;  // the handle stays open for the life of the process
  }();
  return api;
}

namespace {

void onEmbreeError(void* user, RTCError code, const char* str) {
  auto* sink = static_cast<EmbreeScene::ErrorSink*>(user);
  std::lock_guard<std::mutex> lock(sink->mu);
  if (sink->first.empty())
    sink->first = "Embree error " + std::to_string(static_cast<int>(code)) + ": " + (str ? str : "");
}

// Intersection filter: rejects a hit on a one-sided triangle seen from behind, so the ray goes
// on to whatever lies beyond it. The front normal comes from the positions (winding), not from
// the hit's Ng, whose orientation is Embree's convention and not the file's.
void skipBackFaces(const RTCFilterFunctionNArguments* args) {
  const auto* os = static_cast<const EmbreeScene::OneSided*>(args->geometryUserPtr);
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

EmbreeScene::~EmbreeScene() {
  if (scene) embreeApi().rtcReleaseScene(scene);
  if (device) embreeApi().rtcReleaseDevice(device);
}

std::string EmbreeScene::build(const std::vector<TriMesh>& meshes,
                               const std::vector<std::vector<uint8_t>>& one_sided) {
  EmbreeScene& m = *this;
  for (size_t i = 0; i < one_sided.size() && i < meshes.size(); ++i)
    if (!one_sided[i].empty() && one_sided[i].size() != meshes[i].indices.size() / 3)
      return "one-sided flags for " + std::to_string(one_sided[i].size()) + " triangles given for mesh " +
             std::to_string(i) + ", which has " + std::to_string(meshes[i].indices.size() / 3);
  const EmbreeApi& E = embreeApi();
  if (!E.error.empty()) return "Embree: " + E.error;
  if (!m.device) {
    // Below ~100k triangles a one-thread build is faster than starting Embree's thread pool.
    // Sanitizer builds always build on one thread: LeakSanitizer's check at exit stops every
    // thread, and crashed ("Tracer caught signal 11") on TBB workers being torn down meanwhile.
#ifdef P3DS_SANITIZED
    const bool one_thread = true;
#else
    size_t triangles = 0;
    for (const auto& mesh : meshes) triangles += mesh.indices.size() / 3;
    const bool one_thread = triangles < 100000;
#endif
    m.device = E.rtcNewDevice(one_thread ? "threads=1" : nullptr);
    if (!m.device)
      return "Embree: cannot create a device (error " +
             std::to_string(static_cast<int>(E.rtcGetDeviceError(nullptr))) + ")";
    E.rtcSetDeviceErrorFunction(m.device, onEmbreeError, &m.errors);
  }
  if (m.scene) E.rtcReleaseScene(m.scene);
  m.scene = E.rtcNewScene(m.device);
  E.rtcSetSceneBuildQuality(m.scene, RTC_BUILD_QUALITY_HIGH);
  m.vertex_copies.assign(meshes.size(), {});
  m.filters.assign(meshes.size(), {});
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
    E.rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, copy.data(), 0,
                                 3 * sizeof(float), mesh.positions.size());
    E.rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, mesh.indices.data(), 0,
                                 3 * sizeof(uint32_t), ntri);
    if (i < one_sided.size() &&
        std::any_of(one_sided[i].begin(), one_sided[i].end(), [](uint8_t f) { return f != 0; })) {
      m.filters[i] = OneSided{&mesh, one_sided[i]};
      E.rtcSetGeometryUserData(geom, &m.filters[i]);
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

MeshAccel::MeshAccel() : impl_(std::make_unique<EmbreeScene>()) {}
MeshAccel::~MeshAccel() = default;

bool MeshAccel::empty() const { return !impl_->has_geometry; }

std::string MeshAccel::build(const std::vector<TriMesh>& meshes,
                             const std::vector<std::vector<uint8_t>>& one_sided) {
  return impl_->build(meshes, one_sided);
}

RTCRayHit embreeRayHit(const Ray& ray, float t_min, float t_max) {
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

bool MeshAccel::intersect(const Ray& ray, float t_min, float t_max, MeshHit& hit) const {
  const EmbreeApi& E = embreeApi();  // loaded: a scene was built
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh = embreeRayHit(ray, t_min, t_max);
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
  const EmbreeApi& E = embreeApi();  // loaded: a scene was built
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

}  // namespace p3ds
