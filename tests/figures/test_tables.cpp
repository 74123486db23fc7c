// Figure 3's table, and the scene files' materials against docs/MODEL.md §14 (read back through the real
// scene reader, i.e. what the tracer renders).
#include <gtest/gtest.h>

#include "figures/catalog.h"
#include "figures/figures.h"
#include "figures/tables.h"
#include "support.h"

namespace p3ds::figures {
namespace {

TEST(Fig3Table, CellsInThePanelsUnits) {
  Material m;
  m.name = "m";
  m.diffuse = {0.1f, 0.55f, 0.1f};
  m.ambient = m.diffuse;
  m.specular = glm::vec3(0.9f);
  m.specular_level = 2.0f;
  m.glossiness = 0.5f;
  m.soften = 0.3f;
  const auto h = tableHeader();
  const auto c = tableCells({m, {"fig5: x"}});
  ASSERT_EQ(h.size(), c.size());
  auto cell = [&](const std::string& name) {
    for (size_t i = 0; i < h.size(); ++i)
      if (h[i] == name) return c[i];
    return std::string("<missing column>");
  };
  EXPECT_EQ(cell("Diffuse"), "(0.10, 0.55, 0.10) = 26/140/26");  // 25.5 → 26, 140.25 → 140
  EXPECT_EQ(cell("Specular"), "(0.90, 0.90, 0.90) = 230/230/230");
  EXPECT_EQ(cell("Specular Level"), "200 %");
  EXPECT_EQ(cell("Glossiness"), "50");
  EXPECT_EQ(cell("Exponent n"), "32");  // 2^(10·0.5)
  EXPECT_EQ(cell("Soften"), "0.30");
  EXPECT_EQ(cell("Diffuse map"), "none");
  EXPECT_EQ(cell("Used in"), "fig5: x");
}

TEST(Fig3Table, MergesIdenticalMaterialsAndEscapes) {
  Material a;
  a.name = "green";
  Material b = a;
  b.specular_level = 1.0f;
  b.name = "a|b<c>";
  const auto rows = mergeRows({{a, {"p1"}}, {a, {"p2"}}, {b, {"p3"}}});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].used_in, (std::vector<std::string>{"p1", "p2"}));
  const std::string md = materialTableMarkdown(rows, "cap");
  EXPECT_NE(md.find("a\\|b<c>"), std::string::npos);
  const std::string html = materialTableHtml(rows, "cap");
  EXPECT_NE(html.find("a|b&lt;c&gt;"), std::string::npos);
  EXPECT_EQ(html.find("<c>"), std::string::npos);
}

// The scene files carry the choices of docs/MODEL.md §14.
TEST(SceneFiles, MaterialsFollowSpec5) {
  struct Expect {
    int fig;
    size_t panel;
    float level, gloss, soften;
  };
  const Expect cases[] = {{5, 0, 0.0f, 0.3f, 0.1f}, {5, 3, 1.0f, 0.3f, 0.1f},  {5, 5, 5.0f, 0.3f, 0.1f},
                          {6, 0, 1.0f, 0.0f, 0.1f}, {6, 2, 1.0f, 0.25f, 0.1f}, {6, 5, 1.0f, 1.0f, 0.1f},
                          {7, 0, 2.0f, 0.1f, 0.0f}, {7, 3, 2.0f, 0.1f, 0.6f},  {7, 4, 2.0f, 0.1f, 1.0f},
                          {4, 1, 0.0f, 0.3f, 0.1f}, {1, 3, 1.0f, 0.3f, 0.1f}};
  for (const auto& e : cases) {
    const PanelDef& p = findFigure(e.fig)->panels[e.panel];
    Scene s;
    Diagnostics d;
    ASSERT_TRUE(loadPanelScene(p, {}, test::sceneBaseDir(), s, d)) << p.scene;
    ASSERT_EQ(s.materials.size(), 1u) << p.scene;
    const Material& m = s.materials[0];
    EXPECT_FLOAT_EQ(m.specular_level, e.level) << p.scene;
    EXPECT_FLOAT_EQ(m.glossiness, e.gloss) << p.scene;
    EXPECT_FLOAT_EQ(m.soften, e.soften) << p.scene;
    EXPECT_EQ(m.specular, glm::vec3(0.9f)) << p.scene;
    EXPECT_EQ(m.ambient, m.diffuse) << p.scene << ": ambient locked to diffuse";
    EXPECT_EQ(s.ambient, glm::vec3(0.15f)) << p.scene;
  }
  // Figure 4: level 0, the three greens, the checker at 100 % and 50 %.
  const glm::vec3 greens[] = {{0.05f, 0.28f, 0.05f}, {0.10f, 0.55f, 0.10f}, {0.20f, 0.85f, 0.20f}};
  for (size_t i = 0; i < 5; ++i) {
    Scene s;
    Diagnostics d;
    ASSERT_TRUE(loadPanelScene(findFigure(4)->panels[i], {}, test::sceneBaseDir(), s, d));
    EXPECT_EQ(s.materials[0].specular_level, 0.0f);
    EXPECT_EQ(s.materials[0].diffuse, greens[i < 3 ? i : 1]);
    const auto& map = s.materials[0].map(MapChannel::Diffuse);
    if (i < 3) {
      EXPECT_FALSE(map.has_value());
    } else {
      ASSERT_TRUE(map.has_value());
      EXPECT_EQ(map->file, "checker.png");
      EXPECT_FLOAT_EQ(map->amount, i == 3 ? 1.0f : 0.5f);
    }
  }
  // Figure 1: one panel per term, then all three.
  const bool terms[4][3] = {
      {true, false, false}, {false, true, false}, {false, false, true}, {true, true, true}};
  for (size_t i = 0; i < 4; ++i) {
    Scene s;
    Diagnostics d;
    ASSERT_TRUE(loadPanelScene(findFigure(1)->panels[i], {}, test::sceneBaseDir(), s, d));
    EXPECT_EQ(s.term_ambient, terms[i][0]) << i;
    EXPECT_EQ(s.term_diffuse, terms[i][1]) << i;
    EXPECT_EQ(s.term_specular, terms[i][2]) << i;
    EXPECT_EQ(s.objects.size(), 2u) << "sphere and box";
  }
}

// The compiled-in copies are the files in samples/figures (the build is not stale).
TEST(SceneFiles, EmbeddedCopiesMatchSamples) {
  for (const auto& f : figureCatalog())
    for (const auto& p : f.panels) {
      std::string from_disk, embedded;
      Diagnostics d;
      ASSERT_TRUE(panelSceneText(p, P3DS_FIGURES_SAMPLES_DIR, from_disk, d)) << p.scene;
      ASSERT_TRUE(panelSceneText(p, {}, embedded, d)) << p.scene;
      EXPECT_EQ(from_disk, embedded) << p.scene << ": re-run cmake to embed the current file";
    }
}

}  // namespace
}  // namespace p3ds::figures
