#pragma once
// Embree itself, for the two files that call it: tracer/embree_accel.cpp (MeshAccel) and the
// benchmark's raw baseline (src/bench/embree_baseline.cpp), which times Embree's own calls on
// the same scene without MeshAccel's conversions. Nothing else includes this header.
//
// Embree is not linked: libembree3.so.3 (with TBB) is dlopen()ed the first time a scene is
// built. Linking it costs every process ≈ 8 ms of start-up (relocating 43 MB of library and
// TBB's initialisers) although only scenes with triangle meshes use it: a swatch or a
// sphere-and-box figure never does. Each entry point is looked up by name into a pointer of
// the declared type (decltype), so a signature mismatch fails to compile.
#include <embree3/rtcore.h>

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "scene/scene.h"
#include "tracer/geometry.h"

namespace p3ds {

// clang-format off
#define P3DS_EMBREE_FUNCTIONS(X)                                                                       \
  X(rtcNewDevice) X(rtcGetDeviceError) X(rtcSetDeviceErrorFunction) X(rtcReleaseDevice) X(rtcNewScene) \
  X(rtcSetSceneBuildQuality) X(rtcReleaseScene) X(rtcNewGeometry) X(rtcSetSharedGeometryBuffer)        \
  X(rtcCommitGeometry) X(rtcAttachGeometryByID) X(rtcReleaseGeometry) X(rtcCommitScene)               \
  X(rtcIntersect1) X(rtcOccluded1) X(rtcIntersect16) X(rtcSetGeometryUserData)                        \
  X(rtcSetGeometryIntersectFilterFunction)
// clang-format on

struct EmbreeApi {
#define P3DS_EMBREE_POINTER(name) decltype(&::name) name = nullptr;
  P3DS_EMBREE_FUNCTIONS(P3DS_EMBREE_POINTER)
#undef P3DS_EMBREE_POINTER
  std::string error;  // why loading failed ("" when loaded)
};

// The entry points, loaded on the first call (the library stays loaded for the process).
const EmbreeApi& embreeApi();

// The ray (t in [t_min, t_max]) and an empty hit, as rtcIntersect1 takes them.
RTCRayHit embreeRayHit(const Ray& ray, float t_min, float t_max);

// One Embree device and scene of triangle meshes (geometry id = index in the vector built).
struct EmbreeScene {
  struct ErrorSink {
    std::mutex mu;
    std::string first;
  };
  // The triangles of one mesh that are seen from the front only (MeshAccel::build).
  struct OneSided {
    const TriMesh* mesh = nullptr;
    std::vector<uint8_t> flags;  // per triangle, a copy: the caller's may go
  };

  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ErrorSink errors;
  bool has_geometry = false;
  // Embree reads vertex buffers with 16-byte loads: the last vertex needs 4 bytes of padding
  // past its end (rtcSetSharedGeometryBuffer's contract), so positions are copied padded.
  std::vector<std::vector<float>> vertex_copies;
  std::vector<OneSided> filters;  // the filters' user data, one per mesh (addresses stay put)

  EmbreeScene() = default;
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;
  ~EmbreeScene();

  // As MeshAccel::build (tracer/embree_accel.h).
  std::string build(const std::vector<TriMesh>& meshes, const std::vector<std::vector<uint8_t>>& one_sided);
};

}  // namespace p3ds
