#pragma once
// Sample positions inside a pixel (docs/SCENE.md, sampling): spp = 1 → the centre; spp = m² →
// an m×m jittered grid; otherwise spp strata along x with a shuffled y stratum each (Latin
// hypercube). The jitter is a hash of (seed, pixel): the same for any thread count.
#include <cstdint>
#include <glm/vec2.hpp>
#include <vector>

namespace p3ds::tracer {

// The positions in [0,1)² of pixel (x, y)'s spp samples (1 ≤ spp ≤ 4096), into pts.
void samplePattern(int spp, uint64_t seed, int x, int y, std::vector<glm::vec2>& pts);

}  // namespace p3ds::tracer
