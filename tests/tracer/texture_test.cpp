// Texture maps on a mesh quad that exactly fills the image: expected texels by hand.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "image/image.h"
#include "tracer/render.h"

namespace p3ds {
namespace {

// The quad [-1,1]² at z = 0 with UVs (x+1)/2, (y+1)/2 seen head-on from (0,0,1) with a 90°
// field of view fills the image exactly: pixel i's centre has u = (i + 0.5)/W, v = 1 − (j + 0.5)/H.
Scene quadScene(int W, const std::string& dir, const std::string& tex) {
  Scene s;
  s.camera.eye = {0, 0, 1};
  s.camera.fov_deg = 90;
  s.image.width = s.image.height = W;
  s.image.spp = 1;
  s.ambient = glm::vec3(0.0f);
  LightDesc l;
  l.type = LightDesc::Type::Directional;
  l.direction = {0, 0, -1};
  s.lights.push_back(l);
  Material m;
  m.diffuse = glm::vec3(0.0f, 0.0f, 1.0f);
  m.specular_level = 0.0f;
  TextureMap map;
  map.file = tex;
  map.amount = 1.0f;
  m.map(MapChannel::Diffuse) = map;
  s.materials.push_back(m);
  TriMesh q;
  q.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  q.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  q.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  q.indices = {0, 1, 2, 0, 2, 3};
  q.primitives.push_back({0, 0, 6});
  s.meshes.push_back(q);
  ObjectDesc o;
  o.type = ObjectDesc::Type::Mesh;
  o.mesh = 0;
  s.objects.push_back(o);
  s.source_dir = dir;
  return s;
}

struct TempDir {
  std::filesystem::path path;
  TempDir() {
    path = std::filesystem::temp_directory_path() / ("p3ds_tex_" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
};

glm::vec3 texel4(int k, int r) {  // a 4×4 texture of distinct colours, (column k, row r from top)
  return glm::vec3(static_cast<float>(k) / 3.0f, static_cast<float>(r) / 3.0f, 0.2f);
}

TEST(Texture, DiffuseMapTexelsAtTexelCentres) {
  TempDir dir;
  ImageF tex(4, 4);
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) tex.set(k, r, texel4(k, r));
  ASSERT_EQ(writePng(dir.path / "Tex.png", tex), "");
  // The material names it in upper case, as old .3ds files do: resolved case-insensitively.
  Scene s = quadScene(12, dir.path.string(), "TEX.PNG");
  RenderOptions opt;
  RenderResult r;
  Diagnostics diag;
  ASSERT_TRUE(render(s, opt, r, diag));
  // One info line naming the file found (the lookup's report, as 3ds2gltf's -v prints it).
  for (const auto& d : diag.items())
    if (d.severity != Severity::Info ||
        d.message.find("found as 'Tex.png' (matched case-insensitively)") == std::string::npos)
      ADD_FAILURE() << d.str();
  EXPECT_EQ(r.stats.textures_loaded, 1u);
  // W = 12: pixel 3k+1 is at the centre of texel column k (u = (3k+1.5)/12 = (k+0.5)/4).
  for (int rr = 0; rr < 4; ++rr)
    for (int k = 0; k < 4; ++k) {
      const glm::vec3 got = r.image.at(3 * k + 1, 3 * rr + 1);
      const glm::vec3 want =
          glm::vec3(toByte(texel4(k, rr).x), toByte(texel4(k, rr).y), toByte(0.2f)) / 255.0f;
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 1e-5f) << k << "," << rr;
    }
  // Tiling 2 with Wrap: t = 2(uv − ½) + ½; pixel 1 (u = 0.125) → t = −0.25 → 0.75, the edge
  // between columns 2 and 3; row pixel 1 (v = 0.875) → t = 1.25 → 0.25, the edge between rows
  // 2 and 3 from the top: bilinear filtering gives the mean of those four texels.
  s.materials[0].map(MapChannel::Diffuse)->uv_scale = glm::vec2(2.0f);
  ASSERT_TRUE(render(s, opt, r, diag));
  const glm::vec3 got = r.image.at(1, 1);
  const float mean23 = (static_cast<float>(toByte(2.0f / 3.0f)) + 255.0f) / (2.0f * 255.0f);
  EXPECT_NEAR(got.x, mean23, 1e-5f);
  EXPECT_NEAR(got.y, mean23, 1e-5f);
  // Amount 0.5 blends halfway to the base colour (blue).
  s.materials[0].map(MapChannel::Diffuse)->uv_scale = glm::vec2(1.0f);
  s.materials[0].map(MapChannel::Diffuse)->amount = 0.5f;
  ASSERT_TRUE(render(s, opt, r, diag));
  const glm::vec3 half = r.image.at(1, 1);
  EXPECT_NEAR(half.z, 0.5f * (static_cast<float>(toByte(0.2f)) / 255.0f) + 0.5f, 1e-5f);
}

TEST(Texture, SelfIllumMapShowsTheDiffuseColourWithoutLight) {
  // Mono self-illumination si shows si·diffuse and dims the lit terms by (1 − si)
  // (model/shading.h). With no light at all, a pixel is exactly si·diffuse, si the map's mono
  // value blended with the base 0 by the amount.
  TempDir dir;
  ImageF tex(4, 4);
  auto grey = [](int k, int r) { return static_cast<float>(17 * (4 * r + k)) / 255.0f; };  // exact bytes
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) tex.set(k, r, glm::vec3(grey(k, r)));
  ASSERT_EQ(writePng(dir.path / "glow.png", tex), "");
  Scene s = quadScene(12, dir.path.string(), "unused.png");
  s.lights.clear();
  Material& m = s.materials[0];
  m.map(MapChannel::Diffuse).reset();
  m.diffuse = glm::vec3(0.2f, 0.4f, 0.8f);
  TextureMap map;
  map.file = "glow.png";
  map.amount = 1.0f;
  m.map(MapChannel::SelfIllum) = map;
  for (float amount : {1.0f, 0.5f}) {
    m.map(MapChannel::SelfIllum)->amount = amount;
    RenderResult r;
    Diagnostics diag;
    ASSERT_TRUE(render(s, RenderOptions{}, r, diag));
    for (const auto& d : diag.items()) ADD_FAILURE() << d.str();
    for (int rr = 0; rr < 4; ++rr)
      for (int k = 0; k < 4; ++k) {
        const float si = amount * grey(k, rr);
        const glm::vec3 got = r.image.at(3 * k + 1, 3 * rr + 1);
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(got[c], si * m.diffuse[c], 1e-6f) << amount << ": " << k << "," << rr;
      }
  }
  // In colour mode the map is not rendered: a warning, and the colour alone shows.
  m.self_illum_color = glm::vec3(0.25f, 0.5f, 0.75f);
  RenderResult r;
  Diagnostics diag;
  ASSERT_TRUE(render(s, RenderOptions{}, r, diag));
  ASSERT_EQ(diag.count(Severity::Warning), 1u);
  EXPECT_NE(diag.items()[0].str().find("self_illum (colour mode)"), std::string::npos)
      << diag.items()[0].str();
  EXPECT_EQ(r.image.at(1, 1), *m.self_illum_color);
}

TEST(Texture, GlossinessMapSetsTheExponentPerHit) {
  // Specular only (black diffuse, no ambient), soften 0: a pixel is level · specular · (R·V)^n
  // with R = N = L = +z (light and quad head-on) and V the reversed camera ray, so R·V = −d_z.
  // n = 2^(10 g) with g the base glossiness blended with the map's mono value by the amount.
  TempDir dir;
  ImageF tex(4, 4);
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) tex.set(k, r, glm::vec3(153.0f / 255.0f));  // 0.6 exactly in a byte
  ASSERT_EQ(writePng(dir.path / "gloss.png", tex), "");
  Scene s = quadScene(12, dir.path.string(), "unused.png");
  Material& m = s.materials[0];
  m.map(MapChannel::Diffuse).reset();
  m.diffuse = glm::vec3(0.0f);
  m.specular = glm::vec3(0.9f, 0.8f, 0.7f);
  m.specular_level = 1.5f;
  m.soften = 0.0f;
  m.glossiness = 0.2f;
  auto expectExponent = [&](double n, const char* what) {
    RenderResult r;
    Diagnostics diag;
    ASSERT_TRUE(render(s, RenderOptions{}, r, diag)) << what;
    for (const auto& d : diag.items()) ADD_FAILURE() << what << ": " << d.str();
    for (int j : {0, 5, 11})
      for (int i : {0, 3, 6, 11}) {
        const CameraRay cr =
            cameraRay(s.camera, 12, 12, static_cast<float>(i) + 0.5f, static_cast<float>(j) + 0.5f);
        const double rv = -static_cast<double>(cr.direction.z);
        for (int c = 0; c < 3; ++c) {
          const double want = 1.5 * static_cast<double>(m.specular[c]) * std::pow(rv, n);
          EXPECT_NEAR(r.image.at(i, j)[c], want, 2e-5 * want + 1e-7) << what << " at " << i << "," << j;
        }
      }
  };
  expectExponent(4.0, "no map: n = 2^2");
  TextureMap map;
  map.file = "gloss.png";
  map.amount = 1.0f;
  m.map(MapChannel::Glossiness) = map;
  expectExponent(64.0, "map 0.6 at 100 %: n = 2^6");
  m.map(MapChannel::Glossiness)->amount = 0.5f;
  expectExponent(16.0, "map 0.6 at 50 % over 0.2: g = 0.4, n = 2^4");
}

TEST(Texture, MipMapsAverageAMinifiedChecker) {
  TempDir dir;
  ImageF tex(64, 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) tex.set(x, y, glm::vec3(((x + y) & 1) ? 1.0f : 0.0f));
  ASSERT_EQ(writePng(dir.path / "checker.png", tex), "");
  Scene s = quadScene(12, dir.path.string(), "checker.png");  // 64 texels over 12 pixels
  RenderResult r;
  Diagnostics diag;
  ASSERT_TRUE(render(s, RenderOptions{}, r, diag));
  for (int j = 0; j < 12; ++j)
    for (int i = 0; i < 12; ++i) EXPECT_NEAR(r.image.at(i, j).x, 0.5f, 0.05f) << i << "," << j;
}

TEST(Texture, MissingTextureIsAWarningAndTheBaseColourShows) {
  TempDir dir;
  Scene s = quadScene(4, dir.path.string(), "nothere.png");
  RenderResult r;
  Diagnostics diag;
  ASSERT_TRUE(render(s, RenderOptions{}, r, diag));
  EXPECT_EQ(diag.count(Severity::Warning), 1u);
  EXPECT_EQ(r.image.at(1, 1), glm::vec3(0, 0, 1));
  EXPECT_EQ(r.stats.texture_lookups, 0u);
}

}  // namespace
}  // namespace p3ds
