// Mip-maps (Williams 1983, "Pyramidal parametrics") built with a 2×2 box filter; lookups are
// bilinear within a level and linear between levels (trilinear), as OpenGL's
// GL_LINEAR_MIPMAP_LINEAR.
#include "image/texture.h"

#include <algorithm>
#include <cmath>

namespace p3ds {

MipTexture::MipTexture(ImageF base) {
  if (base.empty()) return;
  levels_.push_back(std::move(base));
  while (levels_.back().width > 1 || levels_.back().height > 1) {
    const ImageF& src = levels_.back();
    const int w = std::max(1, src.width / 2), h = std::max(1, src.height / 2);
    ImageF dst(w, h);
    for (int y = 0; y < h; ++y) {
      // Source rows/columns this texel averages; an odd last row/column is folded in.
      const int y0 = std::min(2 * y, src.height - 1);
      const int y1 = (y == h - 1) ? src.height - 1 : std::min(2 * y + 1, src.height - 1);
      for (int x = 0; x < w; ++x) {
        const int x0 = std::min(2 * x, src.width - 1);
        const int x1 = (x == w - 1) ? src.width - 1 : std::min(2 * x + 1, src.width - 1);
        glm::vec3 sum(0.0f);
        int n = 0;
        for (int yy = y0; yy <= y1; ++yy)
          for (int xx = x0; xx <= x1; ++xx) {
            sum += src.at(xx, yy);
            ++n;
          }
        dst.set(x, y, sum / static_cast<float>(n));
      }
    }
    levels_.push_back(std::move(dst));
  }
}

namespace {

int wrapIndex(int i, int n, TexWrap wrap) {
  switch (wrap) {
    case TexWrap::Repeat: {
      int m = i % n;
      return m < 0 ? m + n : m;
    }
    case TexWrap::Mirror: {
      const int period = 2 * n;
      int m = i % period;
      if (m < 0) m += period;
      return m < n ? m : period - 1 - m;
    }
    case TexWrap::Clamp:
    default:
      return std::clamp(i, 0, n - 1);
  }
}

}  // namespace

glm::vec3 MipTexture::bilinear(size_t level, glm::vec2 uv, TexWrap wrap) const {
  const ImageF& img = levels_[std::min(level, levels_.size() - 1)];
  if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) return img.at(0, 0);
  // Keep the coordinates in a range where float keeps sub-texel precision (tiling is periodic).
  float u = uv.x, v = uv.y;
  if (wrap != TexWrap::Clamp) {
    u -= 2.0f * std::floor(u * 0.5f);
    v -= 2.0f * std::floor(v * 0.5f);
  } else {
    u = std::clamp(u, -1.0f, 2.0f);
    v = std::clamp(v, -1.0f, 2.0f);
  }
  const float fx = u * static_cast<float>(img.width) - 0.5f;
  const float fy = (1.0f - v) * static_cast<float>(img.height) - 0.5f;
  const float x0f = std::floor(fx), y0f = std::floor(fy);
  const float tx = fx - x0f, ty = fy - y0f;
  const int x0 = static_cast<int>(x0f), y0 = static_cast<int>(y0f);
  const int xa = wrapIndex(x0, img.width, wrap), xb = wrapIndex(x0 + 1, img.width, wrap);
  const int ya = wrapIndex(y0, img.height, wrap), yb = wrapIndex(y0 + 1, img.height, wrap);
  const glm::vec3 top = img.at(xa, ya) * (1.0f - tx) + img.at(xb, ya) * tx;
  const glm::vec3 bottom = img.at(xa, yb) * (1.0f - tx) + img.at(xb, yb) * tx;
  return top * (1.0f - ty) + bottom * ty;
}

glm::vec3 MipTexture::sample(glm::vec2 uv, float lod, TexWrap wrap) const {
  if (levels_.empty()) return glm::vec3(0.0f);
  if (!(lod > 0.0f)) return bilinear(0, uv, wrap);  // also NaN
  const float max_lod = static_cast<float>(levels_.size() - 1);
  if (lod >= max_lod) return bilinear(levels_.size() - 1, uv, wrap);
  const float l0 = std::floor(lod);
  const float t = lod - l0;
  const size_t i0 = static_cast<size_t>(l0);
  const glm::vec3 a = bilinear(i0, uv, wrap);
  if (t <= 0.0f) return a;
  return a * (1.0f - t) + bilinear(i0 + 1, uv, wrap) * t;
}

}  // namespace p3ds
