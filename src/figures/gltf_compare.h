#pragma once
// Figure 8's measurements: the CIEDE2000 difference of a panel's two renders (the panel's scene,
// and its glTF side, gltf/gltf_writer.h writtenGltfScene).
#include "figures/figures.h"
#include "image/color_difference.h"
#include "scene/scene.h"

namespace p3ds::figures {

// ΔE00 per pixel of two renders of one scene (image/color_difference.h deltaEImages: the 8-bit
// values their PNGs store); the statistics over the pixels wholly covered (coverage 1) in both,
// so that the outline, where the background mixes in, does not count. Renders of different sizes
// (or without coverage) give an empty result (counted 0).
DeltaEImage panelDeltaE(const PanelImages& a, const PanelImages& b);

// The highlight region figure 8, `compare` and `bench look` measure: where the Phong law's specular
// term exceeds 0.05.
inline constexpr double kHighlightAbove = 0.05;

// `d` (panelDeltaE(a, b)) with its statistics over the part of its pixels where `a`'s specular
// term (its largest channel) also exceeds `above`; empty (counted 0) when the sizes differ.
DeltaEImage highlightDeltaE(const DeltaEImage& d, const PanelImages& a, const PanelImages& b,
                            double above = kHighlightAbove);

}  // namespace p3ds::figures
