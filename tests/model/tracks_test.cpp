// Keyframer curves and node placement by closed form (docs/MODEL.md §13): two keys with zero
// TCB are a straight line (the end keys' tangents are the chord, and a Hermite segment whose two
// tangents equal its chord is linear); a single key is a constant; the ease curve is the
// piecewise quadratic of constant acceleration; tension 1 zeroes a key's tangents (no
// overshoot, where tension 0 overshoots); a rotation key of 90° about each axis turns by −90° in
// the right-handed sense (the 3DS sign), and relative keys compose in frame order.
#include "model/tracks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>

#include "model/keyframer.h"

namespace p3ds {
namespace {

VectorKey vkey(int32_t frame, glm::dvec3 v) {
  VectorKey k;
  k.spline.frame = frame;
  k.value = v;
  return k;
}
ScalarKey skey(int32_t frame, double v) {
  ScalarKey k;
  k.spline.frame = frame;
  k.value = v;
  return k;
}
RotationKey rkey(int32_t frame, double angle, glm::dvec3 axis) {
  RotationKey k;
  k.spline.frame = frame;
  k.angle = angle;
  k.axis = axis;
  return k;
}
void expectNear(glm::dvec3 a, glm::dvec3 b, double tol, const char* what) {
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
  EXPECT_NEAR(a.z, b.z, tol) << what;
}
glm::dvec3 rotate(const glm::dquat& q, glm::dvec3 p) { return glm::dmat3(glm::mat3_cast(q)) * p; }

TEST(Tracks, TwoKeysZeroTcbAreLinear) {
  VectorTrack t;
  t.keys = {vkey(10, {1, 2, 3}), vkey(40, {7, -4, 9})};
  const VectorCurve c(t);
  for (int i = 0; i <= 30; ++i) {
    const double u = i / 30.0;
    expectNear(c.at(10 + 30 * u), glm::dvec3(1, 2, 3) + u * glm::dvec3(6, -6, 6), 1e-12, "linear");
  }
  // Outside the keys: held at the nearer end.
  expectNear(c.at(0), {1, 2, 3}, 0, "before");
  expectNear(c.at(100), {7, -4, 9}, 0, "after");
}

TEST(Tracks, KeysAreSortedByFrame) {
  VectorTrack t;
  t.keys = {vkey(40, {7, -4, 9}), vkey(10, {1, 2, 3})};
  expectNear(VectorCurve(t).at(25), {4, -1, 6}, 1e-12, "midpoint of the sorted keys");
}

TEST(Tracks, SingleKeyIsConstant) {
  ScalarTrack t;
  t.keys = {skey(5, 42.0)};
  const ScalarCurve c(t);
  for (double f : {-100.0, 0.0, 5.0, 5.5, 1e6}) EXPECT_EQ(c.at(f), 42.0) << f;
  EXPECT_EQ(ScalarCurve(ScalarTrack{}).at(3.0, 7.0), 7.0);  // no key: the fallback
}

TEST(Tracks, EaseIsConstantAccelerationThenDeceleration) {
  // from = to = 0.5: speed a = 1/(2 − 1) = 1; s = 2u² on [0, ½], 1 − 2(1 − u)² on [½, 1].
  for (int i = 0; i <= 20; ++i) {
    const double u = i / 20.0;
    const double expected = u < 0.5 ? 2 * u * u : 1 - 2 * (1 - u) * (1 - u);
    EXPECT_NEAR(easeParameter(u, 0.5, 0.5), expected, 1e-15) << u;
  }
  // from = 0.2, to = 0: a = 1/1.8; s = u²/(0.36) below 0.2, (2u − 0.2)/1.8 above.
  EXPECT_NEAR(easeParameter(0.1, 0.2, 0.0), 0.01 / 0.36, 1e-15);
  EXPECT_NEAR(easeParameter(0.6, 0.2, 0.0), 1.0 / 1.8, 1e-15);
  EXPECT_NEAR(easeParameter(1.0, 0.2, 0.0), 1.0, 1e-15);
  // Sum above 1: both scaled to sum 1 (0.8, 0.8 → 0.5, 0.5).
  EXPECT_NEAR(easeParameter(0.25, 0.8, 0.8), easeParameter(0.25, 0.5, 0.5), 1e-15);
  EXPECT_EQ(easeParameter(0.3, 0.0, 0.0), 0.3);
  EXPECT_EQ(easeParameter(0.3, NAN, -1.0), 0.3);  // out-of-range parameters: no ease

  // On a two-key track the eased parameter replaces u.
  ScalarTrack t;
  t.keys = {skey(0, 0.0), skey(100, 10.0)};
  t.keys[0].spline.ease_from = 0.5;
  t.keys[1].spline.ease_to = 0.5;
  const ScalarCurve c(t);
  EXPECT_NEAR(c.at(25), 10 * 2 * 0.25 * 0.25, 1e-12);
  EXPECT_NEAR(c.at(75), 10 * (1 - 2 * 0.25 * 0.25), 1e-12);
  EXPECT_NEAR(c.at(50), 5.0, 1e-12);
}

// Keys 0 → 10 → 10: the middle key's Catmull–Rom tangent (½ of the chords, 5 per segment)
// carries the curve above 10 in the second segment; tension 1 makes it 0 and the curve stays in
// [0, 10].
TEST(Tracks, TensionOneDoesNotOvershoot) {
  auto maxOf = [](double tension) {
    ScalarTrack t;
    t.keys = {skey(0, 0.0), skey(10, 10.0), skey(20, 10.0)};
    t.keys[1].spline.tension = tension;
    const ScalarCurve c(t);
    double hi = -1e9, lo = 1e9;
    for (int i = 0; i <= 6000; ++i) {
      hi = std::max(hi, c.at(i / 300.0));
      lo = std::min(lo, c.at(i / 300.0));
    }
    EXPECT_GE(lo, -1e-12) << tension;
    return hi;
  };
  // Tension 0, second segment: h(u) = 10 + (u³ − 2u² + u)·5 (the outgoing tangent 5, the end
  // key's incoming tangent the chord 0); its maximum at u = 1/3 is 10 + 5·4/27.
  EXPECT_NEAR(maxOf(0.0), 10 + 5 * 4.0 / 27, 1e-6);
  EXPECT_LE(maxOf(1.0), 10.0 + 1e-12);
}

TEST(Tracks, TcbTangentsFollowKochanekBartels) {
  // Uniform spacing, key 1 with t, c, b: incoming tangent
  //   ((1−t)(1−c)(1+b)/2)(P1 − P0) + ((1−t)(1+c)(1−b)/2)(P2 − P1),
  // outgoing ((1−t)(1+c)(1+b)/2)(P1 − P0) + ((1−t)(1−c)(1−b)/2)(P2 − P1). At u = ½ of the
  // first segment (P0 = 0, outgoing chord 2 at key 0 as an end key, P1 = 2):
  //   h = ½·0 + ½·2 + ⅛·2 − ⅛·ds1.
  const double t = 0.3, cont = -0.4, b = 0.6;
  ScalarTrack tr;
  tr.keys = {skey(0, 0.0), skey(10, 2.0), skey(20, 3.0)};
  tr.keys[1].spline.tension = t;
  tr.keys[1].spline.continuity = cont;
  tr.keys[1].spline.bias = b;
  const double ds1 = (1 - t) * (1 - cont) * (1 + b) / 2 * 2.0 + (1 - t) * (1 + cont) * (1 - b) / 2 * 1.0;
  const double dd1 = (1 - t) * (1 + cont) * (1 + b) / 2 * 2.0 + (1 - t) * (1 - cont) * (1 - b) / 2 * 1.0;
  const ScalarCurve c(tr);
  EXPECT_NEAR(c.at(5), 1.0 + 2.0 / 8 - ds1 / 8, 1e-12);
  // Second segment at u = ½: ½·2 + ½·3 + ⅛·dd1 − ⅛·1 (the end key's chord).
  EXPECT_NEAR(c.at(15), 2.5 + dd1 / 8 - 1.0 / 8, 1e-12);
}

TEST(Tracks, RepeatWrapsTime) {
  ScalarTrack t;
  t.mode = trackModeFromFlags(kTrackRepeat);
  t.keys = {skey(0, 0.0), skey(10, 10.0)};
  const ScalarCurve c(t);
  EXPECT_NEAR(c.at(15), 5.0, 1e-12);
  EXPECT_NEAR(c.at(27.5), 7.5, 1e-12);
  EXPECT_NEAR(c.at(10), 0.0, 1e-12);  // the end of the range is the start again
}

TEST(Tracks, NinetyDegreeKeyAboutEachAxis) {
  const double s = std::sqrt(0.5);
  struct Case {
    glm::dvec3 axis, p, at_key, at_half;
  };
  // R(−90°) about the axis: X: +Y → −Z; Y: +X → +Z; Z: +X → −Y; halfway R(−45°).
  const Case cases[] = {
      {{1, 0, 0}, {0, 1, 0}, {0, 0, -1}, {0, s, -s}},
      {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}, {s, 0, s}},
      {{0, 0, 1}, {1, 0, 0}, {0, -1, 0}, {s, -s, 0}},
  };
  for (const Case& k : cases) {
    RotationTrack t;
    t.keys = {rkey(0, 0.0, k.axis), rkey(30, std::numbers::pi / 2, k.axis)};
    const RotationCurve c(t);
    expectNear(rotate(c.at(0), k.p), k.p, 1e-12, "frame 0");
    expectNear(rotate(c.at(30), k.p), k.at_key, 1e-12, "key");
    expectNear(rotate(c.at(15), k.p), k.at_half, 1e-12, "halfway");
    // Uniform angular speed: at u = ⅓ the angle is −30°.
    const double a = -std::numbers::pi / 6;
    const glm::dvec3 third = glm::dmat3(glm::rotate(glm::dmat4(1.0), a, k.axis)) * k.p;
    expectNear(rotate(c.at(10), k.p), third, 1e-12, "a third");
  }
}

TEST(Tracks, RelativeRotationKeysAccumulate) {
  RotationTrack t;
  // 90° about Z, then 90° about X relative to it: +X → −Y (first) → −Y about X by −90° → +Z.
  t.keys = {rkey(0, std::numbers::pi / 2, {0, 0, 1}), rkey(10, std::numbers::pi / 2, {1, 0, 0})};
  const RotationCurve c(t);
  expectNear(rotate(c.at(0), {1, 0, 0}), {0, -1, 0}, 1e-12, "first key");
  expectNear(rotate(c.at(10), {1, 0, 0}), {0, 0, 1}, 1e-12, "second key");
  // Three keys of 90° about Z each reach 270°: +X → −Y → −X → +Y.
  RotationTrack z;
  z.keys = {rkey(0, 0.0, {0, 0, 1}), rkey(10, std::numbers::pi / 2, {0, 0, 1}),
            rkey(20, std::numbers::pi / 2, {0, 0, 1}), rkey(30, std::numbers::pi / 2, {0, 0, 1})};
  const RotationCurve cz(z);
  expectNear(rotate(cz.at(30), {1, 0, 0}), {0, 1, 0}, 1e-12, "270 degrees");
  // Equal angles at equal spacing about one axis: the squad is uniform, 45° at frame 5, 135° at 15.
  expectNear(rotate(cz.at(15), {1, 0, 0}), {-std::sqrt(0.5), -std::sqrt(0.5), 0}, 1e-9, "135 degrees");
  // A zero-length axis is no rotation.
  RotationTrack zero;
  zero.keys = {rkey(0, 1.0, {0, 0, 0})};
  expectNear(rotate(RotationCurve(zero).at(0), {1, 2, 3}), {1, 2, 3}, 0, "zero axis");
}

TEST(Keyframer, NodeMatrixIsTranslateRotateScale) {
  NodeTracks tr;
  tr.position.keys = {vkey(0, {5, 0, 0})};
  tr.rotation.keys = {rkey(0, std::numbers::pi / 2, {0, 0, 1})};
  tr.scale.keys = {vkey(0, {2, 3, 4})};
  const glm::dmat4 m = NodeMotion(tr).at(0).matrix();
  // (1, 1, 1) → S (2, 3, 4) → R(−90° about Z) (3, −2, 4) → T (8, −2, 4).
  expectNear(glm::dvec3(m * glm::dvec4(1, 1, 1, 1)), {8, -2, 4}, 1e-12, "T·R·S");
  // No tracks: identity.
  const glm::dmat4 id = NodeMotion(NodeTracks{}).at(7).matrix();
  expectNear(glm::dvec3(id * glm::dvec4(1, 2, 3, 1)), {1, 2, 3}, 0, "identity");
}

TEST(Keyframer, WorldMatricesComposeParentFirst) {
  const glm::dmat4 t1 = glm::translate(glm::dmat4(1.0), {1, 0, 0});
  const glm::dmat4 s2 = glm::scale(glm::dmat4(1.0), {2, 2, 2});
  const glm::dmat4 t3 = glm::translate(glm::dmat4(1.0), {0, 1, 0});
  // Child listed before its parent: 2's parent is 0, 1's parent is 2.
  const auto w = worldMatrices({-1, 2, 0}, {t1, t3, s2});
  expectNear(glm::dvec3(w[0] * glm::dvec4(0, 0, 0, 1)), {1, 0, 0}, 0, "root");
  expectNear(glm::dvec3(w[2] * glm::dvec4(1, 0, 0, 1)), {3, 0, 0}, 0, "child: T1·S2");
  expectNear(glm::dvec3(w[1] * glm::dvec4(0, 0, 0, 1)), {1, 2, 0}, 0, "grandchild: T1·S2·T3");
}

TEST(Keyframer, InstancePlacementUndoesMeshMatrixAndPivot) {
  // MESH_MATRIX: object rotated 90° about Z (X axis → +Y, Y axis → −X) with origin (2, 0, 0).
  const std::array<float, 12> mm = {0, 1, 0, -1, 0, 0, 0, 0, 1, 2, 0, 0};
  const glm::dmat4 mesh = meshMatrixFrom3ds(mm);
  expectNear(glm::dvec3(mesh * glm::dvec4(1, 0, 0, 1)), {2, 1, 0}, 0, "object X → world");
  const auto inv = invertMeshMatrix(mesh);
  ASSERT_TRUE(inv.has_value());
  // Stored point (2, 1, 0) is object (1, 0, 0); pivot (1, 0, 0) → (0, 0, 0); node T(5, 5, 5).
  const glm::dmat4 p = instancePlacement(glm::translate(glm::dmat4(1.0), {5, 5, 5}), {1, 0, 0}, *inv);
  expectNear(glm::dvec3(p * glm::dvec4(2, 1, 0, 1)), {5, 5, 5}, 1e-12, "placement");
  const std::array<float, 12> flat = {1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_FALSE(invertMeshMatrix(meshMatrixFrom3ds(flat)).has_value());
  const std::array<float, 12> nan = {NAN, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  EXPECT_FALSE(invertMeshMatrix(meshMatrixFrom3ds(nan)).has_value());
}

}  // namespace
}  // namespace p3ds
