#pragma once
// Keyframer tracks and their curves: the interpolation 3ds Max's keyframer (and lib3ds, the
// reference for its exact semantics) applies to a .3ds file's POS / ROT / SCL / FOV / ROLL /
// COL / HOT / FALL tracks. docs/MODEL.md §13 states the formulas and their sources:
//  - Vector and scalar tracks: Kochanek–Bartels (TCB) Hermite curves. A key's incoming and
//    outgoing tangents come from its tension, continuity and bias and its neighbours, scaled for
//    unequal key spacing; the first and last key of a non-smooth track take the chord to their
//    one neighbour; a single key is a constant.
//  - Rotation tracks: each key is an angle-axis rotation relative to the previous key (in frame
//    order); the keys are accumulated into absolute quaternions and interpolated as a TCB squad.
//  - Ease to / ease from reshape the parameter inside a segment (constant acceleration, then
//    constant speed, then constant deceleration).
// Canonical types only (no reader types); double precision throughout.
#include <cstdint>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <vector>

namespace p3ds {

// A key's header: its frame and spline parameters. Tension, continuity and bias are in [−1, 1]
// (0 = Catmull–Rom), ease in [0, 1] (fraction of the segment spent accelerating / decelerating).
// Parameters absent from the file's key header are 0.
struct KeySpline {
  int32_t frame = 0;
  double tension = 0.0, continuity = 0.0, bias = 0.0;
  double ease_to = 0.0;    // slows the curve as it arrives at this key
  double ease_from = 0.0;  // slows the curve as it leaves this key
};

// Track flags (the low bits of a track header's flags word, with lib3ds' meaning).
//  repeat: after the last key the track starts again from the first (time wraps modulo the key
//          range); before the first key it holds the first key.
//  smooth: the end keys' tangents treat the track as cyclic (the last key precedes the first).
struct TrackMode {
  bool repeat = false;
  bool smooth = false;
};
inline constexpr uint16_t kTrackRepeat = 0x0001;
inline constexpr uint16_t kTrackSmooth = 0x0002;
TrackMode trackModeFromFlags(uint16_t flags);

struct ScalarKey {
  KeySpline spline;
  double value = 0.0;
};
struct VectorKey {
  KeySpline spline;
  glm::dvec3 value{0.0};
};
// angle in radians, rotating by the 3DS convention: a positive angle about +Z turns +X towards
// −Y (the quaternion of a key is angleAxis(−angle, axis), as lib3ds and Assimp build it). An axis
// of length 0 is the identity rotation.
struct RotationKey {
  KeySpline spline;
  double angle = 0.0;
  glm::dvec3 axis{0.0, 0.0, 1.0};
};

struct ScalarTrack {
  TrackMode mode;
  std::vector<ScalarKey> keys;  // in file order; the curves sort them by frame
};
struct VectorTrack {
  TrackMode mode;
  std::vector<VectorKey> keys;
};
struct RotationTrack {
  TrackMode mode;
  std::vector<RotationKey> keys;
};

// The ease curve on a segment's parameter u ∈ [0, 1]: from = ease_from of the segment's first
// key, to = ease_to of its last. Both are clamped to [0, 1] and scaled down together when they
// sum above 1; with both 0 the result is u. Constant acceleration over [0, from], constant
// speed, constant deceleration over [1 − to, 1]; monotonic, ease(0) = 0, ease(1) = 1.
double easeParameter(double u, double from, double to);

// A vector or scalar track prepared for evaluation: keys sorted by frame (of keys with the
// same frame the later one in the file wins), tangents computed once. Non-finite key values or
// parameters are the importer's to reject; here they propagate.
class VectorCurve {
 public:
  VectorCurve() = default;
  explicit VectorCurve(const VectorTrack& track);
  bool empty() const { return keys_.empty(); }
  size_t keyCount() const { return keys_.size(); }
  // The value at `frame` (fractional frames allowed). Before the first key: the first key's
  // value; after the last: the last key's (or, with repeat, the wrapped time's). Empty: `fallback`.
  glm::dvec3 at(double frame, glm::dvec3 fallback = glm::dvec3(0.0)) const;
  // Frames of the sorted keys.
  int32_t firstFrame() const;
  int32_t lastFrame() const;

 private:
  struct Prepared {
    KeySpline spline;
    glm::dvec3 value, in_tangent, out_tangent;  // lib3ds' ds (incoming) and dd (outgoing)
  };
  std::vector<Prepared> keys_;
  TrackMode mode_;
};

class ScalarCurve {
 public:
  ScalarCurve() = default;
  explicit ScalarCurve(const ScalarTrack& track);
  bool empty() const { return curve_.empty(); }
  size_t keyCount() const { return curve_.keyCount(); }
  double at(double frame, double fallback = 0.0) const;
  int32_t firstFrame() const { return curve_.firstFrame(); }
  int32_t lastFrame() const { return curve_.lastFrame(); }

 private:
  VectorCurve curve_;  // the value in x
};

class RotationCurve {
 public:
  RotationCurve() = default;
  explicit RotationCurve(const RotationTrack& track);
  bool empty() const { return keys_.empty(); }
  size_t keyCount() const { return keys_.size(); }
  // The absolute rotation at `frame` (unit quaternion, glm's convention: mat3_cast gives the
  // matrix that rotates column vectors). Empty: identity. Outside the key range as VectorCurve.
  glm::dquat at(double frame) const;
  // The accumulated rotation of each sorted key.
  glm::dquat keyRotation(size_t i) const { return keys_[i].q; }
  int32_t firstFrame() const;
  int32_t lastFrame() const;

 private:
  struct Prepared {
    KeySpline spline;
    double angle;  // the key's own (relative) angle
    glm::dquat q, in_tangent, out_tangent;
  };
  std::vector<Prepared> keys_;
  TrackMode mode_;
};

// Quaternion helpers in the squad's conventions (Shoemake 1985): slerp without the shortest-path
// flip (an accumulated rotation of more than 180° between keys is kept), and squad.
glm::dquat slerpKeepPath(const glm::dquat& a, const glm::dquat& b, double t);
glm::dquat squad(const glm::dquat& a, const glm::dquat& a_out, const glm::dquat& b_in, const glm::dquat& b,
                 double t);

}  // namespace p3ds
