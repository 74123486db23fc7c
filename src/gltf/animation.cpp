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
#include <map>

#include "gltf/builder.h"
#include "gltf/poses.h"

namespace p3ds::gltf {
namespace {

// A kept sample reaches at most this many samples ahead (so that dropping keys costs
// O(samples · kMaxReach) however long a linear stretch is).
constexpr size_t kMaxReach = 256;

// Indices of the samples to keep: the first and the last, and every sample the interpolation
// between the kept ones would miss by more than the tolerance (off(a, b, k): sample k is off the
// interpolation between a and b). Greedy: each kept sample reaches as far as every sample in
// between stays within tolerance.
template <class Off>
std::vector<size_t> keptSamples(size_t n, Off off) {
  std::vector<size_t> kept{0};
  size_t a = 0;
  while (a + 1 < n) {
    size_t b = a + 1;
    while (b + 1 < n && b + 1 - a <= kMaxReach) {
      bool ok = true;
      for (size_t k = a + 1; k <= b && ok; ++k) ok = !off(a, b + 1, k);
      if (!ok) break;
      ++b;
    }
    kept.push_back(b);
    a = b;
  }
  return kept;
}

double maxAbs(const glm::dvec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

}  // namespace

void Builder::addAnimation(const ScenePoses& poses, const std::vector<int32_t>& at, int base, int lens) {
  if (at.size() < 2 || scene_.nodes.empty()) return;
  const double fps = opt_.fps;
  const size_t frames = at.size();
  // samples[f][i]: node i's local pose at frame at[f].
  std::vector<std::vector<Pose>> samples(frames);
  for (size_t f = 0; f < frames; ++f) poses.at(at[f], samples[f]);
  const size_t nodes = samples[0].size();
  // Where sample k lies between samples a and b, in time.
  auto param = [&](size_t a, size_t b, size_t k) {
    return static_cast<double>(at[k] - at[a]) / static_cast<double>(at[b] - at[a]);
  };

  // The scene's size, for the translation tolerance.
  double extent = 0.0;
  for (const TriMesh& tm : scene_.meshes)
    for (const glm::vec3& p : tm.positions) extent = std::max(extent, maxAbs(glm::dvec3(p)));
  for (const auto& frame : samples)
    for (const Pose& p : frame) extent = std::max(extent, maxAbs(p.t));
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
  auto channel = [&](int node, const char* path, const std::vector<size_t>& kept, std::vector<float>&& values,
                     int type, int comps) {
    auto& data = anim_data_.emplace_back(std::move(values));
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

  for (size_t i = 0; i < nodes; ++i) {
    const int node = i < scene_.nodes.size() ? base + static_cast<int>(i) : lens;
    if (node < 0) continue;
    bool finite = true;
    for (const auto& frame : samples) {
      const Pose& p = frame[i];
      finite = finite && std::isfinite(maxAbs(p.t)) && std::isfinite(maxAbs(p.s)) &&
               std::isfinite(p.r.w + p.r.x + p.r.y + p.r.z);
    }
    if (!finite) {
      diag_.warn(
          "KFDATA node '" + (i < scene_.nodes.size() ? scene_.nodes[i].name : scene_.camera.name) + "'",
          "its motion is not finite at some frame: not animated");
      continue;
    }
    // Translation.
    {
      auto off = [&](size_t a, size_t b, size_t k) {
        const double u = param(a, b, k);
        const glm::dvec3 lerp = glm::mix(samples[a][i].t, samples[b][i].t, u);
        return maxAbs(lerp - samples[k][i].t) > tol_t;
      };
      bool moves = false;
      for (size_t f = 1; f < frames && !moves; ++f) moves = maxAbs(samples[f][i].t - samples[0][i].t) > tol_t;
      if (moves) {
        const std::vector<size_t> kept = keptSamples(frames, off);
        std::vector<float> v;
        for (size_t k : kept)
          for (int c = 0; c < 3; ++c) v.push_back(static_cast<float>(samples[k][i].t[c]) + 0.0f);
        channel(node, "translation", kept, std::move(v), TINYGLTF_TYPE_VEC3, 3);
      }
    }
    // Rotation: one hemisphere, then slerp between kept samples.
    {
      for (size_t f = 1; f < frames; ++f)
        if (glm::dot(samples[f][i].r, samples[f - 1][i].r) < 0.0) samples[f][i].r = -samples[f][i].r;
      auto qoff = [](const glm::dquat& a, const glm::dquat& b) {
        return std::max({std::abs(a.w - b.w), std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
      };
      auto off = [&](size_t a, size_t b, size_t k) {
        const double u = param(a, b, k);
        return qoff(glm::slerp(samples[a][i].r, samples[b][i].r, u), samples[k][i].r) > 1e-6;
      };
      bool turns = false;
      for (size_t f = 1; f < frames && !turns; ++f) turns = qoff(samples[f][i].r, samples[0][i].r) > 1e-6;
      if (turns) {
        const std::vector<size_t> kept = keptSamples(frames, off);
        std::vector<float> v;
        for (size_t k : kept) {
          const glm::dquat q = glm::normalize(samples[k][i].r);
          for (double c : {q.x, q.y, q.z, q.w}) v.push_back(static_cast<float>(c) + 0.0f);
        }
        channel(node, "rotation", kept, std::move(v), TINYGLTF_TYPE_VEC4, 4);
      }
    }
    // Scale.
    {
      double smax = 0.0;
      for (const auto& frame : samples) smax = std::max(smax, maxAbs(frame[i].s));
      const double tol_s = 1e-6 * std::max(smax, 1e-9);
      auto off = [&](size_t a, size_t b, size_t k) {
        const double u = param(a, b, k);
        return maxAbs(glm::mix(samples[a][i].s, samples[b][i].s, u) - samples[k][i].s) > tol_s;
      };
      bool scales = false;
      for (size_t f = 1; f < frames && !scales; ++f)
        scales = maxAbs(samples[f][i].s - samples[0][i].s) > tol_s;
      if (scales) {
        const std::vector<size_t> kept = keptSamples(frames, off);
        std::vector<float> v;
        for (size_t k : kept)
          for (int c = 0; c < 3; ++c) v.push_back(static_cast<float>(samples[k][i].s[c]) + 0.0f);
        channel(node, "scale", kept, std::move(v), TINYGLTF_TYPE_VEC3, 3);
      }
    }
  }
  if (!anim.channels.empty()) {
    model_.animations.push_back(std::move(anim));
    result_.stats.animation_channels = model_.animations.back().channels.size();
  }
}

}  // namespace p3ds::gltf
