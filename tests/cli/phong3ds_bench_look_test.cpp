// phong3ds bench look --renders DIR as bench_look.sh runs it, on a corpus and renders the test
// writes (no browser: the "renders" are patterned PNGs with a look.json, the layout
// tests/js/look_render.mjs writes): every per-material number is the CIEDE2000 statistic
// recomputed here from the two PNGs the bench names, the summary's median is the median of those,
// materials are matched by name (a repeated name in order; an unmatched one counted), and a
// missing look.json, an unreadable PNG or a missing --renders folder fail with one line naming
// the file and a non-zero exit.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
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
  Tmp() : TestDir("p3ds_cli_bench_look_") {}
};

constexpr int kSize = 48;

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) out.push_back(cur);
  return out;
}

uint8_t byteOf(float v) { return static_cast<uint8_t>(std::lround(v * 255.0f)); }

// A glossy material, a diffuse-only one (level 0: no highlight region) and two of one name.
raw::File lookFixture() {
  raw::File f = fixtures::baseFile();
  raw::Material shiny = fixtures::colorMaterial("shiny", {200, 60, 40});
  shiny.shininess = raw::Percent{raw::Percent::Kind::Int, 50, 0};
  shiny.shin2pct = raw::Percent{raw::Percent::Kind::Int, 100, 0};
  f.materials.push_back(shiny);
  f.materials.push_back(fixtures::colorMaterial("matte", {90, 140, 200}));
  f.materials.push_back(fixtures::colorMaterial("twin", {120, 120, 120}));
  f.materials.push_back(fixtures::colorMaterial("twin", {30, 200, 60}));
  return f;
}

// A "render": a pattern that differs per material (k), so each number is its own.
void writeRender(const fs::path& p, int k) {
  ImageF img(kSize, kSize);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      img.set(
          x, y,
          glm::vec3(static_cast<float>((3 * x + 40 * k) % 256) / 255.0f,
                    static_cast<float>((5 * y) % 256) / 255.0f, static_cast<float>(60 + 30 * k) / 255.0f));
    }
  ASSERT_EQ(writePng(p, img), "");
}

// RENDERS/<variant>/<rel>/look.json with the named materials, each with its render.
void writeLook(const fs::path& dir, const std::vector<std::string>& names) {
  fs::create_directories(dir);
  std::string j = "{\"source\": \"model.gltf\", \"size\": " + std::to_string(kSize) + ", \"materials\": [";
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string file = std::to_string(i) + "_" + names[i] + ".png";
    writeRender(dir / file, static_cast<int>(i) + (dir.string().find("assimp") != std::string::npos ? 5 : 0));
    j += std::string(i ? ", " : "") + "{\"index\": " + std::to_string(i) + ", \"name\": \"" + names[i] +
         "\", \"file\": \"" + file + "\"}";
  }
  j += "], \"error\": null}\n";
  fixtures::writeBytes(dir / "look.json", std::vector<uint8_t>(j.begin(), j.end()));
}

struct LookSetup {
  fs::path corpus, renders, out;
};
LookSetup makeSetup(const fs::path& root) {
  LookSetup s{root / "corpus", root / "renders", root / "out"};
  fs::create_directories(s.corpus / "sub");
  fixtures::writeBytes(s.corpus / "sub" / "four.3ds", w3ds::write3ds(lookFixture()));
  // fitted: every material (the twins in order); assimp: no "matte", an extra default material.
  writeLook(s.renders / "fitted" / "sub" / "four.3ds", {"shiny", "matte", "twin", "twin"});
  writeLook(s.renders / "assimp" / "sub" / "four.3ds", {"DefaultMaterial", "shiny", "twin", "twin"});
  return s;
}

std::string lookArgs(const LookSetup& s) {
  return "bench look --renders '" + s.renders.string() + "' --corpus '" + s.corpus.string() + "' -o '" +
         s.out.string() + "' -q --threads 2";
}

TEST(CliPhong3dsBenchLook, NumbersAreTheDeltaEOfTheFilesItNames) {
  Tmp t;
  const LookSetup s = makeSetup(t.dir);
  ASSERT_EQ(test::runPhong3ds(lookArgs(s), t.dir / "stdout", t.dir / "stderr"), 0)
      << test::fileText(t.dir / "stderr");
  const std::vector<std::string> lines = split(test::fileText(s.out / "look_materials.tsv"), '\n');
  ASSERT_FALSE(lines.empty());
  const std::vector<std::string> head = split(lines[0], '\t');
  auto col = [&](const std::string& n) {
    return static_cast<size_t>(std::find(head.begin(), head.end(), n) - head.begin());
  };
  const size_t c_mat = col("material"), c_render = col("render"), c_mean = col("mean"), c_p95 = col("p95"),
               c_hl = col("highlight_pixels"), c_phong = col("phong_png"), c_png = col("render_png"),
               c_index = col("index");
  ASSERT_LT(c_png, head.size());
  const double c = 0.5 * kSize, r = 0.45 * kSize;
  auto onSphere = [&](int x, int y) {
    const double dx = std::max(std::abs(x - c), std::abs(x + 1 - c));
    const double dy = std::max(std::abs(y - c), std::abs(y + 1 - c));
    return dx * dx + dy * dy <= r * r;
  };
  std::map<std::string, std::vector<double>> means;  // render → recomputed means
  std::map<std::string, int> seen;
  for (size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> f = split(lines[i], '\t');
    if (f.size() != head.size()) continue;
    const std::string render = f[c_render];
    ++seen[render];
    if (f[c_mat] == "shiny") {
      EXPECT_GT(std::stoi(f[c_hl]), 0);
    } else {
      EXPECT_EQ(std::stoi(f[c_hl]), 0) << f[c_mat];  // level 0: no highlight
    }
    if (render == "tracer") continue;
    SCOPED_TRACE(lines[i]);
    // The k-th "twin" of the .3ds took the k-th render of that name: its pattern index.
    if (f[c_mat] == "twin") {
      EXPECT_NE(f[c_png].find(f[c_index] == "2" ? "/2_twin" : "/3_twin"), std::string::npos);
    }
    const ImageF a = test::pngFile(s.out / f[c_phong]), b = test::pngFile(s.renders / f[c_png]);
    ASSERT_EQ(a.width, kSize);
    ASSERT_EQ(b.width, kSize);
    std::vector<double> v;
    double sum = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        if (!onSphere(x, y)) continue;
        const glm::vec3 p = a.at(x, y), q = b.at(x, y);
        const double d = deltaE2000(labFromSrgb8(byteOf(p.x), byteOf(p.y), byteOf(p.z)),
                                    labFromSrgb8(byteOf(q.x), byteOf(q.y), byteOf(q.z)));
        v.push_back(d);
        sum += d;
      }
    std::sort(v.begin(), v.end());
    const double mean = sum / static_cast<double>(v.size());
    const double p95 = v[static_cast<size_t>(std::ceil(0.95 * static_cast<double>(v.size()))) - 1];
    EXPECT_NEAR(std::stod(f[c_mean]), mean, 0.00005 + 1e-9);
    EXPECT_NEAR(std::stod(f[c_p95]), p95, 0.00005 + 1e-9);
    means[render].push_back(mean);
  }
  EXPECT_EQ(seen["tracer"], 4);
  EXPECT_EQ(seen["fitted"], 4);
  EXPECT_EQ(seen["assimp"], 3);  // "matte" has no Assimp material of its name
  // The summary: the median of the per-material means, and the unmatched count.
  const std::string md = test::fileText(s.out / "look.md");
  auto medianOf = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[static_cast<size_t>(std::ceil(0.5 * static_cast<double>(v.size()))) - 1];
  };
  char cell[64];
  std::snprintf(cell, sizeof cell, "| 4 | 0 | %.2f |", medianOf(means["fitted"]));
  EXPECT_NE(md.find(std::string("(a) three.js: 3ds2gltf (fitted) ") + cell), std::string::npos) << md;
  std::snprintf(cell, sizeof cell, "| 3 | 1 | %.2f |", medianOf(means["assimp"]));
  EXPECT_NE(md.find(std::string("(c) three.js: assimp export -f gltf2 ") + cell), std::string::npos) << md;
  EXPECT_NE(md.find("assimp: 1 .3ds material(s) have no glTF material of their name"), std::string::npos);
  EXPECT_NE(md.find("assimp: 1 glTF material(s) no .3ds material took"), std::string::npos);
}

// stderr holds exactly one line, and it names `file`.
void expectOneLineNaming(const fs::path& err, const std::string& file) {
  const std::string e = test::fileText(err);
  EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 1) << e;
  EXPECT_NE(e.find(file), std::string::npos) << e;
}

TEST(CliPhong3dsBenchLook, MissingRenderFailsNamingTheFile) {
  Tmp t;
  const LookSetup s = makeSetup(t.dir);
  const fs::path gone = s.renders / "assimp" / "sub" / "four.3ds" / "look.json";
  fs::remove(gone);
  EXPECT_EQ(test::runPhong3ds(lookArgs(s), t.dir / "stdout", t.dir / "stderr"), 2);
  expectOneLineNaming(t.dir / "stderr", gone.string());
}

TEST(CliPhong3dsBenchLook, UnreadablePngFailsNamingTheFile) {
  Tmp t;
  const LookSetup s = makeSetup(t.dir);
  const fs::path bad = s.renders / "fitted" / "sub" / "four.3ds" / "1_matte.png";
  const std::string junk = "not a PNG";
  fixtures::writeBytes(bad, std::vector<uint8_t>(junk.begin(), junk.end()));
  EXPECT_EQ(test::runPhong3ds(lookArgs(s), t.dir / "stdout", t.dir / "stderr"), 2);
  expectOneLineNaming(t.dir / "stderr", bad.string());
}

TEST(CliPhong3dsBenchLook, NoRendersFolderFailsNamingIt) {
  Tmp t;
  LookSetup s = makeSetup(t.dir);
  s.renders = t.dir / "nowhere";
  EXPECT_EQ(test::runPhong3ds(lookArgs(s), t.dir / "stdout", t.dir / "stderr"), 2);
  expectOneLineNaming(t.dir / "stderr", s.renders.string());
  // Without --renders the part says what it needs.
  EXPECT_EQ(test::runPhong3ds("bench look -q -o '" + (t.dir / "o2").string() + "'", t.dir / "stdout",
                              t.dir / "stderr"),
            2);
  expectOneLineNaming(t.dir / "stderr", "--renders");
}

}  // namespace
}  // namespace p3ds
