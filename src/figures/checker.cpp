#include "figures/checker.h"

#include <algorithm>

namespace p3ds::figures {

ImageF makeChecker(const CheckerSpec& spec) {
  const int w = std::max(spec.width, 1), h = std::max(spec.height, 1);
  const int tu = std::max(spec.tiles_u, 1), tv = std::max(spec.tiles_v, 1);
  ImageF img(w, h);
  for (int y = 0; y < h; ++y) {
    const long long ty = static_cast<long long>(y) * tv / h;  // exact integer floor
    for (int x = 0; x < w; ++x) {
      const long long tx = static_cast<long long>(x) * tu / w;
      img.set(x, y, ((tx + ty) % 2 == 0) ? spec.a : spec.b);
    }
  }
  return img;
}

}  // namespace p3ds::figures
