// The .3ds lights in the glTF as KHR_lights_punctual lights (gltf/light.cpp, fixtures.h lamps()):
// types, cones, colour and intensity derived by hand from the fixture's values; the omni on its
// keyframer node, the spot on an aimed child that follows its moving target; without a keyframer,
// each light on a root node of its own; a light that is off is not written; and `phong3ds render`
// of our glTF lights the scene with 3ds Max's colours again.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <map>
#include <numbers>

#include "converters/3ds2gltf/convert.h"
#include "fixtures.h"
#include "gltf/gltf_reader.h"
#include "gltf/gltf_writer.h"
#include "reader/reader.h"
#include "scene/from3ds.h"
#include "scene/instances.h"
#include "support/gltf_read.h"
#include "support/test_dir.h"
#include "writer3ds/writer3ds.h"

namespace p3ds {
namespace {

namespace fs = std::filesystem;

// The sRGB decoding, written out here: IEC 61966-2-1, continued above 1 by the same curve.
double srgbDecoded(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

class LightsTest : public ::testing::Test {
 protected:
  testgltf::Gltf convert(const raw::File& f) {
    const fs::path in = dir_.dir / "lamps.3ds";
    fixtures::writeBytes(in, w3ds::write3ds(f));
    const ConvertResult r = convertFile(in, dir_.dir / "lamps.gltf", ConvertOptions{});
    EXPECT_EQ(r.code, kExitOk) << r.error;
    return testgltf::load(dir_.dir / "lamps.gltf");
  }
  static std::map<std::string, size_t> nodesByName(const testgltf::Gltf& g) {
    std::map<std::string, size_t> out;
    for (size_t i = 0; i < g.doc["nodes"].size(); ++i) out[g.doc["nodes"][i].value("name", "")] = i;
    return out;
  }
  static int lightOf(const testgltf::Gltf& g, size_t node) {
    const auto& n = g.doc["nodes"][node];
    if (!n.contains("extensions") || !n["extensions"].contains("KHR_lights_punctual")) return -1;
    return n["extensions"]["KHR_lights_punctual"]["light"].get<int>();
  }
  test::TestDir dir_{"p3ds_lights_"};
};

// The values both layouts share: bulb = point, colour (255, 128, 0)/255 × 2, so m = 2, colour
// lin(1, 128/255, 0) and intensity π · 5² · lin(2) (the cube's centre is 5 from the bulb); beam =
// spot with half the 3ds cones (15°, 30°), white, 4 from the centre: π · 4² · lin(1) = 16π.
void expectLampObjects(const testgltf::Gltf& g) {
  const auto& used = g.doc["extensionsUsed"];
  EXPECT_NE(std::find(used.begin(), used.end(), "KHR_lights_punctual"), used.end());
  const auto& lights = g.doc["extensions"]["KHR_lights_punctual"]["lights"];
  ASSERT_EQ(lights.size(), 2u);
  for (const auto& l : lights) {
    if (l["name"] == "bulb") {
      EXPECT_EQ(l["type"], "point");
      EXPECT_NEAR(l["color"][0].get<double>(), 1.0, 1e-6);
      EXPECT_NEAR(l["color"][1].get<double>(), srgbDecoded(128.0 / 255.0), 1e-6);
      EXPECT_NEAR(l["color"][2].get<double>(), 0.0, 1e-9);
      const double intensity = std::numbers::pi * 25.0 * srgbDecoded(2.0);  // float decoding: 1e-6
      EXPECT_NEAR(l["intensity"].get<double>(), intensity, 1e-6 * intensity);
      EXPECT_NEAR(l["extras"]["color_3ds"][0].get<double>(), 2.0, 1e-6);
      EXPECT_NEAR(l["extras"]["color_3ds"][1].get<double>(), 2.0 * 128.0 / 255.0, 1e-6);
      EXPECT_NEAR(l["extras"]["reference_distance"].get<double>(), 5.0, 1e-9);
    } else {
      EXPECT_EQ(l["name"], "beam");
      EXPECT_EQ(l["type"], "spot");
      EXPECT_NEAR(l["intensity"].get<double>(), 16.0 * std::numbers::pi, 1e-4);
      EXPECT_NEAR(l["spot"]["innerConeAngle"].get<double>(), std::numbers::pi / 12.0, 1e-6);
      EXPECT_NEAR(l["spot"]["outerConeAngle"].get<double>(), std::numbers::pi / 6.0, 1e-6);
    }
  }
}

// Where node `i` of g looks at time t: its world −Z axis (glTF lights and cameras look down −Z).
glm::dvec3 lookAt(const testgltf::Gltf& g, size_t i, double t) {
  const glm::dmat4 w = testgltf::worldAt(g, t)[i];
  return glm::normalize(-glm::dvec3(w[2]));
}

TEST_F(LightsTest, KeyframerLightsAreOnTheirNodesAndTheSpotFollowsItsTarget) {
  const testgltf::Gltf g = convert(fixtures::lamps());
  expectLampObjects(g);
  auto node = nodesByName(g);
  ASSERT_TRUE(node.count("bulb") && node.count("beam") && node.count("beam.light") &&
              node.count("beam.target"));
  const auto& lights = g.doc["extensions"]["KHR_lights_punctual"]["lights"];
  // The cube is drawn, by its keyframer node.
  ASSERT_TRUE(node.count("cube_flat"));
  EXPECT_TRUE(g.doc["nodes"][node["cube_flat"]].contains("mesh"));
  // The omni on its own node, at (0, 0, 5) Z-up = (0, 5, 0) Y-up.
  const int bulb = lightOf(g, node["bulb"]);
  ASSERT_GE(bulb, 0);
  EXPECT_EQ(lights[static_cast<size_t>(bulb)]["name"], "bulb");
  const glm::dvec3 at(testgltf::worldAt(g, 0.0)[node["bulb"]][3]);
  EXPECT_NEAR(glm::length(at - glm::dvec3(0, 5, 0)), 0.0, 1e-6);
  // The spot on "beam.light", a child of "beam" (which carries none).
  EXPECT_LT(lightOf(g, node["beam"]), 0);
  const int beam = lightOf(g, node["beam.light"]);
  ASSERT_GE(beam, 0);
  EXPECT_EQ(lights[static_cast<size_t>(beam)]["name"], "beam");
  const auto& children = g.doc["nodes"][node["beam"]]["children"];
  EXPECT_NE(std::find(children.begin(), children.end(), node["beam.light"]), children.end());
  // From (4, 0, 0) towards the target: the origin at frame 0, (0, 4, 0) Z-up = (0, 0, −4) Y-up at
  // frame 10 (t = 1/3 s), halfway (0, 2, 0) → (0, 0, −2) at frame 5 (two keys, TCB 0: a line).
  const struct {
    double t;
    glm::dvec3 dir;
  } expect[] = {{0.0, {-1, 0, 0}},
                {5.0 / 30.0, glm::normalize(glm::dvec3(-4, 0, -2))},
                {10.0 / 30.0, glm::normalize(glm::dvec3(-4, 0, -4))}};
  for (const auto& e : expect) {
    const glm::dvec3 d = lookAt(g, node["beam.light"], e.t);
    EXPECT_NEAR(glm::length(d - e.dir), 0.0, 1e-5) << "t = " << e.t;
  }
}

TEST_F(LightsTest, WithoutAKeyframerEachLightIsOnARootNodeOfItsOwn) {
  raw::File f = fixtures::lamps();
  f.kfdata.reset();
  f.keyframer.reset();
  const testgltf::Gltf g = convert(f);
  expectLampObjects(g);
  auto node = nodesByName(g);
  ASSERT_TRUE(node.count("bulb") && node.count("beam"));
  const auto& roots = g.doc["scenes"][0]["nodes"];
  for (const char* name : {"bulb", "beam"}) {
    EXPECT_NE(std::find(roots.begin(), roots.end(), node[name]), roots.end()) << name;
    EXPECT_GE(lightOf(g, node[name]), 0) << name;
  }
  EXPECT_NEAR(glm::length(glm::dvec3(testgltf::worldAt(g, 0.0)[node["beam"]][3]) - glm::dvec3(4, 0, 0)), 0.0,
              1e-6);
  EXPECT_NEAR(glm::length(lookAt(g, node["beam"], 0.0) - glm::dvec3(-1, 0, 0)), 0.0, 1e-6);
}

TEST_F(LightsTest, ALightThatIsOffIsNotWritten) {
  raw::File f = fixtures::lamps();
  f.objects[1].light->off = true;  // the bulb
  const testgltf::Gltf g = convert(f);
  const auto& lights = g.doc["extensions"]["KHR_lights_punctual"]["lights"];
  ASSERT_EQ(lights.size(), 1u);
  EXPECT_EQ(lights[0]["name"], "beam");
  auto node = nodesByName(g);
  EXPECT_LT(lightOf(g, node["bulb"]), 0);
}

// A light node with a moving position moves the preview's light (sceneAtFrame) and the glTF's.
TEST_F(LightsTest, AMovingLightMovesInThePreviewAndInTheGltf) {
  raw::File f = fixtures::lamps();
  raw::Track<glm::vec3>& p = *f.kfdata->nodes[1].position;  // the bulb: (0, 0, 5) → (0, 0, 9)
  raw::KeyHeader at10;
  at10.frame = 10;
  p.keys.push_back({at10, glm::vec3(0, 0, 9)});
  p.key_count = 2;
  const testgltf::Gltf g = convert(f);
  auto node = nodesByName(g);
  const glm::dvec3 end(testgltf::worldAt(g, 10.0 / 30.0)[node["bulb"]][3]);
  EXPECT_NEAR(glm::length(end - glm::dvec3(0, 9, 0)), 0.0, 1e-5);

  ReadResult rr = read3dsFile(dir_.dir / "lamps.3ds");
  ASSERT_TRUE(rr.ok);
  Diagnostics d("lamps.3ds");
  const Scene s = sceneFrom3ds(rr.file, d).scene;
  for (auto [frame, z] : {std::pair{0.0, 5.0f}, {5.0, 7.0f}, {10.0, 9.0f}}) {
    const Scene at = sceneAtFrame(s, frame);
    bool found = false;
    for (const LightDesc& l : at.lights) {
      if (l.name != "bulb") continue;
      found = true;
      EXPECT_NEAR(glm::length(glm::dvec3(l.position) - glm::dvec3(0, 0, z)), 0.0, 1e-5) << "frame " << frame;
    }
    EXPECT_TRUE(found);
  }
}

// Reading our glTF back: both lights come back as 3ds Max's (colour × multiplier, no falloff)
// at their nodes' positions, so the preview of the glTF is lit as the .3ds was.
TEST_F(LightsTest, OurGltfLightsReadBackWithTheir3dsColours) {
  convert(fixtures::lamps());
  Scene s;
  Diagnostics d("lamps.gltf");
  ASSERT_TRUE(readGltfScene(dir_.dir / "lamps.gltf", GltfLaw::Phong, s, d));
  ASSERT_EQ(s.lights.size(), 2u);
  for (const LightDesc& l : s.lights) {
    EXPECT_EQ(l.type, LightDesc::Type::Point);
    if (l.name == "bulb") {
      EXPECT_NEAR(glm::length(glm::dvec3(l.position) - glm::dvec3(0, 5, 0)), 0.0, 1e-5);
      EXPECT_NEAR(l.color.r, 2.0f, 1e-6f);
      EXPECT_NEAR(l.color.g, 2.0f * 128.0f / 255.0f, 1e-6f);
      EXPECT_NEAR(l.color.b, 0.0f, 1e-6f);
    } else {
      EXPECT_EQ(l.name, "beam");
      EXPECT_NEAR(glm::length(glm::dvec3(l.position) - glm::dvec3(4, 0, 0)), 0.0, 1e-5);
      EXPECT_NEAR(l.color.r, 1.0f, 1e-6f);
    }
  }
}

}  // namespace
}  // namespace p3ds

namespace p3ds {
namespace {

// linearLight, the converter's light rule, and writtenGltfScene, which lights a comparison's
// glTF side with it: with m the largest channel of colour × multiplier, colour lin(c / m) and
// intensity scale lin(m), lin the sRGB EOTF written out here.
TEST(LinearLight, ColourByTheLargestChannelAndIntensityByItsDecodedValue) {
  const auto lin = [](double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); };
  const glm::vec3 c(1.2f, 0.6f, 0.3f);  // a light of colour (1, 0.5, 0.25) at multiplier 1.2
  const LinearLight l = linearLight(c);
  EXPECT_NEAR(l.color.r, 1.0, 1e-7);
  EXPECT_NEAR(l.color.g, lin(0.5), 1e-6);
  EXPECT_NEAR(l.color.b, lin(0.25), 1e-6);
  EXPECT_NEAR(l.scale, lin(1.2), 1e-6);                                 // the curve continues above 1
  EXPECT_NEAR(linearLight(glm::vec3(0.6f)).value().g, lin(0.6), 1e-6);  // grey: lin per channel
  EXPECT_EQ(linearLight(glm::vec3(0.0f)).scale, 0.0);
  EXPECT_EQ(linearLight(glm::vec3(NAN)).scale, 0.0);

  Scene s;
  s.ambient = glm::vec3(0.1f);
  LightDesc light;
  light.color = c;
  s.lights.push_back(light);
  s.materials.push_back(Material{});
  const Scene g = writtenGltfScene(s);
  EXPECT_NEAR(g.ambient.r, lin(0.1), 1e-6);
  EXPECT_NEAR(g.lights[0].color.g, lin(0.5) * lin(1.2), 1e-6);
  ASSERT_TRUE(g.materials[0].gltf.has_value());
  EXPECT_FALSE(s.materials[0].gltf.has_value());
}

}  // namespace
}  // namespace p3ds
