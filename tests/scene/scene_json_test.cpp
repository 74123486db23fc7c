// Scene JSON (docs/SCENE.md): the format's own example reads to the values it states; every kind of
// bad key is rejected with the key's path.
#include "scene/scene_json.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <glm/geometric.hpp>
#include <string>

namespace p3ds {
namespace {

const char* kSpecExample = R"({
  "camera": {"eye": [0, 0, 4], "target": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 35},
  "image":  {"width": 512, "height": 256, "spp": 16, "background": [0.2, 0.2, 0.2]},
  "ambient": [0.15, 0.15, 0.15],
  "shadows": true,
  "terms": ["ambient", "specular"],
  "lights": [
    {"type": "point", "position": [-3, 3, 3], "color": [1, 1, 1]},
    {"type": "directional", "direction": [1, -1, -1], "color": [0.5, 0.5, 0.5]}
  ],
  "materials": {
    "green": {"shader": "phong", "ambient": [0.1, 0.55, 0.1], "diffuse": [0.1, 0.55, 0.1],
              "specular": [0.9, 0.9, 0.9], "specular_level": 1.0, "glossiness": 0.3,
              "soften": 0.1, "self_illum": 0, "opacity": 1,
              "maps": {"diffuse": {"file": "checker.png", "amount": 1.0}}}
  },
  "objects": [
    {"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "green"},
    {"type": "box", "center": [2, 0, 0], "size": [1.6, 1.6, 1.6], "rotation_deg": [30, 40, 0],
     "material": "green"}
  ]
})";

TEST(SceneJson, SpecExample) {
  Scene s;
  Diagnostics diag("example.json");
  ASSERT_TRUE(sceneFromJsonText(kSpecExample, "dir", s, diag));
  for (const auto& d : diag.items()) ADD_FAILURE() << d.str();
  EXPECT_EQ(s.camera.eye, glm::vec3(0, 0, 4));
  EXPECT_FLOAT_EQ(s.camera.fov_deg, 35.0f);
  EXPECT_EQ(s.image.width, 512);
  EXPECT_EQ(s.image.height, 256);
  EXPECT_EQ(s.image.spp, 16);
  EXPECT_EQ(s.image.background, glm::vec3(0.2f));
  EXPECT_EQ(s.ambient, glm::vec3(0.15f));
  EXPECT_TRUE(s.shadows);
  EXPECT_TRUE(s.term_ambient);
  EXPECT_FALSE(s.term_diffuse);
  EXPECT_TRUE(s.term_specular);
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.lights[0].type, LightDesc::Type::Point);
  EXPECT_EQ(s.lights[0].position, glm::vec3(-3, 3, 3));
  EXPECT_EQ(s.lights[1].type, LightDesc::Type::Directional);
  EXPECT_EQ(s.lights[1].direction, glm::vec3(1, -1, -1));
  EXPECT_EQ(s.lights[1].color, glm::vec3(0.5f));
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].name, "green");
  EXPECT_FLOAT_EQ(s.materials[0].glossiness, 0.3f);
  EXPECT_FLOAT_EQ(s.materials[0].specular_level, 1.0f);
  ASSERT_TRUE(s.materials[0].map(MapChannel::Diffuse));
  EXPECT_EQ(s.materials[0].map(MapChannel::Diffuse)->file, "checker.png");
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].type, ObjectDesc::Type::Sphere);
  EXPECT_EQ(s.objects[0].material, 0);
  EXPECT_EQ(s.objects[1].type, ObjectDesc::Type::Box);
  EXPECT_EQ(s.objects[1].size, glm::vec3(1.6f));
  EXPECT_EQ(s.objects[1].rotation_deg, glm::vec3(30, 40, 0));
  EXPECT_EQ(s.source_dir, "dir");
}

TEST(SceneJson, DefaultsWhenKeysAreMissing) {
  Scene s;
  Diagnostics diag;
  ASSERT_TRUE(sceneFromJsonText(R"({"objects": [{"type": "sphere"}]})", ".", s, diag));
  EXPECT_EQ(s.image.width, 512);
  EXPECT_EQ(s.image.spp, 16);
  EXPECT_EQ(s.camera.eye, glm::vec3(0, 0, 4));
  EXPECT_TRUE(s.term_ambient && s.term_diffuse && s.term_specular);
  ASSERT_EQ(s.materials.size(), 1u);  // the 3ds Max default material, added once
  EXPECT_FLOAT_EQ(s.materials[0].diffuse.x, 150.0f / 255.0f);
  EXPECT_FLOAT_EQ(s.materials[0].specular_level, 0.0f);
  EXPECT_FLOAT_EQ(s.objects[0].radius, 1.0f);
}

// Each bad document must fail with an error whose `where` is exactly the key's path.
struct Bad {
  const char* json;
  const char* where;
};

class SceneJsonErrors : public ::testing::TestWithParam<Bad> {};

TEST_P(SceneJsonErrors, NameTheKey) {
  Scene s;
  Diagnostics diag("bad.json");
  EXPECT_FALSE(sceneFromJsonText(GetParam().json, ".", s, diag));
  bool found = false;
  for (const auto& d : diag.items())
    if (d.severity == Severity::Error && d.where == GetParam().where) found = true;
  std::string all;
  for (const auto& d : diag.items()) all += d.str() + "\n";
  EXPECT_TRUE(found) << "expected an error at " << GetParam().where << ", got:\n" << all;
}

INSTANTIATE_TEST_SUITE_P(
    All, SceneJsonErrors,
    ::testing::Values(
        Bad{R"({"camra": {}})", "camra"}, Bad{R"({"camera": {"eye": [0, 0]}})", "camera.eye"},
        Bad{R"({"camera": {"eye": [0, "x", 0]}})", "camera.eye[1]"},
        Bad{R"({"camera": {"fov_deg": 0}})", "camera.fov_deg"},
        Bad{R"({"camera": {"fov": 30}})", "camera.fov"}, Bad{R"({"image": {"width": 0}})", "image.width"},
        Bad{R"({"image": {"width": 20000}})", "image.width"},
        Bad{R"({"image": {"width": 16384, "height": 16384}})", "image"},
        Bad{R"({"image": {"spp": 5000}})", "image.spp"}, Bad{R"({"image": {"spp": 2.5}})", "image.spp"},
        Bad{R"({"image": {"background": [0.2, 0.2, -1]}})", "image.background[2]"},
        Bad{R"({"shadows": "yes"})", "shadows"}, Bad{R"({"terms": ["ambient", "glow"]})", "terms[1]"},
        Bad{R"({"lights": [{"type": "spot", "position": [0,0,0]}]})", "lights[0].type"},
        Bad{R"({"lights": [{"type": "point"}]})", "lights[0].position"},
        Bad{R"({"lights": [{"type": "point", "position": [0,0,0], "colour": [1,1,1]}]})", "lights[0].colour"},
        Bad{R"({"lights": [{"type": "directional", "direction": [0,0,0]}]})", "lights[0].direction"},
        Bad{R"({"materials": {"m": {"glosiness": 0.3}}})", "materials.m.glosiness"},
        Bad{R"({"objects": [{"type": "sphere", "radius": -1}]})", "objects[0].radius"},
        Bad{R"({"objects": [{"type": "sphere", "material": "nope"}]})", "objects[0].material"},
        Bad{R"({"objects": [{"type": "cone"}]})", "objects[0].type"},
        Bad{R"({"objects": [{"type": "box", "size": [1, 0, 1]}]})", "objects[0].size[1]"},
        Bad{R"({"objects": [{"type": "box", "radius": 1}]})", "objects[0].radius"},
        Bad{R"({"objects": [{"type": "3ds", "file": "../x.3ds"}]})", "objects[0].file"},
        Bad{R"({"objects": [{"type": "3ds", "file": "missing.3ds"}]})", "objects[0].file"},
        Bad{R"({"shading": "flat"})", "shading"}, Bad{R"({"shading": true})", "shading"},
        Bad{R"({"objects": [{"type": "sphere", "tessellation": [8]}]})", "objects[0].tessellation"},
        Bad{R"({"objects": [{"type": "sphere", "tessellation": [1, 16]}]})", "objects[0].tessellation[0]"},
        Bad{R"({"objects": [{"type": "sphere", "tessellation": [8, 2.5]}]})", "objects[0].tessellation[1]"},
        Bad{R"({"objects": {}})", "objects"}));

// "shading" and a sphere's "tessellation": the sphere becomes scene/mesh_shapes.h's UV sphere
// (rings + 1)·(segments + 1) vertices, 2·rings·segments − 2·segments triangles, on its centre
// and radius with the sphere's material; without the keys the scene is lit per pixel.
TEST(SceneJson, ShadingAndATessellatedSphere) {
  Scene s;
  Diagnostics diag;
  ASSERT_TRUE(sceneFromJsonText(R"({"shading": "vertex", "materials": {"m": {}}, "objects": [
      {"type": "sphere", "center": [1, 2, 3], "radius": 2, "material": "m", "tessellation": [4, 6]}]})",
                                ".", s, diag));
  EXPECT_EQ(s.shading, Shading::Vertex);
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].type, ObjectDesc::Type::Mesh);
  ASSERT_EQ(s.meshes.size(), 1u);
  const TriMesh& m = s.meshes[0];
  EXPECT_EQ(m.positions.size(), 5u * 7u);
  EXPECT_EQ(m.indices.size(), 3u * (2 * 4 * 6 - 2 * 6));
  ASSERT_EQ(m.primitives.size(), 1u);
  EXPECT_EQ(m.primitives[0].material, 0);
  for (const auto& p : m.positions) EXPECT_NEAR(glm::length(p - glm::vec3(1, 2, 3)), 2.0f, 1e-5f);
  Scene d;
  ASSERT_TRUE(sceneFromJsonText(R"({"objects": [{"type": "sphere"}]})", ".", d, diag));
  EXPECT_EQ(d.shading, Shading::Pixel);
  EXPECT_EQ(d.objects[0].type, ObjectDesc::Type::Sphere);
  ASSERT_TRUE(sceneFromJsonText(R"({"shading": "pixel"})", ".", d, diag));
  EXPECT_EQ(d.shading, Shading::Pixel);
}

// The tessellated spheres of one file hold at most 2^24 triangles, counted 2 · rings · segments
// each: sixteen of the largest (512 × 1024: 2^20 each) fit, the seventeenth is refused, with its
// key named, and the file is rejected before any mesh is built.
TEST(SceneJson, TessellatedSpheresPastTheirBoundAreRefusedByKey) {
  std::string text = R"({"objects": [)";
  for (int i = 0; i < 17; ++i)
    text += std::string(i ? "," : "") + R"({"type": "sphere", "tessellation": [512, 1024]})";
  text += "]}";
  Scene s;
  Diagnostics diag;
  EXPECT_FALSE(sceneFromJsonText(text, ".", s, diag));
  std::vector<std::string> where;
  for (const auto& d : diag.items())
    if (d.severity == Severity::Error) where.push_back(d.where);
  ASSERT_EQ(where.size(), 1u);
  EXPECT_EQ(where[0], "objects[16].tessellation");
}

TEST(SceneJson, InvalidJsonSaysWhere) {
  Scene s;
  Diagnostics diag("x.json");
  EXPECT_FALSE(sceneFromJsonText("{\"camera\": {", ".", s, diag));
  ASSERT_FALSE(diag.items().empty());
  EXPECT_NE(diag.items()[0].message.find("line"), std::string::npos) << diag.items()[0].str();
}

TEST(SceneJson, MissingFile) {
  Scene s;
  Diagnostics diag("nope.json");
  EXPECT_FALSE(readSceneJson("definitely/not/here.json", s, diag));
  EXPECT_TRUE(diag.hasErrors());
}

}  // namespace
}  // namespace p3ds

namespace p3ds {
namespace {

TEST(SceneJson, A3dsObjectIsMergedAndTurnedYUp) {
  const std::filesystem::path dir = std::filesystem::path(P3DS_CORPUS_DIR) / "assimp/test/models/3DS";
  if (!std::filesystem::exists(dir / "RotatingCube.3DS"))
    GTEST_SKIP() << "corpus not available at " << P3DS_CORPUS_DIR;
  Scene z, y;
  Diagnostics dz, dy;
  ASSERT_TRUE(sceneFromJsonText(R"({"objects": [{"type": "3ds", "file": "RotatingCube.3DS", "up": "y"}]})",
                                dir, z, dz));
  ASSERT_TRUE(sceneFromJsonText(
      R"({"objects": [{"type": "3ds", "file": "RotatingCube.3DS", "offset": [10, 0, 0], "scale": 2}]})", dir,
      y, dy));
  ASSERT_EQ(z.meshes.size(), 1u);
  ASSERT_EQ(y.meshes.size(), 1u);
  ASSERT_EQ(z.objects.size(), 1u);
  EXPECT_EQ(z.objects[0].type, ObjectDesc::Type::Mesh);
  ASSERT_EQ(z.meshes[0].positions.size(), y.meshes[0].positions.size());
  // "up": "y" keeps the file's coordinates; the default turns Z-up into Y-up,
  // (x, y, z) → (x, z, −y), then scales and offsets.
  for (size_t i = 0; i < z.meshes[0].positions.size(); ++i) {
    const glm::vec3 p = z.meshes[0].positions[i];
    const glm::vec3 q = y.meshes[0].positions[i];
    EXPECT_FLOAT_EQ(q.x, 2.0f * p.x + 10.0f);
    EXPECT_FLOAT_EQ(q.y, 2.0f * p.z);
    EXPECT_FLOAT_EQ(q.z, -2.0f * p.y);
  }
  // Its materials come along, and primitives point at them.
  for (const auto& prim : y.meshes[0].primitives) {
    EXPECT_GE(prim.material, 0);
    EXPECT_LT(prim.material, static_cast<int>(y.materials.size()));
  }
}

}  // namespace
}  // namespace p3ds
