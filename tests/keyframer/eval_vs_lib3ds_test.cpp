// The model's keyframer evaluation (model/tracks.h, model/keyframer.h) against lib3ds 1.3:
//  - random tracks (1–6 keys, unequal spacing, random tension / continuity / bias, the repeat and
//    smooth flags) through both implementations' curves, sampled from the first key to past the
//    last (lib3ds holds the last key's value before the first key of a non-repeating track, we
//    hold the first: docs/MODEL.md §13.4, so those frames are not compared);
//  - the ease curve against lib3ds_ease (lib3ds 1.3 does not apply ease when it evaluates a
//    track; its ease function is the same curve);
//  - every corpus file lib3ds reads: lib3ds' own nodes and keys evaluated by the model, and the
//    world box of each mesh instance (node matrix · T(−pivot) · MESH_MATRIX⁻¹ over the points
//    its faces use) at the first, ⅓, ⅔ and last frame of the segment, equal to lib3ds'
//    within 1e-3 of the scene's extent.
#include <gtest/gtest.h>
#include <lib3ds/ease.h>
#include <lib3ds/matrix.h>
#include <lib3ds/tracks.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <random>

#include "lib3ds_witness.h"
#include "model/keyframer.h"
#include "model/tracks.h"

namespace p3ds {
namespace {

using test::Box;
using test::InstanceBox;
using test::Lib3dsWitness;
using test::WitnessNode;

struct RandomTrack {
  uint16_t flags = 0;
  std::vector<KeySpline> splines;
};

RandomTrack randomTrack(std::mt19937& rng) {
  std::uniform_int_distribution<int> nkeys(1, 6), gap(1, 20), flags(0, 3);
  std::uniform_real_distribution<double> tcb(-1.0, 1.0);
  RandomTrack t;
  t.flags = static_cast<uint16_t>(flags(rng));
  int frame = std::uniform_int_distribution<int>(-10, 10)(rng);
  const int n = nkeys(rng);
  for (int i = 0; i < n; ++i) {
    KeySpline s;
    s.frame = frame;
    frame += gap(rng);
    // Round to float so that both implementations see the same parameters.
    s.tension = float(tcb(rng));
    s.continuity = float(tcb(rng));
    s.bias = float(tcb(rng));
    t.splines.push_back(s);
  }
  return t;
}

Lib3dsTcb lib3dsTcb(const KeySpline& s) {
  Lib3dsTcb t{};
  t.frame = s.frame;
  t.tens = float(s.tension);
  t.cont = float(s.continuity);
  t.bias = float(s.bias);
  return t;
}

// Frames from the first key to one key span past the last, in steps of a quarter frame.
std::vector<double> sampleFrames(const RandomTrack& t) {
  std::vector<double> f;
  const int first = t.splines.front().frame, last = t.splines.back().frame;
  for (double x = first; x <= last + (last - first) + 2; x += 0.25) f.push_back(x);
  return f;
}

TEST(KeyframerVsLib3ds, VectorCurves) {
  std::mt19937 rng(18);
  std::uniform_real_distribution<float> value(-10.0f, 10.0f);
  double worst = 0.0;
  for (int trial = 0; trial < 400; ++trial) {
    const RandomTrack rt = randomTrack(rng);
    VectorTrack ours;
    ours.mode = trackModeFromFlags(rt.flags);
    Lib3dsLin3Track theirs{};
    theirs.flags = rt.flags;
    for (const KeySpline& s : rt.splines) {
      const glm::vec3 v(value(rng), value(rng), value(rng));
      ours.keys.push_back({s, glm::dvec3(v)});
      Lib3dsLin3Key* k = lib3ds_lin3_key_new();
      k->tcb = lib3dsTcb(s);
      k->value[0] = v.x;
      k->value[1] = v.y;
      k->value[2] = v.z;
      lib3ds_lin3_track_insert(&theirs, k);
    }
    lib3ds_lin3_track_setup(&theirs);
    const VectorCurve curve(ours);
    for (double f : sampleFrames(rt)) {
      Lib3dsVector p;
      lib3ds_lin3_track_eval(&theirs, p, float(f));
      const glm::dvec3 o = curve.at(f);
      for (int i = 0; i < 3; ++i) {
        const double err = std::fabs(o[i] - double(p[i])) / (1.0 + std::fabs(double(p[i])));
        worst = std::max(worst, err);
        ASSERT_LT(err, 1e-4) << "trial " << trial << " frame " << f << " flags " << rt.flags << " keys "
                             << rt.splines.size() << ": ours " << o[i] << ", lib3ds " << p[i];
      }
    }
    lib3ds_lin3_track_free_keys(&theirs);
  }
  std::printf("vector curves: largest relative difference %.3g\n", worst);
}

TEST(KeyframerVsLib3ds, RotationCurves) {
  std::mt19937 rng(19);
  std::uniform_real_distribution<float> angle(-3.0f, 3.0f), axis(-1.0f, 1.0f);
  double worst = 0.0;
  for (int trial = 0; trial < 400; ++trial) {
    const RandomTrack rt = randomTrack(rng);
    RotationTrack ours;
    ours.mode = trackModeFromFlags(rt.flags);
    Lib3dsQuatTrack theirs{};
    theirs.flags = rt.flags;
    for (const KeySpline& s : rt.splines) {
      const float a = angle(rng);
      glm::vec3 ax(axis(rng), axis(rng), axis(rng));
      if (glm::length(ax) < 0.1f) ax = glm::vec3(0, 0, 1);
      RotationKey key;
      key.spline = s;
      key.angle = a;
      key.axis = glm::dvec3(ax);
      ours.keys.push_back(key);
      Lib3dsQuatKey* k = lib3ds_quat_key_new();
      k->tcb = lib3dsTcb(s);
      k->angle = a;
      k->axis[0] = ax.x;
      k->axis[1] = ax.y;
      k->axis[2] = ax.z;
      lib3ds_quat_track_insert(&theirs, k);
    }
    lib3ds_quat_track_setup(&theirs);
    const RotationCurve curve(ours);
    for (double f : sampleFrames(rt)) {
      Lib3dsQuat q;
      lib3ds_quat_track_eval(&theirs, q, float(f));
      Lib3dsMatrix m;
      lib3ds_matrix_identity(m);
      lib3ds_matrix_rotate(m, q);
      const glm::dmat3 o(glm::mat3_cast(glm::normalize(curve.at(f))));
      for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) {
          const double err = std::fabs(o[c][r] - double(m[c][r]));
          worst = std::max(worst, err);
          // lib3ds computes in float; its slerp's acos near 1 loses more than the curves' sums.
          ASSERT_LT(err, 2e-4) << "trial " << trial << " frame " << f << " flags " << rt.flags << " keys "
                               << rt.splines.size() << " entry " << c << r;
        }
      }
    }
    lib3ds_quat_track_free_keys(&theirs);
  }
  std::printf("rotation curves: largest matrix-entry difference %.3g\n", worst);
}

TEST(KeyframerVsLib3ds, EaseCurve) {
  std::mt19937 rng(20);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int i = 0; i < 20000; ++i) {
    const float u = unit(rng), from = unit(rng), to = unit(rng);
    const double theirs = lib3ds_ease(0.0f, u, 1.0f, from, to);
    ASSERT_NEAR(easeParameter(u, from, to), theirs, 1e-5) << u << " " << from << " " << to;
  }
}

// The model's placement of every instance lib3ds places, from lib3ds' own keys.
std::vector<Box> modelBoxes(const Lib3dsWitness& w, double frame) {
  const auto& nodes = w.nodes();
  std::vector<int> parent;
  std::vector<glm::dmat4> local;
  for (const WitnessNode& n : nodes) {
    parent.push_back(n.parent);
    const NodeMotion motion(n.tracks);
    const Trs trs = motion.at(frame);
    switch (n.kind) {
      case WitnessNode::Kind::Object:
        local.push_back(trs.matrix());
        break;
      case WitnessNode::Kind::Ambient:
        local.push_back(glm::dmat4(1.0));
        break;
      default:  // camera, target, light, spot: their position only
        local.push_back(glm::translate(glm::dmat4(1.0), trs.translation));
        break;
    }
  }
  const std::vector<glm::dmat4> world = worldMatrices(parent, local);
  std::vector<Box> boxes;
  for (size_t i = 0; i < nodes.size(); ++i) {
    if (nodes[i].mesh < 0) continue;
    const test::WitnessMesh& mesh = w.meshes()[size_t(nodes[i].mesh)];
    const auto inv = invertMeshMatrix(meshMatrixFrom3ds(mesh.matrix));
    if (!inv) continue;
    const glm::dmat4 p = instancePlacement(world[i], nodes[i].pivot, *inv);
    Box b;
    for (const glm::dvec3& v : mesh.face_points) b.add(glm::dvec3(p * glm::dvec4(v, 1.0)));
    boxes.push_back(b);
  }
  return boxes;
}

TEST(KeyframerVsLib3ds, CorpusInstanceBoxes) {
  const std::string dir = P3DS_CORPUS_DIR;
  const auto files = test::corpusFiles(dir);
  if (files.empty()) GTEST_SKIP() << "corpus not found at " << dir;
  int compared = 0, animated = 0;
  for (const std::string& path : files) {
    Lib3dsWitness w(path);
    if (!w.ok()) continue;
    const std::string rel = std::filesystem::relative(path, dir).string();
    bool moves = false;
    for (const WitnessNode& n : w.nodes()) {
      moves = moves || n.tracks.position.keys.size() > 1 || n.tracks.rotation.keys.size() > 1 ||
              n.tracks.scale.keys.size() > 1;
    }
    size_t instances = 0;
    for (double frame : test::comparisonFrames(w.segmentFrom(), w.segmentTo())) {
      const std::vector<InstanceBox> theirs = w.boxesAt(frame);
      const std::vector<Box> ours = modelBoxes(w, frame);
      ASSERT_EQ(ours.size(), theirs.size()) << rel;
      Box scene;
      for (const InstanceBox& b : theirs) scene.add(b.box);
      const double tol = 1e-3 * std::max(scene.diagonal(), 1e-6);
      for (size_t i = 0; i < ours.size(); ++i) {
        for (int k = 0; k < 3; ++k) {
          EXPECT_NEAR(ours[i].lo[k], theirs[i].box.lo[k], tol)
              << rel << " frame " << frame << " node " << theirs[i].node_id << " " << theirs[i].name;
          EXPECT_NEAR(ours[i].hi[k], theirs[i].box.hi[k], tol)
              << rel << " frame " << frame << " node " << theirs[i].node_id << " " << theirs[i].name;
        }
      }
      instances = theirs.size();
    }
    if (instances == 0) continue;
    ++compared;
    animated += moves ? 1 : 0;
    std::printf("%-90s %3zu instances%s\n", rel.c_str(), instances, moves ? ", animated" : "");
  }
  // The corpus has 24 files with keyframer instances, 2 of them with moving mesh nodes
  // (RotatingCube, CameraRollAnimWithChildObject).
  EXPECT_GE(compared, 20);
  EXPECT_GE(animated, 2);
}

// The witness itself: the instance counts of the corpus's instancing files (4 and 8 cubes).
TEST(KeyframerVsLib3ds, WitnessCountsInstances) {
  const std::string dir = P3DS_CORPUS_DIR;
  const std::string base = dir + "/online3dviewer/test/testfiles/3ds/";
  if (!std::filesystem::exists(base)) GTEST_SKIP() << "corpus not found at " << dir;
  Lib3dsWitness four(base + "cube_four_instances.3ds");
  Lib3dsWitness hierarchy(base + "cube_hierarchy.3ds");
  ASSERT_TRUE(four.ok());
  ASSERT_TRUE(hierarchy.ok());
  EXPECT_EQ(four.boxesAt(0).size(), 4u);
  EXPECT_EQ(hierarchy.boxesAt(0).size(), 8u);
  // The second group of cube_hierarchy sits 3 units above the first (its dummy's position).
  const auto boxes = hierarchy.boxesAt(0);
  EXPECT_NEAR(boxes[4].box.lo.z - boxes[0].box.lo.z, 3.0, 1e-6);
}

}  // namespace
}  // namespace p3ds
