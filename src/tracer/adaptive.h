#pragma once
// Adaptive sampling: more samples only where the image still varies (silhouettes, the
// highlight, texture detail), by batches of stratified samples and a per-pixel stopping rule.
//
// The rule (docs/PERFORMANCE.md "Adaptive sampling"):
//  1. Every pixel gets `min_batches` independent batches of `batch_spp` samples (each batch a
//     stratified pattern from its own seed, the tracer's pattern for that count).
//  2. After each pass, per pixel, from its k batches with means m_b of n_b samples (N = Σ n_b,
//     m̄ = Σ n_b·m_b / N), each mean clamped to [0, 1] per channel (the displayed value):
//       s² = Σ n_b·(m_b − m̄)² / (k − 1)      (per-sample variance, unbiased for iid samples)
//       e  = sqrt(s² / N)                     (standard error of the pixel's mean)
//     taking the largest e over R, G, B. Stratification makes a batch mean better than iid,
//     so e over-estimates the error of smooth pixels (safe) and is about right at edges.
//  3. Neighbour check: the decision uses ê = max(e, mean of e over the (2r+1)² window,
//     r = neighbour_radius). The window mean pools the estimates of ~(2r+1)² pixels, so a
//     smooth pixel whose few batches agreed by chance (e has only k − 1 degrees of freedom) is
//     not stopped, and a pixel next to a silhouette or a thin line that its own samples missed
//     is still probed. The neighbourhood counts only while N < 4·batch_spp·min_batches (a
//     pixel that stays at e ≈ 0 after that many samples of its own is not on the feature);
//     after that ê = e. Spread check: where the pixel's mean differs from a 4-neighbour's by
//     more than `spread` (a silhouette, a highlight's edge, a texture edge), that limit is
//     max(4·batch_spp·min_batches, max_spp/4): every batch of a pixel that an edge crosses only
//     in a thin sliver can agree by chance (2×2 strata all missing it), and such a pixel must
//     not stop at e = 0. A pixel is active when ê > tolerance and N < max_spp.
//  4. An active pixel with e > tolerance gets n = clamp(N·(e/tolerance)² − N, max(batch_spp,
//     N/2), N) new samples (the count that reaches the tolerance if the error falls as 1/√N,
//     growing N by ×1.5…×2 per pass: few passes, and re-tested before the cap); one active only
//     through its neighbourhood gets a probe of batch_spp samples. Cut to max_spp − N, then
//     rounded down to a square m² (≥ batch_spp): the tracer stratifies square counts as an
//     m×m jittered grid, much better at edges than the Latin hypercube of other counts.
//  5. Stop when no pixel is active. The pixel value is m̄ (unclamped, like a uniform render).
// What it cannot see: a feature narrower than the sample spacing that no sample of a whole
// neighbourhood hits in the first `min_batches` batches.
//
// The driver is generic (adaptiveSample: any BatchRenderer, so tests can use analytic images);
// renderAdaptive binds it to the tracer through RenderOptions::pixel_spp.
#include <cstdint>
#include <functional>
#include <vector>

#include "core/diag.h"
#include "image/image.h"
#include "scene/scene.h"
#include "tracer/render.h"

namespace p3ds {

struct AdaptiveOptions {
  int batch_spp =
      4;  // samples per pixel in each of the first batches (2×2 jittered grid), 2…4096; a square is best
  int min_batches = 3;  // batches every pixel gets before it may stop, ≥ 2. 3, not 2: with
                        // two batches e has 1 degree of freedom and a pixel whose two batches
                        // agree by chance stops; on the swatch 3 halves the max error
                        // (0.033 → 0.019) for the same time at equal RMSE (docs/PERFORMANCE.md)
  int max_spp = 256;    // cap per pixel, ≥ batch_spp·min_batches, ≤ 4096
  float tolerance = 1.0f / 1024.0f;  // target standard error of a pixel (display units, [0,1] scale)
  int neighbour_radius = 1;          // 0 disables the neighbour check
  float spread = 0.1f;               // spread-check threshold (display units); > 1 disables it
};

struct AdaptiveStats {
  int passes = 0;                          // batch-renderer calls
  uint64_t samples = 0;                    // Σ samples over all pixels
  double mean_spp = 0.0;                   // samples / pixels
  int max_pixel_spp = 0;                   // most samples any pixel got
  double active_fraction_after_min = 0.0;  // fraction of pixels refined after the first test
  std::vector<uint16_t> spp;               // final samples per pixel, row-major (for plots and tests)
  double seconds = 0.0;                    // wall time of the whole adaptive render
};

// Renders one batch: for every pixel i with counts[i] > 0, writes into out(x, y) the mean of
// counts[i] new stratified samples drawn with `seed` (pixels with count 0 are ignored). out is
// W×H. Returns false on failure (the driver stops and returns false).
using BatchRenderer = std::function<bool(const std::vector<uint16_t>& counts, uint64_t seed, ImageF& out)>;

// Runs body(begin, end) over disjoint ranges that cover [0, n), possibly on several threads at
// once, and returns when all are done. The driver's per-pixel loops use it when given one
// (renderAdaptive passes the Renderer's worker pool); each range writes only its own pixels.
using ParallelFor = std::function<void(size_t n, const std::function<void(size_t begin, size_t end)>& body)>;

// Checks options (false and a reason in `error` when out of range).
bool validAdaptiveOptions(const AdaptiveOptions& o, std::string& error);

// The driver (rule above). `seed` seeds batch b with mixSeed(seed, b). out gets the W×H means.
// With `parallel`, the per-pixel loops (accumulating a batch, the tests) run through it; the
// result is the same either way.
bool adaptiveSample(int width, int height, const AdaptiveOptions& options, const BatchRenderer& render_batch,
                    uint64_t seed, ImageF& out, AdaptiveStats& stats, std::string& error,
                    const ParallelFor* parallel = nullptr);

// The seed of batch b (a SplitMix64 step of seed + b): distinct batches get independent patterns.
uint64_t batchSeed(uint64_t seed, int batch);

// The tracer binding: renders scene (scene.image.spp is ignored) with render() and
// RenderOptions::pixel_spp per pass. out.image gets the adaptive image; out.stats sums the passes
// (seconds = wall time of all passes); out.textures_read lists the maps read. Term images
// (options.terms) are not produced.
bool renderAdaptive(const Scene& scene, const RenderOptions& options, const AdaptiveOptions& adaptive,
                    RenderResult& out, AdaptiveStats& stats, Diagnostics& diag);

}  // namespace p3ds
