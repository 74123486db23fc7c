#pragma once
// Texture-map helpers on the canonical TextureMap, which the tracer and the glTF writer share:
// how a texel combines with a base value, and the UV transform in 3ds Max's convention with its
// wrapping (its glTF form is gltf/uv_transform.h). The raw .3ds → canonical mapping is
// import/material.h.
//
// UV convention (docs/MODEL.md §6, fitted to Assimp's UVTransformTest files and their reference
// renders): TextureMap::uv_offset / uv_rotation_deg hold 3ds Max's Coordinates-rollout
// values (U/V Offset, W Angle in degrees), uv_scale the U/V Tiling. The file stores U offset as
// is, V offset and angle negated (MAT_MAP_VOFFSET = −V, MAT_MAP_ANG = −W). The lookup is
//     t = S · Rot(W) · (uv − c − O) + c,    c = (0.5, 0.5), S = diag(U tiling, V tiling),
// Rot(W) the counter-clockwise rotation by W in the (u right, v up) plane; then
//     Wrap   → frac(t);  Mirror → tri(2t) (3ds Max's mirror shows two copies per tile: the
//     doubling is about the UV origin); Clamp → t when inside [0,1]², else no texel (the base
//     colour shows, as in 3ds Max with tiling off).
// A positive U offset moves the map right on the surface, a positive W turns it clockwise.
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>

#include "model/material.h"

namespace p3ds {

// ---- texel combination ---------------------------------------------------------------------

// Colour maps (diffuse, specular, …): base → texel by amount (3ds Max Maps rollout: 100 % covers
// the swatch, 50 % lets it show through). amount ∈ [0,1].
glm::vec3 blendColorMap(glm::vec3 base, glm::vec3 texel, float amount);
// Scalar maps (opacity, self-illum, glossiness): spinner → map value by amount.
float blendScalarMap(float base, float texel_mono, float amount);
// The specular-level map modulates the level: level · ((1 − amount) + amount · texel_mono).
// White keeps the level, black removes the highlight (choice, docs/MODEL.md §5.1).
float modulateLevel(float level, float texel_mono, float amount);
// Rec. 601 luma, the mono value 3ds Max takes of a colour map for a scalar channel.
float monoOf(glm::vec3 texel);

// ---- UV transform --------------------------------------------------------------------------

// t = A·uv + b, with A = [[a, b], [c, d]] acting on column vectors (u, v).
struct UvAffine {
  double a = 1, b = 0, c = 0, d = 1;
  double tx = 0, ty = 0;
  glm::dvec2 apply(glm::dvec2 uv) const { return {a * uv.x + b * uv.y + tx, c * uv.x + d * uv.y + ty}; }
};

// The map's transform in 3ds UV space (V up), including the mirror doubling.
UvAffine uvAffine(const TextureMap& map);

// t for a mesh UV (3ds convention, V up), before wrapping.
glm::vec2 applyUvTransform(const TextureMap& map, glm::vec2 uv_3ds);

// Final lookup coordinate in [0,1]² (3ds convention: v = 0 is the image's bottom row, so the
// pixel row from the top is (1 − v)·height), or nullopt for Clamp outside [0,1]².
std::optional<glm::vec2> wrapUv(Tiling tiling, glm::vec2 t);
std::optional<glm::vec2> textureLookupUv(const TextureMap& map, glm::vec2 uv_3ds);

}  // namespace p3ds
