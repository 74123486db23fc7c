// The keyframer's motion as one glTF animation: each node's translation, rotation and scale
// sampled from the curves at every frame where something moves (gltf/poses.h sampleFrames),
// LINEAR, at time (frame − the segment's first frame) / fps. A path that does not change gives no channel
// (the node's own pose holds it); within a channel a sample is dropped where the curve between the kept
// neighbours is linear (translation, scale: lerp; rotation: slerp, glTF's LINEAR for
// quaternions) to within a tolerance: 1e-6 of the scene's size for translations, 1e-6 of the
// largest scale, 1e-6 in quaternion components (about 2e-6 rad). Consecutive quaternions are
// kept in one hemisphere, so the interpolation takes the short way as the curve does.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <map>

#include "gltf/builder.h"
#include "gltf/poses.h"

namespace p3ds::gltf {
namespace {

// A kept sample reaches at most this many samples ahead.
constexpr size_t kMaxReach = 256;

// Indices of the samples to keep: the first and the last, and in between a chain where the
// interpolation between each kept sample and the next misses none of the samples between them
// by more than the tolerance (fits(a, b): the stretch from sample a to sample b does not).
// From each kept sample a, the next is found by doubling the step while the stretch fits, then
// bisecting between the last stretch that fitted and the first that did not. Checking a
// stretch costs its length, so one kept sample costs O(kMaxReach · log kMaxReach) at worst and
// a sample where every frame is kept costs one check: about 8 checks per sample on a linear
// track, where a one-step-at-a-time search would cost kMaxReach / 2.
template <class Fits>
std::vector<size_t> keptSamples(size_t n, Fits fits) {
  std::vector<size_t> kept{0};
  size_t a = 0;
  while (a + 1 < n) {
    const size_t last = std::min(n - 1, a + kMaxReach);
    size_t good = a + 1;  // a stretch of one step always fits
    size_t bad = last + 1;
    for (size_t step = 2; good < last; step *= 2) {
      const size_t b = std::min(a + step, last);
      if (!fits(a, b)) {
        bad = b;
        break;
      }
      good = b;
    }
    while (bad - good > 1 && bad <= last) {
      const size_t mid = good + (bad - good) / 2;
      (fits(a, mid) ? good : bad) = mid;
    }
    kept.push_back(good);
    a = good;
  }
  return kept;
}

// The two interpolations glTF's LINEAR means, set up once per stretch and evaluated at many u:
// lerp for translations and scales, slerp for rotations (the short way, glm::slerp's formula,
// which falls back to lerp when the two are within machine epsilon of each other).
struct Lerp {
  glm::dvec3 a, b;
  Lerp(const glm::dvec3& a_, const glm::dvec3& b_) : a(a_), b(b_) {}
  glm::dvec3 operator()(double u) const { return glm::mix(a, b, u); }
};
struct Slerp {
  glm::dquat a, b;
  double angle = 0.0, inv_sin = 0.0;
  bool linear = false;
  Slerp(const glm::dquat& a_, const glm::dquat& b_) : a(a_), b(b_) {
    double c = glm::dot(a, b);
    if (c < 0.0) b = -b, c = -c;
    linear = c > 1.0 - std::numeric_limits<double>::epsilon();
    if (!linear) angle = std::acos(c), inv_sin = 1.0 / std::sin(angle);
  }
  glm::dquat operator()(double u) const {
    if (linear)
      return {glm::mix(a.w, b.w, u), glm::mix(a.x, b.x, u), glm::mix(a.y, b.y, u), glm::mix(a.z, b.z, u)};
    return (std::sin((1.0 - u) * angle) * a + std::sin(u * angle) * b) * inv_sin;
  }
};

// Every component a float can hold (false for NaN).
template <class V>
bool inFloatRange(const V& v) {
  for (int c = 0; c < V::length(); ++c)
    if (!(std::abs(v[c]) <= static_cast<double>(std::numeric_limits<float>::max()))) return false;
  return true;
}

double maxAbs(const glm::dvec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }
double maxAbs(const glm::dquat& q) {
  return std::max({std::abs(q.w), std::abs(q.x), std::abs(q.y), std::abs(q.z)});
}

// The samples to keep for one path of one node, whose value at sample f is value(f) (a dvec3 or a
// dquat) and which interpolates as Interp (Lerp or Slerp): none when no sample is off the first
// by more than tol (the path does not move and needs no channel), else keptSamples' chain.
// param(a, b, k) is where sample k lies in time between samples a and b.
template <class Interp, class Value, class Param>
std::vector<size_t> keptForPath(size_t frames, double tol, Value value, Param param) {
  bool moves = false;
  for (size_t f = 1; f < frames && !moves; ++f) moves = maxAbs(value(f) - value(0)) > tol;
  if (!moves) return {};
  return keptSamples(frames, [&](size_t a, size_t b) {
    const Interp between(value(a), value(b));
    for (size_t k = a + 1; k < b; ++k)
      if (maxAbs(between(param(a, b, k)) - value(k)) > tol) return false;
    return true;
  });
}

}  // namespace

void Builder::addAnimation(const ScenePoses& poses, const std::vector<int32_t>& at, int base,
                           const std::vector<int>& aimed) {
  if (at.size() < 2 || scene_.nodes.empty()) return;
  const double fps = opt_.fps;
  const size_t frames = at.size();
  // samples[f · nodes + i]: node i's local pose at frame at[f] (one block, filled in place: the
  // poses can number hundreds of thousands).
  const size_t nodes = poses.poseCount();
  std::vector<Pose> samples(frames * nodes);
  for (size_t f = 0; f < frames; ++f) poses.at(at[f], samples.data() + f * nodes);
  auto param = [&](size_t a, size_t b, size_t k) {
    return static_cast<double>(at[k] - at[a]) / static_cast<double>(at[b] - at[a]);
  };

  // The scene's size, for the translation tolerance.
  double extent = 0.0;
  for (const TriMesh& tm : scene_.meshes)
    for (const glm::vec3& p : tm.positions) extent = std::max(extent, maxAbs(glm::dvec3(p)));
  for (const Pose& p : samples) extent = std::max(extent, maxAbs(p.t));
  const double tol_t = 1e-6 * std::max(extent, 1e-9);

  tinygltf::Animation anim;
  anim.name = "keyframer";
  std::map<std::vector<size_t>, int> input_of;  // kept frames → time accessor
  auto input = [&](const std::vector<size_t>& kept) {
    auto it = input_of.find(kept);
    if (it != input_of.end()) return it->second;
    auto& times = anim_data_.emplace_back();
    for (size_t k : kept) times.push_back(static_cast<float>(static_cast<double>(at[k] - at[0]) / fps));
    const size_t view = addView(times.size() * 4, 0, reinterpret_cast<const uint8_t*>(times.data()), nullptr);
    const int acc = addAccessorVec(view, TINYGLTF_TYPE_SCALAR, times.size(), times.data(), 1);
    input_of.emplace(kept, acc);
    return acc;
  };
  // A channel of the kept samples' values (comps floats each, from get(k, out)).
  auto channel = [&](int node, const char* path, const std::vector<size_t>& kept, int type, int comps,
                     auto get) {
    if (kept.empty()) return;
    auto& data = anim_data_.emplace_back();
    data.reserve(kept.size() * static_cast<size_t>(comps));
    for (size_t k : kept) get(k, data);
    const size_t view = addView(data.size() * 4, 0, reinterpret_cast<const uint8_t*>(data.data()), nullptr);
    tinygltf::AnimationSampler s;
    s.input = input(kept);
    s.output = addAccessorVec(view, type, kept.size(), data.data(), comps);
    s.interpolation = "LINEAR";
    anim.samplers.push_back(s);
    tinygltf::AnimationChannel c;
    c.sampler = static_cast<int>(anim.samplers.size() - 1);
    c.target_node = node;
    c.target_path = path;
    anim.channels.push_back(c);
  };
  auto push = [](std::vector<float>& out, std::initializer_list<double> v) {
    for (double c : v) out.push_back(static_cast<float>(c) + 0.0f);  // + 0: no −0 in the file
  };

  for (size_t i = 0; i < nodes; ++i) {
    const size_t n = scene_.nodes.size();
    const int node = i < n ? base + static_cast<int>(i) : aimed[i - n];
    if (node < 0) continue;
    auto pose = [&](size_t f) -> Pose& { return samples[f * nodes + i]; };
    // The channels are floats: a value past the float range (or NaN) cannot be written.
    bool fits = true;
    for (size_t f = 0; f < frames && fits; ++f)
      fits = inFloatRange(pose(f).t) && inFloatRange(pose(f).s) &&
             inFloatRange(glm::dvec4(pose(f).r.x, pose(f).r.y, pose(f).r.z, pose(f).r.w));
    if (!fits) {
      diag_.warn("KFDATA node '" + (i < n ? scene_.nodes[i].name : poses.aims()[i - n].name) + "'",
                 "its motion is not finite in single precision at some frame: not animated");
      continue;
    }
    // Consecutive rotations in one hemisphere, so that slerp takes the short way, as the curve does.
    for (size_t f = 1; f < frames; ++f)
      if (glm::dot(pose(f).r, pose(f - 1).r) < 0.0) pose(f).r = -pose(f).r;
    double smax = 0.0;
    for (size_t f = 0; f < frames; ++f) smax = std::max(smax, maxAbs(pose(f).s));
    const double tol_s = 1e-6 * std::max(smax, 1e-9);

    channel(node, "translation",
            keptForPath<Lerp>(
                frames, tol_t, [&](size_t f) { return pose(f).t; }, param),
            TINYGLTF_TYPE_VEC3, 3, [&](size_t k, std::vector<float>& out) {
              push(out, {pose(k).t.x, pose(k).t.y, pose(k).t.z});
            });
    channel(node, "rotation",
            keptForPath<Slerp>(
                frames, 1e-6, [&](size_t f) { return pose(f).r; }, param),
            TINYGLTF_TYPE_VEC4, 4, [&](size_t k, std::vector<float>& out) {
              const glm::dquat q = glm::normalize(pose(k).r);
              push(out, {q.x, q.y, q.z, q.w});
            });
    channel(node, "scale",
            keptForPath<Lerp>(
                frames, tol_s, [&](size_t f) { return pose(f).s; }, param),
            TINYGLTF_TYPE_VEC3, 3, [&](size_t k, std::vector<float>& out) {
              push(out, {pose(k).s.x, pose(k).s.y, pose(k).s.z});
            });
  }
  if (!anim.channels.empty()) {
    model_.animations.push_back(std::move(anim));
    result_.stats.animation_channels = model_.animations.back().channels.size();
  }
}

}  // namespace p3ds::gltf
