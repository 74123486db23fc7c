#include "figures/gltf_compare.h"

#include "gltf/gltf_writer.h"

namespace p3ds::figures {

Scene gltfShadedScene(const Scene& scene) {
  Scene g = scene;
  for (Material& m : g.materials) m = writtenGltfMaterial(m);
  return g;
}

DeltaEImage panelDeltaE(const PanelImages& a, const PanelImages& b) {
  DeltaEImage d;
  const size_t n = static_cast<size_t>(a.total.width) * static_cast<size_t>(a.total.height);
  if (a.coverage.size() != n || b.coverage.size() != n) return d;
  std::vector<uint8_t> mask(n);
  for (size_t k = 0; k < n; ++k) mask[k] = a.coverage[k] >= 1.0f && b.coverage[k] >= 1.0f;
  deltaEImages(a.total, b.total, &mask, d);  // false (d untouched) when the sizes differ
  return d;
}

}  // namespace p3ds::figures
