#include "bench/ray_baselines.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <limits>
#include <memory>

#include "core/diag.h"
#include "core/parallel.h"
#include "tracer/camera.h"
#include "tracer/embree_scene.h"
#include "tracer/packet.h"
#include "tracer/prepared_scene.h"
#include "tracer/render.h"
#include "tracer/sampler.h"

namespace p3ds::bench {

std::vector<Ray> tracerCameraRays(const Scene& scene, uint64_t seed) {
  const int W = scene.image.width, H = scene.image.height, spp = scene.image.spp;
  const tracer::CameraFrame cam = tracer::makeFrame(scene.camera, W, H);
  std::vector<Ray> rays;
  rays.reserve(static_cast<size_t>(W) * static_cast<size_t>(H) * static_cast<size_t>(spp));
  std::vector<glm::vec2> pts;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      tracer::samplePattern(spp, seed, x, y, pts);
      for (const glm::vec2& p : pts)
        rays.push_back(
            Ray{cam.eye, tracer::rayDir(cam, static_cast<float>(x) + p.x, static_cast<float>(y) + p.y)});
    }
  return rays;
}

uint64_t tracePrimaryRays(const Scene& scene, const std::vector<Ray>& rays, int threads, double& seconds) {
  using tracer::kPacket;
  auto P = std::make_unique<tracer::PreparedScene>();
  Diagnostics diag;
  if (!tracer::prepareScene(scene, RenderOptions{}, *P, diag)) return UINT64_MAX;
  threads = std::max(1, threads);
  WorkerPool pool(threads);
  std::atomic<uint64_t> hits{0};
  const size_t n = rays.size(), packets = (n + kPacket - 1) / kPacket;
  const auto t0 = std::chrono::steady_clock::now();
  // Packets of consecutive rays (a common origin), as render() traces a pixel's samples, in
  // chunks of ~4 per thread.
  pool.parallelFor(packets, packets / (4 * static_cast<size_t>(threads)) + 1, [&](size_t pb, size_t pe) {
    uint64_t count = 0;
    alignas(64) float dx[kPacket], dy[kPacket], dz[kPacket];
    tracer::PacketHits ph;
    for (size_t p = pb; p < pe; ++p) {
      const size_t i = p * kPacket;
      const int np = static_cast<int>(std::min<size_t>(kPacket, n - i));
      for (int k = 0; k < kPacket; ++k) {
        const size_t r = i + static_cast<size_t>(k < np ? k : 0);  // lanes past np repeat the first ray
        dx[k] = rays[r].d.x;
        dy[k] = rays[r].d.y;
        dz[k] = rays[r].d.z;
      }
      tracer::nearestPacket(*P, rays[i].o, dx, dy, dz, np, ph);
      for (int k = 0; k < np; ++k) count += ph.index[k] >= 0 ? 1 : 0;
    }
    hits += count;
  });
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return hits.load();
}

struct RawEmbree::Impl {
  EmbreeScene scene;
};

RawEmbree::RawEmbree() : impl_(std::make_unique<Impl>()) {}
RawEmbree::~RawEmbree() = default;

std::string RawEmbree::build(const std::vector<TriMesh>& meshes,
                             const std::vector<std::vector<uint8_t>>& one_sided) {
  return impl_->scene.build(meshes, one_sided);
}

size_t RawEmbree::intersect1(const Ray* rays, size_t n, float t_max) const {
  const EmbreeApi& E = embreeApi();  // loaded: a scene was built
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  size_t hits = 0;
  for (size_t i = 0; i < n; ++i) {
    RTCRayHit rh = embreeRayHit(rays[i], 0.0f, t_max);
    E.rtcIntersect1(impl_->scene.scene, &ctx, &rh);
    hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID ? 1 : 0;
  }
  return hits;
}

int RawEmbree::intersect16(const int* valid, const float* ox, const float* oy, const float* oz,
                           const float* dx, const float* dy, const float* dz, float t_max,
                           float* t_out) const {
  const EmbreeApi& E = embreeApi();  // loaded: a scene was built
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  alignas(64) RTCRayHit16 rh;
  for (int i = 0; i < 16; ++i) {
    // Inactive lanes get finite data with tnear > tfar: Embree 3.13.5 built with asserts traces
    // them on some CPUs.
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
  E.rtcIntersect16(valid, impl_->scene.scene, &ctx, &rh);
  int hits = 0;
  for (int i = 0; i < 16; ++i) {
    const bool h = valid[i] != 0 && rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
    t_out[i] = h ? rh.ray.tfar[i] : std::numeric_limits<float>::infinity();
    hits += h ? 1 : 0;
  }
  return hits;
}

}  // namespace p3ds::bench
