// 3ds2gltf and the textures of an asset tree (docs/GLTF.md §2 "Textures"): every image found
// reaches the glTF, converted to PNG with exactly its pixels when glTF does not carry its
// format; the -v report line and tree mode's count; the helper started only when needed; a
// missing helper costs the images, not the conversion. The tree: tests/gltf/texture_fixtures.h.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "gltf/texture_fixtures.h"
#include "image/image.h"
#include "support/gltf_read.h"

namespace fs = std::filesystem;
using namespace p3ds;

namespace {

struct CliRun {
  int code;
  std::string out;  // stdout + stderr
};

CliRun run(const std::string& args, const std::string& env = "") {
  std::string cmd = env;
  cmd += " '";
  cmd += P3DS_3DS2GLTF_EXE;
  cmd += "' ";
  cmd += args;
  cmd += " 2>&1";
  CliRun r{-1, {}};
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = pclose(p);
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

std::string q(const fs::path& p) {
  std::string s = "'";
  s += p.string();
  s += '\'';
  return s;
}

class Textures : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("p3ds_cli_textures_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    ASSERT_EQ(fixtures::writeShipTree(root_ / "in"), "");
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path ship() const { return root_ / "in/game/models/ship.3ds"; }
  // An output path in a fresh folder (3ds2gltf writes a single file into an existing folder).
  fs::path out(const std::string& rel) const {
    fs::create_directories((root_ / rel).parent_path());
    return root_ / rel;
  }
  fs::path root_;
};

const nlohmann::json& materialNamed(const nlohmann::json& doc, const std::string& name) {
  for (const auto& m : doc["materials"])
    if (m["name"] == name) return m;
  throw std::runtime_error("no material " + name);
}

// The bytes of the image of a material's base colour texture (.gltf: the file; .glb: its view).
std::vector<uint8_t> baseColorImage(const testgltf::Gltf& g, const fs::path& dir, const std::string& material,
                                    std::string* mime = nullptr) {
  const auto& m = materialNamed(g.doc, material);
  const int tex = m["pbrMetallicRoughness"]["baseColorTexture"]["index"];
  const int src = g.doc["textures"][static_cast<size_t>(tex)]["source"];
  const auto& im = g.doc["images"][static_cast<size_t>(src)];
  if (mime) *mime = im.value("mimeType", "");
  if (im.contains("uri")) return testgltf::slurp(dir / im["uri"].get<std::string>());
  const auto& v = g.doc["bufferViews"][im["bufferView"].get<size_t>()];
  const size_t off = v.value("byteOffset", size_t{0}), len = v["byteLength"];
  return std::vector<uint8_t>(g.bin.begin() + static_cast<std::ptrdiff_t>(off),
                              g.bin.begin() + static_cast<std::ptrdiff_t>(off + len));
}

const char* kSummary =
    "textures: 6 found, 1 converted from BMP, 1 converted from GIF, 2 converted from TGA, 1 converted from "
    "TIFF, "
    "2 missing: HORSE.JPG, EVIL.PNG";

void checkShip(const fs::path& out, const fs::path& in_root) {
  const testgltf::Gltf g = testgltf::load(out);
  for (const fixtures::ShipTexture& t : fixtures::shipTextures()) {
    const auto& m = materialNamed(g.doc, t.material);
    if (t.rel.empty()) {
      EXPECT_FALSE(m["pbrMetallicRoughness"].contains("baseColorTexture")) << t.material;
      continue;
    }
    std::string mime;
    const std::vector<uint8_t> bytes = baseColorImage(g, out.parent_path(), t.material, &mime);
    if (!mime.empty()) {
      EXPECT_EQ(mime, "image/png") << t.material;  // .glb; a .gltf's uri says .png
    }
    ASSERT_GE(bytes.size(), 8u) << t.material;
    EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 8), std::string("\x89PNG\r\n\x1a\n", 8))
        << t.material;
    if (t.map == "WOOD.PNG") {  // PNG: the same bytes
      EXPECT_EQ(bytes, testgltf::slurp(in_root / t.rel));
      continue;
    }
    StoredImage png;
    ASSERT_EQ(decodeStoredPng(bytes, png), "") << t.material;
    const StoredImage& want = t.frames.front();
    EXPECT_EQ(png.width, want.width) << t.material;
    EXPECT_EQ(png.height, want.height) << t.material;
    EXPECT_EQ(png.channels, want.channels) << t.material;
    EXPECT_EQ(png.bits, want.bits) << t.material;
    EXPECT_TRUE(png.data == want.data) << t.material << ": pixels differ from the source's";
  }
  // The self-illumination map of "lights" is the same image as its diffuse map.
  const auto& lights = materialNamed(g.doc, "lights");
  EXPECT_EQ(
      g.doc["textures"][lights["emissiveTexture"]["index"].get<size_t>()]["source"],
      g.doc["textures"][lights["pbrMetallicRoughness"]["baseColorTexture"]["index"].get<size_t>()]["source"]);
  EXPECT_EQ(g.doc["images"].size(), 6u);
}

TEST_F(Textures, EveryImageOfTheTreeReachesTheGltfPixelForPixel) {
  const fs::path out = this->out("out/ship.gltf");
  const CliRun r = run("-v " + q(ship()) + " -o " + q(out));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find(ship().string() + ": " + kSummary + "\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("'flag.gif' has 2 frames; the first is used"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("HORSE.JPG' not found"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("resolves outside its folder"), std::string::npos) << r.out;
  // The info line naming the choice between textures/lores and textures/medres.
  EXPECT_NE(r.out.find("medres/hull.tga' (matched case-insensitively; chosen from 2 candidates"),
            std::string::npos)
      << r.out;
  checkShip(out, root_ / "in");
  for (const char* f : {"hull.png", "deck.png", "lights.png", "flag.png", "crate-base.png", "wood.png"})
    EXPECT_TRUE(fs::exists(root_ / "out" / f)) << f;
}

TEST_F(Textures, TheGlbEmbedsTheSamePngs) {
  const fs::path gltf = out("out/ship.gltf"), glb = out("out_glb/ship.glb");
  ASSERT_EQ(run(q(ship()) + " -o " + q(gltf)).code, 0);
  const CliRun r = run(q(ship()) + " -o " + q(glb));
  ASSERT_EQ(r.code, 0) << r.out;
  checkShip(glb, root_ / "in");
  EXPECT_EQ(fs::directory_iterator(root_ / "out_glb")->path(), glb);  // nothing written beside it
  const testgltf::Gltf a = testgltf::load(gltf), b = testgltf::load(glb);
  for (const fixtures::ShipTexture& t : fixtures::shipTextures()) {
    if (t.rel.empty()) continue;
    EXPECT_EQ(baseColorImage(a, gltf.parent_path(), t.material), baseColorImage(b, {}, t.material));
  }
}

TEST_F(Textures, AMissingHelperCostsTheConvertedImagesNotTheConversion) {
  const fs::path out = this->out("out/ship.gltf");
  const CliRun r = run("-v " + q(ship()) + " -o " + q(out), "P3DS_TEXCONV=" + q(root_ / "no-helper"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("texture 'HULL.TGA' (TGA file"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("could not be converted to PNG: the image converter p3ds-texconv was not found"),
            std::string::npos)
      << r.out;
  EXPECT_NE(
      r.out.find("textures: 1 found, 7 missing: HULL.TGA, DECK.TIF, LIGHTS.BMP, FLAG.GIF, crate-base.t, "
                 "HORSE.JPG, EVIL.PNG"),
      std::string::npos)
      << r.out;
  const testgltf::Gltf g = testgltf::load(out);
  EXPECT_EQ(g.doc["images"].size(), 1u);
  EXPECT_FALSE(materialNamed(g.doc, "hull")["pbrMetallicRoughness"].contains("baseColorTexture"));
}

TEST_F(Textures, TheHelperIsStartedOnlyForAFileThatNeedsIt) {
  // A stand-in helper that leaves a mark and fails.
  const fs::path helper = root_ / "mark-helper.sh", mark = root_ / "helper-ran";
  {
    std::ofstream f(helper);
    f << "#!/bin/sh\ntouch '" << mark.string() << "'\nexit 3\n";
  }
  fs::permissions(helper, fs::perms::owner_all);
  const std::string env = "P3DS_TEXCONV=" + q(helper);
  fixtures::writeFixtures(root_ / "plain");  // phong.3ds: a PNG texture only
  ASSERT_EQ(run(q(root_ / "plain/phong.3ds") + " -o " + q(out("o1/phong.gltf")), env).code, 0);
  EXPECT_FALSE(fs::exists(mark));
  const CliRun r = run(q(ship()) + " -o " + q(out("o2/ship.gltf")), env);
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(fs::exists(mark));
  EXPECT_NE(r.out.find("failed (exit 3)"), std::string::npos) << r.out;
}

TEST_F(Textures, TreeModeSearchesTheTreeAndCountsTheMissing) {
  // pack/a/models/boat.3ds names FAR.BMP, which only pack/b/pics holds.
  raw::File boat = fixtures::shipFile();
  boat.materials.resize(1);
  boat.objects[0].mesh->groups.resize(1);
  boat.materials[0].maps[static_cast<size_t>(raw::MapSlot::Texture1)]->file = "FAR.BMP";
  fs::create_directories(root_ / "pack/a/models");
  fixtures::writeBytes(root_ / "pack/a/models/boat.3ds", w3ds::write3ds(boat));
  const StoredImage far = fixtures::hashedPixels(3, 5, 3, 8, 0, 42);
  fs::create_directories(root_ / "pack/b/pics");
  ASSERT_EQ(writeStoredImage(root_ / "pack/b/pics/far.bmp", {far}), "");
  const CliRun one = run("-v " + q(root_ / "pack/a/models/boat.3ds") + " -o " + q(out("one/boat.gltf")));
  ASSERT_EQ(one.code, 0) << one.out;
  EXPECT_NE(one.out.find("textures: 0 found, 1 missing: FAR.BMP"), std::string::npos) << one.out;
  const CliRun tree = run("-v " + q(root_ / "pack") + " -o " + q(root_ / "tree"));
  ASSERT_EQ(tree.code, 0) << tree.out;
  EXPECT_NE(tree.out.find("textures: 1 found, 1 converted from BMP"), std::string::npos) << tree.out;
  EXPECT_NE(tree.out.find(", 0 textures missing,"), std::string::npos) << tree.out;
  StoredImage png;
  ASSERT_EQ(decodeStoredPng(testgltf::slurp(root_ / "tree/a/models/far.png"), png), "");
  EXPECT_TRUE(png.data == far.data);
  // The ship's tree: in tree mode EVIL.PNG is found in the tree itself (outside/evil.png is
  // inside it), so one texture is missing in the closing line.
  const CliRun ships = run(q(root_ / "in") + " -o " + q(root_ / "tree2"));
  ASSERT_EQ(ships.code, 0) << ships.out;
  EXPECT_NE(ships.out.find("1 of 1 files converted, 0 failed, "), std::string::npos) << ships.out;
  EXPECT_NE(ships.out.find(", 1 textures missing,"), std::string::npos) << ships.out;
}

TEST_F(Textures, AConvertedImageNeverReplacesAFileBesideItsSource) {
  // Output into the model's folder, where wood.tga (used) sits next to an unrelated wood.png.
  const fs::path dir = root_ / "same";
  fs::create_directories(dir);
  raw::File f = fixtures::shipFile();
  f.materials.resize(1);
  f.objects[0].mesh->groups.resize(1);
  f.materials[0].maps[static_cast<size_t>(raw::MapSlot::Texture1)]->file = "WOOD.TGA";
  fixtures::writeBytes(dir / "m.3ds", w3ds::write3ds(f));
  ASSERT_EQ(writeStoredImage(dir / "wood.tga", {fixtures::hashedPixels(4, 4, 3, 8, 0, 5)}), "");
  ASSERT_EQ(writeStoredImage(dir / "wood.png", {fixtures::hashedPixels(2, 2, 3, 8, 0, 6)}), "");
  const std::vector<uint8_t> before = testgltf::slurp(dir / "wood.png");
  const CliRun r = run(q(dir / "m.3ds") + " -o " + q(dir / "m.gltf"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(testgltf::slurp(dir / "wood.png"), before);
  const testgltf::Gltf g = testgltf::load(dir / "m.gltf");
  EXPECT_EQ(g.doc["images"][0]["uri"], "wood_2.png");
}

}  // namespace
