// core/paths.h: texture names resolved as written, then case-insensitively, then by their 8.3
// form, in the allowed folders only (docs/FORMAT_3DS.md, "Texture file names"). The folder steps,
// cut names and image sniffing are tested on real images in tests/image/texture_lookup_test.cpp.
#include "core/paths.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/name_match.h"
#include "temp_dir.h"

namespace p3ds {
namespace {

namespace fs = std::filesystem;
using test::TempDir;
using test::writeText;

// The lookup counts only image files: each fixture starts with the PNG signature.
void writeImage(const fs::path& p, const std::string& marker) {
  writeText(p, std::string("\x89PNG\r\n\x1a\n", 8) + marker);
}

TEST(DosName83, TruncatesAndUpperCases) {
  EXPECT_EQ(dosName83("UVTransformTestImg.png"), "UVTRANSF.PNG");
  EXPECT_EQ(dosName83("wood.jpeg"), "WOOD.JPE");
  EXPECT_EQ(dosName83("short"), "SHORT");
  EXPECT_EQ(dosName83("my file.tga"), "MYFILE.TGA");     // DOS drops spaces from the base
  EXPECT_EQ(dosName83("a.b.c.bmp"), "ABC.BMP");          // and the dots before the last one
  EXPECT_EQ(dosName83("eight888.png"), "EIGHT888.PNG");  // exactly 8: unchanged
}

TEST(EqualsNoCase, AsciiOnly) {
  EXPECT_TRUE(equalsNoCase("Test.PNG", "test.png"));
  EXPECT_FALSE(equalsNoCase("test.png", "test.pn"));
  EXPECT_FALSE(equalsNoCase("\xC3\xA9", "\xC3\x89"));  // é / É: bytes differ, not ASCII letters
  EXPECT_TRUE(equalsNoCase("", ""));
}

TEST(ResolveTexture, StagesInOrderAcrossFolders) {
  TempDir t("stages");
  const fs::path model = t.root / "model", extra = t.root / "extra";
  writeImage(model / "test.png", "lower");
  writeImage(extra / "TEST.PNG", "upper");
  writeImage(model / "UVTransformTestImg.png", "long");
  // The model's folder comes first whatever the rule: case-insensitively there beats as written
  // in an extra folder.
  TextureLookup r = resolveTexture("TEST.PNG", {model, extra});
  ASSERT_TRUE(r.path);
  EXPECT_EQ(*r.path, model / "test.png");
  // As written in the model's folder: no message.
  r = resolveTexture("test.png", {model, extra});
  ASSERT_TRUE(r.path);
  EXPECT_EQ(*r.path, model / "test.png");
  EXPECT_TRUE(r.message.empty()) << r.message;
  // Only case-insensitively: the message says how it was found.
  r = resolveTexture("Test.Png", {model, extra});
  ASSERT_TRUE(r.path);
  EXPECT_EQ(*r.path, model / "test.png");
  EXPECT_NE(r.message.find("case-insensitively"), std::string::npos) << r.message;
  // Only by the 8.3 form.
  r = resolveTexture("UVTRANSF.PNG", {model});
  ASSERT_TRUE(r.path);
  EXPECT_EQ(*r.path, model / "UVTransformTestImg.png");
  EXPECT_NE(r.message.find("8.3"), std::string::npos) << r.message;
  // Not there at all.
  r = resolveTexture("missing.png", {model, extra});
  EXPECT_FALSE(r.path);
  EXPECT_FALSE(r.refused);
  EXPECT_NE(r.message.find("not found"), std::string::npos) << r.message;
}

TEST(ResolveTexture, WindowsShortNameWithTilde) {
  TempDir t("tilde");
  writeImage(t.root / "beretta_grip.jpg", "b");
  writeImage(t.root / "beretta_slide.jpg", "c");
  const TextureLookup r = resolveTexture("BERETT~1.JPG", {t.root});
  ASSERT_TRUE(r.path);
  EXPECT_EQ(*r.path, t.root / "beretta_grip.jpg");              // several candidates: the first in byte order
  EXPECT_FALSE(resolveTexture("BERETT~1.PNG", {t.root}).path);  // the extension must match
  EXPECT_FALSE(resolveTexture("BERETT~X.JPG", {t.root}).path);  // '~' must be followed by digits
}

TEST(ResolveTexture, SubFoldersWithEitherSeparatorAndAnyCase) {
  TempDir t("sub");
  writeImage(t.root / "Maps" / "Wood.png", "w");
  for (const char* name : {"Maps/Wood.png", "maps\\wood.png", "MAPS/WOOD.PNG", "./maps//wood.png"}) {
    const TextureLookup r = resolveTexture(name, {t.root});
    ASSERT_TRUE(r.path) << name << ": " << r.message;
    EXPECT_EQ(*r.path, t.root / "Maps" / "Wood.png") << name;
  }
  EXPECT_FALSE(resolveTexture("maps", {t.root}).path);  // a folder is not a texture
}

TEST(ResolveTexture, RefusesEveryEscapeEvenWhenTheTargetExists) {
  TempDir t("resolve");
  const fs::path model = t.root / "model";
  writeImage(t.root / "secret.png", "SECRET");
  writeImage(model / "ok.png", "OK");
  writeImage(model / "maps" / "wood.png", "WOOD");
  const std::string abs = (t.root / "secret.png").string();
  const std::vector<std::string> hostile = {"../secret.png",
                                            "..\\secret.png",
                                            "maps/../../secret.png",
                                            "maps\\..\\..\\secret.png",
                                            abs,
                                            "/etc/passwd",
                                            "\\\\server\\share\\secret.png",
                                            "\\secret.png",
                                            "C:secret.png",
                                            "C:\\secret.png",
                                            "c:/secret.png",
                                            std::string("ok.png\0../secret.png", 20),
                                            std::string("\0", 1),
                                            "",
                                            "..",
                                            "./../secret.png"};
  for (const auto& name : hostile) {
    const TextureLookup r = resolveTexture(name, {model});
    EXPECT_FALSE(r.path.has_value()) << "'" << name << "' resolved to " << r.path.value_or("");
    EXPECT_TRUE(r.refused) << "'" << name << "': " << r.message;
  }
  // Controls: legitimate names are found (so the refusals above are not just "not found").
  EXPECT_TRUE(resolveTexture("OK.PNG", {model}).path.has_value());
  EXPECT_TRUE(resolveTexture("maps\\wood.png", {model}).path.has_value());
  EXPECT_TRUE(resolveTexture("maps/wood.png", {model}).path.has_value());
}

TEST(ResolveTexture, RefusesASymlinkLeadingOutside) {
  TempDir t("symlink");
  const fs::path model = t.root / "model";
  writeImage(t.root / "secret.png", "SECRET");
  writeImage(model / "inside.png", "IN");
  fs::create_symlink(t.root / "secret.png", model / "link.png");
  fs::create_symlink(model / "inside.png", model / "alias.png");
  fs::create_directory_symlink(t.root, model / "up");
  EXPECT_FALSE(resolveTexture("link.png", {model}).path.has_value());
  EXPECT_TRUE(resolveTexture("link.png", {model}).refused);
  EXPECT_FALSE(resolveTexture("up/secret.png", {model}).path.has_value());
  EXPECT_FALSE(resolveTexture("UP/SECRET.PNG", {model}).path.has_value());
  // Control: a link that stays inside the folder is followed.
  EXPECT_TRUE(resolveTexture("alias.png", {model}).path.has_value());
}

}  // namespace
}  // namespace p3ds
