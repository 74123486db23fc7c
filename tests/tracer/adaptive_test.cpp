// The adaptive sampler (tracer/adaptive.h) on images whose pixel integrals are known exactly:
// a constant, a half-plane edge (the covered area of a pixel square, by polygon clipping), a
// thin line; and through the tracer (RenderOptions::pixel_spp, renderAdaptive).
#include "tracer/adaptive.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>

#include "scene/default_view.h"
#include "tracer/render.h"

namespace p3ds {
namespace {

using Fn = std::function<float(float, float)>;  // grey value at image point (x, y)

// Independent of the tracer: m×m jittered grid for square counts, else n jittered strata in x
// with random y; xorshift from (seed, pixel).
BatchRenderer analyticBatches(int W, int H, Fn f) {
  return [=](const std::vector<uint16_t>& counts, uint64_t seed, ImageF& out) {
    out = ImageF(W, H);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const int n = counts[static_cast<size_t>(y * W + x)];
        if (n == 0) continue;
        uint64_t s = seed ^ (static_cast<uint64_t>(y * W + x + 1) * 0x9E3779B97F4A7C15ull);
        auto rnd = [&] {
          s ^= s << 13, s ^= s >> 7, s ^= s << 17;
          return static_cast<float>(s >> 40) * (1.0f / 16777216.0f);
        };
        for (int k = 0; k < 4; ++k) rnd();
        const int m = static_cast<int>(std::lround(std::sqrt(n)));
        double sum = 0;
        if (m * m == n) {
          for (int j = 0; j < m; ++j)
            for (int i = 0; i < m; ++i)
              sum += static_cast<double>(
                  f(static_cast<float>(x) + (static_cast<float>(i) + rnd()) / static_cast<float>(m),
                    static_cast<float>(y) + (static_cast<float>(j) + rnd()) / static_cast<float>(m)));
        } else {
          for (int i = 0; i < n; ++i)
            sum += static_cast<double>(
                f(static_cast<float>(x) + (static_cast<float>(i) + rnd()) / static_cast<float>(n),
                  static_cast<float>(y) + rnd()));
        }
        const float v = static_cast<float>(sum / n);
        out.set(x, y, glm::vec3(v));
      }
    return true;
  };
}

// Area of the unit pixel square at (x, y) where a·px + b·py < c: Sutherland–Hodgman clip of the
// square by the half-plane, then the shoelace formula.
double coveredArea(int x, int y, double a, double b, double c) {
  std::vector<std::pair<double, double>> poly = {{x, y}, {x + 1, y}, {x + 1, y + 1}, {x, y + 1}}, out;
  auto inside = [&](std::pair<double, double> p) { return a * p.first + b * p.second < c; };
  for (size_t i = 0; i < poly.size(); ++i) {
    const auto p = poly[i], q = poly[(i + 1) % poly.size()];
    const bool ip = inside(p), iq = inside(q);
    if (ip) out.push_back(p);
    if (ip != iq) {
      const double fp = a * p.first + b * p.second - c, fq = a * q.first + b * q.second - c;
      const double t = fp / (fp - fq);
      out.push_back({p.first + t * (q.first - p.first), p.second + t * (q.second - p.second)});
    }
  }
  double area = 0;
  for (size_t i = 0; i < out.size(); ++i) {
    const auto p = out[i], q = out[(i + 1) % out.size()];
    area += p.first * q.second - q.first * p.second;
  }
  return std::abs(area) / 2;
}

double rmse(const ImageF& img, const std::vector<double>& exact) {
  double s = 0;
  for (size_t i = 0; i < exact.size(); ++i) {
    const double d = static_cast<double>(img.rgb[i * 3]) - exact[i];
    s += d * d;
  }
  return std::sqrt(s / static_cast<double>(exact.size()));
}

// The half-plane 0.6·x + 0.8·y < 0.6·31 + 0.8·29 (a slanted edge through the image).
constexpr double kA = 0.6, kB = 0.8, kC = 0.6 * 31.3 + 0.8 * 29.1;
constexpr int kW = 64, kH = 64;

float edgeFn(float x, float y) {
  return kA * static_cast<double>(x) + kB * static_cast<double>(y) < kC ? 1.0f : 0.0f;
}

std::vector<double> exactEdge() {
  std::vector<double> e(static_cast<size_t>(kW * kH));
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) e[static_cast<size_t>(y * kW + x)] = coveredArea(x, y, kA, kB, kC);
  return e;
}

TEST(CoveredArea, HandChecked) {
  EXPECT_NEAR(coveredArea(0, 0, 1, 0, 0.25), 0.25, 1e-12);  // x < 0.25
  EXPECT_NEAR(coveredArea(0, 0, 1, 1, 1.0), 0.5, 1e-12);    // below the diagonal
  EXPECT_NEAR(coveredArea(3, 5, 1, 0, 10.0), 1.0, 1e-12);   // fully inside
  EXPECT_NEAR(coveredArea(3, 5, 1, 0, -10.0), 0.0, 1e-12);  // fully outside
  EXPECT_NEAR(coveredArea(0, 0, 1, 1, 0.5), 0.125, 1e-12);  // corner triangle ½·½·½
}

TEST(Adaptive, RejectsBadOptions) {
  std::string e;
  AdaptiveOptions o;
  EXPECT_TRUE(validAdaptiveOptions(o, e)) << e;
  o.batch_spp = 1;
  EXPECT_FALSE(validAdaptiveOptions(o, e));  // one sample is the pixel centre: batches agree
  o = {};
  o.min_batches = 1;
  EXPECT_FALSE(validAdaptiveOptions(o, e));
  o = {};
  o.max_spp = 4;  // below batch_spp·min_batches = 8
  EXPECT_FALSE(validAdaptiveOptions(o, e));
  o = {};
  o.max_spp = 5000;
  EXPECT_FALSE(validAdaptiveOptions(o, e));
  o = {};
  o.tolerance = -1.0f;
  EXPECT_FALSE(validAdaptiveOptions(o, e));
  o.tolerance = std::nanf("");
  EXPECT_FALSE(validAdaptiveOptions(o, e));
  ImageF out;
  AdaptiveStats st;
  o = {};
  o.batch_spp = 1;
  EXPECT_FALSE(adaptiveSample(4, 4, o, analyticBatches(4, 4, edgeFn), 1, out, st, e));
}

TEST(Adaptive, ConstantImageStopsAtTheMinimum) {
  AdaptiveOptions o;
  ImageF out;
  AdaptiveStats st;
  std::string e;
  ASSERT_TRUE(
      adaptiveSample(16, 8, o, analyticBatches(16, 8, [](float, float) { return 0.375f; }), 7, out, st, e))
      << e;
  EXPECT_EQ(st.passes, o.min_batches);
  EXPECT_EQ(st.samples, static_cast<uint64_t>(16 * 8 * o.batch_spp * o.min_batches));
  EXPECT_DOUBLE_EQ(st.active_fraction_after_min, 0.0);
  for (float v : out.rgb) EXPECT_FLOAT_EQ(v, 0.375f);
}

TEST(Adaptive, EdgeGetsTheSamplesAndBeatsUniformAtEqualSamples) {
  AdaptiveOptions o;
  o.max_spp = 256;
  o.tolerance = 1.0f / 1024.0f;
  ImageF out;
  AdaptiveStats st;
  std::string e;
  const auto exact = exactEdge();
  ASSERT_TRUE(adaptiveSample(kW, kH, o, analyticBatches(kW, kH, edgeFn), 11, out, st, e)) << e;
  const int floor_spp = o.batch_spp * o.min_batches;
  int crossed = 0, crossed_refined = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const size_t i = static_cast<size_t>(y * kW + x);
      const double a = exact[i];
      // Distance of the pixel centre from the edge, in pixels (|normal| = 1).
      const double dist = std::abs(kA * (x + 0.5) + kB * (y + 0.5) - kC);
      if (a > 0.0 && a < 1.0) {
        ++crossed;
        crossed_refined += st.spp[i] > floor_spp;
      } else if (dist > 3.0) {
        EXPECT_EQ(st.spp[i], floor_spp)
            << "far from the edge at " << x << "," << y;  // exactly constant there
        EXPECT_EQ(out.rgb[i * 3], static_cast<float>(a));
      }
      EXPECT_LE(st.spp[i], o.max_spp);
    }
  EXPECT_GT(crossed, 60);
  EXPECT_EQ(crossed_refined, crossed);  // every pixel the edge crosses got more samples
  EXPECT_LT(st.mean_spp, 32.0);  // ≈ 2 % of the pixels (and their neighbours) carry the extra samples

  // Uniform stratified (an m×m jittered grid) at the next square at or above the adaptive mean.
  int m = 1;
  while (m * m < st.mean_spp) ++m;
  const int u_spp = m * m;
  ImageF uni;
  std::vector<uint16_t> counts(static_cast<size_t>(kW * kH), static_cast<uint16_t>(u_spp));
  ASSERT_TRUE(analyticBatches(kW, kH, edgeFn)(counts, 99, uni));
  const double ra = rmse(out, exact), ru = rmse(uni, exact);
  EXPECT_LT(ra, 0.5 * ru) << "adaptive " << ra << " at " << st.mean_spp << " spp, uniform " << ru << " at "
                          << u_spp;
  double max_err = 0;
  size_t worst = 0;
  for (size_t i = 0; i < exact.size(); ++i) {
    const double d = std::abs(static_cast<double>(out.rgb[i * 3]) - exact[i]);
    if (d > max_err) max_err = d, worst = i;
  }
  EXPECT_LT(max_err, 0.08) << "pixel " << worst << ": " << st.spp[worst] << " spp, exact " << exact[worst]
                           << ", got " << out.rgb[worst * 3];
}

TEST(Adaptive, DeterministicPerSeedAndCapped) {
  AdaptiveOptions o;
  o.max_spp = 64;
  o.tolerance = 0.0f;  // never satisfied where anything varies: those pixels go to the cap
  ImageF a, b, c;
  AdaptiveStats sa, sb, sc;
  std::string e;
  ASSERT_TRUE(adaptiveSample(kW, kH, o, analyticBatches(kW, kH, edgeFn), 5, a, sa, e));
  ASSERT_TRUE(adaptiveSample(kW, kH, o, analyticBatches(kW, kH, edgeFn), 5, b, sb, e));
  ASSERT_TRUE(adaptiveSample(kW, kH, o, analyticBatches(kW, kH, edgeFn), 6, c, sc, e));
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(sa.spp, sb.spp);
  EXPECT_NE(a.rgb, c.rgb);
  EXPECT_EQ(sa.max_pixel_spp, 64);
  const auto exact = exactEdge();
  int crossed = 0, capped = 0;
  for (size_t i = 0; i < exact.size(); ++i) {
    EXPECT_LE(sa.spp[i], 64);
    if (exact[i] > 0.05 && exact[i] < 0.95) {
      // At least the probe limit 4·batch_spp·min_batches; the cap unless every batch agreed.
      EXPECT_GE(sa.spp[i], 32) << i;
      ++crossed;
      capped += sa.spp[i] == 64;
    }
  }
  EXPECT_GE(capped, crossed * 9 / 10);
  EXPECT_EQ(sa.samples, std::accumulate(sa.spp.begin(), sa.spp.end(), uint64_t{0}));
}

TEST(Adaptive, NeighbourCheckFindsAThinLine) {
  // A vertical line 0.1 px wide: the first 8 samples of a pixel miss it with probability ≈ 0.4.
  const float x0 = 20.3f, width = 0.1f;
  const Fn line = [=](float x, float) { return x >= x0 && x < x0 + width ? 1.0f : 0.0f; };
  auto found = [&](int radius) {
    AdaptiveOptions o;
    o.neighbour_radius = radius;
    ImageF out;
    AdaptiveStats st;
    std::string e;
    EXPECT_TRUE(adaptiveSample(kW, kH, o, analyticBatches(kW, kH, line), 3, out, st, e));
    int n = 0;
    for (int y = 0; y < kH; ++y) n += st.spp[static_cast<size_t>(y * kW + 20)] > o.batch_spp * o.min_batches;
    return static_cast<double>(n) / kH;
  };
  const double with = found(1), without = found(0);
  EXPECT_GE(with, 0.9);
  EXPECT_LE(without, 0.8);
  EXPECT_GT(with, without);
}

TEST(Adaptive, FailingBatchRendererFails) {
  AdaptiveOptions o;
  ImageF out;
  AdaptiveStats st;
  std::string e;
  int calls = 0;
  BatchRenderer bad = [&](const std::vector<uint16_t>&, uint64_t, ImageF&) { return ++calls < 2; };
  EXPECT_FALSE(adaptiveSample(8, 8, o, bad, 1, out, st, e));
  EXPECT_FALSE(e.empty());
  BatchRenderer wrong = [&](const std::vector<uint16_t>&, uint64_t, ImageF& img) {
    img = ImageF(3, 3);
    return true;
  };
  EXPECT_FALSE(adaptiveSample(8, 8, o, wrong, 1, out, st, e));
}

// ---- through the tracer ----------------------------------------------------------------------

Material green() {
  Material m;
  m.ambient = m.diffuse = glm::vec3(0.1f, 0.55f, 0.1f);
  m.specular = glm::vec3(0.9f);
  m.specular_level = 1.0f;
  m.glossiness = 0.3f;
  return m;
}

TEST(AdaptiveTracer, PixelSppIsHonoured) {
  SwatchOptions so;
  so.size = 16;
  Scene s = swatchScene(green(), so);
  std::vector<uint16_t> counts(16 * 16, 0);
  for (size_t i = 0; i < counts.size(); i += 3) counts[i] = static_cast<uint16_t>(1 + i % 7);
  RenderOptions ro;
  ro.threads = 1;
  ro.pixel_spp = &counts;
  RenderResult r;
  Diagnostics d;
  ASSERT_TRUE(render(s, ro, r, d));
  EXPECT_EQ(r.stats.primary_rays, std::accumulate(counts.begin(), counts.end(), uint64_t{0}));
  for (size_t i = 0; i < counts.size(); ++i)
    if (counts[i] == 0) {
      EXPECT_EQ(r.image.rgb[i * 3], 0.0f);
    }
  // A pixel with n samples equals a uniform render at n spp there (same pattern, same seed).
  Scene s4 = s;
  s4.image.spp = 4;
  RenderOptions plain;
  plain.threads = 1;
  RenderResult u;
  ASSERT_TRUE(render(s4, plain, u, d));
  for (size_t i = 0; i < counts.size(); ++i)
    if (counts[i] == 4) {
      EXPECT_EQ(r.image.rgb[i * 3 + 1], u.image.rgb[i * 3 + 1]) << i;
    }
  std::vector<uint16_t> wrong(10, 1);
  ro.pixel_spp = &wrong;
  Diagnostics d2;
  EXPECT_FALSE(render(s, ro, r, d2));
  EXPECT_TRUE(d2.hasErrors());
}

// The adaptive passes share one Renderer (one preparation, one worker pool): a run must not
// depend on the runs before it, and a reused image keeps the pixels a run does not sample.
TEST(AdaptiveTracer, RendererRunsAreIndependentAndKeepUnsampledPixels) {
  SwatchOptions so;
  so.size = 24;
  so.spp = 4;
  Scene s = swatchScene(green(), so);
  RenderOptions ro;
  ro.threads = 2;
  Diagnostics d;
  Renderer renderer;
  ASSERT_TRUE(renderer.prepare(s, ro, d));
  RenderResult a;
  ASSERT_TRUE(renderer.run(7, nullptr, nullptr, a, d));
  RenderOptions fresh = ro;
  fresh.seed = 7;
  RenderResult ref;
  ASSERT_TRUE(render(s, fresh, ref, d));
  EXPECT_EQ(a.image.rgb, ref.image.rgb);
  EXPECT_EQ(a.stats.primary_rays, 24u * 24u * 4u);

  // A sparse run into the same result: sampled pixels as a fresh render with those counts,
  // the others untouched.
  std::vector<uint16_t> counts(24 * 24, 0);
  for (size_t i = 0; i < counts.size(); i += 5) counts[i] = static_cast<uint16_t>(9);
  const std::vector<float> before = a.image.rgb;
  ASSERT_TRUE(renderer.run(11, &counts, nullptr, a, d));
  RenderOptions sparse = ro;
  sparse.seed = 11;
  sparse.pixel_spp = &counts;
  RenderResult b;
  ASSERT_TRUE(render(s, sparse, b, d));
  EXPECT_EQ(a.stats.primary_rays, std::accumulate(counts.begin(), counts.end(), uint64_t{0}));
  for (size_t i = 0; i < counts.size(); ++i)
    for (size_t c = 0; c < 3; ++c) {
      if (counts[i] > 0) {
        EXPECT_EQ(a.image.rgb[i * 3 + c], b.image.rgb[i * 3 + c]) << i;
      } else {
        EXPECT_EQ(a.image.rgb[i * 3 + c], before[i * 3 + c]) << i;
      }
    }
  // And the first run again, after the sparse one: the same image and counters.
  RenderResult again;
  ASSERT_TRUE(renderer.run(7, nullptr, nullptr, again, d));
  EXPECT_EQ(again.image.rgb, ref.image.rgb);
  EXPECT_EQ(again.stats.primary_rays, 24u * 24u * 4u);
  EXPECT_EQ(again.stats.shaded_samples, ref.stats.shaded_samples);
  // run() before prepare() is an error, not a crash.
  Renderer unprepared;
  Diagnostics d2;
  RenderResult x;
  EXPECT_FALSE(unprepared.run(1, nullptr, nullptr, x, d2));
  EXPECT_TRUE(d2.hasErrors());
}

TEST(AdaptiveTracer, SwatchRefinesTheSilhouetteOnly) {
  SwatchOptions so;
  so.size = 48;
  Scene s = swatchScene(green(), so);
  RenderOptions ro;
  ro.threads = 2;
  AdaptiveOptions ao;
  ao.max_spp = 64;
  RenderResult r;
  AdaptiveStats st;
  Diagnostics d;
  ASSERT_TRUE(renderAdaptive(s, ro, ao, r, st, d));
  EXPECT_EQ(r.stats.primary_rays, st.samples);
  // Sphere silhouette radius in pixels: 90 % of the height (scene/default_view.h).
  const double R = 0.45 * 48, cx = 24, cy = 24;
  const int floor_spp = ao.batch_spp * ao.min_batches;  // what every pixel gets before the first test
  int bg_far = 0, bg_min = 0, edge = 0, edge_refined = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x) {
      const double dist = std::hypot(x + 0.5 - cx, y + 0.5 - cy) - R;
      const size_t i = static_cast<size_t>(y * 48 + x);
      if (dist > 2.5) {  // background: exactly constant 0.2
        ++bg_far;
        bg_min += st.spp[i] == floor_spp;
        EXPECT_NEAR(r.image.rgb[i * 3], 0.2f, 1e-6f);
      }
      if (std::abs(dist) < 0.3) {
        ++edge;
        edge_refined += st.spp[i] > floor_spp;
      }
    }
  EXPECT_EQ(bg_min, bg_far);
  EXPECT_GT(edge, 20);
  EXPECT_GE(edge_refined, edge * 9 / 10);
  // Against a uniform 1024-spp render: close everywhere.
  Scene ref = s;
  ref.image.spp = 1024;
  RenderResult rr;
  ro.seed = 12345;
  ASSERT_TRUE(render(ref, ro, rr, d));
  double max_err = 0;
  for (size_t i = 0; i < rr.image.rgb.size(); ++i)
    max_err = std::max(max_err, static_cast<double>(std::abs(std::clamp(r.image.rgb[i], 0.0f, 1.0f) -
                                                             std::clamp(rr.image.rgb[i], 0.0f, 1.0f))));
  EXPECT_LT(max_err, 0.08);
}

}  // namespace
}  // namespace p3ds
