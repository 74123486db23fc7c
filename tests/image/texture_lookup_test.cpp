// The texture lookup (core/paths.h) on asset-tree layouts the tests build, with images written
// through OpenImageIO: models beside textures/medres, a sibling Textures/ in another case, cut
// names, several candidates, a link leading out, non-images with a matching name, the tree and
// --texture-path steps, and the order of the steps.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/image_sniff.h"
#include "core/paths.h"
#include "image/image.h"

namespace p3ds {
namespace {

namespace fs = std::filesystem;

struct Tree {
  fs::path root;
  explicit Tree(const std::string& tag) {
    root = fs::temp_directory_path() / ("p3ds_lookup_test_" + tag + "_" + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root);
  }
  ~Tree() { fs::remove_all(root); }
  // An image of w × h grey pixels (its file grows with w · h).
  fs::path image(const std::string& rel, int w = 4, int h = 4) const {
    const fs::path p = root / rel;
    fs::create_directories(p.parent_path());
    StoredImage im;
    im.width = w;
    im.height = h;
    im.channels = 3;
    im.data.assign(im.sampleCount(), 0);
    for (size_t i = 0; i < im.data.size(); ++i) im.data[i] = static_cast<uint8_t>(i * 37 + 11);
    EXPECT_EQ(writeStoredImage(p, {im}), "") << p;
    return p;
  }
  fs::path text(const std::string& rel) const {
    const fs::path p = root / rel;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << "not an image, whatever its name says\n";
    return p;
  }
  fs::path dir(const std::string& rel) const {
    fs::create_directories(root / rel);
    return root / rel;
  }
};

std::string found(const TextureLookup& r) {
  return r.path ? r.path->lexically_normal().string() : "(none: " + r.message + ")";
}
std::string norm(const fs::path& p) { return p.lexically_normal().string(); }

TEST(TextureLookup, SniffKnowsTheFormatsByTheirHeadersNotTheirNames) {
  Tree t("sniff");
  EXPECT_EQ(sniffImage(t.image("a.bmp")), "BMP");
  EXPECT_EQ(sniffImage(t.image("a.tga")), "TGA");
  EXPECT_EQ(sniffImage(t.image("a.tif")), "TIFF");
  EXPECT_EQ(sniffImage(t.image("a.gif")), "GIF");
  EXPECT_EQ(sniffImage(t.image("a.png")), "PNG");
  EXPECT_EQ(sniffImage(t.image("a.jpg")), "JPEG");
  fs::copy_file(t.root / "a.png", t.root / "png_named.tga");
  EXPECT_EQ(sniffImage(t.root / "png_named.tga"), "PNG");
  EXPECT_EQ(sniffImage(t.text("b.tga")), "");
  EXPECT_EQ(sniffImage(t.text("b.png")), "");
  EXPECT_EQ(sniffImage(t.root / "absent.png"), "");
  // A TGA header that promises more pixels than the file holds is not an image.
  std::string tga(4096, '\0');
  {
    std::FILE* f = std::fopen((t.root / "a.tga").c_str(), "rb");
    ASSERT_NE(f, nullptr);
    tga.resize(std::fread(tga.data(), 1, tga.size(), f));
    std::fclose(f);
  }
  ASSERT_GT(tga.size(), 18u);
  std::ofstream(t.root / "short.tga", std::ios::binary) << tga.substr(0, 20);
  const bool rle = tga[2] >= 9;
  EXPECT_EQ(sniffImage(t.root / "short.tga"), rle ? "TGA" : "");
}

TEST(TextureLookup, ModelsBesideTexturesMedres) {
  Tree t("medres");
  const fs::path models = t.dir("game/models");
  const fs::path img = t.image("game/textures/medres/crate.tga");
  TextureLookup r = resolveTexture("CRATE.TGA", {models});
  EXPECT_EQ(found(r), norm(img));
  EXPECT_EQ(r.format, "TGA");
  EXPECT_NE(r.message.find("crate.tga"), std::string::npos) << r.message;
  EXPECT_FALSE(r.refused);
}

TEST(TextureLookup, ASiblingTexturesFolderInAnotherCase) {
  Tree t("case");
  const fs::path models = t.dir("addon/Models");
  const fs::path img = t.image("addon/TEXTURES/Wood.bmp");
  t.image("addon/Other/wood.bmp");  // not a conventional name: never searched
  EXPECT_EQ(found(resolveTexture("wood.bmp", {models})), norm(img));
  for (const char* name : {"texture", "Maps", "IMAGES", "bitmaps", "Tex"}) {
    Tree u(std::string("conv_") + name);
    const fs::path m = u.dir("m");
    const fs::path i = u.image(std::string(name) + "/x.gif");
    EXPECT_EQ(found(resolveTexture("X.GIF", {m})), norm(i)) << name;
  }
}

TEST(TextureLookup, CutNamesMatchTheOneImageTheyStart) {
  Tree t("cut");
  const fs::path m = t.dir("m");
  const fs::path png = t.image("m/crate-base.png");
  // 12 characters, cut from "crate-base.png".
  TextureLookup r = resolveTexture("crate-base.p", {m});
  EXPECT_EQ(found(r), norm(png));
  EXPECT_NE(r.message.find("cut name"), std::string::npos) << r.message;
  EXPECT_EQ(found(resolveTexture("CRATE-BASE.P", {m})), norm(png));
  // An extension shorter than the file's.
  const fs::path tif = t.image("m/stone.tiff");
  EXPECT_EQ(found(resolveTexture("STONE.TI", {m})), norm(tif));
  // Neither 12 characters nor a shorter extension (a name without a dot has none): not a cut name.
  EXPECT_FALSE(resolveTexture("ston", {m}).path.has_value());
  // The start of two images: no match, and the message says why.
  t.image("m/crate-base.pnm.png");
  TextureLookup amb = resolveTexture("crate-base.p", {m});
  EXPECT_FALSE(amb.path.has_value()) << *amb.path;
  EXPECT_NE(amb.message.find("start of 2 images"), std::string::npos) << amb.message;
  // A non-image that starts the same way does not count as a second candidate.
  Tree u("cut2");
  const fs::path m2 = u.dir("m");
  const fs::path only = u.image("m/crate-base.png");
  u.text("m/crate-base.pdf");
  EXPECT_EQ(found(resolveTexture("crate-base.p", {m2})), norm(only));
}

TEST(TextureLookup, TwoCandidatesTheNearestFolderThenTheLargestImage) {
  Tree t("two");
  const fs::path m = t.dir("m");
  const fs::path near_small = t.image("m/a/x.png", 2, 2);
  t.image("m/b/deep/x.png", 64, 64);
  TextureLookup r = resolveTexture("x.png", {m});
  EXPECT_EQ(found(r), norm(near_small));
  EXPECT_NE(r.message.find("chosen from 2 candidates"), std::string::npos) << r.message;
  const fs::path same_depth_large = t.image("m/c/x.png", 32, 32);
  EXPECT_EQ(found(resolveTexture("x.png", {m})), norm(same_depth_large));
  // lores / medres / hires beside the models: the largest.
  Tree u("res");
  const fs::path models = u.dir("models");
  u.image("textures/lores/hull.bmp", 4, 4);
  const fs::path hires = u.image("textures/hires/hull.bmp", 32, 32);
  u.image("textures/medres/hull.bmp", 16, 16);
  TextureLookup h = resolveTexture("HULL.BMP", {models});
  EXPECT_EQ(found(h), norm(hires));
  EXPECT_NE(h.message.find("chosen from 3 candidates"), std::string::npos) << h.message;
  // The sibling folder itself is nearer than its subfolders.
  const fs::path top = u.image("textures/hull.bmp", 2, 2);
  EXPECT_EQ(found(resolveTexture("HULL.BMP", {models})), norm(top));
}

TEST(TextureLookup, TheStepsInOrderAndTheFirstStepWithAMatchStops) {
  Tree t("order");
  const fs::path m = t.dir("m");
  const fs::path extra = t.dir("extra");
  t.image("extra/wood.png");
  t.image("textures/wood.png");
  t.image("m/sub/wood.png");
  const fs::path here = t.image("m/WOOD.PNG");
  // (a): a case-insensitive match in the model's folder beats an exact one anywhere else.
  EXPECT_EQ(found(resolveTexture("wood.png", {m, extra})), norm(here));
  fs::remove(here);
  EXPECT_EQ(found(resolveTexture("wood.png", {m, extra})), norm(m / "sub/wood.png"));  // (b)
  fs::remove_all(m / "sub");
  EXPECT_EQ(found(resolveTexture("wood.png", {m, extra})), norm(t.root / "textures/wood.png"));  // (c)
  fs::remove_all(t.root / "textures");
  EXPECT_EQ(found(resolveTexture("wood.png", {m, extra})), norm(extra / "wood.png"));  // (d)
  // Subfolders of a --texture-path down to depth 2, not deeper.
  fs::remove(extra / "wood.png");
  const fs::path d2 = t.image("extra/one/two/wood.png");
  EXPECT_EQ(found(resolveTexture("wood.png", {m, extra})), norm(d2));
  fs::remove(d2);
  t.image("extra/one/two/three/wood.png");
  EXPECT_FALSE(resolveTexture("wood.png", {m, extra}).path.has_value());
  // Model subfolders too: depth 3 is not searched.
  t.image("m/one/two/three/wood.png");
  EXPECT_FALSE(resolveTexture("wood.png", {m}).path.has_value());
}

TEST(TextureLookup, TreeModeSearchesTheWholeTreeNearestFirst) {
  Tree t("tree");
  const fs::path models = t.dir("pack/ships/models");
  const fs::path far = t.image("pack/other/pics/deep/hull.tga", 64, 64);
  TextureSearch s;
  s.model_dir = models;
  EXPECT_FALSE(findTexture("hull.tga", s).path.has_value());
  s.tree_root = t.root / "pack";
  EXPECT_EQ(found(findTexture("hull.tga", s)), norm(far));
  const fs::path nearer = t.image("pack/ships/pics/hull.tga", 2, 2);  // 3 steps against 5
  EXPECT_EQ(found(findTexture("hull.tga", s)), norm(nearer));
}

TEST(TextureLookup, NonImagesWithTheNameArePassedOver) {
  Tree t("nonimage");
  const fs::path m = t.dir("m");
  t.text("m/wood.png");
  TextureLookup none = resolveTexture("wood.png", {m});
  EXPECT_FALSE(none.path.has_value());
  EXPECT_NE(none.message.find("is not an image"), std::string::npos) << none.message;
  const fs::path real = t.image("textures/wood.png");
  EXPECT_EQ(found(resolveTexture("wood.png", {m})), norm(real));
}

TEST(TextureLookup, ALinkLeadingOutIsRefusedAndNeverFollowed) {
  Tree t("link");
  const fs::path m = t.dir("game/models");
  const fs::path secret = t.image("secret/wood.png");
  t.dir("game/textures");
  fs::create_symlink(secret, t.root / "game/textures/wood.png");
  TextureLookup r = resolveTexture("wood.png", {m});
  EXPECT_FALSE(r.path.has_value());
  EXPECT_TRUE(r.refused);
  EXPECT_NE(r.message.find("outside"), std::string::npos) << r.message;
  // A folder link is never descended into, even by the subfolder walks.
  fs::create_directory_symlink(t.root / "secret", m / "linked");
  EXPECT_FALSE(resolveTexture("wood.png", {m}).path.has_value());
  // A sibling "textures" that is itself a link is not searched.
  Tree u("link2");
  const fs::path m2 = u.dir("models");
  const fs::path out = u.image("elsewhere/wood.png");
  fs::create_directory_symlink(out.parent_path(), u.root / "textures");
  EXPECT_FALSE(resolveTexture("wood.png", {m2}).path.has_value());
  // A link that stays inside its root is followed.
  const fs::path inside = t.image("game/textures/real.png");
  fs::create_symlink(inside, t.root / "game/textures/alias.png");
  EXPECT_EQ(found(resolveTexture("alias.png", {m})), norm(t.root / "game/textures/alias.png"));
}

TEST(TextureLookup, TodaysRefusalsStay) {
  Tree t("refuse");
  const fs::path m = t.dir("m");
  t.image("m/ok.png");
  t.image("textures/ok.png");
  for (const char* name :
       {"../textures/ok.png", "/etc/passwd", "C:\\maps\\ok.png", "c:ok.png", "sub/../ok.png"}) {
    TextureLookup r = resolveTexture(name, {m});
    EXPECT_FALSE(r.path.has_value()) << name;
    EXPECT_TRUE(r.refused) << name;
  }
}

}  // namespace
}  // namespace p3ds
