// Part "render": time against error, uniform stratified against adaptive sampling.
//
// Reference: the tracer's pixel integral has no closed form (a pixel covers an edge, a
// highlight, a texture), so the reference is a uniform render at 4096 spp (64×64 jittered grid)
// with a seed no measured render uses. Its own error at silhouettes falls like N^-3/4 for
// jittered sampling (Mitchell 1996, "Consequences of stratified sampling in graphics"), about
// 1/8 of the 256-spp error; RMSE values far below the 256-spp row are not resolved.
// Times are wall-clock seconds around the whole call (preparation included, every pass of the
// adaptive sampler included), the median of several runs when a run is short.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bench/parts.h"
#include "bench/scenes.h"
#include "bench/svg_plot.h"
#include "image/image.h"
#include "tracer/adaptive.h"
#include "tracer/render.h"

namespace p3ds::bench {

namespace {

constexpr uint64_t kReferenceSeed = 0xC0FFEE5EEDull;

struct Config {
  int swatch_size, figure_size, ref_spp, max_uniform, max_adaptive_min, max_adaptive;
  int reps;
  float tolerance;
};

struct Run {
  std::string sampler;
  int spp = 0;          // nominal: uniform spp, or the adaptive max_spp
  double mean_spp = 0;  // samples actually traced per pixel
  double seconds = 0;
  ImageError err;
  int passes = 1;
  double refined = 0;  // adaptive: fraction of pixels refined after the first test
};

bool renderUniform(Context& c, const Scene& s, int spp, uint64_t seed, RenderResult& r) {
  Scene sc = s;  // analytic scenes: a cheap copy
  sc.image.spp = spp;
  RenderOptions o;
  o.threads = c.opt.threads;
  o.seed = seed;
  o.texture_dirs = {c.tmp};
  Diagnostics d;
  if (!render(sc, o, r, d)) {
    for (const auto& item : d.items()) c.diag.add(item.severity, item.offset, item.where, item.message);
    return false;
  }
  return true;
}

ImageF sppHeatmap(const AdaptiveStats& st, int w, int h, int max_spp) {
  ImageF img(w, h);
  const double top = std::log2(static_cast<double>(std::max(max_spp, 2)));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double n = st.spp[static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)];
      const float v = static_cast<float>(std::clamp(std::log2(std::max(n, 1.0)) / top, 0.0, 1.0));
      img.set(x, y, glm::vec3(v, v * v, 1.0f - v));  // blue (few) → yellow (many)
    }
  return img;
}

}  // namespace

bool partRender(Context& c, PartOutput& po) {
  Config cfg = c.opt.quick ? Config{64, 48, 256, 32, 16, 32, 1, 1.0f / 1024.0f}
                           : Config{256, 128, 4096, 256, 16, 256, 5, 1.0f / 1024.0f};
  if (c.opt.render_size > 0) cfg.swatch_size = cfg.figure_size = c.opt.render_size;
  if (c.opt.reference_spp > 0) cfg.ref_spp = std::min(c.opt.reference_spp, 4096);
  auto wanted = [&](const std::string& name) {
    return c.opt.render_scenes.empty() || std::find(c.opt.render_scenes.begin(), c.opt.render_scenes.end(),
                                                    name) != c.opt.render_scenes.end();
  };
  struct Item {
    std::string name;
    Scene scene;
  };
  std::vector<Item> items;
  if (wanted("swatch")) items.push_back({"swatch", benchSwatch(cfg.swatch_size)});
  bool ok = true;
  for (const auto& rel : benchFigureScenes()) {
    Item it;
    it.name = rel.substr(0, rel.find('.'));
    std::replace(it.name.begin(), it.name.end(), '/', '_');
    if (!wanted(it.name)) continue;
    if (!loadFigureScene(c, rel, cfg.figure_size, it.scene)) {
      ok = false;
      continue;
    }
    items.push_back(std::move(it));
  }

  Table t;
  t.title = "Render time against error (uniform stratified vs adaptive)";
  t.columns = {"scene",
               "size",
               "sampler",
               "spp",
               "mean spp",
               "passes",
               "refined after the first test",
               "time s",
               "RMSE",
               "max error",
               "uniform time at this RMSE s",
               "speed-up at equal RMSE",
               "sample ratio at equal RMSE"};
  t.notes = {
      "Error: displayed values (clamped to [0,1]) against a uniform " + std::to_string(cfg.ref_spp) +
          "-spp render with another seed; RMSE over all pixels and channels, max error the largest channel "
          "difference.",
      "Adaptive: tracer/adaptive.h, batches of " + std::to_string(AdaptiveOptions{}.batch_spp) +
          " spp, at least " + std::to_string(AdaptiveOptions{}.min_batches) + " batches, tolerance " +
          fmtNum(cfg.tolerance) +
          " on the standard error of each pixel, neighbour radius 1; `spp` is its max_spp.",
      "Speed-up at equal RMSE: the uniform time interpolated (log-log) at the adaptive RMSE, over the "
      "adaptive time; "
      "sample ratio: the same with samples per pixel instead of seconds (independent of timing noise).",
      "Threads: " + std::string(c.opt.threads > 0 ? std::to_string(c.opt.threads) : "all cores") +
          "; times are medians of " + std::to_string(cfg.reps) +
          " runs below 1 s, taken in rounds (every configuration once per round), so that a drift of the "
          "machine's speed reaches uniform and adaptive alike."};

  for (auto& it : items) {
    const Scene& s = it.scene;
    const std::string size = std::to_string(s.image.width) + "x" + std::to_string(s.image.height);
    c.say("render " + it.name + " " + size + ": reference at " + std::to_string(cfg.ref_spp) + " spp");
    RenderResult ref;
    if (!renderUniform(c, s, cfg.ref_spp, kReferenceSeed, ref)) {
      ok = false;
      continue;
    }
    // Every configuration (each uniform spp, each adaptive cap) is timed once per round, and
    // the rounds repeat: a drift of the machine's speed during the part (another tenant on the
    // host, the CPU's clock) then reaches uniform and adaptive alike instead of one block of
    // them. A configuration whose first run took ≥ 1 s is not repeated.
    struct Slot {
      bool adaptive;
      int spp;  // uniform spp or adaptive max_spp
      std::vector<double> ts;
      RenderResult r;
      AdaptiveStats st;
    };
    std::vector<Slot> slots;
    for (int spp = 1; spp <= cfg.max_uniform; spp *= 2) slots.push_back({false, spp, {}, {}, {}});
    for (int mx = cfg.max_adaptive_min; mx <= cfg.max_adaptive; mx *= 2)
      slots.push_back({true, mx, {}, {}, {}});
    bool good = true;
    for (int round = 0; round < std::max(cfg.reps, 1) && good; ++round)
      for (Slot& sl : slots) {
        if (!good) break;
        if (round > 0 && sl.ts.front() >= 1.0) continue;
        if (!sl.adaptive) {
          sl.ts.push_back(timeMedian(1, [&] { good = renderUniform(c, s, sl.spp, kDefaultSeed, sl.r); }));
          continue;
        }
        AdaptiveOptions ao;
        ao.max_spp = sl.spp;
        ao.tolerance = cfg.tolerance;
        RenderOptions o;
        o.threads = c.opt.threads;
        o.texture_dirs = {c.tmp};
        Diagnostics d;
        const auto t0 = std::chrono::steady_clock::now();
        good = renderAdaptive(s, o, ao, sl.r, sl.st, d);
        sl.ts.push_back(secondsSince(t0));
        if (!good)
          for (const auto& item : d.items()) c.diag.add(item.severity, item.offset, item.where, item.message);
      }
    if (!good) {
      ok = false;
      continue;
    }
    std::vector<Run> runs;
    AdaptiveStats last_stats;
    ImageF last_image;
    for (Slot& sl : slots) {
      if (!sl.adaptive) {
        runs.push_back({"uniform", sl.spp, static_cast<double>(sl.spp), median(sl.ts),
                        imageError(sl.r.image, ref.image), 1, 1.0});
        continue;
      }
      runs.push_back({"adaptive", sl.spp, sl.st.mean_spp, median(sl.ts), imageError(sl.r.image, ref.image),
                      sl.st.passes, sl.st.active_fraction_after_min});
      last_stats = sl.st;
      last_image = sl.r.image;
    }
    std::vector<CurvePoint> u_time, u_spp;
    for (const auto& r : runs)
      if (r.sampler == "uniform") {
        u_time.push_back({r.seconds, r.err.rmse});
        u_spp.push_back({r.mean_spp, r.err.rmse});
      }
    double best = 0, at_top = 0, best_samples = 0;
    for (const auto& r : runs) {
      std::vector<std::string> row = {it.name,
                                      size,
                                      r.sampler,
                                      std::to_string(r.spp),
                                      fmtNum(r.mean_spp),
                                      std::to_string(r.passes),
                                      r.sampler == "adaptive" ? fmtFixed(100 * r.refined, 1) + " %" : "",
                                      fmtNum(r.seconds, 3),
                                      fmtNum(r.err.rmse),
                                      fmtNum(r.err.max_abs)};
      if (r.sampler == "adaptive") {
        const double tu = costAtError(u_time, r.err.rmse);
        const double su = costAtError(u_spp, r.err.rmse);
        row.push_back(tu > 0 ? fmtNum(tu, 3) : "beyond the uniform sweep");
        row.push_back(tu > 0 ? fmtNum(tu / r.seconds, 3) + "×" : "–");
        row.push_back(su > 0 ? fmtNum(su / r.mean_spp, 3) + "×" : "–");
        if (tu > 0) {
          best = std::max(best, tu / r.seconds);
          if (r.spp == cfg.max_adaptive) at_top = tu / r.seconds;
        }
        if (su > 0) best_samples = std::max(best_samples, su / r.mean_spp);
      } else {
        row.insert(row.end(), {"", "", ""});
      }
      t.rows.push_back(row);
    }
    std::string h =
        it.name + " (" + size + "): adaptive at max " + std::to_string(cfg.max_adaptive) + " spp ";
    h += at_top > 0 ? "is " + fmtNum(at_top, 3) + "× faster than uniform at equal RMSE"
                    : "has no uniform point of equal RMSE";
    h += "; best " + fmtNum(best, 3) + "× (time), " + fmtNum(best_samples, 3) + "× (samples)";
    po.headlines.push_back(h);

    // Plot and images.
    LogLogPlot plot;
    plot.title = it.name + " " + size + ": error against render time";
    plot.x_label = "render time (s, wall, " +
                   std::string(c.opt.threads > 0 ? std::to_string(c.opt.threads) + " threads" : "all cores") +
                   ")";
    plot.y_label = "error against the " + std::to_string(cfg.ref_spp) + "-spp reference";
    PlotSeries ur{"uniform RMSE", "#1f77b4", {}, {}}, ar{"adaptive RMSE", "#d62728", {}, {}};
    PlotSeries um{"uniform max", "#9ecae1", {}, {}}, am{"adaptive max", "#fcae91", {}, {}};
    for (const auto& r : runs) {
      const bool u = r.sampler == "uniform";
      (u ? ur : ar).points.push_back({r.seconds, r.err.rmse});
      (u ? ur : ar).point_labels.push_back(std::to_string(r.spp));
      (u ? um : am).points.push_back({r.seconds, r.err.max_abs});
    }
    plot.series = {ur, ar, um, am};
    const std::string stem = "render_" + it.name;
    if (c.write(po, stem + ".svg", svgLogLog(plot))) {
      std::string why;
      const std::string tool =
          svgToPng(c.out / (stem + ".svg"), c.out / (stem + ".png"), plot.width, plot.height, why);
      if (!tool.empty())
        po.files.push_back(stem + ".png");
      else if (it.name == "swatch")
        t.notes.push_back("Plots: SVG only (" + why + ").");
    }
    if (writePng(c.out / (stem + "_reference.png"), ref.image).empty())
      po.files.push_back(stem + "_reference.png");
    if (!last_image.empty() && writePng(c.out / (stem + "_adaptive.png"), last_image).empty())
      po.files.push_back(stem + "_adaptive.png");
    if (!last_stats.spp.empty() &&
        writePng(c.out / (stem + "_adaptive_spp.png"),
                 sppHeatmap(last_stats, s.image.width, s.image.height, cfg.max_adaptive))
            .empty())
      po.files.push_back(stem + "_adaptive_spp.png");
  }
  t.notes.push_back(
      "Images: `render_<scene>_reference.png` (the reference), `render_<scene>_adaptive.png` (the adaptive "
      "render at the largest max_spp), `render_<scene>_adaptive_spp.png` (samples per "
      "pixel of the adaptive render at the largest max_spp, log scale, blue few → yellow many).");
  po.tables.push_back(std::move(t));
  return ok;
}

}  // namespace p3ds::bench
