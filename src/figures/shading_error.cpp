#include "figures/shading_error.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "tracer/render.h"

namespace p3ds::figures {

bool specularPeak(const ImageF& specular, const CameraDesc& cam, glm::vec3 centre, float radius, int& x,
                  int& y, glm::dvec3& dir, double& value) {
  value = 0.0;
  x = y = -1;
  for (int j = 0; j < specular.height; ++j)
    for (int i = 0; i < specular.width; ++i) {
      const double s = specular.at(i, j).x;
      if (s > value) value = s, x = i, y = j;
    }
  if (x < 0) return false;
  const CameraRay r = cameraRay(cam, specular.width, specular.height, static_cast<float>(x) + 0.5f,
                                static_cast<float>(y) + 0.5f);
  const glm::dvec3 f = glm::dvec3(r.origin) - glm::dvec3(centre), d = glm::normalize(glm::dvec3(r.direction));
  const double b = glm::dot(f, d), c = glm::dot(f, f) - double{radius} * double{radius}, disc = b * b - c;
  if (disc < 0.0) return false;
  dir = glm::normalize(f + (-b - std::sqrt(disc)) * d);
  return true;
}

ShadingError compareShading(const PanelImages& ref, const PanelImages& img, const CameraDesc& cam,
                            glm::vec3 centre, float radius, ImageF* map) {
  ShadingError e;
  const int W = img.total.width, H = img.total.height;
  if (map) *map = ImageF(W, H, glm::vec3(0.15f, 0.15f, 0.35f));
  if (ref.total.width != W || ref.total.height != H) return e;
  const size_t n = static_cast<size_t>(W) * static_cast<size_t>(H);
  const bool coverage = ref.coverage.size() == n && img.coverage.size() == n;
  double sum = 0.0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const size_t k = static_cast<size_t>(y) * static_cast<size_t>(W) + static_cast<size_t>(x);
      if (coverage && (ref.coverage[k] < 1.0f || img.coverage[k] < 1.0f)) continue;
      const glm::vec3 a = glm::clamp(ref.total.at(x, y), glm::vec3(0.0f), glm::vec3(1.0f));
      const glm::vec3 b = glm::clamp(img.total.at(x, y), glm::vec3(0.0f), glm::vec3(1.0f));
      const glm::vec3 d = glm::abs(a - b);
      const double m = std::max({d.x, d.y, d.z});
      sum += double{d.x} + double{d.y} + double{d.z};
      e.max_abs = std::max(e.max_abs, m);
      ++e.pixels;
      if (map) map->set(x, y, glm::vec3(static_cast<float>(std::min(1.0, 4.0 * m))));
    }
  if (e.pixels > 0) e.mean_abs = sum / (3.0 * static_cast<double>(e.pixels));
  glm::dvec3 ref_dir(0.0);
  int rx, ry;
  double rv;
  const bool ref_ok = specularPeak(ref.specular, cam, centre, radius, rx, ry, ref_dir, rv);
  if (specularPeak(img.specular, cam, centre, radius, e.peak_x, e.peak_y, e.peak_dir, e.peak_value) && ref_ok)
    e.peak_error_deg =
        std::acos(std::clamp(glm::dot(e.peak_dir, ref_dir), -1.0, 1.0)) * 180.0 / std::numbers::pi;
  return e;
}

}  // namespace p3ds::figures
