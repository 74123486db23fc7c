#include "support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>

#include "core/file.h"
#include "figures/catalog.h"
#include "figures/strip.h"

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

PanelImages renderCatalogPanel(int number, size_t index, int size, int spp, Scene* scene_out) {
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
  if (auto e = renderPanel(scene, 2, out); !e.empty()) ADD_FAILURE() << fig->panels[index].scene << ": " << e;
  if (scene_out) *scene_out = scene;
  return out;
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

double rmse8(const ImageF& a, const ImageF& b) {
  if (a.width != b.width || a.height != b.height || a.rgb.size() != b.rgb.size() || a.rgb.empty())
    return std::numeric_limits<double>::infinity();
  const auto ba = toBytes(a), bb = toBytes(b);
  double s = 0;
  for (size_t i = 0; i < ba.size(); ++i) {
    const double d = static_cast<double>(ba[i]) - static_cast<double>(bb[i]);
    s += d * d;
  }
  return std::sqrt(s / static_cast<double>(ba.size()));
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
      for (int x = 0; x < panels[i].width; ++x) out.set(l.panels[i].x + x, l.panels[i].y + y, panels[i].at(x, y));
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

void expectMatchesGolden(const ImageF& actual, const std::string& name, double tolerance) {
  const fs::path golden = fs::path(P3DS_FIGURES_GOLDEN_DIR) / (name + ".png");
  const char* update = std::getenv("P3DS_UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    const std::string err = writePng(golden, actual, {{"phong3ds:golden", name}}, {}, 9);
    ASSERT_EQ(err, "") << golden;
    std::printf("updated golden %s\n", golden.string().c_str());
    return;
  }
  std::vector<uint8_t> bytes;
  std::string err;
  ASSERT_TRUE(readFile(golden, bytes, err)) << golden << ": " << err
                                            << " (run with P3DS_UPDATE_GOLDEN=1 to create it)";
  ImageF expected;
  ASSERT_EQ(decodePng(bytes, expected), "") << golden;
  ASSERT_EQ(actual.width, expected.width) << name;
  ASSERT_EQ(actual.height, expected.height) << name;
  const double e = rmse8(actual, expected);
  EXPECT_LE(e, tolerance) << name << ": RMSE " << e << " (8-bit) against " << golden;
  if (e > tolerance) {
    const fs::path got = fs::temp_directory_path() / (name + ".actual.png");
    if (writePng(got, actual).empty()) std::printf("actual image written to %s\n", got.string().c_str());
  }
}

}  // namespace p3ds::figures::test
