// Texture conversion to PNG (image.h convertToPng, the p3ds-texconv helper of texconv.h):
// fixtures written through OpenImageIO in BMP, TGA 24/32-bit, TIFF 8/16-bit and GIF; the PNG
// decoded by libpng must hold exactly the pixels that were written (and that OpenImageIO decodes
// from the source), with the source's depth and channels.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "image/image.h"
#include "image/texconv.h"
#include "support/pixel_pattern.h"

namespace p3ds {
namespace {

namespace fs = std::filesystem;
using fixtures::hashedPixels;

fs::path tempDir(const std::string& tag) {
  auto d = fs::temp_directory_path() / ("p3ds_texconv_test_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void expectSamePixels(const StoredImage& a, const StoredImage& b, const std::string& what) {
  EXPECT_EQ(a.width, b.width) << what;
  EXPECT_EQ(a.height, b.height) << what;
  EXPECT_EQ(a.channels, b.channels) << what;
  EXPECT_EQ(a.bits, b.bits) << what;
  ASSERT_EQ(a.data.size(), b.data.size()) << what;
  size_t differing = 0;
  for (size_t i = 0; i < a.data.size(); ++i) differing += a.data[i] != b.data[i];
  EXPECT_EQ(differing, 0u) << what << ": bytes that differ";
}

struct Case {
  const char* file;
  int channels, bits, levels;
  const char* format;
};

TEST(TextureConvert, EveryFormatGivesThePngOfExactlyItsPixels) {
  const fs::path dir = tempDir("formats");
  const std::vector<Case> cases = {
      {"rgb.bmp", 3, 8, 0, "BMP"},   {"rgb.tga", 3, 8, 0, "TGA"},      {"rgba.tga", 4, 8, 0, "TGA"},
      {"rgb.tif", 3, 8, 0, "TIFF"},  {"rgba16.tif", 4, 16, 0, "TIFF"}, {"grey16.tif", 1, 16, 0, "TIFF"},
      {"grey.tif", 1, 8, 0, "TIFF"}, {"palette.gif", 3, 8, 4, "GIF"},
  };
  for (const Case& c : cases) {
    const StoredImage src = hashedPixels(13, 7, c.channels, c.bits, c.levels);
    const fs::path file = dir / c.file;
    ASSERT_EQ(writeStoredImage(file, {src}), "") << c.file;
    StoredImage decoded;
    ASSERT_EQ(readStoredImage(file, decoded), "") << c.file;
    expectSamePixels(decoded, src, std::string(c.file) + " (OpenImageIO's decoding of the fixture)");

    PngConversion conv;
    ASSERT_EQ(convertToPng(file, conv), "") << c.file;
    EXPECT_EQ(conv.format, c.format) << c.file;
    EXPECT_EQ(conv.warning, "") << c.file;
    StoredImage png;
    ASSERT_EQ(decodeStoredPng(conv.png, png), "") << c.file;
    expectSamePixels(png, src, std::string(c.file) + " -> PNG");
  }
  fs::remove_all(dir);
}

TEST(TextureConvert, AGifOfSeveralFramesGivesItsFirstFrameAndAWarning) {
  const fs::path dir = tempDir("gif");
  const StoredImage f0 = hashedPixels(9, 5, 3, 8, 4, 1), f1 = hashedPixels(9, 5, 3, 8, 4, 2),
                    f2 = hashedPixels(9, 5, 3, 8, 4, 3);
  ASSERT_NE(f0.data, f1.data);
  const fs::path file = dir / "anim.gif";
  ASSERT_EQ(writeStoredImage(file, {f0, f1, f2}), "");
  PngConversion conv;
  ASSERT_EQ(convertToPng(file, conv), "");
  EXPECT_EQ(conv.warning, "has 3 frames; the first is used");
  StoredImage png;
  ASSERT_EQ(decodeStoredPng(conv.png, png), "");
  expectSamePixels(png, f0, "first frame");
  fs::remove_all(dir);
}

TEST(TextureConvert, UnreadableFilesAreErrorsNotImages) {
  const fs::path dir = tempDir("bad");
  std::ofstream(dir / "notes.tga") << "these are not pixels";
  PngConversion conv;
  EXPECT_NE(convertToPng(dir / "notes.tga", conv), "");
  EXPECT_TRUE(conv.png.empty());
  EXPECT_NE(convertToPng(dir / "absent.bmp", conv), "");
  fs::remove_all(dir);
}

// The helper gives the same bytes as the in-process conversion, one answer per file in order,
// errors for the files it cannot read, all in one spawn.
TEST(TextureConvert, TheHelperAnswersEveryFileOfABatchInOrder) {
  const fs::path dir = tempDir("helper");
  ASSERT_EQ(writeStoredImage(dir / "a.tga", {hashedPixels(6, 4, 4, 8)}), "");
  ASSERT_EQ(writeStoredImage(dir / "b.tif", {hashedPixels(5, 3, 3, 16)}), "");
  ASSERT_EQ(
      writeStoredImage(dir / "anim.gif", {hashedPixels(4, 4, 3, 8, 4, 1), hashedPixels(4, 4, 3, 8, 4, 2)}),
      "");
  std::ofstream(dir / "text.bmp") << "BM but not really";
  const std::vector<fs::path> files = {dir / "a.tga", dir / "text.bmp", dir / "b.tif", dir / "missing.tga",
                                       dir / "anim.gif"};
  const std::vector<TexconvResult> r = convertTexturesWithHelper(files);
  ASSERT_EQ(r.size(), files.size());
  for (size_t i : {size_t{0}, size_t{2}, size_t{4}}) {
    ASSERT_TRUE(r[i].ok) << files[i] << ": " << r[i].error;
    PngConversion local;
    ASSERT_EQ(convertToPng(files[i], local), "");
    EXPECT_EQ(r[i].png, local.png) << files[i];
    EXPECT_EQ(r[i].format, local.format) << files[i];
    EXPECT_EQ(r[i].warning, local.warning) << files[i];
  }
  EXPECT_EQ(r[0].format, "TGA");
  EXPECT_EQ(r[4].warning, "has 2 frames; the first is used");
  EXPECT_FALSE(r[1].ok);
  EXPECT_FALSE(r[1].error.empty());
  EXPECT_FALSE(r[3].ok);
  EXPECT_FALSE(r[3].error.empty());
  EXPECT_TRUE(convertTexturesWithHelper({}).empty());
  fs::remove_all(dir);
}

TEST(TextureConvert, AMissingHelperIsAnErrorThatSaysWhereItWasLookedFor) {
  const fs::path dir = tempDir("nohelper");
  ASSERT_EQ(writeStoredImage(dir / "a.tga", {hashedPixels(2, 2, 3, 8)}), "");
  const char* old = std::getenv("P3DS_TEXCONV");
  const std::string saved = old ? old : "";
  ::setenv("P3DS_TEXCONV", (dir / "no-such-helper").c_str(), 1);
  const std::vector<TexconvResult> r = convertTexturesWithHelper({dir / "a.tga"});
  if (old)
    ::setenv("P3DS_TEXCONV", saved.c_str(), 1);
  else
    ::unsetenv("P3DS_TEXCONV");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_FALSE(r[0].ok);
  EXPECT_NE(r[0].error.find("p3ds-texconv was not found"), std::string::npos) << r[0].error;
  EXPECT_NE(r[0].error.find((dir / "no-such-helper").string()), std::string::npos) << r[0].error;
  EXPECT_NE(r[0].error.find("P3DS_TEXCONV"), std::string::npos) << r[0].error;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace p3ds
