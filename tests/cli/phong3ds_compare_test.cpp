// phong3ds compare FILE.3ds -o DIR as a user runs it, on a .3ds the test writes: every file is
// there, the page's numbers are the CIEDE2000 statistics recomputed here from the two PNGs it
// wrote, the ΔE image follows the stated scale, a pure-diffuse grey differs between the laws,
// bad input or an unwritable DIR fail with one line and leave no folder behind, and a DIR that
// is not empty is kept unless --force.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "cli_files.h"
#include "core/file.h"
#include "gltf/fixtures.h"
#include "image/color_difference.h"
#include "image/image.h"
#include "support/test_dir.h"

namespace p3ds {
namespace {

namespace fs = std::filesystem;

struct Tmp : test::TestDir {
  Tmp() : TestDir("p3ds_cli_compare_") {}
};

constexpr int kSize = 96;

uint8_t byteOf(float v) { return static_cast<uint8_t>(std::lround(v * 255.0f)); }

// A grey pure-diffuse material (3ds Max's defaults: no specular level), a shiny red Blinn, a
// name that is no file name, and a material with a texture map.
raw::File compareFixture() {
  raw::File f = fixtures::baseFile();
  raw::Material plain;
  plain.name = "plain";
  f.materials.push_back(plain);
  raw::Material red = fixtures::colorMaterial("shiny red", {200, 40, 30});
  red.shininess = raw::Percent{raw::Percent::Kind::Int, 60, 0};
  red.shin2pct = raw::Percent{raw::Percent::Kind::Int, 90, 0};
  red.shading = 3;
  f.materials.push_back(red);
  f.materials.push_back(fixtures::colorMaterial("../a/b\xE9", {40, 90, 200}));  // Latin-1 é
  raw::Material mapped = fixtures::colorMaterial("mapped", {120, 160, 60});
  raw::MapBlock tex;
  tex.chunk_id = 0xA200;
  tex.amount = raw::Percent{raw::Percent::Kind::Int, 100, 0};
  tex.file = "NOTHERE.PNG";
  mapped.maps[static_cast<size_t>(raw::MapSlot::Texture1)] = tex;
  f.materials.push_back(mapped);
  return f;
}

struct PageRow {
  std::string file;
  double mean = 0, p95 = 0, max = 0;
  bool maps_off = false;
};

// The table's rows: <tr data-file="F"><td class="name">N</td><td class="num mean">M</td>
// <td class="num p95">P</td><td class="num max">X</td>. (A plain scan, not std::regex: GCC 12
// warns falsely, -Wmaybe-uninitialized, inside <regex> in the sanitizer build.)
std::vector<PageRow> pageRows(const std::string& html) {
  std::vector<PageRow> rows;
  // The text between `open` and the next `close` from `at`, moving `at` past it; false if absent.
  auto between = [&](size_t& at, const std::string& open, const std::string& close, std::string& out) {
    const size_t a = html.find(open, at);
    if (a == std::string::npos) return false;
    const size_t b = html.find(close, a + open.size());
    if (b == std::string::npos) return false;
    out = html.substr(a + open.size(), b - a - open.size());
    at = b + close.size();
    return true;
  };
  size_t at = 0;
  std::string file, name, mean, p95, max;
  while (between(at, "<tr data-file=\"", "\">", file) && between(at, "<td class=\"name\">", "</td>", name) &&
         between(at, "<td class=\"num mean\">", "</td>", mean) &&
         between(at, "<td class=\"num p95\">", "</td>", p95) &&
         between(at, "<td class=\"num max\">", "</td>", max)) {
    PageRow r;
    r.file = file;
    r.maps_off = name.find("maps off") != std::string::npos;
    r.mean = std::stod(mean);
    r.p95 = std::stod(p95);
    r.max = std::stod(max);
    rows.push_back(r);
  }
  return rows;
}

TEST(CliPhong3dsCompare, TableIsTheDeltaEOfTheWrittenImages) {
  Tmp t;
  const fs::path in = t.dir / "four.3ds", dir = t.dir / "out";
  fixtures::writeBytes(in, w3ds::write3ds(compareFixture()));
  ASSERT_EQ(test::runPhong3ds("compare '" + in.string() + "' -o '" + dir.string() + "' --size " +
                                  std::to_string(kSize) + " --spp 4 --threads 2",
                              t.dir / "stdout", t.dir / "stderr"),
            0)
      << test::fileText(t.dir / "stderr");
  const std::string html = test::fileText(dir / "index.html");
  EXPECT_NE(html.find("<td class=\"name\">../a/b\xC3\xA9<br>"), std::string::npos);  // UTF-8 é
  const std::vector<PageRow> rows = pageRows(html);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].file, "plain");
  EXPECT_EQ(rows[1].file, "shiny_red");
  EXPECT_EQ(rows[2].file, "___a_b_");
  EXPECT_EQ(rows[3].file, "mapped");
  EXPECT_FALSE(rows[0].maps_off);
  EXPECT_TRUE(rows[3].maps_off);
  // Nothing but the three images per material and the page.
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    (void)e;
    ++n;
  }
  EXPECT_EQ(n, 4u * 3u + 1u);

  // The statistics' pixels, by the stated rule: wholly inside the circle of radius 0.45·size
  // about the image centre.
  const double c = 0.5 * kSize, r = 0.45 * kSize;
  auto onSphere = [&](int x, int y) {
    const double dx = std::max(std::abs(x - c), std::abs(x + 1 - c));
    const double dy = std::max(std::abs(y - c), std::abs(y + 1 - c));
    return dx * dx + dy * dy <= r * r;
  };
  const std::string out = test::fileText(t.dir / "stdout");
  for (const PageRow& row : rows) {
    SCOPED_TRACE(row.file);
    const ImageF a = test::pngFile(dir / (row.file + ".phong.png")),
                 b = test::pngFile(dir / (row.file + ".gltf.png"));
    const ImageF heat = test::pngFile(dir / (row.file + ".delta.png"));
    ASSERT_EQ(a.width, kSize);
    ASSERT_EQ(b.width, kSize);
    ASSERT_EQ(heat.width, kSize);
    std::vector<double> v;
    double sum = 0.0, mx = 0.0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const glm::vec3 p = a.at(x, y), q = b.at(x, y);
        const double d = deltaE2000(labFromSrgb8(byteOf(p.x), byteOf(p.y), byteOf(p.z)),
                                    labFromSrgb8(byteOf(q.x), byteOf(q.y), byteOf(q.z)));
        // The heat map: byte = round(255 · min(ΔE, 20) / 20), grey.
        const int expect = static_cast<int>(std::lround(255.0 * std::min(d, 20.0) / 20.0));
        const glm::vec3 h = heat.at(x, y);
        EXPECT_NEAR(byteOf(h.x), expect, 1) << x << "," << y;  // float rounding at a half
        EXPECT_EQ(byteOf(h.x), byteOf(h.z));
        if (!onSphere(x, y)) continue;
        v.push_back(d);
        sum += d;
        mx = std::max(mx, d);
      }
    ASSERT_FALSE(v.empty());
    std::sort(v.begin(), v.end());
    const double mean = sum / static_cast<double>(v.size());
    const double p95 = v[static_cast<size_t>(std::ceil(0.95 * static_cast<double>(v.size()))) - 1];
    EXPECT_NEAR(row.mean, mean, 0.0005 + 1e-9);
    EXPECT_NEAR(row.p95, p95, 0.0005 + 1e-9);
    EXPECT_NEAR(row.max, mx, 0.0005 + 1e-9);
    // The table on stdout carries the same numbers.
    char line[64];
    std::snprintf(line, sizeof line, "%8.3f %8.3f %8.3f", row.mean, row.p95, row.max);
    EXPECT_NE(out.find(line), std::string::npos) << out;
  }
  // A pure-diffuse grey is not the same under both laws: 3ds Max shades the display value,
  // a viewer the linear one and then encodes it.
  EXPECT_GT(rows[0].mean, 1.0);
  EXPECT_GT(rows[0].max, rows[0].mean);
}

TEST(CliPhong3dsCompare, BadInputFailsWithOneLineAndNoFolder) {
  Tmp t;
  const fs::path bad = t.dir / "bad.3ds", dir = t.dir / "out";
  fixtures::writeBytes(bad, std::vector<uint8_t>(64, 0x5A));
  EXPECT_EQ(
      test::runPhong3ds("compare '" + bad.string() + "' -o '" + dir.string() + "'", t.dir / "o", t.dir / "e"),
      2);
  std::string err = test::fileText(t.dir / "e");
  EXPECT_NE(err.find(bad.string()), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(dir));

  const fs::path missing = t.dir / "missing.3ds";
  EXPECT_EQ(test::runPhong3ds("compare '" + missing.string() + "' -o '" + dir.string() + "'", t.dir / "o",
                              t.dir / "e"),
            2);
  err = test::fileText(t.dir / "e");
  EXPECT_NE(err.find(missing.string()), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir));

  // A file without materials.
  const fs::path empty = t.dir / "empty.3ds";
  fixtures::writeBytes(empty, w3ds::write3ds(fixtures::baseFile()));
  EXPECT_EQ(test::runPhong3ds("compare '" + empty.string() + "' -o '" + dir.string() + "'", t.dir / "o",
                              t.dir / "e"),
            2);
  EXPECT_NE(test::fileText(t.dir / "e").find("no materials"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir));

  // Usage errors.
  EXPECT_EQ(test::runPhong3ds("compare '" + empty.string() + "'", t.dir / "o", t.dir / "e"), 1);
  EXPECT_EQ(test::runPhong3ds("compare -o '" + dir.string() + "'", t.dir / "o", t.dir / "e"), 1);
  EXPECT_EQ(test::runPhong3ds("compare '" + empty.string() + "' -o x --size 2", t.dir / "o", t.dir / "e"), 1);

  // DIR is a file: exit 4, the file untouched.
  const fs::path good = t.dir / "good.3ds", file = t.dir / "file";
  fixtures::writeBytes(good, w3ds::write3ds(compareFixture()));
  fixtures::writeBytes(file, {1, 2, 3});
  EXPECT_EQ(test::runPhong3ds("compare '" + good.string() + "' -o '" + file.string() + "' --size 16 --spp 1",
                              t.dir / "o", t.dir / "e"),
            4);
  EXPECT_EQ(fs::file_size(file), 3u);

  // A DIR holding anything is kept unless --force; with it, the files of the same names are
  // replaced and the others left.
  const fs::path full = t.dir / "full";
  fs::create_directories(full);
  fixtures::writeBytes(full / "mine.txt", {7});
  EXPECT_EQ(test::runPhong3ds("compare '" + good.string() + "' -o '" + full.string() + "' --size 16 --spp 1",
                              t.dir / "o", t.dir / "e"),
            4);
  EXPECT_NE(test::fileText(t.dir / "e").find("--force"), std::string::npos);
  EXPECT_FALSE(fs::exists(full / "index.html"));
  EXPECT_EQ(test::runPhong3ds(
                "compare '" + good.string() + "' -o '" + full.string() + "' --size 16 --spp 1 --force",
                t.dir / "o", t.dir / "e"),
            0);
  EXPECT_TRUE(fs::exists(full / "index.html"));
  EXPECT_TRUE(fs::exists(full / "plain.delta.png"));
  EXPECT_EQ(fs::file_size(full / "mine.txt"), 1u);

  // A write that fails half-way (plain.gltf.png is a folder here): exit 4, and the files this
  // run had written are gone again — no partial set, no page.
  const fs::path half = t.dir / "half";
  fs::create_directories(half / "plain.gltf.png");
  fixtures::writeBytes(half / "plain.gltf.png" / "x", {1});
  EXPECT_EQ(test::runPhong3ds(
                "compare '" + good.string() + "' -o '" + half.string() + "' --size 16 --spp 1 --force",
                t.dir / "o", t.dir / "e"),
            4);
  const std::string e = test::fileText(t.dir / "e");
  EXPECT_NE(e.find("plain.gltf.png"), std::string::npos) << e;
  EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 1) << e;
  EXPECT_FALSE(fs::exists(half / "plain.phong.png"));
  EXPECT_FALSE(fs::exists(half / "index.html"));
  EXPECT_TRUE(fs::exists(half / "plain.gltf.png" / "x"));
}

// --pbr fitted|formulas: the Phong side is the same, the glTF side shades the factors of that
// mode (the page says which), and on this fixture the fitted factors are nearer 3ds Max's look.
TEST(CliPhong3dsCompare, PbrSwitchShadesTheFactorsOfEitherMode) {
  Tmp t;
  const fs::path in = t.dir / "four.3ds";
  fixtures::writeBytes(in, w3ds::write3ds(compareFixture()));
  const std::string common = "compare '" + in.string() + "' --size 48 --spp 1 --threads 2 -o '";
  ASSERT_EQ(test::runPhong3ds(common + (t.dir / "fit").string() + "'", t.dir / "o1", t.dir / "e1"), 0)
      << test::fileText(t.dir / "e1");
  ASSERT_EQ(
      test::runPhong3ds(common + (t.dir / "fml").string() + "' --pbr formulas", t.dir / "o2", t.dir / "e2"),
      0)
      << test::fileText(t.dir / "e2");
  EXPECT_EQ(test::runPhong3ds(common + (t.dir / "bad").string() + "' --pbr fit", t.dir / "o3", t.dir / "e3"),
            1);
  EXPECT_EQ(test::fileText(t.dir / "e3"),
            "phong3ds compare: --pbr needs 'fitted' or 'formulas' (see 'phong3ds compare --help')\n");
  EXPECT_NE(test::fileText(t.dir / "fit" / "index.html").find("--pbr fitted"), std::string::npos);
  EXPECT_NE(test::fileText(t.dir / "fml" / "index.html").find("--pbr formulas"), std::string::npos);
  const std::vector<PageRow> fit = pageRows(test::fileText(t.dir / "fit" / "index.html")),
                             fml = pageRows(test::fileText(t.dir / "fml" / "index.html"));
  ASSERT_EQ(fit.size(), fml.size());
  double sum_fit = 0.0, sum_fml = 0.0;
  for (size_t i = 0; i < fit.size(); ++i) {
    // Pixels (the PNGs' metadata carry the render time).
    EXPECT_TRUE(test::pngFile(t.dir / "fit" / (fit[i].file + ".phong.png")).rgb ==
                test::pngFile(t.dir / "fml" / (fml[i].file + ".phong.png")).rgb);
    EXPECT_FALSE(test::pngFile(t.dir / "fit" / (fit[i].file + ".gltf.png")).rgb ==
                 test::pngFile(t.dir / "fml" / (fml[i].file + ".gltf.png")).rgb);
    sum_fit += fit[i].mean;
    sum_fml += fml[i].mean;
  }
  EXPECT_LT(sum_fit, sum_fml);
}

TEST(CliPhong3dsCompare, HelpListsOutputsAndExitCodes) {
  Tmp t;
  EXPECT_EQ(test::runPhong3ds("compare --help", t.dir / "o", t.dir / "e"), 0);
  const std::string help = test::fileText(t.dir / "o");
  for (const char* s : {".phong.png", ".gltf.png", ".delta.png", "index.html", "exit codes"})
    EXPECT_NE(help.find(s), std::string::npos) << s;
}

}  // namespace
}  // namespace p3ds
