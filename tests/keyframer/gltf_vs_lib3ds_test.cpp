// The keyframer through the whole converter against lib3ds 1.3: every corpus file lib3ds reads is
// converted by 3ds2gltf's pipeline (p3ds::convert) to .glb, and the written file — its node
// hierarchy and its animation, evaluated by the tests' own glTF reader (support/gltf_read.h, as
// the glTF specification defines nodes and LINEAR channels) — places every mesh instance where
// lib3ds does: lib3ds_file_eval, then node matrix · T(−pivot) · MESH_MATRIX⁻¹ over the points
// its faces use, at the first, ⅓, ⅔ and last frame of the segment, within 1e-3 of the scene's
// extent. Instances are matched by name ("name" or "name.instance", in order). The animated ones
// are also played by three.js (tests/js/anim_boxes.mjs: GLTFLoader and an AnimationMixer in Node)
// at the same times, and its boxes must be lib3ds' too.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "converters/3ds2gltf/convert.h"
#include "lib3ds_witness.h"
#include "support/gltf_read.h"

namespace p3ds {
namespace {

namespace fs = std::filesystem;
using test::Box;
using test::InstanceBox;
using test::Lib3dsWitness;

struct Converted {
  testgltf::Gltf gltf;
  bool ok = false;
};

Converted convert(const std::string& path, const fs::path& dir) {
  Converted c;
  const fs::path out = dir / "out.glb";
  std::error_code ec;
  fs::remove(out, ec);
  ConvertOptions o;
  const ConvertResult r = convertFile(path, out, o);
  if (r.code != kExitOk) return c;
  c.gltf = testgltf::load(out);
  c.ok = true;
  return c;
}

// three.js' boxes of the mesh nodes of `glb` at `times` (anim_boxes.mjs), by glTF node index, in
// the file's Z-up frame; empty when node or three.js is missing.
std::map<size_t, std::vector<Box>> threeBoxes(const fs::path& glb, const std::vector<double>& times) {
  std::map<size_t, std::vector<Box>> out;
  std::string cmd = "node '";
  cmd += P3DS_JS_DIR;
  cmd += "/anim_boxes.mjs' '";
  cmd += glb.string();
  cmd += "'";
  for (double t : times) {
    cmd += ' ';
    cmd += std::to_string(t);
  }
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return out;
  std::string text;
  char buf[4096];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) text.append(buf, n);
  const int status = ::pclose(p);
  if (status != 0 || !nlohmann::json::accept(text)) {
    std::fprintf(stderr, "%s: exit status %d, %zu bytes of output\n", cmd.c_str(), status, text.size());
    return out;
  }
  const nlohmann::json doc = nlohmann::json::parse(text);
  for (const auto& n : doc["nodes"]) {
    std::vector<Box>& boxes = out[n["node"].get<size_t>()];
    for (const auto& b : n["boxes"]) {
      Box box;  // Y-up → the file's Z-up: (x, y, z) → (x, −z, y)
      box.add(glm::dvec3(b[0].get<double>(), -b[2].get<double>(), b[1].get<double>()));
      box.add(glm::dvec3(b[3].get<double>(), -b[5].get<double>(), b[4].get<double>()));
      boxes.push_back(box);
    }
  }
  return out;
}

bool threeAvailable() {
  return std::system("node --version > /dev/null 2>&1") == 0 &&
         fs::exists(fs::path(P3DS_JS_DIR) / "node_modules" / "three");
}

TEST(GltfVsLib3ds, EveryMeshInstanceOfTheWrittenFileIsWhereLib3dsPutsIt) {
  const std::string dir = P3DS_CORPUS_DIR;
  const auto files = test::corpusFiles(dir);
  if (files.empty()) GTEST_SKIP() << "corpus not found at " << dir;
  const fs::path tmp = fs::temp_directory_path() / ("p3ds_gltf_vs_lib3ds_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  if (!threeAvailable()) GTEST_SKIP() << "node or " << P3DS_JS_DIR << "/node_modules/three missing";
  int compared = 0, animated = 0, played = 0, three_compared = 0;
  for (const std::string& path : files) {
    Lib3dsWitness w(path);
    if (!w.ok()) continue;
    const std::string rel = fs::relative(path, dir).string();
    const std::vector<InstanceBox> first = w.boxesAt(w.segmentFrom());
    if (first.empty()) continue;
    const Converted c = convert(path, tmp);
    ASSERT_TRUE(c.ok) << rel << ": conversion failed";
    const bool has_animation = c.gltf.doc.contains("animations");
    const std::vector<double> frames = test::comparisonFrames(w.segmentFrom(), w.segmentTo());
    std::map<size_t, std::vector<Box>> three;
    if (has_animation) {
      std::vector<double> times;
      for (double f : frames) times.push_back((f - w.segmentFrom()) / 30.0);
      three = threeBoxes(tmp / "out.glb", times);
      EXPECT_FALSE(three.empty()) << rel << ": three.js did not play the animation";
      ++played;
    }
    for (size_t fi = 0; fi < frames.size(); ++fi) {
      const double frame = frames[fi];
      const std::vector<InstanceBox> theirs = w.boxesAt(frame);
      const double t = (frame - w.segmentFrom()) / 30.0;
      const std::vector<testgltf::InstanceBox> ours = testgltf::instanceBoxes(c.gltf, t, true);
      std::multimap<std::string, const testgltf::InstanceBox*> by_name;
      for (const auto& b : ours) by_name.emplace(b.name, &b);
      Box scene;
      for (const InstanceBox& b : theirs) scene.add(b.box);
      const double tol = 1e-3 * std::max(scene.diagonal(), 1e-6);
      for (const InstanceBox& b : theirs) {
        const std::string key = b.instance.empty() ? b.name : b.name + "." + b.instance;
        auto it = by_name.find(key);
        ASSERT_NE(it, by_name.end()) << rel << ": no glTF node '" << key << "'";
        const testgltf::InstanceBox& o = *it->second;
        by_name.erase(it);
        for (int k = 0; k < 3; ++k) {
          EXPECT_NEAR(o.lo[k], b.box.lo[k], tol) << rel << " frame " << frame << " " << key;
          EXPECT_NEAR(o.hi[k], b.box.hi[k], tol) << rel << " frame " << frame << " " << key;
        }
        if (auto t3 = three.find(o.node); has_animation && t3 != three.end() && fi < t3->second.size()) {
          for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(t3->second[fi].lo[k], b.box.lo[k], tol)
                << rel << " three.js, frame " << frame << " " << key;
            EXPECT_NEAR(t3->second[fi].hi[k], b.box.hi[k], tol)
                << rel << " three.js, frame " << frame << " " << key;
          }
          ++three_compared;
        }
      }
    }
    ++compared;
    animated += has_animation ? 1 : 0;
    std::printf("%-90s %3zu instances%s\n", rel.c_str(), first.size(), has_animation ? ", animated" : "");
  }
  fs::remove_all(tmp);
  // As in KeyframerVsLib3ds.CorpusInstanceBoxes: 24 files with keyframer instances, and the
  // animated ones among them (RotatingCube, the camera animations).
  EXPECT_GE(compared, 20);
  EXPECT_GE(animated, 2);
  EXPECT_EQ(played, animated);
  EXPECT_GE(three_compared, 4 * animated);
  std::printf("[gltf vs lib3ds] %d files, %d animated; %d instance boxes of three.js' playback compared\n",
              compared, animated, three_compared);
}

// The instance counts the keyframer issue names, in the written glTF: cube_four_instances is
// four cubes sharing one mesh; cube_hierarchy eight in two groups, the second 3 units above.
TEST(GltfVsLib3ds, InstancesShareOneMeshAndGroupsKeepTheirHierarchy) {
  const std::string base = std::string(P3DS_CORPUS_DIR) + "/online3dviewer/test/testfiles/3ds/";
  if (!fs::exists(base)) GTEST_SKIP() << "corpus not found at " << base;
  const fs::path tmp = fs::temp_directory_path() / ("p3ds_gltf_instances_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  const Converted four = convert(base + "cube_four_instances.3ds", tmp);
  ASSERT_TRUE(four.ok);
  EXPECT_EQ(four.gltf.doc["meshes"].size(), 1u);
  EXPECT_EQ(testgltf::instanceBoxes(four.gltf, 0.0, true).size(), 4u);
  const Converted tree = convert(base + "cube_hierarchy.3ds", tmp);
  ASSERT_TRUE(tree.ok);
  EXPECT_EQ(tree.gltf.doc["meshes"].size(), 1u);
  const auto boxes = testgltf::instanceBoxes(tree.gltf, 0.0, true);
  ASSERT_EQ(boxes.size(), 8u);
  EXPECT_EQ(tree.gltf.doc["scenes"][0]["nodes"].size(), 2u);  // the two dummies
  for (const auto& root : tree.gltf.doc["scenes"][0]["nodes"])
    EXPECT_EQ(tree.gltf.doc["nodes"][root.get<size_t>()]["children"].size(), 4u);
  EXPECT_NEAR(boxes[4].lo.z - boxes[0].lo.z, 3.0, 1e-6);
  fs::remove_all(tmp);
}

}  // namespace
}  // namespace p3ds
