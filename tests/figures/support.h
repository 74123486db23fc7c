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
// The same panel with its materials on the glTF BRDF of the factors our glTF writer gives them
// (gltf/gltf_writer.h writtenGltfScene); scene_out receives that scene.
PanelImages renderCatalogPanelGltf(int number, size_t index, int size, int spp, Scene* scene_out = nullptr);

// Channel c (0..2) maximum over the image.
float maxChannel(const ImageF& img, int c);
// The 8-bit version of an image, as the PNG writer stores it (image/image.h toByte).
std::vector<uint8_t> toBytes(const ImageF& img);
// Per-pixel difference of two images in 8-bit levels, as the PNG writer stores them: a pixel's
// difference is the largest of its three channel differences. `max` is the largest over the
// image, `p99` the 99th percentile (nearest rank: at most 1 % of the pixels differ by more),
// `rmse` the root mean square over all channel values. Images of different sizes (or empty)
// compare as `comparable` = false.
struct PixelDiff {
  bool comparable = false;
  int max = 0;
  int p99 = 0;
  double rmse = 0.0;
};
PixelDiff comparePixels(const ImageF& a, const ImageF& b);

// What a golden comparison allows; every bound must hold.
struct GoldenTolerance {
  int max;      // no pixel differs by more
  int p99;      // 99 % of the pixels differ by at most this
  double rmse;  // over all channel values
};

// The figure's panels side by side, without captions (golden images: no font in the loop).
ImageF tilePanels(const std::vector<ImageF>& panels);
// Box-filter downscale by an integer factor.
ImageF downscale(const ImageF& img, int factor);

// What each golden file holds, made by the code under test (test_golden.cpp compares,
// make_goldens.cpp writes them — only when run by scripts/update_goldens.sh).
//   stripGolden: figure `number`'s panels at 64 px (longer side), 4 spp, tiled;
//   fig2Golden: the cos^n plot rasterised by rsvg-convert, downscaled 4× ("" or an error);
//   fig3Golden: the Markdown parameter table.
ImageF stripGolden(int number);
std::string fig2Golden(ImageF& out);
std::string fig3Golden();
// The figures with a golden strip image.
inline constexpr int kStripGoldens[] = {1, 4, 5, 6, 7, 9};

// Compares `actual` with golden/<name>.png under `tol`; on a mismatch writes the actual image
// to $TMPDIR/<name>.actual.png. Never writes the golden (scripts/update_goldens.sh does).
void expectMatchesGolden(const ImageF& actual, const std::string& name, const GoldenTolerance& tol);

}  // namespace p3ds::figures::test
