#pragma once
// Helpers shared by the figures tests: render a catalogue panel small and fast, image metrics.
#include <filesystem>
#include <string>
#include <vector>

#include "figures/figures.h"
#include "image/image.h"

namespace p3ds::figures::test {

// A fresh temporary folder, removed at destruction.
struct TempDir {
  std::filesystem::path path;
  TempDir();
  ~TempDir();
};

// The folder (created once per process) holding the checker texture, where panel scenes are
// parsed so that figure 4's "checker.png" resolves.
const std::filesystem::path& sceneBaseDir();

// Loads panel `index` of figure `number` (embedded scene), sets the longer side to `size` and
// spp, renders with 2 threads. Fails the calling test (ADD_FAILURE) on any error.
PanelImages renderCatalogPanel(int number, size_t index, int size, int spp, Scene* scene_out = nullptr);

// Channel c (0..2) maximum over the image.
float maxChannel(const ImageF& img, int c);
// The 8-bit version of an image, as the PNG writer stores it (image/image.h toByte).
std::vector<uint8_t> toBytes(const ImageF& img);
// RMSE over all 8-bit channel values; images must have the same size (else +inf).
double rmse8(const ImageF& a, const ImageF& b);

// The figure's panels side by side, without captions (golden images: no font in the loop).
ImageF tilePanels(const std::vector<ImageF>& panels);
// Box-filter downscale by an integer factor.
ImageF downscale(const ImageF& img, int factor);

// Compares `actual` with golden/<name>.png by rmse8 ≤ tolerance; with P3DS_UPDATE_GOLDEN=1 in
// the environment writes it instead (and the test passes, saying so).
void expectMatchesGolden(const ImageF& actual, const std::string& name, double tolerance);

}  // namespace p3ds::figures::test
