// The driver: Renderer::prepare() checks the scene and builds the PreparedScene; run() hands
// image rows to the worker pool (core/parallel.h) from an atomic counter. Each thread gathers a
// row's samples into packets of kPacket, traces them (tracer/packet.h) and shades each lane on
// the packet path or per hit (tracer/integrator.h). Threads set FTZ/DAZ first: x^n at large n
// produces denormals, which slow SSE/AVX arithmetic ~100× (docs/PERFORMANCE.md).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "tracer/render.h"

#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#define P3DS_HAVE_MXCSR 1
#endif

#include "core/parallel.h"
#include "tracer/integrator.h"
#include "tracer/packet.h"
#include "tracer/prepared_scene.h"
#include "tracer/sampler.h"

namespace p3ds {

using namespace tracer;

namespace {

struct PixelSum {
  SampleOut sum;
  int hits = 0;
};

}  // namespace

struct Renderer::Impl {
  const Scene* scene = nullptr;
  RenderOptions options;  // as prepared (threads, terms, texture folders, exact shading)
  PreparedScene P;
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

bool Renderer::run(uint64_t seed, const std::vector<uint16_t>* pixel_spp, Progress* progress,
                   RenderResult& out, Diagnostics& diag) {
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
  const PreparedScene& PR = I.P;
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
      if (PR.packet)
        ts.packet +=
            static_cast<uint64_t>(shadePacket(PR, PR.cam.eye, dx, dy, dz, nl, ph, done, cr, cg, cb, ts));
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
    out.stats.packet_samples += ts.packet;
    out.stats.texture_lookups += ts.lookups;
    out.stats.rejected += ts.rejected;
  }
  if (out.stats.rejected > 0)
    diag.warn("shading",
              std::to_string(out.stats.rejected) + " non-finite shading inputs were replaced by 0");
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

bool render(const Scene& scene, const RenderOptions& options, RenderResult& out, Diagnostics& diag) {
  Renderer r;
  if (!r.prepare(scene, options, diag)) return false;
  out = RenderResult{};
  return r.run(options.seed, options.pixel_spp, options.progress, out, diag);
}

}  // namespace p3ds
