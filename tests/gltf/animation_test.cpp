// The keyframer in the glTF (fixtures.h rig()): the written nodes and animation, evaluated by the
// tests' own glTF reader (support/gltf_read.h), put every vertex of every instance where the
// model's evaluation of the same scene puts it (scene/instances.h sceneAtFrame: matrices, not the
// writer's TRS and axis conversion); instances with the same pivot share a mesh; constant tracks
// give no channel and linear ones two keys; triangles keep their front where their normals point,
// through a mirroring MESH_MATRIX too; --fps scales the times.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <map>

#include "converters/3ds2gltf/convert.h"
#include "fixtures.h"
#include "reader/reader.h"
#include "scene/from3ds.h"
#include "scene/instances.h"
#include "support/gltf_read.h"
#include "writer3ds/writer3ds.h"

namespace p3ds {
namespace {

namespace fs = std::filesystem;

class RigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("p3ds_rig_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    in_ = dir_ / "rig.3ds";
    fixtures::writeBytes(in_, w3ds::write3ds(fixtures::rig()));
  }
  void TearDown() override { fs::remove_all(dir_); }
  testgltf::Gltf convert(double fps = 30.0) {
    ConvertOptions o;
    o.fps = fps;
    const ConvertResult r = convertFile(in_, dir_ / "rig.gltf", o);
    EXPECT_EQ(r.code, kExitOk) << r.error;
    return testgltf::load(dir_ / "rig.gltf");
  }
  Scene scene() {
    ReadResult rr = read3dsFile(in_);
    EXPECT_TRUE(rr.ok);
    Diagnostics d(in_.string());
    return sceneFrom3ds(rr.file, d).scene;
  }
  fs::path dir_, in_;
};

TEST_F(RigTest, EveryVertexOfEveryInstanceIsWhereTheModelPutsIt) {
  const testgltf::Gltf g = convert();
  const Scene s = scene();
  ASSERT_EQ(g.doc["nodes"].size(), 5u);
  for (int frame : {0, 3, 5, 10}) {
    const Scene at = sceneAtFrame(s, frame);
    std::map<std::string, const TriMesh*> by_name;
    for (const TriMesh& m : at.meshes) by_name[m.name] = &m;
    const std::vector<glm::dmat4> world = testgltf::worldAt(g, frame / 30.0);
    size_t instances = 0;
    for (size_t i = 0; i < world.size(); ++i) {
      const auto& n = g.doc["nodes"][i];
      if (!n.contains("mesh")) continue;
      ++instances;
      const std::string name = n["name"];
      ASSERT_TRUE(by_name.count(name)) << name;
      const TriMesh& expect = *by_name[name];
      const auto& prim = g.doc["meshes"][n["mesh"].get<size_t>()]["primitives"][0];
      const std::vector<double> p = g.accessor(prim["attributes"]["POSITION"].get<int>());
      ASSERT_EQ(p.size(), expect.positions.size() * 3) << name;
      for (size_t v = 0; v < expect.positions.size(); ++v) {
        const glm::dvec3 y(world[i] * glm::dvec4(p[v * 3], p[v * 3 + 1], p[v * 3 + 2], 1.0));
        const glm::dvec3 z(y.x, -y.z, y.y);  // back to the file's Z-up
        for (int k = 0; k < 3; ++k)
          EXPECT_NEAR(z[k], expect.positions[v][k], 1e-4) << name << " frame " << frame << " vertex " << v;
      }
    }
    EXPECT_EQ(instances, 4u);
  }
  // Hand-derived spot checks: box.a = rig(t) · T(0,0,2) · T(−pivot) — at frame 5 the rig is at
  // x = 5, so the cube [−1,1]³ spans x ∈ [3, 5], z ∈ [1, 3].
  const Scene five = sceneAtFrame(s, 5);
  for (const TriMesh& m : five.meshes) {
    if (m.name != "box.a") continue;
    glm::dvec3 lo(1e9), hi(-1e9);
    for (const glm::vec3& v : m.positions) lo = glm::min(lo, glm::dvec3(v)), hi = glm::max(hi, glm::dvec3(v));
    EXPECT_NEAR(lo.x, 3.0, 1e-5);
    EXPECT_NEAR(hi.x, 5.0, 1e-5);
    EXPECT_NEAR(lo.z, 1.0, 1e-5);
    EXPECT_NEAR(hi.z, 3.0, 1e-5);
  }
}

TEST_F(RigTest, InstancesWithOnePivotShareAMeshAndOnlyMovingPathsAreChannels) {
  const testgltf::Gltf g = convert();
  // box.a and box.b share pivot (1,0,0), box.c has pivot 0, arm is its own mesh.
  EXPECT_EQ(g.doc["meshes"].size(), 3u);
  std::map<std::string, size_t> node;
  for (size_t i = 0; i < g.doc["nodes"].size(); ++i) node[g.doc["nodes"][i]["name"]] = i;
  EXPECT_EQ(g.doc["nodes"][node["box.a"]]["mesh"], g.doc["nodes"][node["box.b"]]["mesh"]);
  EXPECT_NE(g.doc["nodes"][node["box.a"]]["mesh"], g.doc["nodes"][node["box.c"]]["mesh"]);
  // The hierarchy: rig holds box.a and box.b; box.c, arm and rig are roots.
  EXPECT_EQ(g.doc["nodes"][node["rig"]]["children"].size(), 2u);
  EXPECT_EQ(g.doc["scenes"][0]["nodes"].size(), 3u);
  ASSERT_EQ(g.doc["animations"].size(), 1u);
  const auto& a = g.doc["animations"][0];
  ASSERT_EQ(a["channels"].size(), 2u);
  for (const auto& ch : a["channels"]) {
    const size_t target = ch["target"]["node"];
    const std::string path = ch["target"]["path"];
    const auto& smp = a["samplers"][ch["sampler"].get<size_t>()];
    EXPECT_EQ(smp["interpolation"], "LINEAR");
    const std::vector<double> times = g.accessor(smp["input"].get<int>());
    // Both motions are linear between their two keys (two keys, TCB 0: a line; two rotation
    // keys about one axis: a slerp), so the 11 sampled frames reduce to the two keys.
    ASSERT_EQ(times.size(), 2u) << path;
    EXPECT_DOUBLE_EQ(times[0], 0.0);
    EXPECT_NEAR(times[1], 10.0 / 30.0, 1e-7);
    if (target == node["rig"]) {
      EXPECT_EQ(path, "translation");
      const std::vector<double> v = g.accessor(smp["output"].get<int>());
      EXPECT_NEAR(v[3], 10.0, 1e-6);  // (10, 0, 0) in Y-up is (10, 0, 0)
    } else {
      EXPECT_EQ(target, node["box.b"]);
      EXPECT_EQ(path, "rotation");
      // 90° then 180° about the file's +Z, which is glTF's −Y... with 3DS' sign (a positive
      // angle turns +X towards −Y): quaternion (0, sin(±45°), 0, cos 45°) at the first key.
      const std::vector<double> q = g.accessor(smp["output"].get<int>());
      EXPECT_NEAR(std::abs(q[1]), std::sqrt(0.5), 1e-6);
      EXPECT_NEAR(std::abs(q[3]), std::sqrt(0.5), 1e-6);
      EXPECT_NEAR(std::abs(q[5]), 1.0, 1e-6);  // 180° at the last key
    }
  }
}

TEST_F(RigTest, TrianglesFaceWhereTheirNormalsPointThroughAMirroringMeshMatrix) {
  const testgltf::Gltf g = convert();
  const std::vector<glm::dmat4> world = testgltf::worldAt(g, 0.0);
  size_t checked = 0;
  for (size_t i = 0; i < world.size(); ++i) {
    const auto& n = g.doc["nodes"][i];
    if (!n.contains("mesh")) continue;
    const glm::dmat3 nm = glm::transpose(glm::inverse(glm::dmat3(world[i])));
    for (const auto& prim : g.doc["meshes"][n["mesh"].get<size_t>()]["primitives"]) {
      const std::vector<double> p = g.accessor(prim["attributes"]["POSITION"].get<int>());
      const std::vector<double> nn = g.accessor(prim["attributes"]["NORMAL"].get<int>());
      const std::vector<double> idx = g.accessor(prim["indices"].get<int>());
      auto pos = [&](size_t v) {
        return glm::dvec3(world[i] * glm::dvec4(p[v * 3], p[v * 3 + 1], p[v * 3 + 2], 1.0));
      };
      for (size_t t = 0; t + 2 < idx.size(); t += 3) {
        const size_t a = size_t(idx[t]), b = size_t(idx[t + 1]), c = size_t(idx[t + 2]);
        const glm::dvec3 face = glm::cross(pos(b) - pos(a), pos(c) - pos(a));
        const glm::dvec3 normal = nm * glm::dvec3(nn[a * 3], nn[a * 3 + 1], nn[a * 3 + 2]);
        EXPECT_GT(glm::dot(face, normal), 0.0) << n["name"] << " triangle " << t / 3;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 4u * 12u);
}

TEST_F(RigTest, FpsScalesTheTimes) {
  const testgltf::Gltf g = convert(10.0);
  const auto& a = g.doc["animations"][0];
  const std::vector<double> times = g.accessor(a["samplers"][0]["input"].get<int>());
  ASSERT_EQ(times.size(), 2u);
  EXPECT_NEAR(times[1], 1.0, 1e-7);
}

// A segment past the sampling budget is sampled every k-th frame with a warning (every kept key on
// the k-frame grid), and the keys at
// frames 300,000 (a multiple of k) and 600,000 (the last, always kept) still land exactly. The
// budget: 2^18 poses and 2^16 frames, k = ceil(600,001 / (budget − 1)) as poses.cpp computes it:
//  - the rig's 5 nodes: 2^18 / 5 = 52,428 frames → k = 12 (the pose budget binds);
//  - the dummy alone: 2^16 = 65,536 frames → k = 10 (the frame budget binds).
void expectThinnedSampling(const fs::path& in, const fs::path& out, bool dummy_only, int k) {
  raw::File f = fixtures::rig();
  f.kfdata->segment = std::array<int32_t, 2>{0, 600000};
  if (dummy_only) f.kfdata->nodes.resize(1);
  raw::Track<glm::vec3>& p = *f.kfdata->nodes[0].position;  // the dummy "rig"
  p.keys.clear();
  for (auto [frame, v] :
       {std::pair{0, glm::vec3(0, 0, 0)}, {300000, glm::vec3(10, 5, 0)}, {600000, glm::vec3(20, 0, 0)}}) {
    raw::KeyHeader h;
    h.frame = static_cast<uint32_t>(frame);
    p.keys.push_back({h, v});
  }
  p.key_count = 3;
  for (auto& n : f.kfdata->nodes) n.rotation->keys.resize(1), n.rotation->key_count = 1;
  fixtures::writeBytes(in, w3ds::write3ds(f));
  const ConvertResult r = convertFile(in, out, ConvertOptions{});
  ASSERT_EQ(r.code, kExitOk) << r.error;
  bool warned = false;
  for (const auto& d : r.diagnostics.items())
    warned = warned || d.message.find("sampled every few frames") != std::string::npos;
  EXPECT_TRUE(warned);
  const testgltf::Gltf g = testgltf::load(out);
  const auto& a = g.doc["animations"][0];
  ASSERT_EQ(a["channels"].size(), 1u);
  const std::vector<double> times = g.accessor(a["samplers"][0]["input"].get<int>());
  ASSERT_GE(times.size(), 3u);
  EXPECT_NEAR(times.back(), 600000.0 / 30.0, 2e-3);
  const double half = 0.5 * k;
  for (double t : times) {
    const double frame = t * 30.0;
    EXPECT_NEAR(std::fmod(frame + half, static_cast<double>(k)), half, 0.2)
        << "a key off the " << k << "-frame grid at frame "
        << frame;  // float times: ±0.06 frames at 20,000 s
  }
  // The rig's node at the middle and last keys: (10, 5, 0) and (20, 0, 0) in the file's Z-up are
  // (10, 0, −5) and (20, 0, 0) in glTF's Y-up.
  size_t rig = 0;
  for (size_t i = 0; i < g.doc["nodes"].size(); ++i)
    if (g.doc["nodes"][i]["name"] == "rig") rig = i;
  for (auto [frame, expect] :
       {std::pair{300000.0, glm::dvec3(10, 0, -5)}, {600000.0, glm::dvec3(20, 0, 0)}}) {
    const glm::dvec3 at(testgltf::worldAt(g, frame / 30.0)[rig][3]);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(at[c], expect[c], 1e-3) << "frame " << frame;
  }
}

TEST_F(RigTest, ASegmentPastThePoseBudgetIsSampledEveryFewFramesWithAWarning) {
  expectThinnedSampling(in_, dir_ / "rig.gltf", false, 12);
}

TEST_F(RigTest, ASegmentPastTheFrameBudgetIsSampledEveryFewFramesWithAWarning) {
  expectThinnedSampling(in_, dir_ / "rig.gltf", true, 10);
}

// A keyframer node with an empty name that names no object, at the origin and without children,
// is a glTF node with nothing in it: written as {} (an object, as glTF wants), not as the null
// tinygltf's serialiser gives an object without members.
TEST_F(RigTest, ANamelessDummyAtTheOriginIsAnEmptyNodeObject) {
  raw::File f = fixtures::rig();
  f.kfdata->nodes.push_back(fixtures::kfNode(5, "", 0xFFFF, "", {0, 0, 0}, {0, 0, 0}));
  fixtures::writeBytes(in_, w3ds::write3ds(f));
  const testgltf::Gltf g = convert();
  size_t empty = 0;
  for (const auto& n : g.doc["nodes"]) {
    ASSERT_TRUE(n.is_object()) << n.dump();
    empty += n.empty() ? 1 : 0;
  }
  EXPECT_EQ(empty, 1u);
}

// A file without a keyframer keeps one root node per mesh and no animation.
TEST_F(RigTest, AFileWithoutKeyframerHasNoAnimation) {
  raw::File f = fixtures::rig();
  f.kfdata.reset();
  f.keyframer.reset();
  fixtures::writeBytes(in_, w3ds::write3ds(f));
  const testgltf::Gltf g = convert();
  EXPECT_FALSE(g.doc.contains("animations"));
  EXPECT_EQ(g.doc["nodes"].size(), 2u);
  EXPECT_EQ(g.doc["scenes"][0]["nodes"].size(), 2u);
}

}  // namespace
}  // namespace p3ds
