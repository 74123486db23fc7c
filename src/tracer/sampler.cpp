#include "tracer/sampler.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "tracer/simd.h"
#include "tracer/splitmix.h"

namespace p3ds::tracer {

namespace {

// SplitMix64 (tracer/splitmix.h) as a generator: the state advances by the golden gamma and each output is
// the mix of the state, so successive outputs do not wait on each other; one output gives two 24-bit floats.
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
    return {static_cast<float>(z >> 40) * (1.0f / 16777216.0f),
            static_cast<float>((z >> 16) & 0xFFFFFFu) * (1.0f / 16777216.0f)};
  }
};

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
    for (int i = 0; i < m; ++i, ++k)
      pts[k] = glm::vec2((static_cast<float>(i) + ux[k]) * inv, (static_cast<float>(j) + uy[k]) * inv);
}

}  // namespace

// Sample positions inside a pixel, in [0,1)².
void samplePattern(int spp, uint64_t seed, int x, int y, std::vector<glm::vec2>& pts) {
  pts.resize(static_cast<size_t>(spp));
  if (spp == 1) {
    pts[0] = glm::vec2(0.5f);
    return;
  }
  Rng rng{splitMix64(
      seed ^ splitMix64((static_cast<uint64_t>(static_cast<uint32_t>(y)) << 32) | static_cast<uint32_t>(x)))};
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
        pts[static_cast<size_t>(j * m + i)] =
            glm::vec2((static_cast<float>(i) + u.x) * inv, (static_cast<float>(j) + u.y) * inv);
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
    pts[static_cast<size_t>(k)] =
        glm::vec2((static_cast<float>(k) + rng.next()) * inv,
                  (static_cast<float>(perm[static_cast<size_t>(k)]) + rng.next()) * inv);
}

}  // namespace p3ds::tracer
