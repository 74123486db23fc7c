#include "figures/gltf_compare.h"

#include <algorithm>

#include "gltf/gltf_writer.h"

namespace p3ds::figures {

namespace {

// Pixels wholly covered in both renders.
std::vector<uint8_t> coveredMask(const PanelImages& a, const PanelImages& b) {
  const size_t n = static_cast<size_t>(a.total.width) * static_cast<size_t>(a.total.height);
  if (a.coverage.size() != n || b.coverage.size() != n) return {};
  std::vector<uint8_t> mask(n);
  for (size_t k = 0; k < n; ++k) mask[k] = a.coverage[k] >= 1.0f && b.coverage[k] >= 1.0f;
  return mask;
}

}  // namespace

DeltaEImage panelDeltaE(const PanelImages& a, const PanelImages& b) {
  DeltaEImage d;
  const std::vector<uint8_t> mask = coveredMask(a, b);
  if (mask.empty()) return d;
  deltaEImages(a.total, b.total, &mask, d);  // false (d untouched) when the sizes differ
  return d;
}

DeltaEImage highlightDeltaE(const DeltaEImage& d, const PanelImages& a, const PanelImages& b, double above) {
  DeltaEImage h;
  const std::vector<uint8_t> mask = coveredMask(a, b);
  if (mask.empty() || mask.size() != d.delta.size() || a.specular.rgb.size() != 3 * mask.size()) return h;
  h.width = d.width;
  h.height = d.height;
  h.delta = d.delta;
  std::vector<double> v;
  double sum = 0.0;
  for (size_t k = 0; k < mask.size(); ++k) {
    const float* s = &a.specular.rgb[3 * k];
    if (!mask[k] || !(double{std::max({s[0], s[1], s[2]})} > above)) continue;
    v.push_back(d.delta[k]);
    sum += d.delta[k];
    h.max = std::max(h.max, d.delta[k]);
  }
  h.counted = v.size();
  if (!v.empty()) {
    h.mean = sum / static_cast<double>(v.size());
    h.p95 = percentileNearestRank(v, 95.0);
  }
  return h;
}

}  // namespace p3ds::figures
