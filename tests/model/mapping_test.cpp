// The canonical material's defaults, texel combination and the UV convention (model/mapping.h).
// Expected values come from the 3ds Max SDK defaults (docs/MODEL.md §4), the UVTransformTest
// file names (which state the transform their author set in 3ds Max), and hand algebra.
#include "model/mapping.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "core/diag.h"
#include "import/material.h"
#include "model/shading.h"
#include "reader/reader.h"

namespace p3ds {
namespace {

TEST(Defaults, NewStandardMaterial) {
  // 3ds Max SDK Reset(): ambient = diffuse = 0.588 (150/255), specular 0.9 (229/255), level 0,
  // glossiness 10 → 0.1, soften 0.1, self-illum 0, opacity 1, nothing two-sided; shader Phong
  // (our choice for the canonical default, docs/MODEL.md §2 and §4).
  const Material m;
  EXPECT_EQ(m.shader, Shader::Phong);
  EXPECT_NEAR(m.ambient.x, 0.588f, 0.001f);
  EXPECT_NEAR(m.diffuse.y, 0.588f, 0.001f);
  EXPECT_NEAR(m.specular.z, 0.898f, 0.001f);
  EXPECT_EQ(m.specular_level, 0.0f);
  EXPECT_FLOAT_EQ(m.glossiness, 0.1f);
  EXPECT_FLOAT_EQ(m.soften, 0.1f);
  EXPECT_EQ(m.k_mode, KMode::Soften);
  EXPECT_EQ(m.self_illum, 0.0f);
  EXPECT_FALSE(m.self_illum_color.has_value());
  EXPECT_EQ(m.opacity, 1.0f);
  EXPECT_FALSE(m.two_sided);
  EXPECT_FALSE(m.faceted);
  EXPECT_FALSE(m.wire);
  EXPECT_FALSE(m.exponent_override.has_value());
  for (const auto& map : m.maps) EXPECT_FALSE(map.has_value());
  // Default exponent: n = 2^(10·0.1) = 2; with level 0 the highlight path is off.
  EXPECT_NEAR(specularExponent(m), 2.0, 1e-6);
  EXPECT_EQ(prepare(m).path, SpecularPath::None);
  const TextureMap t;
  EXPECT_EQ(t.amount, 1.0f);
  EXPECT_EQ(t.uv_scale, glm::vec2(1.0f));
  EXPECT_EQ(t.uv_offset, glm::vec2(0.0f));
  EXPECT_EQ(t.uv_rotation_deg, 0.0f);
  EXPECT_EQ(t.tiling, Tiling::Wrap);
}

TEST(Blend, ColourScalarAndLevel) {
  // amount 0.5: base 0.2 → texel 1.0 gives 0.6; level 2 with texel 0.25 at amount 0.5:
  // 2·(0.5 + 0.5·0.25) = 1.25; mono of (0.3, 0.6, 0.9) = 0.6.
  EXPECT_NEAR(blendColorMap(glm::vec3(0.2f), glm::vec3(1.0f), 0.5f).x, 0.6f, 1e-6f);
  EXPECT_EQ(blendColorMap(glm::vec3(0.2f), glm::vec3(1.0f), 1.0f), glm::vec3(1.0f));
  EXPECT_EQ(blendColorMap(glm::vec3(0.2f), glm::vec3(1.0f), 0.0f), glm::vec3(0.2f));
  EXPECT_NEAR(blendScalarMap(1.0f, 0.0f, 0.25f), 0.75f, 1e-6f);
  EXPECT_NEAR(modulateLevel(2.0f, 0.25f, 0.5f), 1.25f, 1e-6f);
  EXPECT_NEAR(monoOf({0.3f, 0.6f, 0.9f}), 0.6f, 1e-6f);
}

// ---- UV transform ---------------------------------------------------------------------------

TextureMap uvMap(glm::vec2 scale, glm::vec2 offset, float deg, Tiling t = Tiling::Wrap) {
  TextureMap m;
  m.file = "t.png";
  m.uv_scale = scale;
  m.uv_offset = offset;
  m.uv_rotation_deg = deg;
  m.tiling = t;
  return m;
}

void expectVec(glm::vec2 a, glm::vec2 b, float tol = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
}

TEST(Uv, HandWorked) {
  // Identity.
  expectVec(applyUvTransform(uvMap({1, 1}, {0, 0}, 0), {0.3f, 0.7f}), {0.3f, 0.7f});
  // Offset U 0.25: t = uv − O; the texel at uv 0.5 is t 0.25 (the map moved right by 0.25).
  expectVec(applyUvTransform(uvMap({1, 1}, {0.25f, 0}, 0), {0.5f, 0.5f}), {0.25f, 0.5f});
  // Tiling 2 about the centre: uv (0.75, 0.5) → 2·(0.25, 0) + 0.5 = (1.0, 0.5); centre fixed.
  expectVec(applyUvTransform(uvMap({2, 2}, {0, 0}, 0), {0.75f, 0.5f}), {1.0f, 0.5f});
  expectVec(applyUvTransform(uvMap({2, 2}, {0, 0}, 0), {0.5f, 0.5f}), {0.5f, 0.5f});
  // W = 90°: (uv − c) = (0.25, 0) → Rot(90°) → (0, 0.25) → (0.5, 0.75).
  expectVec(applyUvTransform(uvMap({1, 1}, {0, 0}, 90), {0.75f, 0.5f}), {0.5f, 0.75f});
  // Scale after rotation: S=(1,2), W=90°: (0.25, 0) → (0, 0.25) → (0, 0.5) → (0.5, 1.0).
  expectVec(applyUvTransform(uvMap({1, 2}, {0, 0}, 90), {0.75f, 0.5f}), {0.5f, 1.0f});
  // Mirror doubles about the origin: uv (0.75, 0.25) → t = (1.5, 0.5) → tri → (0.5, 0.5).
  const TextureMap mir = uvMap({1, 1}, {0, 0}, 0, Tiling::Mirror);
  expectVec(applyUvTransform(mir, {0.75f, 0.25f}), {1.5f, 0.5f});
  expectVec(*textureLookupUv(mir, {0.75f, 0.25f}), {0.5f, 0.5f});
  expectVec(*textureLookupUv(mir, {0.9f, 0.1f}), {0.2f, 0.2f});
  // Wrap: t = 1.25 → 0.25; −0.25 → 0.75.
  expectVec(*wrapUv(Tiling::Wrap, {1.25f, -0.25f}), {0.25f, 0.75f});
  // Clamp: outside → no texel.
  EXPECT_FALSE(wrapUv(Tiling::Clamp, {1.25f, 0.5f}).has_value());
  EXPECT_FALSE(wrapUv(Tiling::Clamp, {0.5f, -0.01f}).has_value());
  expectVec(*wrapUv(Tiling::Clamp, {0.5f, 0.25f}), {0.5f, 0.25f});
  EXPECT_FALSE(wrapUv(Tiling::Wrap, {NAN, 0.5f}).has_value());
}

// ---- the UVTransformTest files --------------------------------------------------------------

#ifndef P3DS_CORPUS_DIR
#define P3DS_CORPUS_DIR ""
#endif

struct UvCase {
  const char* file;
  glm::vec2 scale, offset;  // as the file name states them (3ds Max's U/V Tiling and Offset)
  float deg;                // W angle as named
  Tiling tiling;
};

TEST(UvCorpus, FileNamesStateTheCanonicalValues) {
  const std::filesystem::path dir =
      std::filesystem::path(P3DS_CORPUS_DIR) / "assimp/test/models/3DS/UVTransformTest";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "corpus not found at " << dir;
  // "clampUV" = tiling off, "mirror…" = mirror bit; the angle and offsets as named.
  const UvCase cases[] = {
      {"UVTransform_Normal.3DS", {1, 1}, {0, 0}, 0, Tiling::Wrap},
      {"UVTransform_OffsetUV0.5.3DS", {1, 1}, {0.5f, 0.5f}, 0, Tiling::Wrap},
      {"UVTransform_OffsetUV0.5-clampUV.3DS", {1, 1}, {0.5f, 0.5f}, 0, Tiling::Clamp},
      {"UVTransform_OffsetUV0.5-mirrorUV.3DS", {1, 1}, {0.5f, 0.5f}, 0, Tiling::Mirror},
      {"UVTransform_ScaleUV2x.3DS", {2, 2}, {0, 0}, 0, Tiling::Wrap},
      {"UVTransform_ScaleUV2x_Rotate45.3DS", {2, 2}, {0, 0}, 45, Tiling::Wrap},
      {"UVTransform_OffsetU0.56V0.5_ScaleU10V2_Rotate45.3DS", {10, 2}, {0.56f, 0.5f}, 45, Tiling::Wrap},
      {"UVTransform_OffsetU0.5_ScaleUV2_Rotate45_clampUV.3DS", {2, 2}, {0.5f, 0}, 45, Tiling::Clamp},
      {"UVTransform_ScaleUV1-2_OffsetUV0-0.9_Rotate-72_mirrorU.3ds", {1, 2}, {0, 0.9f}, -72, Tiling::Mirror},
      {"UVTransform_ScaleUV10-2_OffsetUV10-mirrorUV.3DS", {10, 2}, {10, 10}, 0, Tiling::Mirror},
      {"UVTransform_Cube_ScaleUV2x_clampUV.3DS", {2, 2}, {0, 0}, 0, Tiling::Clamp},
  };
  for (const UvCase& c : cases) {
    SCOPED_TRACE(c.file);
    const ReadResult rr = read3dsFile(dir / c.file, ReadOptions::materialsOnly());
    ASSERT_TRUE(rr.ok);
    ASSERT_EQ(rr.file.materials.size(), 1u);
    Diagnostics d;
    const Material m = mapMaterial(rr.file.materials[0], d);
    const auto& t = m.map(MapChannel::Diffuse);
    ASSERT_TRUE(t.has_value());
    EXPECT_NEAR(t->uv_scale.x, c.scale.x, 1e-5f);
    EXPECT_NEAR(t->uv_scale.y, c.scale.y, 1e-5f);
    EXPECT_NEAR(t->uv_offset.x, c.offset.x, 1e-5f);
    EXPECT_NEAR(t->uv_offset.y, c.offset.y, 1e-5f);
    EXPECT_NEAR(t->uv_rotation_deg, c.deg, 1e-4f);
    EXPECT_EQ(t->tiling, c.tiling);
  }
}

TEST(UvCorpus, LookupMatchesTheReferenceRenders) {
  // Points read off corpus/assimp/test/models/ReferenceImages/UVTransform/*.png (the texture
  // UVTransformTestImg.png has 2×2 big squares: black at bottom-left and top-right, light at
  // top-left and bottom-right, its centre where the red bar starts):
  //  * OffsetUV0.5-clampUV: the texture's bottom-left corner sits at the quad's centre and the
  //    map covers only the upper-right quarter (grey base colour elsewhere).
  //  * ScaleUV2x_Rotate45: the quad's centre shows the texture's centre; the red bar (texture
  //    +U) runs towards the lower right — the map is turned clockwise by 45°.
  const TextureMap clampMap = uvMap({1, 1}, {0.5f, 0.5f}, 0, Tiling::Clamp);
  expectVec(*textureLookupUv(clampMap, {0.5f, 0.5f}), {0.0f, 0.0f});
  expectVec(*textureLookupUv(clampMap, {0.75f, 0.75f}), {0.25f, 0.25f});
  EXPECT_FALSE(textureLookupUv(clampMap, {0.25f, 0.25f}).has_value());
  EXPECT_FALSE(textureLookupUv(clampMap, {0.75f, 0.25f}).has_value());
  const TextureMap rot = uvMap({2, 2}, {0, 0}, 45);
  expectVec(*textureLookupUv(rot, {0.5f, 0.5f}), {0.5f, 0.5f});
  // A surface step along (+1, −1)/√2 from the centre (towards the lower right) moves along +U in
  // the texture: (uv − c) = (d, −d)/√2 → Rot(45°) → (d, 0) → ×2 → (2d, 0).
  const float dd = 0.05f;
  expectVec(applyUvTransform(rot, {0.5f + dd / std::sqrt(2.0f), 0.5f - dd / std::sqrt(2.0f)}),
            {0.5f + 2 * dd, 0.5f});
}

}  // namespace
}  // namespace p3ds
