// The numerical stress test of the shading law (docs/MODEL.md §7): ≥ 10 million random
// (material, N, L, V) samples including the extremes, checked for the properties the law must
// have, and compared with the independent long-double evaluation (shadeReference).
//
// Printed: the sample count, the worst relative error against long double, and the time.
// The relative error is |f − ref| / max(|ref|, 1e-6): below 1e-6 (invisible in any output: an
// 8-bit step is 4e-3, a half-float EXR's smallest normal 6e-5) errors are measured against 1e-6,
// because there the reference value is itself rounding noise (N·L of nearly perpendicular
// vectors, powers flushed below 2^-100). The worst absolute error is printed too.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <thread>

#include "model/shading.h"

namespace p3ds {
namespace {

#if defined(__SANITIZE_ADDRESS__)
#define P3DS_STRESS_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define P3DS_STRESS_SANITIZED 1
#endif
#endif

#ifdef P3DS_STRESS_SANITIZED
constexpr long kSamples = 1'000'000;  // ASan/UBSan builds run ~10× slower; Release runs 10 M
#else
constexpr long kSamples = 10'000'000;
#endif

// xoshiro256** (Blackman & Vigna): the sample generator must be cheap next to the code it tests.
struct Rng {
  uint64_t s[4];
  explicit Rng(uint64_t seed) {
    for (uint64_t& x : s) {  // splitmix64 seeding
      seed += 0x9E3779B97F4A7C15ull;
      uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
      x = z ^ (z >> 31);
    }
  }
  static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t next() {
    const uint64_t result = rotl(s[1] * 5, 7) * 9, t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return result;
  }
};

// 10^x without pow.
double pow10(double x) { return std::exp2(x * 3.321928094887362); }

struct Gen {
  explicit Gen(uint64_t seed) : rng(seed) {}
  Rng rng;
  double u() { return static_cast<double>(rng.next() >> 11) * 0x1p-53; }
  bool p(double prob) { return u() < prob; }

  glm::dvec3 unitDir() {
    const double z = 2 * u() - 1, phi = 2 * std::numbers::pi * u();
    const double r = std::sqrt(std::max(0.0, 1 - z * z));
    return {r * std::cos(phi), r * std::sin(phi), z};
  }
  // An orthonormal frame around n.
  static void frame(glm::dvec3 n, glm::dvec3& t, glm::dvec3& b) {
    const glm::dvec3 a = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    t = glm::normalize(glm::cross(a, n));
    b = glm::cross(n, t);
  }
  // Magnitude of an input vector: unit, unnormalised, huge, tiny, denormal.
  float magnitude() {
    const double x = u();
    if (x < 0.5) return 1.0f;
    if (x < 0.7) return static_cast<float>(0.01 + 100 * u());
    if (x < 0.8) return static_cast<float>(pow10(-30 + 60 * u()));  // 1e-30 .. 1e30
    if (x < 0.87)
      return static_cast<float>(0x1p-140 * static_cast<double>(1 << static_cast<int>(10 * u())));  // denormal
    if (x < 0.94) return 1e37f * static_cast<float>(1 + u());  // huge (|v|² overflows float)
    return 1e-37f;
  }
  float gloss() {
    const double x = u();
    return x < 0.15 ? 0.0f : x < 0.3 ? 1.0f : static_cast<float>(u());
  }
  float level() {
    const double x = u();
    return x < 0.1 ? 0.0f : x < 0.25 ? 9.99f : static_cast<float>(9.99 * u());
  }
  float soften() {
    const double x = u();
    return x < 0.2 ? 0.0f : x < 0.35 ? 1.0f : static_cast<float>(u());
  }
  float unit() {
    const double x = u();
    return x < 0.05 ? 0.0f : x < 0.1 ? 1.0f : static_cast<float>(u());
  }
  glm::vec3 color() { return {unit(), unit(), unit()}; }
};

struct Sample {
  Material m;
  glm::vec3 N, L, V, C, ambient;
  bool hostile = false;  // NaN/Inf injected
};

void makeGeometry(Gen& g, Sample& s);

Sample makeSample(Gen& g) {
  Sample s;
  Material& m = s.m;
  m.shader = g.p(0.5) ? Shader::Blinn : Shader::Phong;
  m.glossiness = g.gloss();
  m.specular_level = g.level();
  m.soften = g.soften();
  const double km = g.u();
  m.k_mode = km < 0.8 ? KMode::Soften : km < 0.9 ? KMode::InsideConst : KMode::OutsideConst;
  m.k = g.unit();
  m.ambient = g.color();
  m.diffuse = g.color();
  m.specular = g.color();
  if (g.p(0.2)) m.self_illum = g.unit();
  if (g.p(0.05)) m.self_illum_color = g.color();
  m.opacity = g.unit();
  makeGeometry(g, s);
  return s;
}

// N, L, V, the light colour and the scene ambient of a sample (the material stays).
void makeGeometry(Gen& g, Sample& s) {
  s.hostile = false;
  const glm::dvec3 n = g.unitDir();
  glm::dvec3 t, b;
  Gen::frame(n, t, b);
  // L with a controlled N·L: ordinary, → 0 from above, → 0 from below, exactly 0, or grazing.
  double nl;
  const double lc = g.u();
  if (lc < 0.6)
    nl = g.u();
  else if (lc < 0.75)
    nl = pow10(-12 + 9 * g.u());  // 1e-12 .. 1e-3
  else if (lc < 0.9)
    nl = -pow10(-12 + 9 * g.u());  // −1e-12 .. −1e-3
  else if (lc < 0.95)
    nl = 0.0;
  else
    nl = -g.u();
  const double phi = 2 * std::numbers::pi * g.u();
  const double st = std::sqrt(std::max(0.0, 1 - nl * nl));
  const glm::dvec3 l = nl * n + st * (std::cos(phi) * t + std::sin(phi) * b);
  // V: random, exactly on R (R·V → 1), or a tiny angle away from R.
  const glm::dvec3 r = 2 * glm::dot(n, l) * n - l;
  glm::dvec3 v;
  const double vc = g.u();
  if (vc < 0.5)
    v = g.unitDir();
  else if (vc < 0.7)
    v = r;
  else
    v = glm::normalize(r + pow10(-8 + 7 * g.u()) * g.unitDir());
  s.N = glm::vec3(n) * g.magnitude();
  s.L = glm::vec3(l) * g.magnitude();
  s.V = glm::vec3(v) * g.magnitude();
  s.C = g.color();
  s.ambient = g.color();
  if (g.p(0.01)) {  // hostile input
    s.hostile = true;
    const float bad = g.p(0.5) ? std::numeric_limits<float>::quiet_NaN() : (g.p(0.5) ? INFINITY : -INFINITY);
    glm::vec3* targets[] = {&s.N, &s.L, &s.V, &s.C, &s.ambient};
    (*targets[static_cast<size_t>(g.u() * 5) % 5])[static_cast<int>(g.u() * 3) % 3] = bad;
  }
}

double relErr(double f, long double ref) {
  const long double d = std::fabs(static_cast<long double>(f) - ref);
  const long double den = std::max(std::fabs(ref), 1e-6L);
  return static_cast<double>(d / den);
}

bool finite3(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

struct Stats {
  long compared = 0, soften_checked = 0;
  long failures_finite = 0, failures_bound = 0, failures_level = 0, failures_gloss = 0, failures_soften = 0,
       failures_ref = 0;
  std::string first_failure;
  double worst_rel = 0.0, worst_abs = 0.0;
  std::string worst_desc;

  void note(long& counter, const std::string& what, const Sample& s) {
    if (counter++ == 0 && first_failure.empty()) {
      char buf[512];
      std::snprintf(buf, sizeof buf, "%s: g=%a level=%a soften=%a N=(%a,%a,%a) L=(%a,%a,%a) V=(%a,%a,%a)",
                    what.c_str(), static_cast<double>(s.m.glossiness),
                    static_cast<double>(s.m.specular_level), static_cast<double>(s.m.soften),
                    static_cast<double>(s.N.x), static_cast<double>(s.N.y), static_cast<double>(s.N.z),
                    static_cast<double>(s.L.x), static_cast<double>(s.L.y), static_cast<double>(s.L.z),
                    static_cast<double>(s.V.x), static_cast<double>(s.V.y), static_cast<double>(s.V.z));
      first_failure = buf;
    }
  }
  void merge(const Stats& o) {
    compared += o.compared;
    soften_checked += o.soften_checked;
    failures_finite += o.failures_finite;
    failures_bound += o.failures_bound;
    failures_level += o.failures_level;
    failures_gloss += o.failures_gloss;
    failures_soften += o.failures_soften;
    failures_ref += o.failures_ref;
    if (first_failure.empty()) first_failure = o.first_failure;
    if (o.worst_rel > worst_rel) {
      worst_rel = o.worst_rel;
      worst_desc = o.worst_desc;
    }
    worst_abs = std::max(worst_abs, o.worst_abs);
  }
};

void runSamples(uint64_t seed, long count, Stats& st) {
  Gen g(seed);
  Sample s;
  PreparedMaterial pm;
  for (long i = 0; i < count; ++i) {
    // A material serves 4 consecutive geometries (its preparation is shared, as in a render).
    if (i % 4 == 0) {
      s = makeSample(g);
      pm = prepare(s.m);
    } else {
      makeGeometry(g, s);
    }
    const LightSample light{s.L, s.C};
    const std::span<const LightSample> lights(&light, 1);
    const ShadingPoint sp = makeShadingPoint(s.N, s.V);
    LightAccum acc;
    const double lobe1 = accumulateLight(pm, sp, s.L, s.C, acc);
    HitColors hc = baseColors(pm);
    const ShadeResult r = finish(pm, hc, acc, s.ambient);
    if (i % 64 == 0) {  // the one-call form gives the same numbers
      const ShadeResult r0 = shade(pm, s.N, s.V, lights, s.ambient);
      if (r0.total != r.total || r0.specular != r.specular)
        st.note(st.failures_level, "shade() differs from the steps", s);
    }

    // 1. Every value finite.
    if (!finite3(r.total) || !finite3(r.specular) || !finite3(r.diffuse) || !finite3(r.ambient) ||
        !finite3(r.self_illum) || !finite3(clampOutput(r.total)))
      st.note(st.failures_finite, "non-finite output", s);

    // 2. 0 ≤ specular ≤ level · max(specular colour) before the clamp (one light, C ≤ 1).
    const float maxspec = std::max({s.m.specular.x, s.m.specular.y, s.m.specular.z});
    const float bound = s.m.specular_level * maxspec;
    for (int c = 0; c < 3; ++c)
      if (!(r.specular[c] >= 0.0f) || r.specular[c] > bound * (1.0f + 1e-6f))
        st.note(st.failures_bound, "specular bound", s);

    // 3. Specular non-decreasing in level (the level is applied in finish(), once per hit).
    {
      hc.level = pm.level + static_cast<float>(g.u()) * (9.99f - pm.level);
      const ShadeResult r2 = finish(pm, hc, acc, s.ambient);
      for (int c = 0; c < 3; ++c)
        if (r2.specular[c] < r.specular[c]) st.note(st.failures_level, "specular decreased with level", s);
    }
    // 4. Highlight width non-increasing in glossiness: at fixed geometry the lobe does not grow
    //    when g grows (c ≤ 1 and n = 2^(10g) increasing). The prepared path is kept, only n moves.
    if (pm.path != SpecularPath::None) {
      PreparedMaterial pm2 = pm;
      const float g2 = s.m.glossiness + static_cast<float>(g.u()) * (1.0f - s.m.glossiness);
      if (!s.m.exponent_override) pm2.n = specularExponent(s.m.shader, g2);
      LightAccum a2;
      const double lobe2 = accumulateLight(pm2, sp, s.L, s.C, a2);
      if (lobe2 > lobe1) st.note(st.failures_gloss, "lobe grew with glossiness", s);
    }
    // 5. Continuity across the soften threshold: soften just above and just below this
    //    sample's N·L (ε = 1e-4 relative) changes the lobe by at most ~ n·ε² (s(1−ε) = 1 − ε²),
    //    never by a jump.
    if (pm.path == SpecularPath::PhongSoften || pm.path == SpecularPath::BlinnSoften) {
      const glm::dvec3 Nn = glm::normalize(glm::dvec3(s.N)), Ln = glm::normalize(glm::dvec3(s.L));
      const double x = glm::dot(Nn, Ln);
      constexpr double eps = 1e-4;
      if (sp.valid && x > 1e-6 && x * (1 + eps) <= 1.0) {
        PreparedMaterial pin = pm, pout = pm;
        pin.soften = x * (1 + eps);
        pin.inv_soften = 1.0 / pin.soften;
        pout.soften = x * (1 - eps);
        pout.inv_soften = 1.0 / pout.soften;
        LightAccum a1, a2;
        const double l_in = accumulateLight(pin, sp, s.L, s.C, a1);
        const double l_out = accumulateLight(pout, sp, s.L, s.C, a2);
        const double allowed = l_out * (3.0 * pin.n * eps * eps) + 1e-30;
        if (std::abs(l_in - l_out) > allowed) st.note(st.failures_soften, "jump at the soften threshold", s);
        ++st.soften_checked;
      }
    }
    // 6. Against the long-double evaluation of the same law.
    const ReferenceResult ref = shadeReference(s.m, s.N, s.V, lights, s.ambient);
    for (int c = 0; c < 3; ++c) {
      const double errs[] = {relErr(r.total[c], ref.total[c]), relErr(r.specular[c], ref.specular[c]),
                             relErr(r.diffuse[c], ref.diffuse[c]), relErr(r.ambient[c], ref.ambient[c])};
      const double aerr[] = {
          std::fabs(static_cast<double>(r.total[c]) - static_cast<double>(ref.total[c])),
          std::fabs(static_cast<double>(r.specular[c]) - static_cast<double>(ref.specular[c]))};
      for (double e : aerr) st.worst_abs = std::max(st.worst_abs, e);
      for (double e : errs) {
        if (e > st.worst_rel) {
          st.worst_rel = e;
          char buf[640];
          std::snprintf(buf, sizeof buf,
                        "seed %llu sample %ld channel %d: shader %s g=%a level=%a soften=%a k_mode=%d k=%a "
                        "N=(%a,%a,%a) L=(%a,%a,%a) "
                        "V=(%a,%a,%a) total=%.9g ref=%.12Lg spec=%.9g ref=%.12Lg diffuse=%.9g ref=%.12Lg "
                        "ambient=%.9g ref=%.12Lg",
                        static_cast<unsigned long long>(seed), i, c,
                        s.m.shader == Shader::Blinn ? "blinn" : "phong", static_cast<double>(s.m.glossiness),
                        static_cast<double>(s.m.specular_level), static_cast<double>(s.m.soften),
                        static_cast<int>(s.m.k_mode), static_cast<double>(s.m.k), static_cast<double>(s.N.x),
                        static_cast<double>(s.N.y), static_cast<double>(s.N.z), static_cast<double>(s.L.x),
                        static_cast<double>(s.L.y), static_cast<double>(s.L.z), static_cast<double>(s.V.x),
                        static_cast<double>(s.V.y), static_cast<double>(s.V.z),
                        static_cast<double>(r.total[c]), ref.total[c], static_cast<double>(r.specular[c]),
                        ref.specular[c], static_cast<double>(r.diffuse[c]), ref.diffuse[c],
                        static_cast<double>(r.ambient[c]), ref.ambient[c]);
          st.worst_desc = buf;
        }
        if (e > 1e-5) st.note(st.failures_ref, "relative error above 1e-5", s);
      }
    }
    ++st.compared;
  }
}

TEST(Stress, TenMillionSamples) {
  // Two threads (the machine has two cores), each with its own seed; the union is checked.
  const auto t0 = std::chrono::steady_clock::now();
  Stats parts[2];
  std::thread worker([&] { runSamples(20261214, kSamples / 2, parts[1]); });
  runSamples(1975, kSamples - kSamples / 2, parts[0]);
  worker.join();
  Stats st;
  for (const Stats& p : parts) st.merge(p);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const long compared = st.compared, soften_checked = st.soften_checked;
  const double worst_rel = st.worst_rel, worst_abs = st.worst_abs;
  const std::string& worst_desc = st.worst_desc;
  const std::string& first_failure = st.first_failure;
  const long failures_finite = st.failures_finite, failures_bound = st.failures_bound,
             failures_level = st.failures_level, failures_gloss = st.failures_gloss,
             failures_soften = st.failures_soften, failures_ref = st.failures_ref;

  std::printf("[ stress   ] %ld samples (%ld soften-threshold pairs) in %.2f s\n", compared, soften_checked,
              seconds);
  std::printf("[ stress   ] worst relative error vs long double: %.3g (%s)\n", worst_rel, worst_desc.c_str());
  std::printf("[ stress   ] worst absolute error vs long double: %.3g\n", worst_abs);
  RecordProperty("samples", std::to_string(compared));
  RecordProperty("worst_relative_error", std::to_string(worst_rel));
  RecordProperty("seconds", std::to_string(seconds));

  EXPECT_GE(compared, kSamples);
  EXPECT_EQ(failures_finite, 0) << first_failure;
  EXPECT_EQ(failures_bound, 0) << first_failure;
  EXPECT_EQ(failures_level, 0) << first_failure;
  EXPECT_EQ(failures_gloss, 0) << first_failure;
  EXPECT_EQ(failures_soften, 0) << first_failure;
  EXPECT_EQ(failures_ref, 0) << first_failure;
  EXPECT_LE(worst_rel, 1e-5);
  EXPECT_GT(soften_checked, kSamples / 10);
}

}  // namespace
}  // namespace p3ds
