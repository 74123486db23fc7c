#include "support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "core/atomic_file.h"
#include "core/file.h"
#include "figures/catalog.h"
#include "figures/gltf_compare.h"
#include "figures/plot.h"
#include "figures/rasterize.h"
#include "figures/strip.h"
#include "figures/tables.h"
#include "gltf/gltf_writer.h"

namespace p3ds::figures::test {

namespace fs = std::filesystem;

TempDir::TempDir() {
  std::string tmpl = (fs::temp_directory_path() / "p3ds-figtest-XXXXXX").string();
  if (::mkdtemp(tmpl.data())) path = tmpl;
}

TempDir::~TempDir() {
  std::error_code ec;
  if (!path.empty()) fs::remove_all(path, ec);
}

const fs::path& sceneBaseDir() {
  static TempDir dir;
  static bool made = false;
  if (!made) {
    made = true;
    const std::string err = writeChecker(dir.path);
    if (!err.empty()) ADD_FAILURE() << "checker: " << err;
  }
  return dir.path;
}

namespace {

PanelImages renderPanelOf(int number, size_t index, int size, int spp, bool gltf, Scene* scene_out) {
  PanelImages out;
  const FigureDef* fig = findFigure(number);
  if (!fig || index >= fig->panels.size()) {
    ADD_FAILURE() << "no panel " << index << " in figure " << number;
    return out;
  }
  Scene scene;
  Diagnostics diag;
  if (!loadPanelScene(fig->panels[index], {}, sceneBaseDir(), scene, diag)) {
    for (const auto& d : diag.items()) ADD_FAILURE() << d.str();
    return out;
  }
  overrideImage(scene, size, spp);
  if (gltf) scene = writtenGltfScene(scene);
  if (auto e = renderPanel(scene, 2, out); !e.empty()) ADD_FAILURE() << fig->panels[index].scene << ": " << e;
  if (scene_out) *scene_out = scene;
  return out;
}

}  // namespace

PanelImages renderCatalogPanel(int number, size_t index, int size, int spp, Scene* scene_out) {
  return renderPanelOf(number, index, size, spp, false, scene_out);
}

PanelImages renderCatalogPanelGltf(int number, size_t index, int size, int spp, Scene* scene_out) {
  return renderPanelOf(number, index, size, spp, true, scene_out);
}

float maxChannel(const ImageF& img, int c) {
  float m = -std::numeric_limits<float>::infinity();
  for (size_t i = static_cast<size_t>(c); i < img.rgb.size(); i += 3) m = std::max(m, img.rgb[i]);
  return m;
}

std::vector<uint8_t> toBytes(const ImageF& img) {
  std::vector<uint8_t> b(img.rgb.size());
  for (size_t i = 0; i < b.size(); ++i) b[i] = toByte(img.rgb[i]);
  return b;
}

PixelDiff comparePixels(const ImageF& a, const ImageF& b) {
  PixelDiff d;
  if (a.width != b.width || a.height != b.height || a.rgb.size() != b.rgb.size() || a.rgb.empty()) return d;
  d.comparable = true;
  const auto ba = toBytes(a), bb = toBytes(b);
  std::vector<int> per_pixel(ba.size() / 3, 0);
  double sq = 0.0;
  for (size_t i = 0; i < ba.size(); ++i) {
    const int diff = std::abs(static_cast<int>(ba[i]) - static_cast<int>(bb[i]));
    sq += static_cast<double>(diff) * static_cast<double>(diff);
    per_pixel[i / 3] = std::max(per_pixel[i / 3], diff);
  }
  d.rmse = std::sqrt(sq / static_cast<double>(ba.size()));
  std::sort(per_pixel.begin(), per_pixel.end());
  d.max = per_pixel.back();
  // Nearest rank: the smallest value that at least 99 % of the pixels do not exceed.
  const size_t rank = (per_pixel.size() * 99 + 99) / 100;  // ceil(0.99 · n), n ≥ 1
  d.p99 = per_pixel[rank - 1];
  return d;
}

ImageF tilePanels(const std::vector<ImageF>& panels) {
  std::vector<std::pair<int, int>> sizes;
  for (const auto& p : panels) sizes.emplace_back(p.width, p.height);
  StripStyle style;
  style.margin = 2;
  style.title_height = 0;
  style.caption_height = 0;
  const StripLayout l = layoutStrip(sizes, style);
  ImageF out(l.width, l.height, glm::vec3(1.0f));
  for (size_t i = 0; i < panels.size(); ++i)
    for (int y = 0; y < panels[i].height; ++y)
      for (int x = 0; x < panels[i].width; ++x)
        out.set(l.panels[i].x + x, l.panels[i].y + y, panels[i].at(x, y));
  return out;
}

ImageF downscale(const ImageF& img, int f) {
  ImageF out(img.width / f, img.height / f);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      glm::vec3 s(0.0f);
      for (int j = 0; j < f; ++j)
        for (int i = 0; i < f; ++i) s += img.at(x * f + i, y * f + j);
      out.set(x, y, s / static_cast<float>(f * f));
    }
  return out;
}

ImageF stripGolden(int number) {
  const FigureDef* fig = findFigure(number);
  if (!fig) {
    ADD_FAILURE() << "no figure " << number;
    return {};
  }
  std::vector<ImageF> panels;
  for (size_t i = 0; i < fig->panels.size(); ++i)
    panels.push_back(renderCatalogPanel(number, i, 64, 4).total);
  return tilePanels(panels);
}

std::string fig2Golden(ImageF& out) {
  const std::string tool = availableSvgRasterizer();
  if (tool != "rsvg-convert")
    return tool.empty() ? "no rsvg-convert on PATH (Debian package librsvg2-bin): fig2.png cannot be made"
                        : "golden fig2 is made with rsvg-convert; found only " + tool;
  TempDir dir;
  const CosPowerPlot plot = makeCosPowerPlot();
  if (auto e = writeFileAtomic(dir.path / "fig2.svg", plot.svg); !e.empty()) return e;
  const RasterizeResult r =
      rasterizeSvg(dir.path / "fig2.svg", dir.path / "fig2.png", plot.width, plot.height);
  if (!r.error.empty()) return r.error;
  std::vector<uint8_t> bytes;
  std::string err;
  if (!readFile(dir.path / "fig2.png", bytes, err)) return err;
  ImageF img;
  if (auto e = decodePng(bytes, img); !e.empty()) return e;
  if (img.width != plot.width || img.height != plot.height) return "rasterised plot has the wrong size";
  out = downscale(img, 4);
  return {};
}

std::string fig3Golden() {
  std::vector<MaterialRow> rows;
  Diagnostics diag;
  if (!collectMaterialRows({}, sceneBaseDir(), rows, diag))
    for (const auto& d : diag.items()) ADD_FAILURE() << d.str();
  return materialTableMarkdown(rows, findFigure(3)->caption);
}

void expectMatchesGolden(const ImageF& actual, const std::string& name, const GoldenTolerance& tol) {
  const fs::path golden = fs::path(P3DS_FIGURES_GOLDEN_DIR) / (name + ".png");
  std::vector<uint8_t> bytes;
  std::string err;
  ASSERT_TRUE(readFile(golden, bytes, err)) << golden << ": " << err;
  ImageF expected;
  ASSERT_EQ(decodePng(bytes, expected), "") << golden;
  ASSERT_EQ(actual.width, expected.width) << name;
  ASSERT_EQ(actual.height, expected.height) << name;
  const PixelDiff d = comparePixels(actual, expected);
  ASSERT_TRUE(d.comparable) << name;
  EXPECT_LE(d.max, tol.max) << name << ": a pixel differs by " << d.max << " levels from " << golden;
  EXPECT_LE(d.p99, tol.p99) << name << ": 1 % of the pixels differ by more than " << d.p99 << " levels";
  EXPECT_LE(d.rmse, tol.rmse) << name << ": RMSE " << d.rmse << " levels";
  if (d.max > tol.max || d.p99 > tol.p99 || d.rmse > tol.rmse) {
    const fs::path got = fs::temp_directory_path() / (name + ".actual.png");
    if (writePng(got, actual).empty()) std::printf("actual image written to %s\n", got.string().c_str());
  }
}

}  // namespace p3ds::figures::test
