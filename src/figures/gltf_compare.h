#pragma once
// Figure 8's measurements: a panel's scene with its materials on the glTF BRDF of the factors
// our glTF writer gives them, and the CIEDE2000 difference of two renders of one scene.
#include "figures/figures.h"
#include "image/color_difference.h"
#include "scene/scene.h"

namespace p3ds::figures {

// `scene` with every material as a reader of our glTF file shades it (gltf/gltf_writer.h
// writtenGltfMaterial: the glTF BRDF on the written factors, the glTF side's opacity); camera,
// lights, ambient, objects and image unchanged.
Scene gltfShadedScene(const Scene& scene);

// ΔE00 per pixel of two renders of one scene (image/color_difference.h deltaEImages: the 8-bit
// values their PNGs store); the statistics over the pixels wholly covered (coverage 1) in both,
// so that the outline, where the background mixes in, does not count. Renders of different sizes
// (or without coverage) give an empty result (counted 0).
DeltaEImage panelDeltaE(const PanelImages& a, const PanelImages& b);

// The highlight region of issue 15's targets: where the Phong law's specular term exceeds 0.05.
inline constexpr double kHighlightAbove = 0.05;

// `d` (panelDeltaE(a, b)) with its statistics over the part of its pixels where `a`'s specular
// term (its largest channel) also exceeds `above`; empty (counted 0) when the sizes differ.
DeltaEImage highlightDeltaE(const DeltaEImage& d, const PanelImages& a, const PanelImages& b,
                            double above = kHighlightAbove);

}  // namespace p3ds::figures
