// Image I/O: the 8-bit rule of docs/SCENE.md, PNG and EXR round trips with metadata, mip-maps and
// filtering against hand-computed values, and the lean start-up (PNG never loads OpenImageIO).
#include "image/image.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <vector>

#include "core/atomic_file.h"
#include "core/file.h"
#include "image/texture.h"

namespace p3ds {
namespace {

std::filesystem::path tempDir() {
  auto d = std::filesystem::temp_directory_path() / ("p3ds_image_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

TEST(ToByte, ClampScaleRound) {
  EXPECT_EQ(toByte(0.0f), 0);
  EXPECT_EQ(toByte(-3.0f), 0);
  EXPECT_EQ(toByte(1.0f), 255);
  EXPECT_EQ(toByte(7.5f), 255);
  EXPECT_EQ(toByte(std::nanf("")), 0);
  // 0.5·255 = 127.5 rounds up; 1/255 is exactly 1; 0.4/255 rounds to 0, 0.6/255 to 1.
  EXPECT_EQ(toByte(0.5f), 128);
  EXPECT_EQ(toByte(1.0f / 255.0f), 1);
  EXPECT_EQ(toByte(0.4f / 255.0f), 0);
  EXPECT_EQ(toByte(0.6f / 255.0f), 1);
  EXPECT_EQ(toByte(200.49f / 255.0f), 200);
}

// The vectorised conversion agrees with lround(clamp(v)·255) — computed here in double, as
// the reference — on 2.8 M floats spread over [0, 1] and on the values outside it.
TEST(ToByte, ArrayConversionMatchesRoundingOfEveryValue) {
  std::vector<float> in;
  for (uint32_t bits = 0; bits <= 0x3F800000u; bits += 389) {
    float f;
    std::memcpy(&f, &bits, sizeof f);
    in.push_back(f);
  }
  for (int k = 0; k <= 255; ++k) {  // the halves between bytes, and their float neighbours
    const float h = (static_cast<float>(k) + 0.5f) / 255.0f;
    in.insert(in.end(), {h, std::nextafter(h, 0.0f), std::nextafter(h, 1.0f)});
  }
  in.insert(in.end(), {-0.0f, -1e-30f, -5.0f, 1.0f, 1.0000001f, 3e38f, std::numeric_limits<float>::infinity(),
                       -std::numeric_limits<float>::infinity(), std::nanf(""), 0.49999997f / 255.0f});
  std::vector<uint8_t> out(in.size());
  toBytes(in.data(), out.data(), in.size());
  size_t bad = 0;
  for (size_t i = 0; i < in.size(); ++i) {
    const float v = in[i];
    const long want = !(v > 0.0f) ? 0 : (v >= 1.0f ? 255 : std::lround(static_cast<double>(v * 255.0f)));
    if (out[i] != want || out[i] != toByte(v)) ++bad;
  }
  EXPECT_EQ(bad, 0u) << "of " << in.size();
}

TEST(Png, RoundTripWithTextChunks) {
  ImageF img(5, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x)
      img.set(x, y, glm::vec3(static_cast<float>(x) / 4.0f, static_cast<float>(y) / 2.0f, 2.0f));
  std::vector<uint8_t> bytes;
  ASSERT_EQ(encodePng(img, {{"phong3ds:spp", "16"}, {"Software", "phong3ds"}}, bytes), "");
  ImageF back;
  ImageMetadata meta;
  ASSERT_EQ(decodePng(bytes, back, &meta), "");
  ASSERT_EQ(back.width, 5);
  ASSERT_EQ(back.height, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) {
      const glm::vec3 c = back.at(x, y);
      EXPECT_FLOAT_EQ(c.x * 255.0f, static_cast<float>(toByte(static_cast<float>(x) / 4.0f)));
      EXPECT_FLOAT_EQ(c.y * 255.0f, static_cast<float>(toByte(static_cast<float>(y) / 2.0f)));
      EXPECT_FLOAT_EQ(c.z, 1.0f);  // 2.0 clamps to 255
    }
  ASSERT_EQ(meta.size(), 2u);
  EXPECT_EQ(meta[0].first, "phong3ds:spp");
  EXPECT_EQ(meta[0].second, "16");
}

TEST(Png, RejectsGarbage) {
  ImageF out;
  EXPECT_NE(decodePng(std::vector<uint8_t>{1, 2, 3}, out), "");
  std::vector<uint8_t> bytes;
  ASSERT_EQ(encodePng(ImageF(4, 4, glm::vec3(0.5f)), {}, bytes), "");
  bytes.resize(bytes.size() / 2);  // truncated
  EXPECT_NE(decodePng(bytes, out), "");
}

TEST(Png, WritingNeverLoadsOpenImageIO) {
  // In a child process, so the answer does not depend on which tests ran before.
  const auto dir = tempDir();
  pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::string e = writeImage(dir / "lean.png", ImageF(8, 8, glm::vec3(0.3f)));
    ::_exit(!e.empty() ? 2 : (oiioPluginLoaded() ? 1 : 0));
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: the plugin was loaded, 2: the PNG was not written";
  EXPECT_TRUE(std::filesystem::exists(dir / "lean.png"));
  std::filesystem::remove_all(dir);
}

TEST(Exr, RoundTripKeepsUnclampedFloatsAndAttributes) {
  const auto dir = tempDir();
  ImageF img(4, 2);
  img.set(0, 0, glm::vec3(3.5f, -0.25f, 1e-3f));
  img.set(3, 1, glm::vec3(0.123456789f, 100.0f, 0.5f));
  img.set(1, 1, glm::vec3(std::nanf(""), INFINITY, 0.0f));
  ASSERT_EQ(writeImage(dir / "x.exr", img, {{"phong3ds:seed", "981"}}), "") << oiioPluginStatus();
  EXPECT_TRUE(oiioPluginLoaded());
  ImageF back;
  ImageMetadata meta;
  ASSERT_EQ(readExr(dir / "x.exr", back, &meta), "");
  ASSERT_EQ(back.width, 4);
  ASSERT_EQ(back.height, 2);
  EXPECT_EQ(back.at(0, 0), glm::vec3(3.5f, -0.25f, 1e-3f));  // 32-bit float: bit exact
  EXPECT_EQ(back.at(3, 1), glm::vec3(0.123456789f, 100.0f, 0.5f));
  EXPECT_EQ(back.at(1, 1), glm::vec3(0.0f));  // NaN and Inf never reach a file
  bool found = false;
  for (const auto& [k, v] : meta)
    if (k == "phong3ds:seed" && v == "981") found = true;
  EXPECT_TRUE(found);
  std::filesystem::remove_all(dir);
}

TEST(WriteImage, UnknownExtensionAndInputProtection) {
  const auto dir = tempDir();
  EXPECT_NE(writeImage(dir / "x.jpg", ImageF(2, 2)), "");
  EXPECT_FALSE(std::filesystem::exists(dir / "x.jpg"));
  // An output that is one of the inputs is refused and the input survives.
  ASSERT_EQ(writeFileAtomic(dir / "in.png", std::string("not an image")), "");
  EXPECT_NE(writePng(dir / "in.png", ImageF(2, 2), {}, {dir / "in.png"}), "");
  std::vector<uint8_t> bytes;
  std::string err;
  ASSERT_TRUE(readFile(dir / "in.png", bytes, err));
  EXPECT_EQ(std::string(bytes.begin(), bytes.end()), "not an image");
  std::filesystem::remove_all(dir);
}

TEST(MipTexture, PyramidAveragesBoxes) {
  ImageF base(4, 2);
  // Row 0: 0 1 2 3, row 1: 4 5 6 7 (red channel).
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) base.set(x, y, glm::vec3(static_cast<float>(y * 4 + x), 0.0f, 1.0f));
  MipTexture t(base);
  ASSERT_EQ(t.levelCount(), 3u);  // 4×2, 2×1, 1×1
  EXPECT_EQ(t.level(1).width, 2);
  EXPECT_EQ(t.level(1).height, 1);
  EXPECT_FLOAT_EQ(t.level(1).at(0, 0).x, (0 + 1 + 4 + 5) / 4.0f);
  EXPECT_FLOAT_EQ(t.level(1).at(1, 0).x, (2 + 3 + 6 + 7) / 4.0f);
  EXPECT_FLOAT_EQ(t.level(2).at(0, 0).x, 3.5f);
}

TEST(MipTexture, BilinearAtTexelCentresAndBetween) {
  ImageF base(2, 2);
  base.set(0, 0, glm::vec3(1, 0, 0));  // top-left
  base.set(1, 0, glm::vec3(0, 1, 0));  // top-right
  base.set(0, 1, glm::vec3(0, 0, 1));  // bottom-left
  base.set(1, 1, glm::vec3(1, 1, 1));  // bottom-right
  MipTexture t(base);
  // V up: texel row 0 (top) is at v = 0.75.
  EXPECT_EQ(t.bilinear(0, {0.25f, 0.75f}, TexWrap::Clamp), glm::vec3(1, 0, 0));
  EXPECT_EQ(t.bilinear(0, {0.75f, 0.25f}, TexWrap::Clamp), glm::vec3(1, 1, 1));
  const glm::vec3 mid = t.bilinear(0, {0.5f, 0.5f}, TexWrap::Clamp);
  EXPECT_NEAR(mid.x, 0.5f, 1e-6f);
  EXPECT_NEAR(mid.y, 0.5f, 1e-6f);
  EXPECT_NEAR(mid.z, 0.5f, 1e-6f);
  // Halfway between the two top texels.
  const glm::vec3 top = t.bilinear(0, {0.5f, 0.75f}, TexWrap::Clamp);
  EXPECT_NEAR(top.x, 0.5f, 1e-6f);
  EXPECT_NEAR(top.y, 0.5f, 1e-6f);
  // Wrap: u = 1.25 is u = 0.25; mirror: u = 1.25 is u = 0.75; clamp: u = 1.25 is the edge.
  EXPECT_EQ(t.bilinear(0, {1.25f, 0.75f}, TexWrap::Repeat), glm::vec3(1, 0, 0));
  EXPECT_EQ(t.bilinear(0, {1.25f, 0.75f}, TexWrap::Mirror), glm::vec3(0, 1, 0));
  EXPECT_EQ(t.bilinear(0, {1.25f, 0.75f}, TexWrap::Clamp), glm::vec3(0, 1, 0));
  EXPECT_EQ(t.bilinear(0, {-0.75f, 0.75f}, TexWrap::Repeat), glm::vec3(1, 0, 0));
  // Trilinear: lod 1 is the 1×1 average, lod 0.5 halfway.
  const glm::vec3 avg = t.sample({0.25f, 0.75f}, 1.0f, TexWrap::Repeat);
  EXPECT_NEAR(avg.x, 0.5f, 1e-6f);
  EXPECT_NEAR(avg.z, 0.5f, 1e-6f);
  const glm::vec3 half = t.sample({0.25f, 0.75f}, 0.5f, TexWrap::Repeat);
  EXPECT_NEAR(half.x, 0.75f, 1e-6f);
  EXPECT_NEAR(half.y, 0.25f, 1e-6f);
}

// The box of the pixels text changed against a uniform background (x1, y1 inclusive).
struct Ink {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  size_t pixels = 0;
};
Ink inkOf(const ImageF& img, glm::vec3 background) {
  Ink ink;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (img.at(x, y) != background) {
        ink.x0 = std::min(ink.x0, x), ink.x1 = std::max(ink.x1, x);
        ink.y0 = std::min(ink.y0, y), ink.y1 = std::max(ink.y1, y);
        ++ink.pixels;
      }
  return ink;
}

// "Phong" at 18 px, baseline-left at (4, 26): the glyphs sit on the baseline ('P' and 'h' rise
// about 0.73 em above it, 'g' descends below it), start at the origin and are several em wide
// but less than one em per letter; each covered pixel is coverage × the colour.
TEST(Text, GlyphsSitOnTheBaselineInTheRequestedColour) {
  const glm::vec3 black(0.0f), color(1.0f, 0.5f, 0.25f);
  ImageF img(120, 40, black);
  const std::string e = drawText(img, 4, 26, "Phong", 18, color);
  if (!e.empty() && e.find("font") != std::string::npos) GTEST_SKIP() << "no font: " << e;
  ASSERT_EQ(e, "");
  const Ink ink = inkOf(img, black);
  ASSERT_GT(ink.pixels, 0u);
  EXPECT_GE(ink.x0, 4);  // no glyph reaches left of its origin ('P' has a left side bearing)
  EXPECT_LE(ink.x0, 4 + 4);
  EXPECT_GT(ink.x1 - ink.x0 + 1, 2 * 18);  // five letters: wider than 2 em …
  EXPECT_LT(ink.x1 - ink.x0 + 1, 5 * 18);  // … and narrower than 1 em each
  EXPECT_GE(ink.y0, 26 - 18);              // nothing higher than the font size above the baseline
  EXPECT_LE(ink.y0, 26 - 10);              // the cap of 'P', the ascender of 'h'
  EXPECT_GT(ink.y1, 26);                   // the descender of 'g'
  EXPECT_LE(ink.y1, 26 + 6);
  float peak = 0.0f;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const glm::vec3 p = img.at(x, y);
      peak = std::max(peak, p.x);
      EXPECT_NEAR(p.y, 0.5f * p.x, 1e-5f) << x << "," << y;
      EXPECT_NEAR(p.z, 0.25f * p.x, 1e-5f) << x << "," << y;
    }
  EXPECT_GT(peak, 0.9f);  // the stems of P and h are wider than a pixel: fully covered somewhere
}

TEST(Text, OnlyTheGlyphsChangeAndLongerTextReachesFurther) {
  const glm::vec3 grey(0.2f);
  ImageF one(120, 40, grey), five(120, 40, grey);
  const std::string e = drawText(one, 4, 26, "P", 18, glm::vec3(1.0f));
  if (!e.empty() && e.find("font") != std::string::npos) GTEST_SKIP() << "no font: " << e;
  ASSERT_EQ(e, "");
  ASSERT_EQ(drawText(five, 4, 26, "Phong", 18, glm::vec3(1.0f)), "");
  const Ink a = inkOf(one, grey), b = inkOf(five, grey);
  ASSERT_GT(a.pixels, 0u);
  EXPECT_EQ(a.x0, b.x0);  // the same first glyph at the same place
  EXPECT_LT(a.x1 + 18, b.x1);
  EXPECT_GT(b.pixels, 2 * a.pixels);
  // White over grey: every pixel between the two; the first glyph's pixels are the same in both.
  for (int y = 0; y < five.height; ++y)
    for (int x = 0; x < five.width; ++x) {
      const glm::vec3 p = five.at(x, y);
      EXPECT_GE(p.x, 0.2f - 1e-6f);
      EXPECT_LE(p.x, 1.0f + 1e-6f);
      if (x <= a.x1 - 2) {  // left of where the second glyph may start
        EXPECT_EQ(p, one.at(x, y)) << x << "," << y;
      }
    }
  // Text outside the image draws nothing and is not an error.
  ImageF off(40, 20, grey);
  EXPECT_EQ(drawText(off, 200, 10, "Phong", 18, glm::vec3(1.0f)), "");
  EXPECT_EQ(inkOf(off, grey).pixels, 0u);
}

}  // namespace
}  // namespace p3ds
