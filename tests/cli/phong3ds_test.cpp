// phong3ds render / swatch as a user runs them: exit codes, outputs, metadata, and the lean
// start-up (a PNG swatch works with the OpenImageIO plugin unreachable).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/atomic_file.h"
#include "core/file.h"
#include "image/image.h"
#include "support/test_dir.h"

#ifndef P3DS_PHONG3DS_EXE
#error "P3DS_PHONG3DS_EXE must name the phong3ds executable"
#endif

namespace p3ds {
namespace {

namespace fs = std::filesystem;

struct Tmp : test::TestDir {
  Tmp() : TestDir("p3ds_cli_") {}
};

// Runs phong3ds with args (shell-quoted by the caller); returns the exit code.
int run(const std::string& args, const std::string& env = {}) {
  const std::string cmd = env + " " + std::string(P3DS_PHONG3DS_EXE) + " " + args + " >/dev/null 2>&1";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

ImageF readPng(const fs::path& p, ImageMetadata* meta = nullptr) {
  std::vector<uint8_t> bytes;
  std::string err;
  ImageF img;
  EXPECT_TRUE(readFile(p, bytes, err)) << err;
  EXPECT_EQ(decodePng(bytes, img, meta), "");
  return img;
}

TEST(CliPhong3ds, SwatchPngNeedsNoOpenImageIO) {
  Tmp t;
  const fs::path out = t.dir / "s.png";
  // The plugin is made unreachable: a PNG swatch must still work (it never loads it) …
  EXPECT_EQ(run("swatch --params 'specular_level=1,glossiness=0.3' --size 64 -o " + out.string(),
                "P3DS_OIIO_PLUGIN=/nonexistent/plugin.so"),
            0);
  ImageMetadata meta;
  ImageF img = readPng(out, &meta);
  EXPECT_EQ(img.width, 64);
  EXPECT_EQ(img.at(1, 1), glm::vec3(toByte(0.2f) / 255.0f));  // grey 0.2 background
  bool spp = false;
  for (const auto& [k, v] : meta)
    if (k == "phong3ds:spp" && v == "16") spp = true;
  EXPECT_TRUE(spp);
}

TEST(CliPhong3ds, RenderSceneJsonAndTerms) {
  Tmp t;
  ASSERT_EQ(writeFileAtomic(t.dir / "s.json", std::string(R"({
    "camera": {"eye": [0, 0, 5], "fov_deg": 30},
    "image": {"width": 33, "height": 33, "spp": 1},
    "ambient": [0.15, 0.15, 0.15],
    "lights": [{"type": "directional", "direction": [0, 0, -1]}],
    "materials": {"g": {"ambient": [0.1, 0.3, 0.1], "diffuse": [0.2, 0.55, 0.1], "specular_level": 0}},
    "objects": [{"type": "sphere", "material": "g"}]})")),
            "");
  EXPECT_EQ(run((t.dir / "s.json").string() + " -o " + (t.dir / "o.png").string(), ""), 1);  // no command
  EXPECT_EQ(run("render " + (t.dir / "s.json").string() + " -o " + (t.dir / "o.png").string() +
                " --terms-out " + (t.dir / "t").string()),
            0);
  ImageF img = readPng(t.dir / "o.png");
  // Centre pixel, head-on: ambient 0.15·0.3 + diffuse 0.55 (N·L = 1) → byte round(0.595·255).
  EXPECT_FLOAT_EQ(img.at(16, 16).y * 255.0f, static_cast<float>(toByte(0.15f * 0.3f + 0.55f)));
  ImageF amb = readPng(t.dir / "t_ambient.png");
  EXPECT_FLOAT_EQ(amb.at(16, 16).y * 255.0f, static_cast<float>(toByte(0.045f)));
  EXPECT_TRUE(fs::exists(t.dir / "t_diffuse.png"));
  EXPECT_TRUE(fs::exists(t.dir / "t_specular.png"));
  // --force-two-sided concerns mesh faces only: the analytic sphere renders the same.
  EXPECT_EQ(run("render " + (t.dir / "s.json").string() + " -o " + (t.dir / "f.png").string() +
                " --force-two-sided"),
            0);
  EXPECT_EQ(readPng(t.dir / "f.png").at(16, 16), img.at(16, 16));
}

// --shading: per pixel is the default and what "pixel" gives; "vertex" lights the tessellated
// sphere per vertex (other pixels, metadata phong3ds:shading) and overrides the scene's key.
TEST(CliPhong3ds, RenderShadingPixelOrVertex) {
  Tmp t;
  const std::string scene = R"({
    "camera": {"eye": [0, 0, 4], "fov_deg": 35},
    "image": {"width": 40, "height": 40, "spp": 1},
    "lights": [{"type": "directional", "direction": [1, -1, -1]}],
    "materials": {"g": {"diffuse": [0.1, 0.55, 0.1], "specular_level": 1, "glossiness": 0.5}},
    "objects": [{"type": "sphere", "material": "g", "tessellation": [8, 16]}]})";
  ASSERT_EQ(writeFileAtomic(t.dir / "s.json", scene), "");
  std::string vertex_scene = scene;
  vertex_scene.insert(1, R"("shading": "vertex",)");
  ASSERT_EQ(writeFileAtomic(t.dir / "v.json", vertex_scene), "");
  const std::string in = (t.dir / "s.json").string();
  ASSERT_EQ(run("render " + in + " -o " + (t.dir / "d.png").string()), 0);
  ASSERT_EQ(run("render " + in + " --shading pixel -o " + (t.dir / "p.png").string()), 0);
  ASSERT_EQ(run("render " + in + " --shading vertex -o " + (t.dir / "v.png").string()), 0);
  ASSERT_EQ(run("render " + (t.dir / "v.json").string() + " -o " + (t.dir / "sv.png").string()), 0);
  ASSERT_EQ(
      run("render " + (t.dir / "v.json").string() + " --shading pixel -o " + (t.dir / "sp.png").string()), 0);
  ImageMetadata meta_d, meta_v;
  const ImageF d = readPng(t.dir / "d.png", &meta_d), v = readPng(t.dir / "v.png", &meta_v);
  EXPECT_EQ(readPng(t.dir / "p.png").rgb, d.rgb);
  EXPECT_EQ(readPng(t.dir / "sp.png").rgb, d.rgb);
  EXPECT_EQ(readPng(t.dir / "sv.png").rgb, v.rgb);
  EXPECT_NE(v.rgb, d.rgb);
  auto has = [](const ImageMetadata& m, const std::string& k, const std::string& val) {
    for (const auto& [key, value] : m)
      if (key == k && value == val) return true;
    return false;
  };
  EXPECT_TRUE(has(meta_v, "phong3ds:shading", "vertex"));
  EXPECT_FALSE(has(meta_d, "phong3ds:shading", "vertex"));
  EXPECT_EQ(run("render " + in + " --shading flat -o " + (t.dir / "x.png").string()), 1);
  EXPECT_EQ(run("render " + in + " --shading -o " + (t.dir / "x.png").string()), 1);
}

TEST(CliPhong3ds, ExitCodes) {
  Tmp t;
  const std::string out = (t.dir / "o.png").string();
  EXPECT_EQ(run("render --help"), 0);
  EXPECT_EQ(run("swatch --help"), 0);
  EXPECT_EQ(run("render"), 1);
  EXPECT_EQ(run("render x.json -o " + (t.dir / "o.jpg").string()), 1);
  EXPECT_EQ(run("render x.json -o " + out + " --spp 0"), 1);
  EXPECT_EQ(run("swatch --params 'glosiness=0.3' -o " + out), 1);  // unknown key
  EXPECT_EQ(run("render " + (t.dir / "missing.json").string() + " -o " + out), 2);
  ASSERT_EQ(writeFileAtomic(t.dir / "bad.json", std::string(R"({"image": {"spp": 100000}})")), "");
  EXPECT_EQ(run("render " + (t.dir / "bad.json").string() + " -o " + out), 2);
  ASSERT_EQ(writeFileAtomic(t.dir / "junk.3ds", std::string("not a 3ds file at all")), "");
  EXPECT_EQ(run("swatch " + (t.dir / "junk.3ds").string() + " -o " + out), 2);
  EXPECT_EQ(run("render " + (t.dir / "junk.3ds").string() + " -o " + out), 2);
  EXPECT_FALSE(fs::exists(out));
  // An output folder that does not exist: nothing written, exit 4.
  EXPECT_EQ(
      run("swatch --params 'specular_level=1' --size 16 -o " + (t.dir / "no" / "such" / "dir.png").string()),
      4);
  // EXR without the plugin: exit 4 and no file.
  EXPECT_EQ(run("swatch --params 'specular_level=1' --size 16 -o " + (t.dir / "x.exr").string(),
                "P3DS_OIIO_PLUGIN=/nonexistent/plugin.so"),
            4);
  EXPECT_FALSE(fs::exists(t.dir / "x.exr"));
}

// --adaptive: the same swatch as a converged uniform render (within the 8-bit step and the
// noise the tolerance allows), the background exact, and a cap below the first batches refused.
TEST(CliPhong3ds, SwatchAdaptiveAgreesWithAConvergedUniformRender) {
  Tmp t;
  const std::string mat = "swatch --params 'specular_level=1,glossiness=0.3' --size 48 ";
  ASSERT_EQ(run(mat + "--adaptive -o " + (t.dir / "a.png").string()), 0);
  ASSERT_EQ(run(mat + "--spp 1024 -o " + (t.dir / "u.png").string()), 0);
  const ImageF a = readPng(t.dir / "a.png"), u = readPng(t.dir / "u.png");
  ASSERT_EQ(a.width, 48);
  double sq = 0.0;
  for (size_t i = 0; i < a.rgb.size(); ++i) {
    const double d = static_cast<double>(a.rgb[i]) - static_cast<double>(u.rgb[i]);
    sq += d * d;
  }
  EXPECT_LT(std::sqrt(sq / static_cast<double>(a.rgb.size())), 2.0 / 255.0);
  EXPECT_EQ(a.at(1, 1), glm::vec3(toByte(0.2f) / 255.0f));
  EXPECT_EQ(run(mat + "--adaptive --spp 4 -o " + (t.dir / "b.png").string()), 1);
  EXPECT_FALSE(fs::exists(t.dir / "b.png"));
}

TEST(CliPhong3ds, SwatchOfACorpusFileOnePerMaterialAndSheet) {
  const fs::path corpus = P3DS_CORPUS_DIR;
  const fs::path f = corpus / "assimp/test/models/3DS/test1.3ds";
  if (!fs::exists(f)) GTEST_SKIP() << "corpus not available at " << corpus;
  Tmp t;
  EXPECT_EQ(run("swatch " + f.string() + " --size 32 --spp 1 -o " + (t.dir / "s.png").string()), 0);
  int n = 0;
  for (const auto& e : fs::directory_iterator(t.dir))
    if (e.path().filename().string().rfind("s_", 0) == 0) ++n;
  EXPECT_GE(n, 2);  // test1.3ds has several materials: one file each, s_<material>.png
  EXPECT_EQ(run("swatch " + f.string() + " --size 32 --spp 1 --sheet -o " + (t.dir / "sheet.png").string()),
            0);
  ImageF sheet = readPng(t.dir / "sheet.png");
  EXPECT_GE(sheet.width, 64);
  EXPECT_EQ(run("render " + f.string() + " --size 48 --spp 1 -o " + (t.dir / "r.png").string()), 0);
  EXPECT_EQ(readPng(t.dir / "r.png").width, 48);
}

}  // namespace
}  // namespace p3ds
