// Adaptive sampling by batches (the rule is in adaptive.h and docs/PERFORMANCE.md).
//
// Why batches and not a running per-sample variance: the tracer's render() gives pixel means,
// and a stratified batch mean is what converges fast on smooth pixels; the spread of
// independent batch means estimates the error of their combination without assuming the
// samples inside a batch are independent (they are not: strata). The weighted form
// Σ n_b (m_b − m̄)² / (k − 1) is the classical between-batch estimator of the per-sample
// variance (batch means method, e.g. Law & Kelton, "Simulation Modeling and Analysis", §9.5),
// unbiased for iid samples with unequal batch sizes.
// Accumulators are double: sums of up to 4096 squared means must not cancel.
#include "tracer/adaptive.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <string>

#include "tracer/splitmix.h"

namespace p3ds {

namespace {

struct PixelAcc {
  double sum[3] = {0, 0, 0};   // Σ n_b·m_b (unclamped: the output mean)
  double csum[3] = {0, 0, 0};  // Σ n_b·clamp(m_b)
  double csq[3] = {0, 0, 0};   // Σ n_b·clamp(m_b)²
  uint32_t n = 0;              // samples
  uint32_t k = 0;              // batches
};

inline double clamp01(double v) { return v < 0.0 ? 0.0 : (v > 1.0 ? 1.0 : v); }

// Standard error of the pixel's mean, the largest over channels; 0 with fewer than 2 batches.
double standardError(const PixelAcc& a) {
  if (a.k < 2 || a.n == 0) return 0.0;
  const double N = static_cast<double>(a.n);
  double worst = 0.0;
  for (int c = 0; c < 3; ++c) {
    const double mean = a.csum[c] / N;
    const double ss = std::max(0.0, a.csq[c] - N * mean * mean);  // Σ n_b (m_b − m̄)²
    const double s2 = ss / static_cast<double>(a.k - 1);
    worst = std::max(worst, s2 / N);
  }
  return std::sqrt(worst);
}

// The largest m² ≤ n, but not below `floor` (when n ≥ floor) and n itself when n < floor: the
// tracer stratifies a square count as an m×m jittered grid, whose error at an edge falls like
// n^-3/4; other counts get a Latin hypercube, which is worse at edges (Mitchell 1996).
uint32_t squareBelow(uint32_t n, uint32_t floor) {
  if (n <= floor) return n;
  auto m = static_cast<uint32_t>(std::sqrt(static_cast<double>(n)));
  while ((m + 1) * (m + 1) <= n) ++m;
  while (m * m > n) --m;
  return std::max(m * m, floor);
}

}  // namespace

uint64_t batchSeed(uint64_t seed, int batch) {
  return splitMix64(seed + static_cast<uint64_t>(batch) * 0x632BE59BD9B4E019ull);
}

bool validAdaptiveOptions(const AdaptiveOptions& o, std::string& error) {
  if (o.batch_spp < 2 || o.batch_spp > 4096) {
    error = "adaptive batch_spp " + std::to_string(o.batch_spp) +
            " out of range [2, 4096] (1 sample is the pixel centre: batches would agree)";
    return false;
  }
  if (o.min_batches < 2) {
    error = "adaptive min_batches must be at least 2 (a variance needs two batches)";
    return false;
  }
  if (o.max_spp > 4096 || o.max_spp < o.batch_spp * o.min_batches) {
    error = "adaptive max_spp " + std::to_string(o.max_spp) + " out of range [batch_spp·min_batches, 4096]";
    return false;
  }
  if (!(o.tolerance >= 0.0f) || !std::isfinite(o.tolerance)) {
    error = "adaptive tolerance must be a finite number ≥ 0";
    return false;
  }
  if (!(o.spread > 0.0f)) {
    error = "adaptive spread threshold must be > 0 (use a value above 1 to disable the check)";
    return false;
  }
  if (o.neighbour_radius < 0 || o.neighbour_radius > 8) {
    error = "adaptive neighbour_radius out of range [0, 8]";
    return false;
  }
  return true;
}

bool adaptiveSample(int width, int height, const AdaptiveOptions& o, const BatchRenderer& render_batch,
                    uint64_t seed, ImageF& out, AdaptiveStats& stats, std::string& error,
                    const ParallelFor* parallel) {
  // body(begin, end) over [0, n): through `parallel` when given, else here.
  auto forRange = [parallel](size_t n, const std::function<void(size_t, size_t)>& body) {
    if (parallel && n > 0)
      (*parallel)(n, body);
    else if (n > 0)
      body(0, n);
  };
  const auto t0 = std::chrono::steady_clock::now();
  stats = AdaptiveStats{};
  if (!validAdaptiveOptions(o, error)) return false;
  if (width <= 0 || height <= 0 || static_cast<long long>(width) * height > (1LL << 26)) {
    error = "image size out of range";
    return false;
  }
  const size_t W = static_cast<size_t>(width), H = static_cast<size_t>(height), count = W * H;
  std::vector<PixelAcc> acc(count);
  std::vector<uint16_t> counts(count, static_cast<uint16_t>(o.batch_spp));
  std::vector<uint8_t> active(count, 0);
  ImageF batch(width, height);
  const uint32_t max_spp = static_cast<uint32_t>(o.max_spp);
  const double tol = static_cast<double>(o.tolerance);
  const uint32_t probe_limit = 4u * static_cast<uint32_t>(o.batch_spp * o.min_batches);
  const uint32_t spread_limit = std::max(probe_limit, max_spp / 4);
  const double spread_tol = static_cast<double>(o.spread);
  std::vector<double> spread(count, 0.0);
  // Per pixel, kept up to date by runBatch() for the pixels a batch touched (they depend on
  // that pixel's accumulator only): the clamped mean per channel and the standard error. The
  // tests below then read them instead of dividing again for every pixel, neighbour and pass.
  std::vector<double> cmean(count * 3, 0.0), err(count, 0.0);
  const uint32_t min_k = static_cast<uint32_t>(o.min_batches);
  // The pixels of the next batch (counts > 0): every pixel for the first batches, then the
  // active ones. Each pass costs in proportion to them, not to the image.
  std::vector<uint32_t> sampled(count);
  for (size_t i = 0; i < count; ++i) sampled[i] = static_cast<uint32_t>(i);

  auto runBatch = [&]() -> bool {
    if (!render_batch(counts, batchSeed(seed, stats.passes), batch)) {
      if (error.empty()) error = "batch render failed";
      return false;
    }
    if (batch.width != width || batch.height != height) {
      error = "batch renderer returned an image of the wrong size";
      return false;
    }
    ++stats.passes;
    forRange(sampled.size(), [&](size_t begin, size_t end) {
      for (size_t s_i = begin; s_i < end; ++s_i) {
        const size_t i = sampled[s_i];
        const uint16_t n = counts[i];
        if (n == 0) continue;
        PixelAcc& a = acc[i];
        const double w = static_cast<double>(n);
        for (int c = 0; c < 3; ++c) {
          const double m = static_cast<double>(batch.rgb[i * 3 + static_cast<size_t>(c)]);
          const double mc = clamp01(std::isfinite(m) ? m : 0.0);
          a.sum[c] += w * m;
          a.csum[c] += w * mc;
          a.csq[c] += w * mc * mc;
        }
        a.n += n;
        ++a.k;
        // Read only from the first test on, when every pixel has had its first batches.
        if (a.k < min_k) continue;
        for (int c = 0; c < 3; ++c) cmean[i * 3 + static_cast<size_t>(c)] = a.csum[c] / a.n;
        err[i] = standardError(a);
      }
    });
    return true;
  };

  for (int b = 0; b < o.min_batches; ++b)
    if (!runBatch()) return false;

  bool first_test = true;
  const int r = o.neighbour_radius;
  std::vector<double> pooled(count, 0.0);
  // Only pixels whose inputs changed are tested again: a pixel's decision reads its own
  // accumulator, the errors in its (2r+1)² window and its 4-neighbours' means, so a pixel with
  // no changed pixel within max(r, 1) keeps its last decision — inactive, since every active
  // pixel gets samples. `todo` lists the windows around the pixels the last batch touched (each
  // pixel once: `stamp`); the tests then cost in proportion to the pixels still being refined,
  // not to the image.
  const size_t reach = static_cast<size_t>(std::max(r, 1));
  std::vector<uint32_t> todo(sampled), next_todo;  // every pixel is tested after the first batches
  next_todo.reserve(count);
  std::vector<uint32_t> stamp(count, 0);  // pass in which a pixel was last put on next_todo
  uint32_t epoch = 0;
  for (int guard = 0; guard < 4096; ++guard) {
    // Neighbour check: the decision uses max(own e, mean e over the (2r+1)² window). The window
    // mean has ~(2r+1)² times the degrees of freedom of one pixel's estimate (which has k − 1),
    // so a smooth pixel whose two batches agreed by chance is not stopped, and a pixel next to
    // an edge or a thin line that its own samples missed is probed.
    std::atomic<size_t> n_active{0};
    forRange(todo.size(), [&](size_t begin, size_t end) {
      size_t n_here = 0;
      for (size_t t = begin; t < end; ++t) {
        const size_t i = todo[t];
        const size_t y = i / W, x = i % W;
        if (r > 0) {
          const size_t y0 = y >= static_cast<size_t>(r) ? y - static_cast<size_t>(r) : 0;
          const size_t x0 = x >= static_cast<size_t>(r) ? x - static_cast<size_t>(r) : 0;
          const size_t y1 = std::min(H - 1, y + static_cast<size_t>(r)),
                       x1 = std::min(W - 1, x + static_cast<size_t>(r));
          double sum = 0.0;
          for (size_t yy = y0; yy <= y1; ++yy)
            for (size_t xx = x0; xx <= x1; ++xx) sum += err[yy * W + xx];
          const double mean = sum / static_cast<double>((y1 - y0 + 1) * (x1 - x0 + 1));
          pooled[i] = std::max(err[i], mean);
        } else {
          pooled[i] = err[i];
        }
        // Spread check: the largest difference between the pixel's mean and a 4-neighbour's.
        if (spread_limit > probe_limit) {
          double sp = 0.0;
          auto cmp = [&](size_t j) {
            for (size_t c = 0; c < 3; ++c) sp = std::max(sp, std::abs(cmean[i * 3 + c] - cmean[j * 3 + c]));
          };
          if (x > 0) cmp(i - 1);
          if (x + 1 < W) cmp(i + 1);
          if (y > 0) cmp(i - W);
          if (y + 1 < H) cmp(i + W);
          spread[i] = sp;
        }
        // The neighbourhood counts only until the pixel has had probe_limit samples of its own
        // (spread_limit where the spread check fired): a pixel beside a silhouette that stays at
        // e ≈ 0 after that many is not on it.
        const uint32_t limit = spread[i] > spread_tol ? spread_limit : probe_limit;
        const double e = acc[i].n < limit ? pooled[i] : err[i];
        active[i] = acc[i].n < max_spp && e > tol;
        n_here += active[i];
      }
      n_active += n_here;
    });
    if (first_test) {
      stats.active_fraction_after_min = static_cast<double>(n_active.load()) / static_cast<double>(count);
      first_test = false;
    }
    if (n_active.load() == 0) break;
    for (const uint32_t i : sampled) counts[i] = 0;
    sampled.clear();
    next_todo.clear();
    ++epoch;
    for (const uint32_t ii : todo) {
      const size_t i = ii;
      if (!active[i]) continue;
      const double N = static_cast<double>(acc[i].n);
      const double e = err[i];
      uint32_t n = static_cast<uint32_t>(o.batch_spp);  // a probe: only the neighbourhood is above tolerance
      if (e > tol) {
        // Samples to reach the tolerance if the error falls as 1/√N, between ×1.5 and ×2 of N
        // (fewer passes than small steps, and re-tested before the cap).
        const double want =
            std::clamp(N * (e / tol) * (e / tol) - N, std::max(static_cast<double>(o.batch_spp), 0.5 * N), N);
        n = static_cast<uint32_t>(std::ceil(want));
      }
      n = std::min(n, max_spp - acc[i].n);
      n = squareBelow(n, static_cast<uint32_t>(o.batch_spp));
      counts[i] = static_cast<uint16_t>(n);
      sampled.push_back(ii);
      active[i] = 0;  // decided again after this batch, if its window changes
      // The window this pixel's new samples can change: tested again after the batch.
      const size_t y = i / W, x = i % W;
      const size_t y0 = y >= reach ? y - reach : 0, x0 = x >= reach ? x - reach : 0;
      const size_t y1 = std::min(H - 1, y + reach), x1 = std::min(W - 1, x + reach);
      for (size_t yy = y0; yy <= y1; ++yy)
        for (size_t xx = x0; xx <= x1; ++xx) {
          const size_t j = yy * W + xx;
          if (stamp[j] == epoch) continue;
          stamp[j] = epoch;
          next_todo.push_back(static_cast<uint32_t>(j));
        }
    }
    todo.swap(next_todo);
    if (!runBatch()) return false;
  }

  out = ImageF(width, height);
  stats.spp.resize(count);
  for (size_t i = 0; i < count; ++i) {
    const PixelAcc& a = acc[i];
    const double N = static_cast<double>(std::max<uint32_t>(a.n, 1));
    for (int c = 0; c < 3; ++c) out.rgb[i * 3 + static_cast<size_t>(c)] = static_cast<float>(a.sum[c] / N);
    stats.samples += a.n;
    stats.spp[i] = static_cast<uint16_t>(a.n);
    stats.max_pixel_spp = std::max(stats.max_pixel_spp, static_cast<int>(a.n));
  }
  stats.mean_spp = static_cast<double>(stats.samples) / static_cast<double>(count);
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return true;
}

bool renderAdaptive(const Scene& scene, const RenderOptions& options, const AdaptiveOptions& adaptive,
                    RenderResult& out, AdaptiveStats& stats, Diagnostics& diag) {
  const auto t0 = std::chrono::steady_clock::now();
  RenderStats total;
  std::vector<std::filesystem::path> textures_read;  // the maps, read once by prepare()
  bool have_threads = false;
  // One preparation (geometry, Embree, textures) and one set of worker threads for every pass.
  Renderer renderer;
  RenderOptions ro = options;
  ro.terms = false;
  if (!renderer.prepare(scene, ro, diag)) return false;
  RenderResult r;  // its image is reused pass after pass (swapped with the driver's)
  BatchRenderer batch = [&](const std::vector<uint16_t>& counts, uint64_t seed, ImageF& image) -> bool {
    if (!renderer.run(seed, &counts, nullptr, r, diag)) return false;
    std::swap(image, r.image);
    total.primary_rays += r.stats.primary_rays;
    total.shadow_rays += r.stats.shadow_rays;
    total.shaded_samples += r.stats.shaded_samples;
    total.texture_lookups += r.stats.texture_lookups;
    total.rejected += r.stats.rejected;
    total.textures_loaded = std::max(total.textures_loaded, r.stats.textures_loaded);
    if (!have_threads) {
      total.threads = r.stats.threads, have_threads = true;
      total.prepare_seconds = r.stats.prepare_seconds;  // once: the passes share the preparation
    }
    if (textures_read.empty()) textures_read = r.textures_read;
    return true;
  };
  std::string error;
  out = RenderResult{};
  const ParallelFor parallel = [&renderer](size_t n, const std::function<void(size_t, size_t)>& body) {
    renderer.parallelFor(n, body);
  };
  if (!adaptiveSample(scene.image.width, scene.image.height, adaptive, batch, options.seed, out.image, stats,
                      error, &parallel)) {
    if (!error.empty() && error != "batch render failed") diag.error("adaptive", error);
    return false;
  }
  total.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  stats.seconds = total.seconds;
  out.stats = total;
  out.textures_read = std::move(textures_read);
  return true;
}

}  // namespace p3ds
