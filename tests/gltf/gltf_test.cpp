// glTF writer and 3ds2gltf tests. Fixtures are built with writer3ds (fixtures.h); expectations
// are worked out by hand in the comments (geometry) or from the documented formulas applied to
// the fixture's own numbers (materials), never copied from the program's output.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "converters/3ds2gltf/convert.h"
#include "core/paths.h"
#include "fixtures.h"
#include "gltf/gltf_writer.h"
#include "import/material.h"
#include "model/mapping.h"
#include "reader/reader.h"
#include "scene/from3ds.h"
#include "scene/scene_json.h"
#include "support/gltf_read.h"
#include "support/material_checks.h"

namespace fs = std::filesystem;
using namespace p3ds;

namespace {

double lin(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

class GltfTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("p3ds_gltf_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fixtures::writeFixtures(dir_ / "in");
    fs::create_directories(dir_ / "out");
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  // --pbr formulas: these tests check the written factors against docs/GLTF.md §2's closed forms
  // (the fitted factors are tests/pbrfit's and read_scene_test's).
  static ConvertResult convert(const std::string& name, const std::string& out_name) {
    ConvertOptions o;
    o.pbr = PbrMode::Formulas;
    return convertFile(dir_ / "in" / name, dir_ / "out" / out_name, o);
  }
  static testgltf::Gltf convertLoad(const std::string& name, bool glb = false) {
    std::string out = fs::path(name).stem().string() + (glb ? ".glb" : ".gltf");
    ConvertResult r = convert(name, out);
    EXPECT_EQ(r.code, kExitOk) << r.error;
    return testgltf::load(dir_ / "out" / out);
  }
  static bool hasMessage(const Diagnostics& d, const std::string& needle) {
    for (const auto& x : d.items())
      if (x.message.find(needle) != std::string::npos) return true;
    return false;
  }
  static fs::path dir_;
};
fs::path GltfTest::dir_;

TEST_F(GltfTest, QuadIsTwoTrianglesOnFourVertices) {
  for (bool glb : {false, true}) {
    testgltf::Gltf g = convertLoad("quad.3ds", glb);
    ASSERT_EQ(g.doc["meshes"].size(), 1u);
    const auto& prims = g.doc["meshes"][0]["primitives"];
    ASSERT_EQ(prims.size(), 1u);
    std::vector<double> idx = g.accessor(prims[0]["indices"].get<int>());
    EXPECT_EQ(idx.size(), 6u);  // 2 triangles
    // Both faces share smoothing group 1 and are coplanar: the 4 points stay 4 vertices.
    EXPECT_EQ(g.doc["accessors"][prims[0]["attributes"]["POSITION"].get<size_t>()]["count"], 4);
    // Normal of the z = 0 plane (faces wound counter-clockwise seen from +z) is +z → glTF +y.
    std::vector<double> n = g.accessor(prims[0]["attributes"]["NORMAL"].get<int>());
    for (size_t v = 0; v < 4; ++v) {
      EXPECT_DOUBLE_EQ(n[v * 3 + 0], 0.0);
      EXPECT_DOUBLE_EQ(n[v * 3 + 1], 1.0);
      EXPECT_DOUBLE_EQ(n[v * 3 + 2], 0.0);
    }
    const auto& m = g.doc["materials"][0];
    EXPECT_EQ(m["name"], "red");
    EXPECT_EQ(m["pbrMetallicRoughness"]["baseColorFactor"], nlohmann::json({1.0, 0.0, 0.0, 1.0}));
    EXPECT_EQ(m["pbrMetallicRoughness"]["metallicFactor"], 0.0);
  }
  EXPECT_TRUE(fs::exists(dir_ / "out" / "quad.bin"));
}

TEST_F(GltfTest, FacetedCubeHas24VerticesWithAxisNormals) {
  testgltf::Gltf g = convertLoad("cube_flat.3ds");
  const auto& p = g.doc["meshes"][0]["primitives"][0];
  std::vector<double> n = g.accessor(p["attributes"]["NORMAL"].get<int>());
  ASSERT_EQ(n.size(), 24u * 3);  // 6 sides × 4 corners
  std::set<std::array<int, 3>> dirs;
  for (size_t v = 0; v < 24; ++v) {
    std::array<int, 3> d{};
    for (int k = 0; k < 3; ++k) {
      double c = n[v * 3 + static_cast<size_t>(k)];
      EXPECT_TRUE(c == 0.0 || c == 1.0 || c == -1.0) << c;
      d[static_cast<size_t>(k)] = static_cast<int>(c);
    }
    dirs.insert(d);
  }
  EXPECT_EQ(dirs.size(), 6u);
  EXPECT_EQ(g.accessor(p["indices"].get<int>()).size(), 36u);
}

TEST_F(GltfTest, SmoothCubeHas8VerticesWithDiagonalNormals) {
  testgltf::Gltf g = convertLoad("cube_smooth.3ds");
  const auto& p = g.doc["meshes"][0]["primitives"][0];
  std::vector<double> pos = g.accessor(p["attributes"]["POSITION"].get<int>());
  std::vector<double> n = g.accessor(p["attributes"]["NORMAL"].get<int>());
  ASSERT_EQ(n.size(), 8u * 3);
  // Each corner touches 3 sides whose corner angles sum to 90° each: normal = position / √3.
  for (size_t v = 0; v < 8; ++v)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(n[v * 3 + static_cast<size_t>(k)], pos[v * 3 + static_cast<size_t>(k)] / std::sqrt(3.0),
                  1e-6);
}

TEST_F(GltfTest, ZUpBecomesYUpAndVIsFlippedAndMatrixNotApplied) {
  testgltf::Gltf g = convertLoad("axes.3ds");
  const auto& p = g.doc["meshes"][0]["primitives"][0];
  std::vector<double> pos = g.accessor(p["attributes"]["POSITION"].get<int>());
  std::vector<double> uv = g.accessor(p["attributes"]["TEXCOORD_0"].get<int>());
  std::vector<double> n = g.accessor(p["attributes"]["NORMAL"].get<int>());
  ASSERT_EQ(pos.size(), 9u);
  // (x, y, z) → (x, z, −y): (1,2,3) → (1,3,−2); MESH_MATRIX's translation (10,20,30) not added.
  EXPECT_EQ(std::vector<double>(pos.begin(), pos.begin() + 3), (std::vector<double>{1, 3, -2}));
  EXPECT_EQ(std::vector<double>(pos.begin() + 3, pos.begin() + 6), (std::vector<double>{2, 3, -2}));
  EXPECT_EQ(std::vector<double>(pos.begin() + 6, pos.end()), (std::vector<double>{1, 4, -2}));
  EXPECT_DOUBLE_EQ(uv[0], 0.25);
  EXPECT_DOUBLE_EQ(uv[1], 0.25);  // 1 − 0.75
  EXPECT_DOUBLE_EQ(uv[5], 0.0);   // 1 − 1
  // Face normal (1,0,0)×(0,0,1) = (0,−1,0) in 3ds → (0,0,1) in glTF.
  EXPECT_DOUBLE_EQ(n[0], 0.0);
  EXPECT_DOUBLE_EQ(n[1], 0.0);
  EXPECT_DOUBLE_EQ(n[2], 1.0);
  // min/max present on POSITION and equal to the data.
  const auto& acc = g.doc["accessors"][p["attributes"]["POSITION"].get<size_t>()];
  EXPECT_EQ(acc["min"], nlohmann::json({1.0, 3.0, -2.0}));
  EXPECT_EQ(acc["max"], nlohmann::json({2.0, 4.0, -2.0}));
}

TEST_F(GltfTest, NonContiguousGroupsAndDefaultMaterial) {
  ConvertResult r = convert("groups.3ds", "groups.gltf");
  ASSERT_EQ(r.code, kExitOk) << r.error;
  EXPECT_EQ(r.scene_stats.faces_degenerate, 2u);  // repeated index + collinear
  testgltf::Gltf g = testgltf::load(dir_ / "out" / "groups.gltf");
  // Materials: A, B, C (unused, still written), then the default appended for face 3.
  ASSERT_EQ(g.doc["materials"].size(), 4u);
  EXPECT_EQ(g.doc["materials"][2]["name"], "C");
  EXPECT_EQ(g.doc["materials"][3]["name"], kDefaultMaterialName);
  const double grey = lin(150.0 / 255.0);
  const auto& dc = g.doc["materials"][3]["pbrMetallicRoughness"]["baseColorFactor"];
  EXPECT_NEAR(dc[0].get<double>(), grey, 1e-6);
  const auto& prims = g.doc["meshes"][0]["primitives"];
  ASSERT_EQ(prims.size(), 3u);
  EXPECT_EQ(prims[0]["material"], 0);  // A: faces 0 and 2
  EXPECT_EQ(prims[1]["material"], 1);  // B: face 1
  EXPECT_EQ(prims[2]["material"], 3);  // default: face 3
  EXPECT_EQ(g.accessor(prims[0]["indices"].get<int>()).size(), 6u);
  EXPECT_EQ(g.accessor(prims[1]["indices"].get<int>()).size(), 3u);
  EXPECT_EQ(g.accessor(prims[2]["indices"].get<int>()).size(), 3u);
  // Face 2 of A is (0, 2, 3): its positions, Y-up, are (0,0,0), (1,0,−1), (0,0,−1).
  std::vector<double> pos = g.accessor(prims[0]["attributes"]["POSITION"].get<int>());
  std::vector<double> ia = g.accessor(prims[0]["indices"].get<int>());
  auto P = [&](size_t corner, int k) {
    return pos[static_cast<size_t>(ia[corner]) * 3 + static_cast<size_t>(k)];
  };
  EXPECT_EQ(P(4, 0), 1.0);
  EXPECT_EQ(P(4, 2), -1.0);
  EXPECT_EQ(P(5, 0), 0.0);
  EXPECT_EQ(P(5, 2), -1.0);
}

TEST_F(GltfTest, PhongMaterialPbrExtensionsAndExtras) {
  ConvertResult r = convert("phong.3ds", "phong.gltf");
  ASSERT_EQ(r.code, kExitOk) << r.error;
  testgltf::Gltf g = testgltf::load(dir_ / "out" / "phong.gltf");
  const auto& m = g.doc["materials"][0];
  // Diffuse map present (CHECKERB.PNG → checkerboard.png by its 8.3 name): factor white.
  const auto& pbr = m["pbrMetallicRoughness"];
  EXPECT_EQ(pbr["baseColorFactor"], nlohmann::json({1.0, 1.0, 1.0, 0.75}));  // opacity 1 − 25 %
  EXPECT_EQ(m["alphaMode"], "BLEND");
  EXPECT_EQ(m["doubleSided"], true);
  // glossiness 0.5 → n = 2^5 = 32 (Phong) → n_B = 128 → α = √(2/130), roughness = √α.
  EXPECT_NEAR(pbr["roughnessFactor"].get<double>(), std::pow(2.0 / 130.0, 0.25), 1e-6);
  const auto& spec = m["extensions"]["KHR_materials_specular"];
  EXPECT_NEAR(spec["specularFactor"].get<double>(), 0.8, 1e-6);
  EXPECT_NEAR(spec["specularColorFactor"][0].get<double>(), lin(229.0 / 255.0), 1e-6);
  EXPECT_FALSE(spec.contains("specularColorTexture"));  // MISSING.PNG
  EXPECT_FALSE(m.contains("emissiveTexture"));          // ../outside.png refused
  EXPECT_TRUE(hasMessage(r.diagnostics, "MISSING.PNG"));
  EXPECT_TRUE(hasMessage(r.diagnostics, "refused"));
  EXPECT_TRUE(hasMessage(r.diagnostics, "bump"));
  EXPECT_TRUE(hasMessage(r.diagnostics, "ambient"));
  // The image: copied next to the output, referenced by URI.
  ASSERT_EQ(g.doc["images"].size(), 1u);
  EXPECT_EQ(g.doc["images"][0]["uri"], "checkerboard.png");
  EXPECT_TRUE(fs::exists(dir_ / "out" / "checkerboard.png"));
  // Extensions declared.
  std::set<std::string> used(g.doc["extensionsUsed"].begin(), g.doc["extensionsUsed"].end());
  EXPECT_TRUE(used.count("KHR_materials_specular"));
  EXPECT_TRUE(used.count("KHR_texture_transform"));
  // KHR_texture_transform reproduces 3ds Max's lookup (model/mapping.h) in glTF UV space:
  // t_g(uv_g) = F(t_3ds(F(uv_g))), F(u, v) = (u, 1 − v); checked at three points.
  const auto& tt = pbr["baseColorTexture"]["extensions"]["KHR_texture_transform"];
  const double ox = tt["offset"][0], oy = tt["offset"][1], rot = tt.value("rotation", 0.0);
  const double sx = tt["scale"][0], sy = tt["scale"][1];
  ReadResult rr = read3dsFile(dir_ / "in" / "phong.3ds");
  Diagnostics d;
  Material canon = mapMaterial(rr.file.materials[0], d);
  const TextureMap& tm = *canon.map(MapChannel::Diffuse);
  for (glm::vec2 uvg : {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(0.3f, 0.9f)}) {
    glm::vec2 t3 = applyUvTransform(tm, glm::vec2(uvg.x, 1.0f - uvg.y));
    double gu = t3.x, gv = 1.0 - static_cast<double>(t3.y);
    double c = std::cos(rot), s = std::sin(rot);
    const double u = uvg.x, v = uvg.y;
    double ku = ox + c * sx * u + s * sy * v;
    double kv = oy - s * sx * u + c * sy * v;
    EXPECT_NEAR(ku, gu, 1e-5);
    EXPECT_NEAR(kv, gv, 1e-5);
  }
  // extras.phong: docs/GLTF.md §3 keys, the file's values, and the raw fields.
  const auto& ph = m["extras"]["phong"];
  for (const char* k : {"version", "shader", "ambient", "diffuse", "specular", "specular_level", "glossiness",
                        "exponent", "soften", "self_illum", "opacity", "two_sided", "maps", "source_3ds"})
    EXPECT_TRUE(ph.contains(k)) << k;
  EXPECT_NEAR(ph["diffuse"][0].get<double>(), 51.0 / 255.0, 1e-6);
  EXPECT_NEAR(ph["ambient"][2].get<double>(), 30.0 / 255.0, 1e-6);
  EXPECT_NEAR(ph["glossiness"].get<double>(), 0.5, 1e-6);
  EXPECT_NEAR(ph["specular_level"].get<double>(), 0.8, 1e-6);
  EXPECT_NEAR(ph["opacity"].get<double>(), 0.75, 1e-6);
  EXPECT_NEAR(ph["exponent"].get<double>(), 32.0, 1e-4);
  EXPECT_EQ(ph["two_sided"], true);
  EXPECT_EQ(ph["maps"]["diffuse"]["file"], "CHECKERB.PNG");
  EXPECT_EQ(ph["source_3ds"]["MAT_NAME"], "shiny");
  EXPECT_EQ(ph["source_3ds"]["MAT_SHIN2PCT"]["value"], 80);
}

TEST_F(GltfTest, GlbEmbedsTheImage) {
  testgltf::Gltf g = convertLoad("phong.3ds", true);
  ASSERT_EQ(g.doc["images"].size(), 1u);
  EXPECT_FALSE(g.doc["images"][0].contains("uri"));
  EXPECT_EQ(g.doc["images"][0]["mimeType"], "image/png");
  const auto& v = g.doc["bufferViews"][g.doc["images"][0]["bufferView"].get<size_t>()];
  std::vector<uint8_t> png = fixtures::checkerPng();
  ASSERT_EQ(v["byteLength"].get<size_t>(), png.size());
  EXPECT_EQ(0, std::memcmp(&g.bin.at(v.value("byteOffset", size_t{0})), png.data(), png.size()));
}

TEST_F(GltfTest, MoreThan65535VerticesUse32BitIndices) {
  testgltf::Gltf g = convertLoad("big.3ds", true);
  const auto& p = g.doc["meshes"][0]["primitives"][0];
  EXPECT_EQ(g.doc["accessors"][p["attributes"]["POSITION"].get<size_t>()]["count"], 68000);
  const auto& ia = g.doc["accessors"][p["indices"].get<size_t>()];
  EXPECT_EQ(ia["componentType"], 5125);  // UNSIGNED_INT
  EXPECT_EQ(ia["count"], 3 * 34000);
  std::vector<double> idx = g.accessor(p["indices"].get<int>());
  EXPECT_EQ(*std::max_element(idx.begin(), idx.end()), 67999.0);
}

TEST_F(GltfTest, MaterialLibraryConvertsMaterialsOnly) {
  testgltf::Gltf g = convertLoad("library.mli");
  ASSERT_EQ(g.doc["materials"].size(), 2u);
  EXPECT_FALSE(g.doc.contains("meshes"));
  EXPECT_FALSE(g.doc.contains("buffers"));
  EXPECT_NEAR(g.doc["materials"][1]["extensions"]["KHR_materials_specular"]["specularFactor"].get<double>(),
              0.4, 1e-6);
}

// Converts `in`, reads extras.phong back, compares with the mapping of the raw file.
void roundTrip(const fs::path& in, const fs::path& out) {
  SCOPED_TRACE(in.string());
  ConvertResult r = convertFile(in, out, {});
  ASSERT_EQ(r.code, kExitOk) << r.error;
  ReadResult rr = read3dsFile(in);
  ASSERT_TRUE(rr.ok);
  std::vector<Material> back;
  std::string err;
  ASSERT_TRUE(readGltfPhongMaterials(out, back, err)) << err;
  size_t expected = rr.file.materials.size() + (r.scene_stats.default_material_faces > 0 ? 1 : 0);
  ASSERT_EQ(back.size(), expected) << in;
  for (size_t i = 0; i < rr.file.materials.size(); ++i) {
    Diagnostics d;
    checks::expectSameMaterial(mapMaterial(rr.file.materials[i], d), back[i]);
  }
  if (expected > rr.file.materials.size()) {
    Material def;
    def.name = kDefaultMaterialName;
    checks::expectSameMaterial(def, back.back());
  }
}

// extras.phong goes back through every reader of the project: a material without maps is written
// with "maps": {} (not null), which a scene file takes as its material as it is.
TEST_F(GltfTest, ExtrasPhongOfAMaterialWithoutMapsIsASceneFileMaterial) {
  const testgltf::Gltf g = convertLoad("quad.3ds");
  const nlohmann::json& phong = g.doc["materials"][0]["extras"]["phong"];
  ASSERT_TRUE(phong.contains("maps"));
  EXPECT_TRUE(phong["maps"].is_object()) << phong["maps"].dump();
  EXPECT_TRUE(phong["maps"].empty());
  nlohmann::json scene = {
      {"materials", {{"red", phong}}},
      {"objects", {{{"type", "sphere"}, {"center", {0, 0, 0}}, {"radius", 1}, {"material", "red"}}}}};
  const fs::path file = dir_ / "out" / "quad_material_scene.json";
  {
    std::ofstream f(file);
    f << scene.dump();
  }
  Scene sc;
  Diagnostics d(file.string());
  ASSERT_TRUE(readSceneJson(file, sc, d)) << (d.items().empty() ? "" : d.items().front().str());
  ASSERT_EQ(sc.materials.size(), 1u);
  EXPECT_FLOAT_EQ(sc.materials[0].diffuse.r, 1.0f);
  EXPECT_FLOAT_EQ(sc.materials[0].diffuse.g, 0.0f);
}

TEST_F(GltfTest, RoundTripFixtures) {
  for (const auto& [name, file] : fixtures::all()) {
    roundTrip(dir_ / "in" / name, dir_ / "out" / (name + ".rt.gltf"));
    roundTrip(dir_ / "in" / name, dir_ / "out" / (name + ".rt.glb"));
  }
}

TEST_F(GltfTest, RoundTripCorpus) {
  const fs::path corpus = P3DS_CORPUS_DIR;
  if (!fs::is_directory(corpus)) GTEST_SKIP() << "corpus not found at " << corpus << "; skipped";
  size_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(corpus)) {
    if (!e.is_regular_file() || e.path().string().find("/peers/") != std::string::npos) continue;
    std::string ext = e.path().extension().string();
    for (auto& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (ext != ".3ds") continue;
    ReadResult rr = read3dsFile(e.path());
    if (!rr.ok) continue;  // not a 3DS file (empty.3ds, wrong.3ds): 3ds2gltf refuses them, tested below
    roundTrip(e.path(), dir_ / "out" / ("corpus_" + std::to_string(n++) + ".glb"));
  }
  EXPECT_GE(n, 30u);
}

TEST_F(GltfTest, NotA3dsFileIsBadInputAndWritesNothing) {
  fixtures::writeBytes(dir_ / "in" / "junk.3ds", {'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o', 'r', 'l', 'd'});
  ConvertResult r = convert("junk.3ds", "junk.gltf");
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.error.find("junk.3ds"), std::string::npos) << r.error;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "junk.gltf"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "junk.bin"));
}

TEST_F(GltfTest, UnwritableOutputFailsWithWriteCodeAndLeavesNothing) {
  ConvertResult r = convertFile(dir_ / "in" / "quad.3ds", dir_ / "no_such_dir" / "quad.gltf", {});
  EXPECT_EQ(r.code, kExitWriteFailed);
  EXPECT_FALSE(fs::exists(dir_ / "no_such_dir"));
}

// Raw fields the canonical material cannot hold (MAT_ADDITIVE, map masks, map tint colours,
// MAT_ACUBIC) are reported by the mapping, once each and for every consumer, in its words ("not
// modelled", "kept in source_3ds only"); neither the scene nor the glTF writer repeats them, and
// nothing but the writer gives glTF advice.
TEST_F(GltfTest, RawOnlyLossesAreReportedOnceEach) {
  raw::File f = fixtures::quad();
  raw::Material& m = f.materials.at(0);
  m.additive = true;
  raw::MapBlock tex;
  tex.chunk_id = 0xA200;
  tex.file = "checkerboard.png";
  tex.col1 = raw::Rgb8{10, 20, 30};
  m.maps[static_cast<size_t>(raw::MapSlot::Texture1)] = tex;
  raw::MapBlock mask;
  mask.chunk_id = 0xA344;
  mask.file = "checkerboard.png";
  m.masks[static_cast<size_t>(raw::MapSlot::Bump)] = mask;
  m.acubic = raw::Acubic{};
  const fs::path in = dir_ / "in" / "raw_only.3ds";
  fixtures::writeBytes(in, w3ds::write3ds(f));

  auto count = [&](const Diagnostics& d, const std::string& needle) {
    size_t n = 0;
    for (const auto& x : d.items()) n += x.message.find(needle) != std::string::npos;
    return n;
  };
  ConvertResult r = convertFile(in, dir_ / "out" / "raw_only.gltf", {});
  ASSERT_EQ(r.code, kExitOk) << r.error;
  EXPECT_EQ(count(r.diagnostics, "additive"), 1u);
  EXPECT_EQ(count(r.diagnostics, "mask"), 1u);
  EXPECT_EQ(count(r.diagnostics, "tint"), 1u);
  EXPECT_EQ(count(r.diagnostics, "automatic reflection"), 1u);

  ReadResult rr = read3dsFile(in);
  ASSERT_TRUE(rr.ok);
  Diagnostics d(in.string());
  sceneFrom3ds(rr.file, d);
  EXPECT_EQ(count(d, "glTF"), 0u);
  for (const char* what : {"additive", "mask", "tint", "automatic reflection"})
    EXPECT_EQ(count(d, what), 1u) << what;
}

TEST(GltfFormulas, SrgbAndRoughness) {
  EXPECT_DOUBLE_EQ(srgbToLinear(0.0), 0.0);
  EXPECT_DOUBLE_EQ(srgbToLinear(1.0), 1.0);
  EXPECT_NEAR(srgbToLinear(0.5), 0.21404114, 1e-8);      // IEC 61966-2-1
  EXPECT_NEAR(srgbToLinear(0.04), 0.04 / 12.92, 1e-12);  // linear segment
  // n_B = 0 → α = 1 → roughness 1; n_B = 2 → α = √(1/2) → r = 2^(−1/4); n_B = 198 → α = 0.1.
  EXPECT_DOUBLE_EQ(roughnessFromBlinnExponent(0.0), 1.0);
  EXPECT_NEAR(roughnessFromBlinnExponent(2.0), std::pow(2.0, -0.25), 1e-12);
  EXPECT_NEAR(roughnessFromBlinnExponent(198.0), std::sqrt(0.1), 1e-12);
  // Default 3ds Max material (glossiness 0.1, Phong): n = 2, n_B = 8, α = √0.2.
  Material m;
  EXPECT_NEAR(pbrApproximation(m, PbrMode::Formulas).roughness, std::pow(0.2, 0.25), 1e-6);
  // Mono self-illumination 0.5: emissive = 0.5·lin(d), base = 0.5·lin(d).
  m.self_illum = 0.5f;
  m.diffuse = glm::vec3(0.5f);
  PbrApprox p = pbrApproximation(m, PbrMode::Formulas);
  EXPECT_NEAR(p.emissive[0], 0.5 * 0.21404114, 1e-6);
  EXPECT_NEAR(p.base_color[0], 0.5 * 0.21404114, 1e-6);
}

}  // namespace

// resolveTexture's fast checks (one lstat per component instead of canonical paths): a link
// that stays inside the folder is still followed, a link that leaves it is refused, a file
// standing where a folder is needed is not found, and each stage still finds what it finds.
TEST(TextureLookup, LinksInsideFollowedOutsideRefusedFilesAreNotFolders) {
  const fs::path root = fs::temp_directory_path() / ("p3ds_gltf_lookup_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const fs::path model = root / "model";
  fs::create_directories(model / "Maps");
  // The lookup counts only image files: each one starts with the PNG signature.
  auto touch = [](const fs::path& p) {
    std::FILE* f = std::fopen(p.c_str(), "wb");
    ASSERT_TRUE(f);
    std::fwrite("\x89PNG\r\n\x1a\n", 1, 8, f);
    std::fclose(f);
  };
  touch(model / "Maps" / "Wood.png");
  touch(model / "plain.png");
  touch(root / "outside.png");
  fs::create_symlink(model / "plain.png", model / "inner_link.png");   // stays inside
  fs::create_symlink(root / "outside.png", model / "outer_link.png");  // leaves the folder
  fs::create_directory_symlink(model / "Maps", model / "maplink");     // folder link inside
  const std::vector<fs::path> folders = {model};

  TextureLookup a = resolveTexture("plain.png", folders);  // stage 1, no link
  ASSERT_TRUE(a.path.has_value());
  EXPECT_EQ(*a.path, model / "plain.png");
  EXPECT_TRUE(a.message.empty());

  TextureLookup b = resolveTexture("maps\\WOOD.PNG", folders);  // stage 2, two components
  ASSERT_TRUE(b.path.has_value());
  EXPECT_EQ(*b.path, model / "Maps" / "Wood.png");
  EXPECT_NE(b.message.find("case-insensitively"), std::string::npos);

  TextureLookup c = resolveTexture("inner_link.png", folders);  // a link, but inside
  ASSERT_TRUE(c.path.has_value());
  EXPECT_FALSE(c.refused);

  TextureLookup d = resolveTexture("maplink/Wood.png", folders);  // a folder link, inside
  ASSERT_TRUE(d.path.has_value());
  EXPECT_FALSE(d.refused);

  TextureLookup e = resolveTexture("outer_link.png", folders);  // leaves the folder
  EXPECT_FALSE(e.path.has_value());
  EXPECT_TRUE(e.refused);

  TextureLookup f = resolveTexture("plain.png/Wood.png", folders);  // a file is not a folder
  EXPECT_FALSE(f.path.has_value());
  EXPECT_FALSE(f.refused);

  TextureLookup g = resolveTexture("Maps", folders);  // a folder is not an image
  EXPECT_FALSE(g.path.has_value());
  EXPECT_FALSE(g.refused);

  fs::remove_all(root);
}
