// Strip layout arithmetic, the checker texture and the catalogue's consistency with the
// figures' choices (docs/MODEL.md §14).
#include <gtest/gtest.h>

#include <set>

#include "figures/catalog.h"
#include "figures/checker.h"
#include "figures/strip.h"

namespace p3ds::figures {
namespace {

TEST(StripLayout, PanelsInOneRowWithMargins) {
  StripStyle s;  // margin 12, title 34, caption 30
  const StripLayout l = layoutStrip({{256, 256}, {256, 256}, {100, 50}}, s);
  ASSERT_EQ(l.panels.size(), 3u);
  EXPECT_EQ(l.panels[0].x, 12);
  EXPECT_EQ(l.panels[1].x, 12 + 256 + 12);
  EXPECT_EQ(l.panels[2].x, 12 + 2 * (256 + 12));
  for (const auto& p : l.panels) EXPECT_EQ(p.y, 12 + 34);
  EXPECT_EQ(l.width, 12 + 256 + 12 + 256 + 12 + 100 + 12);
  EXPECT_EQ(l.height, 12 + 34 + 256 + 30 + 6);
  // Captions sit under the tallest panel, inside the caption band, left-aligned to their panel.
  for (const auto& p : l.panels) {
    EXPECT_GT(p.caption_y, 12 + 34 + 256);
    EXPECT_LT(p.caption_y, 12 + 34 + 256 + 30);
    EXPECT_GE(p.caption_x, p.x);
  }
  EXPECT_LT(l.title_y, 12 + 34);
}

TEST(StripLayout, StackedPanelsOneAboveAnotherWithWhiteGaps) {
  const ImageF a(3, 2, glm::vec3(0.25f)), b(5, 1, glm::vec3(2.0f));
  const ImageF s = stackPanels({a, b}, 4);
  ASSERT_EQ(s.width, 5);
  ASSERT_EQ(s.height, 2 + 4 + 1);
  EXPECT_EQ(s.at(0, 0), glm::vec3(0.25f));
  EXPECT_EQ(s.at(2, 1), glm::vec3(0.25f));
  EXPECT_EQ(s.at(3, 0), glm::vec3(1.0f));  // right of the narrower panel: white
  for (int y = 2; y < 6; ++y) EXPECT_EQ(s.at(0, y), glm::vec3(1.0f)) << y;  // the gap
  EXPECT_EQ(s.at(4, 6), glm::vec3(2.0f));                                   // values kept, not clamped
  EXPECT_TRUE(stackPanels({}, 4).empty());
  EXPECT_EQ(stackPanels({a, b}, -3).height, 3);  // a negative gap is none
}

TEST(StripLayout, ComposeRejectsMismatchedLabels) {
  ImageF out;
  EXPECT_NE(composeStrip({ImageF(4, 4)}, {}, "t", out), "");
}

TEST(Checker, AlternatesTiles) {
  const ImageF c = makeChecker();  // 256×128, 16×8 tiles of 16 px, top-left white
  ASSERT_EQ(c.width, 256);
  ASSERT_EQ(c.height, 128);
  EXPECT_EQ(c.at(0, 0), glm::vec3(1.0f));
  EXPECT_EQ(c.at(15, 15), glm::vec3(1.0f));
  EXPECT_EQ(c.at(16, 0), glm::vec3(0.0f));
  EXPECT_EQ(c.at(0, 16), glm::vec3(0.0f));
  EXPECT_EQ(c.at(16, 16), glm::vec3(1.0f));
  EXPECT_EQ(c.at(255, 127), glm::vec3(1.0f));  // tile (15, 7): even sum
  size_t white = 0;
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) white += c.at(x, y).x > 0.5f;
  EXPECT_EQ(white, 256u * 128u / 2u);
}

TEST(Catalog, FiguresOneToNineWithTheirPanels) {
  const auto& cat = figureCatalog();
  auto values = [](int n) {
    std::vector<double> v;
    for (const auto& p : findFigure(n)->panels) v.push_back(p.value);
    return v;
  };
  ASSERT_EQ(cat.size(), 9u);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(cat[i].number, i + 1);
  EXPECT_EQ(findFigure(10), nullptr);
  // Figure 8: figure 5's panels, then figure 6's, the same scene files and labels.
  ASSERT_EQ(findFigure(8)->panels.size(), 12u);
  EXPECT_EQ(findFigure(8)->kind, FigureKind::GltfBeside);
  for (size_t i = 0; i < 12; ++i) {
    const PanelDef& p = findFigure(8)->panels[i];
    const PanelDef& q = findFigure(i < 6 ? 5 : 6)->panels[i % 6];
    EXPECT_EQ(p.scene, q.scene) << i;
    EXPECT_EQ(p.label, q.label) << i;
    EXPECT_EQ(p.value, q.value) << i;
  }
  // Figure 9: the analytic reference, then each tessellation per vertex and per pixel (value:
  // its facet count rings × segments).
  const std::vector<double> facets = {0, 128, 128, 512, 512, 8192, 8192};
  EXPECT_EQ(values(9), facets);
  EXPECT_EQ(findFigure(9)->panels[1].scene, "fig9/uv008x016_vertex.json");
  EXPECT_EQ(findFigure(1)->panels.size(), 4u);
  EXPECT_EQ(findFigure(4)->panels.size(), 5u);
  const std::vector<double> levels = {0, 25, 50, 100, 200, 500}, gloss = {0, 10, 25, 50, 75, 100},
                            soften = {0, 0.1, 0.3, 0.6, 1.0};
  EXPECT_EQ(values(5), levels);
  EXPECT_EQ(values(6), gloss);
  EXPECT_EQ(values(7), soften);
  EXPECT_EQ(findFigure(5)->panels[4].label, "Specular Level 200 %");
  // Every panel's scene is compiled in, and every compiled-in scene belongs to a panel.
  std::set<std::string> used;
  for (const auto& f : cat)
    for (const auto& p : f.panels) {
      EXPECT_TRUE(embeddedScene(p.scene).has_value()) << p.scene;
      used.insert(p.scene);
    }
  for (const auto& e : embeddedScenePaths()) EXPECT_TRUE(used.count(e)) << e << " is not in the catalogue";
}

}  // namespace
}  // namespace p3ds::figures
