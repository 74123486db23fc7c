// libFuzzer target: the whole `phong3ds dump` path on arbitrary bytes — read3ds (full and
// materialsOnly) → mapMaterial → the extras.phong / source_3ds JSON (pipeline.h) — aborting on
// any broken invariant.
#include <cstdio>
#include <cstdlib>

#include "pipeline.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  p3ds::fuzz::Outcome o = p3ds::fuzz::dumpPipeline(std::span<const uint8_t>(data, size), "fuzz.3ds");
  if (!o.violations.empty()) {
    for (const auto& v : o.violations) std::fprintf(stderr, "invariant violated: %s\n", v.c_str());
    std::abort();
  }
  return 0;
}
