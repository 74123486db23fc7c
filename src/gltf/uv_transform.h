#pragma once
// Texture coordinates in glTF's space: the V flip and the KHR_texture_transform form of a
// map's UV transform (model/mapping.h uvAffine, 3ds Max's convention). docs/GLTF.md §2.
//
// glTF's UV origin is the image's top-left corner (v down), 3ds's its bottom-left (v up):
// v_gltf = 1 − v_3ds for a mesh's texture coordinates and for a transform's result.
#include <glm/vec2.hpp>
#include <optional>

#include "model/mapping.h"

namespace p3ds {

// A mesh UV (3ds convention, V up) as glTF's TEXCOORD_n stores it.
inline glm::vec2 toGltfUv(glm::vec2 uv_3ds) { return {uv_3ds.x, 1.0f - uv_3ds.y}; }

// The same affine in glTF's UV space (v_gltf = 1 − v_3ds on input and on output):
// A_g = P·A·P, b_g = P·(A·e + b) + e with P = diag(1, −1), e = (0, 1).
UvAffine toGltfUvSpace(const UvAffine& m);

// KHR_texture_transform: t_g = offset + Rot_g(rotation)·diag(scale)·uv_g with
// Rot_g(r) = [[cos r, sin r], [−sin r, cos r]] (the matrix the extension's README example —
// "lower left quadrant, rotated clockwise 90°" — requires). 3ds Max scales AFTER rotating, so
// the decomposition exists only when the tiling is uniform (|U| = |V|) or the angle is a
// multiple of 90°; otherwise nullopt, and the writer bakes toGltfUvSpace(uvAffine(map)) into
// an extra UV set. The sampler's wrap mode comes from map.tiling (Mirror → MIRRORED_REPEAT:
// the doubling is already in `scale`).
struct KhrTextureTransform {
  glm::vec2 offset{0.0f};
  float rotation = 0.0f;  // radians
  glm::vec2 scale{1.0f};
};
std::optional<KhrTextureTransform> khrTextureTransform(const TextureMap& map);

}  // namespace p3ds
