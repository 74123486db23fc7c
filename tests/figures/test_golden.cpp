// One golden comparison per figure (golden/README.md). Metric: RMSE over the 8-bit channel
// values of the whole image (as the PNG writer stores them), tolerance stated per figure.
#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "core/file.h"
#include "figures/catalog.h"
#include "figures/figures.h"
#include "figures/plot.h"
#include "figures/rasterize.h"
#include "support.h"

namespace p3ds::figures {
namespace {

// Panels at 64 px (longer side), 4 samples per pixel, tiled without captions. The tracer is
// deterministic (fixed seed, same image for any thread count), so the tolerance only absorbs
// floating-point differences between compilers/CPUs: RMSE ≤ 1.0 of 255.
constexpr double kPanelTolerance = 1.0;

void checkStripGolden(int number) {
  const FigureDef* fig = findFigure(number);
  ASSERT_NE(fig, nullptr);
  std::vector<ImageF> panels;
  for (size_t i = 0; i < fig->panels.size(); ++i) {
    PanelImages p = test::renderCatalogPanel(number, i, 64, 4);
    panels.push_back(std::move(p.total));
  }
  test::expectMatchesGolden(test::tilePanels(panels), fig->id, kPanelTolerance);
}

TEST(Golden, Fig1) { checkStripGolden(1); }
TEST(Golden, Fig4) { checkStripGolden(4); }
TEST(Golden, Fig5) { checkStripGolden(5); }
TEST(Golden, Fig6) { checkStripGolden(6); }
TEST(Golden, Fig7) { checkStripGolden(7); }

// Figure 2: the plot as rasterised by the SVG renderer, downscaled 4× (190×120). Text
// anti-aliasing differs between renderer versions, hence RMSE ≤ 6.
TEST(Golden, Fig2) {
  const std::string tool = availableSvgRasterizer();
  if (tool.empty()) GTEST_SKIP() << "no rsvg-convert or chromium on PATH: fig2.png cannot be made";
  if (tool != "rsvg-convert") GTEST_SKIP() << "golden fig2 was made with rsvg-convert; found only " << tool;
  test::TempDir dir;
  const CosPowerPlot plot = makeCosPowerPlot();
  ASSERT_EQ(writeFileAtomic(dir.path / "fig2.svg", plot.svg), "");
  const RasterizeResult r = rasterizeSvg(dir.path / "fig2.svg", dir.path / "fig2.png", plot.width, plot.height);
  ASSERT_EQ(r.error, "");
  std::vector<uint8_t> bytes;
  std::string err;
  ASSERT_TRUE(readFile(dir.path / "fig2.png", bytes, err)) << err;
  ImageF img;
  ASSERT_EQ(decodePng(bytes, img), "");
  ASSERT_EQ(img.width, plot.width);
  ASSERT_EQ(img.height, plot.height);
  test::expectMatchesGolden(test::downscale(img, 4), "fig2", 6.0);
}

// Figure 3: the Markdown table; metric: the text is identical.
TEST(Golden, Fig3) {
  std::vector<MaterialRow> rows;
  Diagnostics diag;
  ASSERT_TRUE(collectMaterialRows({}, test::sceneBaseDir(), rows, diag));
  const std::string md = materialTableMarkdown(rows, findFigure(3)->caption);
  const auto golden = std::filesystem::path(P3DS_FIGURES_GOLDEN_DIR) / "fig3.md";
  const char* update = std::getenv("P3DS_UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    ASSERT_EQ(writeFileAtomic(golden, md), "");
    std::printf("updated golden %s\n", golden.string().c_str());
    return;
  }
  std::vector<uint8_t> bytes;
  std::string err;
  ASSERT_TRUE(readFile(golden, bytes, err)) << err << " (run with P3DS_UPDATE_GOLDEN=1 to create it)";
  EXPECT_EQ(md, std::string(bytes.begin(), bytes.end()));
}

}  // namespace
}  // namespace p3ds::figures
