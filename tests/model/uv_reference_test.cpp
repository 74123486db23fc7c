// The UV convention (model/mapping.h) against the reference renders of Assimp's UVTransformTest:
// each .3DS file is read, mapped, and its quad (UVs u = x, v = y over [0,1]²) is "rendered" with
// textureLookupUv and the test texture; pixels are classified black / light / red / grey-base
// and compared with corpus/assimp/test/models/ReferenceImages/UVTransform/*.png.
// libpng is used here only to read the fixtures (the model itself is standard C++ and GLM).
#include <gtest/gtest.h>
#include <png.h>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/diag.h"
#include "import/material.h"
#include "model/mapping.h"
#include "reader/reader.h"

#ifndef P3DS_CORPUS_DIR
#define P3DS_CORPUS_DIR ""
#endif

namespace p3ds {
namespace {

namespace fs = std::filesystem;

struct Rgba {
  int w = 0, h = 0;
  std::vector<uint8_t> px;  // RGBA8, rows from the top
  const uint8_t* at(int x, int y) const {
    return &px[(static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)) * 4];
  }
};

std::optional<Rgba> readPng(const fs::path& p) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, p.string().c_str())) return std::nullopt;
  img.format = PNG_FORMAT_RGBA;
  Rgba out;
  out.w = static_cast<int>(img.width);
  out.h = static_cast<int>(img.height);
  out.px.resize(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, out.px.data(), 0, nullptr)) return std::nullopt;
  return out;
}

enum Cls { kBlack = 0, kLight = 1, kRed = 2, kGrey = 3, kOther = -1 };

Cls classify(const uint8_t* p) {
  const int r = p[0], g = p[1], b = p[2];
  if (r > 150 && g < 90) return kRed;
  if (r < 70 && g < 70 && b < 70) return kBlack;
  if (r > 170 && g > 170 && b > 170) return kLight;
  if (r >= 90 && r <= 170 && std::abs(r - g) < 12 && std::abs(r - b) < 12) return kGrey;
  return kOther;
}

struct Case {
  const char* png;
  const char* file;  // the .3DS holding the map
  bool force_wrap;   // the render without mirror has no file of its own: use the mirror file, tiling Wrap
};

double agreement(const Rgba& ref, const Rgba& tex, const TextureMap& map) {
  // The quad: the bounding box of the opaque pixels (the renders have a transparent background).
  int x0 = ref.w, x1 = -1, y0 = ref.h, y1 = -1;
  for (int y = 0; y < ref.h; ++y)
    for (int x = 0; x < ref.w; ++x)
      if (ref.at(x, y)[3] > 128) {
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
  if (x1 <= x0 || y1 <= y0) return 0.0;
  long ok = 0, n = 0;
  for (int y = y0 + 2; y < y1 - 1; y += 2) {
    for (int x = x0 + 2; x < x1 - 1; x += 2) {
      const Cls want = ref.at(x, y)[3] > 128 ? classify(ref.at(x, y)) : kOther;
      if (want == kOther) continue;
      const glm::vec2 uv(static_cast<float>(x - x0) / static_cast<float>(x1 - x0),
                         1.0f - static_cast<float>(y - y0) / static_cast<float>(y1 - y0));
      const std::optional<glm::vec2> t = textureLookupUv(map, uv);
      Cls got = kGrey;  // no texel: the base (grey) colour shows
      if (t) {
        const int tx = std::clamp(static_cast<int>(t->x * static_cast<float>(tex.w)), 0, tex.w - 1);
        const int ty = std::clamp(static_cast<int>((1.0f - t->y) * static_cast<float>(tex.h)), 0, tex.h - 1);
        got = classify(tex.at(tx, ty));
      }
      ok += got == want;
      ++n;
    }
  }
  return n ? static_cast<double>(ok) / static_cast<double>(n) : 0.0;
}

TEST(UvReference, RendersAgreeWithTheReferenceImages) {
  const fs::path base = fs::path(P3DS_CORPUS_DIR) / "assimp/test/models";
  const fs::path refdir = base / "ReferenceImages/UVTransform", dir = base / "3DS/UVTransformTest";
  if (!fs::exists(refdir) || !fs::exists(dir)) GTEST_SKIP() << "corpus not found at " << base;
  const std::optional<Rgba> tex = readPng(dir / "UVTransformTestImg.png");
  ASSERT_TRUE(tex.has_value());
  const Case cases[] = {
      {"UVTransform_Normal.png", "UVTransform_Normal.3DS", false},
      {"UVTransform_OffsetUV0.5.png", "UVTransform_OffsetUV0.5.3DS", false},
      {"UVTransform_OffsetUV0.5-clampUV.png", "UVTransform_OffsetUV0.5-clampUV.3DS", false},
      {"UVTransform_OffsetUV0.5-mirrorUV.png", "UVTransform_OffsetUV0.5-mirrorUV.3DS", false},
      {"UVTransform_ScaleUV2x.png", "UVTransform_ScaleUV2x.3DS", false},
      {"UVTransform_ScaleUV2x_Rotate45.png", "UVTransform_ScaleUV2x_Rotate45.3DS", false},
      {"UVTransform_ScaleUV1-2_OffsetUV0-0.9_Rotate-72.png",
       "UVTransform_ScaleUV1-2_OffsetUV0-0.9_Rotate-72_mirrorU.3ds", true},
      {"UVTransform_ScaleUV1-2_OffsetUV0-0.9_Rotate-72_mirrorU.png",
       "UVTransform_ScaleUV1-2_OffsetUV0-0.9_Rotate-72_mirrorU.3ds", false},
      {"UVTransform_ScaleUV10-2_OffsetUV10-mirrorUV.png", "UVTransform_ScaleUV10-2_OffsetUV10-mirrorUV.3DS",
       false},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.png);
    const std::optional<Rgba> ref = readPng(refdir / c.png);
    ASSERT_TRUE(ref.has_value());
    const ReadResult rr = read3dsFile(dir / c.file, ReadOptions::materialsOnly());
    ASSERT_TRUE(rr.ok);
    ASSERT_FALSE(rr.file.materials.empty());
    Diagnostics d;
    const Material m = mapMaterial(rr.file.materials[0], d);
    ASSERT_TRUE(m.map(MapChannel::Diffuse).has_value());
    TextureMap map = *m.map(MapChannel::Diffuse);
    if (c.force_wrap) map.tiling = Tiling::Wrap;
    const double a = agreement(*ref, *tex, map);
    std::printf("[ uv       ] %-60s agreement %.3f\n", c.png, a);
    EXPECT_GE(a, 0.92);
    // Negative controls: the opposite sign of W, or no mirror doubling, must not fit where
    // they make a difference (so the agreement above is evidence, not an accident).
    if (map.uv_rotation_deg != 0.0f && std::abs(map.uv_rotation_deg) != 180.0f) {
      TextureMap flipped = map;
      flipped.uv_rotation_deg = -map.uv_rotation_deg;
      EXPECT_LT(agreement(*ref, *tex, flipped), 0.8) << "W sign";
    }
    if (map.uv_offset.y != 0.0f && map.uv_rotation_deg != 0.0f) {
      TextureMap flipped = map;
      flipped.uv_offset.y = -map.uv_offset.y;
      EXPECT_LT(agreement(*ref, *tex, flipped), 0.8) << "V offset sign";
    }
  }
}

}  // namespace
}  // namespace p3ds
