#pragma once
// The sample-slot swatch evaluated analytically at pixel centres, without the tracer: the unit
// sphere's normal at the hit of each pixel's centre ray is known in closed form, so the Phong
// law (model/shading.h) and the glTF BRDF (model/gltf_brdf.h, as the tracer's shadeGltf sums it)
// are evaluated there directly. At 1 sample per pixel the tracer samples the pixel centre, so
// these are its swatch pixels (tests/pbrfit checks it against render()).
//
// Camera and sphere: scene/default_view.h swatchScene (pinhole on +Z at swatchCameraDistance(),
// 30° field of view, up +Y). Only the pixels wholly on the sphere (swatchPixelOnSphere) are
// evaluated: the statistics of `phong3ds compare` are over those.
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "image/color_difference.h"
#include "model/material.h"
#include "model/shading.h"

namespace p3ds {

struct SwatchPixel {
  int x = 0, y = 0;                               // pixel of a size × size swatch
  glm::dvec3 N{0.0, 0.0, 1.0}, V{0.0, 0.0, 1.0};  // unit normal and direction to the eye at the hit
};

// The pixels of a size × size swatch wholly on the sphere, row by row, with their centre's hit.
std::vector<SwatchPixel> swatchPixels(int size);

// A lighting of the swatch: directional lights (L toward the light, C its colour) and the
// ambient light (Phong: × the ambient colour; glTF: × (1 − metallic) × base, as shadeGltf), in
// 3ds Max's display values; the glTF side sees them as the converter writes lights
// (gltf/gltf_writer.h linearLight, as writtenGltfScene lights the tracer's glTF side).
struct SwatchLighting {
  std::string name;
  std::vector<LightSample> lights;
  glm::vec3 ambient{0.1f};
};
// The sample slot of swatchScene with its back light (key (−1, 1, 1)/√3 intensity 1, back
// (1, −1, −1)/√3 intensity 0.6, ambient 0.1).
SwatchLighting slotLighting();
// One white key light of intensity 1 at `elevation_deg` from the view axis (+Z), toward the
// upper left (the slot key's azimuth: direction (−sin e/√2, sin e/√2, cos e)), ambient 0.1.
SwatchLighting keyLighting(double elevation_deg);

// Phong swatch: per pixel the display colour 3ds Max's frame buffer holds (finish().total,
// clampOutput) and the specular term's largest channel (before the clamp).
struct PhongPixel {
  glm::dvec3 display{0.0};
  double specular = 0.0;
};
std::vector<PhongPixel> phongSwatch(const Material& m, const std::vector<SwatchPixel>& px,
                                    const SwatchLighting& lighting);

// The cosines of each pixel with each light that lights it (N·L > 0), computed once so that
// many glTF materials can be shaded on the same pixels cheaply; C and the ambient linear.
struct LitPixels {
  struct Term {
    double NL, NV, NH, sin2_NH, VH;  // sin2_NH = |N×H|²
    glm::dvec3 C;
  };
  std::vector<uint32_t> first;  // pixel i's terms are terms[first[i], first[i + 1])
  std::vector<Term> terms;
  glm::dvec3 ambient{0.0};
  size_t size() const { return first.empty() ? 0 : first.size() - 1; }
};
LitPixels litPixels(const std::vector<SwatchPixel>& px, const SwatchLighting& lighting);

// glTF swatch of an opaque material: srgbEncode(ambient·(1 − metallic)·base + Σ π f (N·L) C +
// emissive), per pixel (unclamped; labFromSrgb clamps).
std::vector<glm::dvec3> gltfSwatch(const GltfPbr& g, const LitPixels& lit);
std::vector<glm::dvec3> gltfSwatch(const GltfPbr& g, const std::vector<SwatchPixel>& px,
                                   const SwatchLighting& lighting);

}  // namespace p3ds
