// One golden comparison per figure (golden/README.md), pixel by pixel: the largest difference,
// the 99th percentile and the RMSE, in 8-bit levels as the PNG writer stores them. The test only
// reads the goldens; scripts/update_goldens.sh writes them, as a reviewed commit.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/file.h"
#include "support.h"

namespace p3ds::figures {
namespace {

// The tracer is deterministic (fixed seed, the same image for any thread count, no FMA
// contraction, the same result from every SIMD clone), so a panel may differ from its golden
// only by a rounding step at a value that falls on a level boundary: 1 level, at a few pixels.
constexpr test::GoldenTolerance kPanelTolerance{1, 0, 0.1};

// Figure 2's text is anti-aliased by librsvg, whose versions place glyph edges differently:
// the curves and the frame must match (99 % of the pixels within 8 levels), the text may not
// be pixel-exact (a glyph edge moved by a subpixel changes a pixel by up to the full range).
constexpr test::GoldenTolerance kPlotTolerance{255, 8, 6.0};

TEST(Golden, Fig1) { test::expectMatchesGolden(test::stripGolden(1), "fig1", kPanelTolerance); }
TEST(Golden, Fig4) { test::expectMatchesGolden(test::stripGolden(4), "fig4", kPanelTolerance); }
TEST(Golden, Fig5) { test::expectMatchesGolden(test::stripGolden(5), "fig5", kPanelTolerance); }
TEST(Golden, Fig6) { test::expectMatchesGolden(test::stripGolden(6), "fig6", kPanelTolerance); }
TEST(Golden, Fig7) { test::expectMatchesGolden(test::stripGolden(7), "fig7", kPanelTolerance); }

TEST(Golden, Fig2) {
  ImageF img;
  const std::string err = test::fig2Golden(img);
  if (!err.empty()) GTEST_SKIP() << err;
  test::expectMatchesGolden(img, "fig2", kPlotTolerance);
}

// Figure 3: the Markdown table; the text is identical.
TEST(Golden, Fig3) {
  const auto golden = std::filesystem::path(P3DS_FIGURES_GOLDEN_DIR) / "fig3.md";
  std::vector<uint8_t> bytes;
  std::string err;
  ASSERT_TRUE(readFile(golden, bytes, err)) << golden << ": " << err;
  EXPECT_EQ(test::fig3Golden(), std::string(bytes.begin(), bytes.end()));
}

// The comparison itself, on images built by hand.
ImageF flat(int w, int h, float v) { return ImageF(w, h, glm::vec3(v)); }

TEST(GoldenCompare, IdenticalImagesDifferByNothing) {
  const test::PixelDiff d = test::comparePixels(flat(10, 10, 0.5f), flat(10, 10, 0.5f));
  EXPECT_TRUE(d.comparable);
  EXPECT_EQ(d.max, 0);
  EXPECT_EQ(d.p99, 0);
  EXPECT_EQ(d.rmse, 0.0);
}

TEST(GoldenCompare, OnePixelFarOffFailsTheMaximumNotTheRmse) {
  // 100 × 100 pixels, one of them 40 levels off in one channel: RMSE = sqrt(40² / 30000) = 0.23.
  const ImageF a = flat(100, 100, 100.0f / 255.0f);
  ImageF b = a;
  b.set(7, 3, glm::vec3(100.0f / 255.0f, 140.0f / 255.0f, 100.0f / 255.0f));
  const test::PixelDiff d = test::comparePixels(a, b);
  EXPECT_EQ(d.max, 40);
  EXPECT_EQ(d.p99, 0);
  EXPECT_NEAR(d.rmse, std::sqrt(1600.0 / 30000.0), 1e-12);
}

TEST(GoldenCompare, TwoPercentOfThePixelsOffSetThePercentile) {
  // 200 of 10 000 pixels 3 levels off: the 99th percentile sees them, the RMSE (0.42) barely.
  const ImageF a = flat(100, 100, 0.2f);
  ImageF b = a;
  for (int i = 0; i < 200; ++i) b.set(i % 100, i / 100, glm::vec3(toByte(0.2f) + 3) / 255.0f);
  const test::PixelDiff d = test::comparePixels(a, b);
  EXPECT_EQ(d.max, 3);
  EXPECT_EQ(d.p99, 3);
  EXPECT_NEAR(d.rmse, std::sqrt(200.0 * 3 * 9 / 30000.0), 1e-12);
  // 100 pixels (exactly 1 %) off: the percentile is still 0.
  ImageF c = a;
  for (int i = 0; i < 100; ++i) c.set(i, 0, glm::vec3(toByte(0.2f) + 3) / 255.0f);
  EXPECT_EQ(test::comparePixels(a, c).p99, 0);
}

TEST(GoldenCompare, DifferentSizesAreNotComparable) {
  EXPECT_FALSE(test::comparePixels(flat(10, 10, 0.5f), flat(10, 11, 0.5f)).comparable);
  EXPECT_FALSE(test::comparePixels(ImageF(), ImageF()).comparable);
}

}  // namespace
}  // namespace p3ds::figures
