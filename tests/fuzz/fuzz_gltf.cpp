// libFuzzer target: the `3ds2gltf` path on arbitrary bytes — read3ds → sceneFrom3ds → glTF in
// memory (pipeline.h) — aborting on any broken invariant (indices in range, unit normals, no
// NaN/Inf in the scene or the glTF JSON).
#include <cstdio>
#include <cstdlib>

#include "pipeline.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  p3ds::fuzz::Outcome o = p3ds::fuzz::gltfPipeline(std::span<const uint8_t>(data, size), "fuzz.3ds");
  if (!o.violations.empty()) {
    for (const auto& v : o.violations) std::fprintf(stderr, "invariant violated: %s\n", v.c_str());
    std::abort();
  }
  return 0;
}
