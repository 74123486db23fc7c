// .3ds keyframer → Scene::nodes and the scene at a frame (scene/from3ds.h nodesFrom3ds,
// scene/instances.h): the instance and hierarchy files of the corpus, hostile hierarchies and
// keys, and the rule for a mesh node without rotation and scale tracks (docs/MODEL.md §13.5).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>

#include "reader/reader.h"
#include "scene/from3ds.h"
#include "scene/instances.h"

namespace p3ds {
namespace {

raw::Mesh triangle(const glm::mat4& m) {
  raw::Mesh mesh;
  // Object-space points (0,0,0), (1,0,0), (0,1,0), stored in world space by m.
  for (glm::vec3 p : {glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)})
    mesh.points.push_back(glm::vec3(m * glm::vec4(p, 1)));
  mesh.faces = {{0, 1, 2, 7}};
  std::array<float, 12> mm{};
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 3; ++k) mm[size_t(3 * c + k)] = m[c][k];
  mesh.matrix = mm;
  return mesh;
}

raw::KeyframerNode node(uint16_t id, const std::string& name, uint16_t parent) {
  raw::KeyframerNode n;
  n.tag = 0xB002;
  n.node_id = id;
  n.header = raw::NodeHeader{name, 0, 0, parent};
  return n;
}

raw::Track<glm::vec3> posTrack(glm::vec3 v) {
  raw::Track<glm::vec3> t;
  t.key_count = 1;
  t.keys = {{raw::KeyHeader{}, v}};
  return t;
}

bool hasMessage(const Diagnostics& d, const std::string& part) {
  for (const auto& x : d.items())
    if (x.message.find(part) != std::string::npos) return true;
  return false;
}

TEST(KeyframerNodes, CorpusInstancesAndHierarchy) {
  const std::filesystem::path dir =
      std::filesystem::path(P3DS_CORPUS_DIR) / "online3dviewer/test/testfiles/3ds";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "corpus not found at " << dir;
  {
    const ReadResult r = read3dsFile(dir / "cube_four_instances.3ds");
    Diagnostics d("four");
    const Scene s = sceneFrom3ds(r.file, d).scene;
    ASSERT_EQ(s.nodes.size(), 4u);
    for (size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(s.nodes[i].kind, SceneNode::Kind::Mesh);
      EXPECT_EQ(s.nodes[i].mesh, 0);
      EXPECT_EQ(s.nodes[i].name, "cube.0" + std::to_string(i + 1));
    }
    const Scene at = sceneAtFrame(s, s.first_frame);
    ASSERT_EQ(at.meshes.size(), 4u);
    // The instances sit 2 units apart (positions (0,0,0), (2,0,0), (2,2,0), (0,2,0)).
    const glm::vec3 shift = at.meshes[1].positions[0] - at.meshes[0].positions[0];
    EXPECT_NEAR(shift.x, 2.0f, 1e-5f);
    EXPECT_NEAR(shift.y, 0.0f, 1e-5f);
  }
  {
    const ReadResult r = read3dsFile(dir / "cube_hierarchy.3ds");
    Diagnostics d("hierarchy");
    const Scene s = sceneFrom3ds(r.file, d).scene;
    ASSERT_EQ(s.nodes.size(), 10u);
    EXPECT_EQ(s.nodes[0].kind, SceneNode::Kind::Group);
    EXPECT_EQ(s.nodes[0].name, "Node 01");
    EXPECT_EQ(s.nodes[1].parent, 0);
    EXPECT_EQ(s.nodes[1].name, "Cube.01");
    EXPECT_EQ(s.nodes[5].name, "Node 02");
    EXPECT_EQ(s.nodes[6].parent, 5);
    const Scene at = sceneAtFrame(s, 0);
    EXPECT_EQ(at.meshes.size(), 8u);
    // The second group is 3 units above the first.
    EXPECT_NEAR(at.meshes[4].positions[0].z - at.meshes[0].positions[0].z, 3.0f, 1e-5f);
  }
}

TEST(KeyframerNodes, HostileHierarchyBecomesRoots) {
  raw::File f;
  f.root_id = 0x4D4D;
  raw::Object o;
  o.name = "Tri";
  o.mesh = triangle(glm::mat4(1.0f));
  f.objects.push_back(o);
  raw::Keyframer k;
  k.nodes = {node(0, "Tri", 2), node(1, "Tri", 1), node(2, "Tri", 0), node(3, "Tri", 999),
             node(4, "Tri", 0xFFFF)};
  k.nodes[4].position = posTrack(glm::vec3(std::nanf(""), 0, 0));
  raw::Track<raw::RotationValue> rot;
  rot.key_count = 1;
  rot.keys = {{raw::KeyHeader{}, {1.0f, glm::vec3(0)}}};
  k.nodes[4].rotation = rot;
  f.kfdata = k;
  Diagnostics d("hostile");
  const Scene s = sceneFrom3ds(f, d).scene;
  ASSERT_EQ(s.nodes.size(), 5u);
  EXPECT_TRUE(hasMessage(d, "node is its own parent")) << d.items().size();
  EXPECT_TRUE(hasMessage(d, "parent id 999 names no node"));
  EXPECT_TRUE(hasMessage(d, "loops back"));
  EXPECT_TRUE(hasMessage(d, "non-finite values dropped"));
  EXPECT_TRUE(hasMessage(d, "zero-length axis"));
  for (size_t i = 0; i < s.nodes.size(); ++i) EXPECT_LT(s.nodes[i].parent, int(i)) << "parents come first";
  const Scene at = sceneAtFrame(s, 0);
  EXPECT_EQ(at.meshes.size(), 5u);
  for (const TriMesh& m : at.meshes)
    for (const glm::vec3& p : m.positions)
      EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
}

// A position track only (no rotation, no scale), the rotation living in MESH_MATRIX: the mesh is
// drawn where its points are stored. lib3ds' rule (R = I, S = 1) would turn it back by −90°.
TEST(KeyframerNodes, PositionOnlyNodeKeepsTheMeshMatrixRotation) {
  const glm::mat4 m =
      glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(5, 0, 0)), 1.5707964f, glm::vec3(0, 0, 1));
  raw::File f;
  f.root_id = 0x4D4D;
  raw::Object o;
  o.name = "Tri";
  o.mesh = triangle(m);
  f.objects.push_back(o);
  raw::Keyframer k;
  k.nodes = {node(0, "Tri", 0xFFFF)};
  k.nodes[0].position = posTrack(glm::vec3(5, 0, 0));
  f.kfdata = k;
  Diagnostics d("incomplete");
  const Scene s = sceneFrom3ds(f, d).scene;
  EXPECT_TRUE(hasMessage(d, "taken from MESH_MATRIX"));
  const Scene at = sceneAtFrame(s, 0);
  ASSERT_EQ(at.meshes.size(), 1u);
  const glm::vec3 stored = o.mesh->points[1];  // object (1,0,0) → world (5,1,0)
  bool found = false;
  for (const glm::vec3& p : at.meshes[0].positions) found = found || glm::length(p - stored) < 1e-5f;
  EXPECT_TRUE(found);
  // lib3ds: T(pos) · MESH_MATRIX⁻¹ puts that point at (6, 0, 0).
  const glm::dmat4 lib3ds = instancePlacement(glm::translate(glm::dmat4(1.0), glm::dvec3(5, 0, 0)),
                                              glm::dvec3(0), glm::inverse(glm::dmat4(m)));
  const glm::dvec3 theirs = glm::dvec3(lib3ds * glm::dvec4(glm::dvec3(stored), 1.0));
  EXPECT_NEAR(theirs.x, 6.0, 1e-5);
  EXPECT_NEAR(theirs.y, 0.0, 1e-5);
}

TEST(KeyframerNodes, NoKeyframerNoNodes) {
  raw::File f;
  f.root_id = 0x4D4D;
  raw::Object o;
  o.name = "Tri";
  o.mesh = triangle(glm::mat4(1.0f));
  f.objects.push_back(o);
  Diagnostics d("plain");
  const Scene s = sceneFrom3ds(f, d).scene;
  EXPECT_TRUE(s.nodes.empty());
  const Scene at = sceneAtFrame(s, 0);
  ASSERT_EQ(at.meshes.size(), 1u);
  EXPECT_EQ(at.meshes[0].positions, s.meshes[0].positions);
}

}  // namespace
}  // namespace p3ds
