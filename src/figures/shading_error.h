#pragma once
// Figure 9's measurements: a render of a tessellated sphere against the render of the analytic
// sphere it approximates (same camera, light, material), in display values — what the reader
// of a PNG sees.
//
// Pixels compared: those fully covered (coverage 1) in both renders, so the polygonal outline
// of a mesh (its facets lie inside the sphere, up to 1 − cos(π/rings) of the radius) does not
// count as a lighting error. Per compared pixel, the difference of each channel after the clamp
// to [0, 1]. The highlight's peak: the pixel whose specular term (red channel) is largest,
// placed on the analytic sphere by its pixel-centre camera ray (docs/SCENE.md), so its position
// is a direction from the sphere's centre.
#include <glm/vec3.hpp>
#include <string>

#include "figures/figures.h"
#include "scene/scene.h"

namespace p3ds::figures {

struct ShadingError {
  long pixels = 0;          // pixels compared
  double mean_abs = 0.0;    // mean |a − b| over their channels, display values [0, 1]
  double max_abs = 0.0;     // largest channel difference
  double peak_value = 0.0;  // the largest specular term value of `img`
  int peak_x = -1, peak_y = -1;
  glm::dvec3 peak_dir{0.0};     // its unit direction on the sphere (0 when the ray misses it)
  double peak_error_deg = 0.0;  // angle between the peak directions of `img` and `ref`
};

// The brightest pixel of the specular term and its direction on the sphere (centre, radius)
// seen by `cam` over a width × height image; false when the image has no specular > 0 or that
// pixel's ray misses the sphere.
bool specularPeak(const ImageF& specular, const CameraDesc& cam, glm::vec3 centre, float radius, int& x,
                  int& y, glm::dvec3& dir, double& value);

// `img` against the reference render `ref` (both with coverage, renderPanel), the sphere of the
// reference scene (centre, radius, the camera). `map`, when not null, receives the error map:
// grey min(1, 4 · max channel |a − b|) where compared, (0.15, 0.15, 0.35) where not.
ShadingError compareShading(const PanelImages& ref, const PanelImages& img, const CameraDesc& cam,
                            glm::vec3 centre, float radius, ImageF* map);

}  // namespace p3ds::figures
