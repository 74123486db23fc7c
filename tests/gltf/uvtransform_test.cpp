// KHR_texture_transform on Assimp's UVTransformTest files: for every vertex, the texture
// coordinate glTF ends up sampling (TEXCOORD_0 through the written transform, or the baked
// TEXCOORD_n) must equal 3ds Max's lookup (model/mapping.h applyUvTransform) in glTF's V-down
// space; and the transform must say what the file name says (scale, rotation).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>

#include "converters/3ds2gltf/convert.h"
#include "gltf/uv_transform.h"
#include "import/material.h"
#include "model/mapping.h"
#include "reader/reader.h"
#include "support/gltf_read.h"

namespace fs = std::filesystem;
using namespace p3ds;

namespace {

TextureMap uvMap(glm::vec2 scale, glm::vec2 offset, float deg, Tiling t = Tiling::Wrap) {
  TextureMap m;
  m.file = "t.png";
  m.uv_scale = scale;
  m.uv_offset = offset;
  m.uv_rotation_deg = deg;
  m.tiling = t;
  return m;
}

// The glTF pipeline: uv_g = (u, 1 − v); t_g = offset + Rot_g(r)·diag(s)·uv_g; the texel is at
// (t_g.x, t_g.y from the top). Ours: t = A·uv + b; texel at (t.x, 1 − t.y from the top).
glm::dvec2 viaKhr(const KhrTextureTransform& k, glm::dvec2 uv) {
  const glm::dvec2 g(uv.x, 1.0 - uv.y);
  const double c = std::cos(static_cast<double>(k.rotation)), s = std::sin(static_cast<double>(k.rotation));
  const double x = static_cast<double>(k.scale.x) * g.x, y = static_cast<double>(k.scale.y) * g.y;
  return {c * x + s * y + static_cast<double>(k.offset.x), -s * x + c * y + static_cast<double>(k.offset.y)};
}

TEST(UvTransform, KhrTextureTransformReproducesTheLookup) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> U(-3, 3), A(-360, 360);
  int representable = 0;
  for (int i = 0; i < 2000; ++i) {
    // Half uniform scales (any angle), half non-uniform at multiples of 90°.
    const bool uniform = i % 2 == 0;
    const float s = U(rng);
    const glm::vec2 scale = uniform ? glm::vec2(s == 0 ? 1 : s, (i % 4 == 0 ? 1 : -1) * (s == 0 ? 1 : s))
                                    : glm::vec2(U(rng), U(rng));
    const float deg = uniform ? A(rng) : 90.0f * static_cast<float>(static_cast<int>(A(rng)) / 90);
    const TextureMap m = uvMap(scale, {U(rng), U(rng)}, deg, i % 3 == 0 ? Tiling::Mirror : Tiling::Wrap);
    const auto k = khrTextureTransform(m);
    ASSERT_TRUE(k.has_value()) << "scale " << scale.x << "," << scale.y << " deg " << deg;
    ++representable;
    const UvAffine a = uvAffine(m);
    for (glm::dvec2 uv : {glm::dvec2(0, 0), glm::dvec2(1, 0), glm::dvec2(0, 1), glm::dvec2(0.3, 0.8)}) {
      const glm::dvec2 t = a.apply(uv);
      const glm::dvec2 tg = viaKhr(*k, uv);
      EXPECT_NEAR(tg.x, t.x, 1e-4 * (1 + std::abs(t.x)));
      EXPECT_NEAR(tg.y, 1.0 - t.y, 1e-4 * (1 + std::abs(t.y)));
    }
  }
  EXPECT_EQ(representable, 2000);
  // Non-uniform tiling with a rotation that is not a multiple of 90°: 3ds Max's S·R has no
  // KHR_texture_transform (R·S) equivalent.
  EXPECT_FALSE(khrTextureTransform(uvMap({1, 2}, {0, 0.9f}, -72)).has_value());
  // toGltfUvSpace is the conjugation by the V flip.
  const UvAffine a = uvAffine(uvMap({1, 2}, {0.1f, 0.9f}, -72));
  const UvAffine g = toGltfUvSpace(a);
  const glm::dvec2 uv(0.3, 0.6);
  const glm::dvec2 t = a.apply(uv), tg = g.apply({uv.x, 1.0 - uv.y});
  EXPECT_NEAR(tg.x, t.x, 1e-12);
  EXPECT_NEAR(tg.y, 1.0 - t.y, 1e-12);
}

TEST(UvTransform, UVTransformTestFilesMatch3dsMaxLookup) {
  const fs::path dir = fs::path(P3DS_CORPUS_DIR) / "assimp/test/models/3DS/UVTransformTest";
  if (!fs::is_directory(dir)) GTEST_SKIP() << "corpus not found at " << dir << "; skipped";
  const fs::path out = fs::temp_directory_path() / ("p3ds_uvt_" + std::to_string(::getpid()));
  fs::create_directories(out);
  size_t files = 0, checked = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::string ext = e.path().extension().string();
    if (ext != ".3DS" && ext != ".3ds") continue;
    SCOPED_TRACE(e.path().filename().string());
    const fs::path o = out / (e.path().stem().string() + ".glb");
    ConvertResult r = convertFile(e.path(), o, {});
    ASSERT_EQ(r.code, kExitOk) << r.error;
    ReadResult rr = read3dsFile(e.path());
    Diagnostics d;
    Material m = mapMaterial(rr.file.materials.at(0), d);
    ASSERT_TRUE(m.map(MapChannel::Diffuse).has_value());
    const TextureMap& tm = *m.map(MapChannel::Diffuse);
    testgltf::Gltf g = testgltf::load(o);
    const auto& tex = g.doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"];
    ASSERT_TRUE(tex.is_object()) << "texture UVTRANSF.PNG should be found by its 8.3 name";
    const int tc = tex.value("texCoord", 0);
    const auto& kt =
        tex.contains("extensions") ? tex["extensions"]["KHR_texture_transform"] : nlohmann::json();
    for (const auto& p : g.doc["meshes"][0]["primitives"]) {
      std::vector<double> uv0 = g.accessor(p["attributes"]["TEXCOORD_0"].get<int>());
      std::vector<double> uvk =
          tc ? g.accessor(p["attributes"]["TEXCOORD_" + std::to_string(tc)].get<int>()) : uv0;
      for (size_t v = 0; v * 2 < uv0.size(); ++v) {
        // 3ds Max: t = lookup(uv_3ds), uv_3ds = (u_g, 1 − v_g); glTF samples (t.x, 1 − t.y).
        glm::vec2 t = applyUvTransform(
            tm, glm::vec2(static_cast<float>(uv0[v * 2]), 1.0f - static_cast<float>(uv0[v * 2 + 1])));
        double want_u = t.x, want_v = 1.0 - static_cast<double>(t.y);
        double got_u = uvk[v * 2], got_v = uvk[v * 2 + 1];
        if (tc == 0 && kt.is_object()) {
          const double rot = kt.value("rotation", 0.0), c = std::cos(rot), s = std::sin(rot);
          const double sx = kt["scale"][0], sy = kt["scale"][1], ox = kt["offset"][0], oy = kt["offset"][1];
          const double u = uv0[v * 2], w = uv0[v * 2 + 1];
          got_u = ox + c * sx * u + s * sy * w;
          got_v = oy - s * sx * u + c * sy * w;
        }
        EXPECT_NEAR(got_u, want_u, 1e-4);
        EXPECT_NEAR(got_v, want_v, 1e-4);
        ++checked;
      }
    }
    // The file name's own statement, where the transform was not baked.
    const std::string name = e.path().filename().string();
    if (tc == 0 && name.find("mirror") == std::string::npos) {
      if (name.find("ScaleUV2x") != std::string::npos) {
        ASSERT_TRUE(kt.is_object());
        EXPECT_NEAR(std::abs(kt["scale"][0].get<double>()), 2.0, 1e-6);
        EXPECT_NEAR(std::abs(kt["scale"][1].get<double>()), 2.0, 1e-6);
      }
      // "Rotate<degrees>" in the file name (a scan, not std::regex: GCC 12 warns falsely inside it).
      if (const size_t at = name.find("Rotate"); at != std::string::npos) {
        size_t used = 0;
        const double deg = static_cast<double>(
            std::stol(name.substr(at + 6), &used));  // integer degrees: "Rotate45.3DS" is 45
        ASSERT_GT(used, 0u);
        ASSERT_TRUE(kt.is_object());
        EXPECT_NEAR(std::abs(kt.value("rotation", 0.0)), std::abs(deg) * std::numbers::pi / 180.0, 1e-5);
      }
    }
    ++files;
  }
  fs::remove_all(out);
  EXPECT_EQ(files, 12u);
  EXPECT_GT(checked, 100u);
}

}  // namespace
