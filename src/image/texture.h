#pragma once
// Mip-mapped textures with bilinear filtering (trilinear between levels).
//
// Coordinates follow the 3ds convention (V up): uv (0,0) is the image's bottom-left corner,
// (1,1) its top-right; texel (i, j) (row j from the top) has its centre at
// u = (i + 0.5)/w, v = 1 − (j + 0.5)/h. The pyramid halves each axis (2×2 box filter; an odd
// edge folds its last texel in) down to 1×1. lod is log2 of the footprint in level-0 texels:
// lod ≤ 0 samples level 0 bilinearly, fractional lods blend the two nearest levels.
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "image/image.h"

namespace p3ds {

enum class TexWrap { Repeat, Mirror, Clamp };  // outside [0,1): tile, tile mirrored, clamp to the edge

class MipTexture {
 public:
  MipTexture() = default;
  explicit MipTexture(ImageF base);
  bool empty() const { return levels_.empty(); }
  int width() const { return levels_.empty() ? 0 : levels_[0].width; }
  int height() const { return levels_.empty() ? 0 : levels_[0].height; }
  size_t levelCount() const { return levels_.size(); }
  const ImageF& level(size_t i) const { return levels_[i]; }

  glm::vec3 bilinear(size_t level, glm::vec2 uv, TexWrap wrap) const;
  glm::vec3 sample(glm::vec2 uv, float lod, TexWrap wrap) const;

 private:
  std::vector<ImageF> levels_;
};

}  // namespace p3ds
