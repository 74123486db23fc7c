#pragma once
// The default views: the 3ds Max Material Editor sample slot (swatch), and the view fitted to a
// .3ds file that has no camera or no lights.
#include "scene/scene.h"

namespace p3ds {

struct SwatchOptions {
  int size = 256;  // square image side, pixels
  int spp = 16;
  bool checker = false;   // the sample slot's checkered Background
  bool backlight = true;  // the sample slot's Backlight button (on by default in 3ds Max)
};

// The sample slot (3ds Max's Material Editor; our numbers where its manuals give none):
// a unit sphere at the origin seen by a 30° pinhole camera on +Z at the distance where the
// sphere's silhouette spans 90 % of the image height (tan α = 0.9·tan 15°, d = 1/sin α ≈ 4.27);
// key light: directional, white, intensity 1, arriving from upper-left-front (toward-light
// direction (−1, 1, 1)/√3 in camera space); back light: directional, white, intensity 0.6,
// from lower-right-behind (toward-light (1, −1, −1)/√3), which lights only a rim on the lower
// right; slot ambient 0.1 grey; background grey 0.2 (3ds Max's Background Intensity default)
// or the checker; no shadows (nothing can occlude). The material is copied in as material 0.
Scene swatchScene(const Material& material, const SwatchOptions& options = {});

// Distance from the sphere centre to the swatch camera.
float swatchCameraDistance();

// Whether pixel (x, y) (covering [x, x+1) × [y, y+1)) of a size × size swatch lies wholly inside
// the sphere's silhouette: the circle of radius 0.45·size about the image centre (the
// silhouette spans 90 % of the image), so every sample of the pixel sees the sphere.
bool swatchPixelOnSphere(int size, int x, int y);

// For a scene built from a .3ds file: with has_camera false, a three-quarter view (from the
// front-right, above: direction (1, −1.25, 0.9) for Z-up, (1, 0.9, 1.25) for Y-up) fitted to the
// bounds of all meshes so their bounding sphere fills the 35° view; without lights, a white key
// point light above-left of the camera at four bounding radii, and scene ambient 0.1 if the
// file's is black. Does nothing to a scene with neither meshes nor objects.
void fitDefaultView(Scene& scene);

}  // namespace p3ds
