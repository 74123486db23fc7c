// Keyframer curves (docs/MODEL.md §13). Sources: D. Kochanek, R. Bartels, "Interpolating Splines
// with Local Tension, Continuity, and Bias Control", SIGGRAPH 1984 (the TCB tangents and their
// adjustment for unequal key spacing); K. Shoemake, "Animating Rotation with Quaternion Curves",
// SIGGRAPH 1985 (squad); lib3ds 1.3 (tracks.c, tcb.c, quat.c, ease.c) for the .3ds keyframer's
// exact conventions: which neighbours the end keys use, the rotation sign, the accumulation order
// of relative rotation keys, the squad's tangent construction and the ease curve.
#include "model/tracks.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace p3ds {
namespace {

constexpr double kEpsilon = 1e-8;  // lib3ds' LIB3DS_EPSILON: below it an axis or angle is 0
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kHalfPi = std::numbers::pi / 2.0;

// The four tangent weights of key c (Kochanek–Bartels eq. 9–10 with the spacing adjustment of
// §5): incoming tangent = ksm·(c − p) + ksp·(n − c), outgoing = kdm·(c − p) + kdp·(n − c).
// `prev_span` and `next_span` are the frame spans of the segments before and after c (for a
// smooth track's end keys, the spans at the other end of the track).
struct TcbWeights {
  double ksm, ksp, kdm, kdp;
};
TcbWeights tcbWeights(const KeySpline& c, double prev_span, double next_span) {
  double fp = 1.0, fn = 1.0;
  const double dt = 0.5 * (prev_span + next_span);
  if (dt != 0.0) {
    fp = prev_span / dt;
    fn = next_span / dt;
  }
  const double cc = std::fabs(c.continuity);
  fp = fp + cc - cc * fp;
  fn = fn + cc - cc * fn;
  const double cm = 1.0 - c.continuity, cp = 1.0 + c.continuity;
  const double bm = 1.0 - c.bias, bp = 1.0 + c.bias;
  const double tm = 0.5 * (1.0 - c.tension);
  return {tm * cm * bp * fp, tm * cp * bm * fp, tm * cp * bp * fn, tm * cm * bm * fn};
}

// Sorted by frame, stable (keys of one frame keep their file order).
template <typename Key>
std::vector<Key> sortedKeys(const std::vector<Key>& keys) {
  std::vector<Key> sorted = keys;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const Key& a, const Key& b) { return a.spline.frame < b.spline.frame; });
  return sorted;
}

// Of consecutive keys with one frame, keep the last.
template <typename Prepared>
void dropDuplicateFrames(std::vector<Prepared>& keys) {
  std::vector<Prepared> kept;
  kept.reserve(keys.size());
  for (size_t i = 0; i < keys.size(); ++i) {
    if (i + 1 < keys.size() && keys[i + 1].spline.frame == keys[i].spline.frame) continue;
    kept.push_back(keys[i]);
  }
  keys.swap(kept);
}

// The segment [k, k+1] holding `frame` and the (eased) parameter in it, for a key list of at
// least two keys. Returns false with `hold` set when the frame lies outside the keys.
struct Segment {
  size_t k = 0;
  double u = 0.0;
  bool inside = false;
  size_t hold = 0;
};
template <typename Prepared>
Segment findSegment(const std::vector<Prepared>& keys, const TrackMode& mode, double frame) {
  Segment s;
  const double first = keys.front().spline.frame, last = keys.back().spline.frame;
  double t = frame;
  if (!(t >= first)) {  // before the first key (or NaN): hold the first key
    s.hold = 0;
    return s;
  }
  if (t >= last) {
    if (!mode.repeat) {
      s.hold = keys.size() - 1;
      return s;
    }
    t = std::fmod(t - first, last - first) + first;
  }
  const auto it = std::upper_bound(keys.begin(), keys.end(), t,
                                   [](double v, const Prepared& key) { return v < key.spline.frame; });
  s.k = static_cast<size_t>(it - keys.begin()) - 1;
  const double f0 = keys[s.k].spline.frame, f1 = keys[s.k + 1].spline.frame;
  s.u = easeParameter((t - f0) / (f1 - f0), keys[s.k].spline.ease_from, keys[s.k + 1].spline.ease_to);
  s.inside = true;
  return s;
}

// The neighbours of key i for its tangents: p before and nx after it, with the spans (in
// frames) of the segments into and out of it. A smooth track's first key takes the
// second-to-last key as its predecessor and the last segment's span; its last key the second
// key and the first segment's span (lib3ds' track setup). An end key of a track that is not
// smooth has no neighbour on that side (null, span 0). keys.size() >= 2.
template <typename Prepared>
struct Neighbours {
  const Prepared* p = nullptr;
  const Prepared* nx = nullptr;
  double prev_span = 0.0, next_span = 0.0;
  bool wrapped_p = false;  // p is the smooth track's second-to-last key
};

template <typename Prepared>
Neighbours<Prepared> neighbours(const std::vector<Prepared>& keys, size_t i, bool smooth) {
  const size_t n = keys.size();
  const Prepared& c = keys[i];
  Neighbours<Prepared> nb;
  nb.p = i > 0 ? &keys[i - 1] : nullptr;
  nb.nx = i + 1 < n ? &keys[i + 1] : nullptr;
  nb.prev_span = nb.p ? double(c.spline.frame) - nb.p->spline.frame : 0.0;
  nb.next_span = nb.nx ? double(nb.nx->spline.frame) - c.spline.frame : 0.0;
  if (smooth && !nb.p) {
    nb.p = &keys[n - 2];
    nb.prev_span = double(keys[n - 1].spline.frame) - keys[n - 2].spline.frame;
    nb.wrapped_p = true;
  }
  if (smooth && !nb.nx) {
    nb.nx = &keys[1];
    nb.next_span = double(keys[1].spline.frame) - keys[0].spline.frame;
  }
  return nb;
}

// A curve's value at `frame`: `fallback` without keys, the one key's value, the held key's
// outside the keyed range, else interpolate(a, b, u) on the segment from key a to key b.
template <typename Prepared, typename Value, typename Interpolate>
Value evaluate(const std::vector<Prepared>& keys, const TrackMode& mode, double frame, const Value& fallback,
               Value Prepared::*value, Interpolate interpolate) {
  if (keys.empty()) return fallback;
  if (keys.size() == 1) return keys[0].*value;
  const Segment s = findSegment(keys, mode, frame);
  if (!s.inside) return keys[s.hold].*value;
  return interpolate(keys[s.k], keys[s.k + 1], s.u);
}

glm::dvec3 hermite(const glm::dvec3& a, const glm::dvec3& a_out, const glm::dvec3& b_in, const glm::dvec3& b,
                   double t) {
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * a + (-2 * t3 + 3 * t2) * b + (t3 - 2 * t2 + t) * a_out + (t3 - t2) * b_in;
}

// A key's rotation: angleAxis(−angle, axis) (the 3DS sign), identity for an axis of length 0.
glm::dquat keyQuat(double angle, const glm::dvec3& axis) {
  const double l = glm::length(axis);
  if (!(l >= kEpsilon)) return glm::dquat(1.0, 0.0, 0.0, 0.0);
  const double omega = -0.5 * angle, s = std::sin(omega) / l;
  return glm::dquat(std::cos(omega), s * axis.x, s * axis.y, s * axis.z);
}

// Logarithm of a unit quaternion (a pure quaternion: w = 0) and its inverse, the exponential.
glm::dquat qlog(const glm::dquat& q) {
  const double s = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  const double om = std::atan2(s, q.w);
  const double t = std::fabs(s) < kEpsilon ? 0.0 : om / s;
  return glm::dquat(0.0, q.x * t, q.y * t, q.z * t);
}
glm::dquat qexp(const glm::dquat& q) {
  const double om = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  const double s = std::fabs(om) < kEpsilon ? 1.0 : std::sin(om) / om;
  return glm::dquat(std::cos(om), q.x * s, q.y * s, q.z * s);
}
glm::dquat qinverse(const glm::dquat& q) {
  const double l = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (std::fabs(l) < kEpsilon) return glm::dquat(1.0, 0.0, 0.0, 0.0);
  return glm::dquat(q.w / l, -q.x / l, -q.y / l, -q.z / l);
}
double qdot(const glm::dquat& a, const glm::dquat& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
}

}  // namespace

TrackMode trackModeFromFlags(uint16_t flags) {
  TrackMode m;
  m.repeat = (flags & kTrackRepeat) != 0;
  m.smooth = (flags & kTrackSmooth) != 0;
  return m;
}

double easeParameter(double u, double from, double to) {
  from = std::isfinite(from) ? std::clamp(from, 0.0, 1.0) : 0.0;
  to = std::isfinite(to) ? std::clamp(to, 0.0, 1.0) : 0.0;
  const double sum = from + to;
  if (sum == 0.0) return u;
  if (sum > 1.0) {
    from /= sum;
    to /= sum;
  }
  const double a = 1.0 / (2.0 - (from + to));  // the constant speed, so that the curve ends at 1
  if (u < from) return a / from * u * u;
  if (to > 0.0 && u >= 1.0 - to) {
    const double r = 1.0 - u;
    return 1.0 - a / to * r * r;
  }
  return a * (2.0 * u - from);
}

// ---- VectorCurve -----------------------------------------------------------------------------

VectorCurve::VectorCurve(const VectorTrack& track) : mode_(track.mode) {
  for (const VectorKey& key : sortedKeys(track.keys)) {
    keys_.push_back({key.spline, key.value, glm::dvec3(0.0), glm::dvec3(0.0)});
  }
  dropDuplicateFrames(keys_);
  const size_t n = keys_.size();
  if (n < 2) return;
  for (size_t i = 0; i < n; ++i) {
    Prepared& c = keys_[i];
    const auto [p, nx, prev_span, next_span, wrapped_p] = neighbours(keys_, i, mode_.smooth);
    if (p && nx) {
      const TcbWeights w = tcbWeights(c.spline, prev_span, next_span);
      const glm::dvec3 np = c.value - p->value, nn = nx->value - c.value;
      c.in_tangent = w.ksm * np + w.ksp * nn;
      c.out_tangent = w.kdm * np + w.kdp * nn;
    } else {  // an end key: the chord to its one neighbour
      const glm::dvec3 chord = i > 0 ? c.value - keys_[i - 1].value : keys_[i + 1].value - c.value;
      c.in_tangent = c.out_tangent = chord;
    }
  }
}

glm::dvec3 VectorCurve::at(double frame, glm::dvec3 fallback) const {
  return evaluate(keys_, mode_, frame, fallback, &Prepared::value,
                  [](const Prepared& a, const Prepared& b, double u) {
                    return hermite(a.value, a.out_tangent, b.in_tangent, b.value, u);
                  });
}

int32_t VectorCurve::firstFrame() const { return keys_.empty() ? 0 : keys_.front().spline.frame; }
int32_t VectorCurve::lastFrame() const { return keys_.empty() ? 0 : keys_.back().spline.frame; }

// ---- ScalarCurve -----------------------------------------------------------------------------

namespace {
VectorTrack asVectorTrack(const ScalarTrack& track) {
  VectorTrack v;
  v.mode = track.mode;
  for (const ScalarKey& key : track.keys) v.keys.push_back({key.spline, glm::dvec3(key.value, 0.0, 0.0)});
  return v;
}
}  // namespace

ScalarCurve::ScalarCurve(const ScalarTrack& track) : curve_(asVectorTrack(track)) {}

double ScalarCurve::at(double frame, double fallback) const {
  return curve_.at(frame, glm::dvec3(fallback, 0.0, 0.0)).x;
}

// ---- RotationCurve ---------------------------------------------------------------------------

RotationCurve::RotationCurve(const RotationTrack& track) : mode_(track.mode) {
  // Accumulate in frame order: q_k = r_k · q_(k−1), so key k turns the orientation reached at
  // key k−1 further by its own rotation (applied after it, in world axes).
  glm::dquat acc(1.0, 0.0, 0.0, 0.0);
  for (const RotationKey& key : sortedKeys(track.keys)) {
    acc = keyQuat(key.angle, key.axis) * acc;
    keys_.push_back({key.spline, key.angle, acc, acc, acc});
  }
  dropDuplicateFrames(keys_);
  const size_t n = keys_.size();
  if (n < 2) return;
  for (size_t i = 0; i < n; ++i) {
    Prepared& c = keys_[i];
    const auto [p, nx, prev_span, next_span, wrapped_p] = neighbours(keys_, i, mode_.smooth);
    // The angle of the segment into c (c's own relative angle; for the smooth wrap, the last
    // key's, whose segment ends where c stands) and out of c (the next key's).
    const double angle_in = wrapped_p ? keys_[n - 1].angle : c.angle;
    if (!p || !nx) continue;  // an end key: its tangent quaternions are the key itself
    // Log-differences to the neighbours, each taken on c's side of the double cover. A segment
    // turning a full turn or more has no quaternion difference: its contribution is 0.
    glm::dquat qp(0.0, 0.0, 0.0, 0.0), qn(0.0, 0.0, 0.0, 0.0);
    if (!(std::fabs(angle_in) > kTwoPi - kEpsilon)) {
      glm::dquat q = p->q;
      if (qdot(q, c.q) < 0) q = -q;
      qp = qlog(qinverse(q) * c.q);
    }
    if (!(std::fabs(nx->angle) > kTwoPi - kEpsilon)) {
      glm::dquat q = nx->q;
      if (qdot(q, c.q) < 0) q = -q;
      qn = qlog(qinverse(c.q) * q);
    }
    const TcbWeights w = tcbWeights(c.spline, prev_span, next_span);
    const glm::dquat qa = 0.5 * (w.kdm * qp + (w.kdp - 1.0) * qn);
    const glm::dquat qb = 0.5 * ((1.0 - w.ksm) * qp - w.ksp * qn);
    c.in_tangent = c.q * qexp(qb);
    c.out_tangent = c.q * qexp(qa);
  }
}

glm::dquat RotationCurve::at(double frame) const {
  const glm::dquat identity(1.0, 0.0, 0.0, 0.0);
  return evaluate(keys_, mode_, frame, identity, &Prepared::q,
                  [](const Prepared& a, const Prepared& b, double u) {
                    return squad(a.q, a.out_tangent, b.in_tangent, b.q, u);
                  });
}

int32_t RotationCurve::firstFrame() const { return keys_.empty() ? 0 : keys_.front().spline.frame; }
int32_t RotationCurve::lastFrame() const { return keys_.empty() ? 0 : keys_.back().spline.frame; }

glm::dquat slerpKeepPath(const glm::dquat& a, const glm::dquat& b, double t) {
  double l = qdot(a, b);
  if (1.0 + l > kEpsilon) {
    l = std::clamp(l, -1.0, 1.0);
    const double om = std::acos(l), sinom = std::sin(om);
    double sp = 1.0 - t, sq = t;
    if (std::fabs(sinom) > kEpsilon) {
      sp = std::sin((1.0 - t) * om) / sinom;
      sq = std::sin(t * om) / sinom;
    }
    return sp * a + sq * b;
  }
  // Opposite quaternions: no unique great arc; turn through a quaternion perpendicular to a.
  const glm::dquat perp(a.z, -a.y, a.x, -a.w);  // (x, y, z, w) = (−a.y, a.x, −a.w, a.z)
  const double sp = std::sin((1.0 - t) * kHalfPi), sq = std::sin(t * kHalfPi);
  return sp * a + sq * perp;
}

glm::dquat squad(const glm::dquat& a, const glm::dquat& a_out, const glm::dquat& b_in, const glm::dquat& b,
                 double t) {
  return slerpKeepPath(slerpKeepPath(a, b, t), slerpKeepPath(a_out, b_in, t), 2.0 * t * (1.0 - t));
}

}  // namespace p3ds
