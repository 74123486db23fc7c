// The whole `figures` run, small (panels 48 px, 1 spp): every promised file exists, index.html
// links only to files that exist by relative paths, strip sizes are what index.html expects.
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "core/file.h"
#include "figures/catalog.h"
#include "figures/figures.h"
#include "figures/strip.h"
#include "support.h"

namespace p3ds::figures {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::vector<uint8_t> b;
  std::string err;
  EXPECT_TRUE(readFile(p, b, err)) << p << ": " << err;
  return {b.begin(), b.end()};
}

TEST(Pipeline, WritesEveryFigureAndAGalleryThatLinksOnlyExistingFiles) {
  test::TempDir dir;
  FiguresOptions opt;
  opt.out_dir = dir.path / "out";
  opt.panel_size = 48;
  opt.spp = 1;
  opt.threads = 2;
  opt.quiet = true;
  FiguresStats stats;
  Diagnostics diag;
  const int rc = runFigures(opt, stats, diag);
  for (const auto& d : diag.items()) std::printf("%s\n", d.str().c_str());
  ASSERT_EQ(rc, kExitOk);
  // Figure 8 renders its 12 panels' glTF side; their Phong side is figures 5's and 6's renders.
  EXPECT_EQ(stats.panels, 4 + 5 + 6 + 6 + 5 + 12 + 7);
  const fs::path& o = opt.out_dir;
  for (const char* f : {"index.html",
                        "fig1.png",
                        "fig2.svg",
                        "fig3.html",
                        "fig3.md",
                        "fig4.png",
                        "fig5.png",
                        "fig6.png",
                        "fig7.png",
                        "fig8_fig5.png",
                        "fig8_fig6.png",
                        "fig8/level_200_phong.png",
                        "fig8/level_200_gltf.png",
                        "fig8/gloss_100_delta.png",
                        "fig9.png",
                        "fig9_error.png",
                        "fig9/uv008x016_vertex_error.png",
                        "fig1/all.exr",
                        "fig1/ambient.png",
                        "fig5/level_200.png",
                        "scenes/fig4/checker.png",
                        "scenes/fig7/soften_060.json"})
    EXPECT_TRUE(fs::is_regular_file(o / f)) << f;
  if (!stats.rasterizer.empty()) {
    EXPECT_TRUE(fs::is_regular_file(o / "fig2.png"));
  }
  // Scene copies are the files rendered.
  for (const auto& fig : figureCatalog())
    for (const auto& p : fig.panels)
      EXPECT_EQ(slurp(o / "scenes" / p.scene), std::string(*embeddedScene(p.scene)));

  const std::string html = slurp(o / "index.html");
  // Every src="…" and href="…" whose value has no '#' (a scan, not std::regex: GCC 12 warns
  // falsely, -Wmaybe-uninitialized, inside <regex>).
  std::set<std::string> links;
  for (const std::string attr : {"src=\"", "href=\""})
    for (size_t p = html.find(attr); p != std::string::npos; p = html.find(attr, p + 1)) {
      const size_t b = p + attr.size(), e = html.find_first_of("\"#", b);
      if (e == std::string::npos) break;
      if (html[e] == '"' && e > b) links.insert(html.substr(b, e - b));
    }
  EXPECT_GE(links.size(), 20u);
  for (const auto& l : links) {
    EXPECT_NE(l.front(), '/') << l;
    EXPECT_EQ(l.find(':'), std::string::npos) << l;
    EXPECT_EQ(l.find(".."), std::string::npos) << l;
    EXPECT_TRUE(fs::is_regular_file(o / l)) << l;
  }
  // Strip sizes: index.html's expectation equals the PNG, and the layout of 48-px panels.
  ImageF strip;
  ASSERT_EQ(decodePng(
                [&] {
                  const std::string s = slurp(o / "fig5.png");
                  return std::vector<uint8_t>(s.begin(), s.end());
                }(),
                strip),
            "");
  const StripLayout l = layoutStrip(std::vector<std::pair<int, int>>(6, {48, 48}));
  EXPECT_EQ(strip.width, l.width);
  EXPECT_EQ(strip.height, l.height);
  EXPECT_NE(html.find("<img src=\"fig5.png\" alt=\"Figure 5: Specular Level\" width=\"" +
                      std::to_string(l.width) + "\" height=\"" + std::to_string(l.height) + "\""),
            std::string::npos);
  // Figure 8's strips: columns of three 48-px panels 4 px apart; a table row per panel.
  for (const char* f : {"fig8_fig5.png", "fig8_fig6.png"}) {
    ImageF s8;
    const std::string bytes = slurp(o / f);
    ASSERT_EQ(decodePng(std::vector<uint8_t>(bytes.begin(), bytes.end()), s8), "") << f;
    const StripLayout l8 = layoutStrip(std::vector<std::pair<int, int>>(6, {48, 3 * 48 + 2 * 4}));
    EXPECT_EQ(s8.width, l8.width) << f;
    EXPECT_EQ(s8.height, l8.height) << f;
  }
  {
    const size_t b = html.find("<section id=\"fig8\">"), e = html.find("</section>", b);
    ASSERT_NE(e, std::string::npos);
    const std::string sec = html.substr(b, e - b);
    size_t rows = 0;
    for (size_t p = sec.find("<tr><td>"); p != std::string::npos; p = sec.find("<tr><td>", p + 1)) ++rows;
    EXPECT_EQ(rows, 12u);
  }
  // Captions were drawn: the caption band under the first panel is not blank white.
  int dark = 0;
  for (int y = l.panels[0].y + 48; y < strip.height; ++y)
    for (int x = l.panels[0].x; x < l.panels[0].x + 48; ++x) dark += strip.at(x, y).x < 0.5f;
  EXPECT_GT(dark, 20) << "no caption text under the first panel";
  // Every figure has its section and caption in order.
  size_t pos = 0;
  for (const auto& fig : figureCatalog()) {
    const size_t at = html.find("<section id=\"" + fig.id + "\">");
    ASSERT_NE(at, std::string::npos) << fig.id;
    EXPECT_GT(at, pos) << fig.id << " out of order";
    pos = at;
  }
}

TEST(Pipeline, OutputThatIsAFileFailsWithExit4) {
  test::TempDir dir;
  std::ofstream(dir.path / "file") << "x";
  FiguresOptions opt;
  opt.out_dir = dir.path / "file";
  opt.only = {2};
  FiguresStats stats;
  Diagnostics diag;
  EXPECT_EQ(runFigures(opt, stats, diag), kExitWriteFailed);
  EXPECT_TRUE(diag.hasErrors());
}

TEST(Pipeline, BadSceneFolderFailsWithExit2AndNamesTheFile) {
  test::TempDir dir;
  fs::copy(P3DS_FIGURES_SAMPLES_DIR, dir.path / "scenes", fs::copy_options::recursive);
  std::ofstream(dir.path / "scenes" / "fig1" / "ambient.json") << "{\"camera\": {\"fov_deg\": \"wide\"}}";
  FiguresOptions opt;
  opt.out_dir = dir.path / "out";
  opt.scenes_dir = dir.path / "scenes";
  opt.only = {1};
  FiguresStats stats;
  Diagnostics diag;
  EXPECT_EQ(runFigures(opt, stats, diag), kExitBadInput);
  ASSERT_TRUE(diag.hasErrors());
  bool named = false;
  for (const auto& d : diag.items()) named |= d.str().find("ambient.json") != std::string::npos;
  EXPECT_TRUE(named);
  EXPECT_FALSE(fs::exists(opt.out_dir / "fig1.png"));
}

}  // namespace
}  // namespace p3ds::figures
