// Part "skips": what the pipeline does not compute when a scene does not need it, each as an
// A/B pair measured in the same process (or two processes for library loading):
// A = the scene where the skip applies, B = the nearest variant where the work must be done.
// The tracer implements the skips (tracer/render.h "Cost is paid only where needed"); this part
// only measures them, with the tracer's own counters as evidence that the work was skipped.
#include <cmath>
#include <fstream>
#include <sstream>

#include "bench/big_file.h"
#include "bench/parts.h"
#include "bench/scenes.h"
#include "image/image.h"
#include "model/shading.h"
#include "reader/reader.h"
#include "tracer/render.h"

namespace p3ds::bench {

namespace {

struct Measured {
  double seconds = 0;  // median render time (RenderStats::seconds)
  RenderStats stats;
  bool ok = false;
};

Measured renderOnce(Context& c, const Scene& s, Measured& m) {
  RenderOptions o;
  o.threads = 1;  // one thread: the A/B difference is not blurred by scheduling
  o.texture_dirs = {c.tmp};
  RenderResult r;
  Diagnostics d;
  if (!render(s, o, r, d)) {
    for (const auto& item : d.items()) c.diag.add(item.severity, item.offset, item.where, item.message);
    m.ok = false;
    return m;
  }
  m.stats = r.stats;
  m.seconds = r.stats.seconds;
  return m;
}

// A and B alternately, after one unmeasured run of each (textures, caches), medians.
std::pair<Measured, Measured> measurePair(Context& c, const Scene& a, const Scene& b, int reps) {
  Measured ma, mb, tmp;
  ma.ok = mb.ok = tmp.ok = true;
  renderOnce(c, a, tmp);
  renderOnce(c, b, tmp);
  std::vector<double> ta, tb;
  for (int k = 0; k < reps && ma.ok && mb.ok; ++k) {
    ta.push_back(renderOnce(c, a, ma).seconds);
    tb.push_back(renderOnce(c, b, mb).seconds);
  }
  ma.seconds = median(ta);
  mb.seconds = median(tb);
  return {ma, mb};
}

std::string ms(double s) { return fmtNum(s * 1e3, 3); }

std::string gain(double a, double b) {
  if (!(a > 0) || !(b > 0)) return "–";
  return fmtNum(b / a, 3) + "× (" + fmtNum((b - a) * 1e3, 3) + " ms saved)";
}

Scene sized(Scene s, int size, int spp) {
  s.image.width = s.image.height = size;
  s.image.spp = spp;
  return s;
}

// Objects LD_DEBUG=files reported loading, and whether any is OpenImageIO.
struct LoadReport {
  int objects = 0;
  bool oiio = false;
  bool ok = false;
};

LoadReport ldFiles(const std::filesystem::path& prefix, long pid) {
  LoadReport r;
  std::ifstream f(prefix.string() + "." + std::to_string(pid));
  if (!f) return r;
  r.ok = true;
  std::string line;
  while (std::getline(f, line)) {
    if (line.find("calling init:") != std::string::npos) ++r.objects;
    if (line.find("file=libOpenImageIO") != std::string::npos) r.oiio = true;
  }
  return r;
}

}  // namespace

bool partSkips(Context& c, PartOutput& po) {
  const bool quick = c.opt.quick;
  const int size = quick ? 64 : 160, spp = quick ? 4 : 16, reps = quick ? 1 : 5;
  Table t;
  t.title = "Work skipped when a scene does not need it";
  t.columns = {"skip", "A: skip applies", "B: work done", "A ms", "B ms", "gain (B / A)", "evidence"};
  bool ok = true;
  auto row = [&](const std::string& skip, const std::string& a, const std::string& b, const Measured& ma,
                 const Measured& mb, const std::string& ev) {
    ok = ok && ma.ok && mb.ok;
    t.rows.push_back({skip, a, b, ms(ma.seconds), ms(mb.seconds), gain(ma.seconds, mb.seconds), ev});
  };
  const Scene sw = benchSwatch(size);

  // 1. Specular: level 0 → SpecularPath::None (chosen once in prepare()).
  {
    Scene a = sized(sw, size, spp), b = a, b2 = a;
    a.materials[0].specular_level = 0.0f;
    b.materials[0].specular_level = 1e-4f;  // as good as invisible, but the lobe is evaluated
    b2.term_specular = false;
    b2.materials[0].specular_level = 1.0f;
    const auto [ma, mb] = measurePair(c, a, b, reps);
    row("specular when Specular Level is 0", "swatch, level 0", "swatch, level 1e-4", ma, mb,
        "SpecularPath::None chosen by prepare()");
    Scene full = sized(sw, size, spp);
    const auto [mc, mf] = measurePair(c, b2, full, reps);
    row("specular when the term is not requested", "swatch, level 1, terms ambient+diffuse",
        "swatch, level 1, all terms", mc, mf, "");
  }
  // 2. Texture lookups only with maps.
  {
    Scene a, b;
    if (loadFigureScene(c, "fig4/mid_green.json", size, a) &&
        loadFigureScene(c, "fig4/checker_100.json", size, b)) {
      a = sized(a, size, spp), b = sized(b, size, spp);
      const auto [ma, mb] = measurePair(c, a, b, reps);
      row("texture lookups without maps", "fig4 mid_green (no map)", "fig4 checker_100 (diffuse map)", ma, mb,
          std::to_string(ma.stats.texture_lookups) + " vs " + std::to_string(mb.stats.texture_lookups) +
              " lookups");
    } else {
      ok = false;
    }
  }
  // 3. Shadow rays: off, and nothing can occlude.
  {
    Scene f1;
    if (loadFigureScene(c, "fig1/all.json", size, f1)) {
      Scene a = sized(f1, size, spp), b = a;
      a.shadows = false;
      const auto [ma, mb] = measurePair(c, a, b, reps);
      row("shadow rays when shadows are off", "fig1 all, shadows off", "fig1 all, shadows on", ma, mb,
          std::to_string(ma.stats.shadow_rays) + " vs " + std::to_string(mb.stats.shadow_rays) +
              " shadow rays");
    } else {
      ok = false;
    }
    Scene a = sized(sw, size, spp);
    a.shadows = true;  // one convex object: the tracer traces no shadow ray
    Scene b = a;
    ObjectDesc far;  // a second sphere behind the camera: it can never occlude, but then the
    far.type = ObjectDesc::Type::Sphere;  // scene has two objects and shadow rays are traced
    far.center = glm::vec3(0.0f, 0.0f, 50.0f);
    far.radius = 0.01f;
    far.material = 0;
    b.objects.push_back(far);
    const auto [ma, mb] = measurePair(c, a, b, reps);
    row("shadow rays when nothing can occlude", "swatch (one sphere), shadows on",
        "same + a 0.01 sphere behind the camera", ma, mb,
        std::to_string(ma.stats.shadow_rays) + " vs " + std::to_string(mb.stats.shadow_rays) +
            " shadow rays");
  }
  // 4. Lights behind the surface: one dot product, no shading, no shadow ray.
  {
    Scene one = sized(sw, size, spp);
    one.lights.resize(1);  // key light only
    Scene behind = one, front = one;
    LightDesc lb = one.lights[0];
    lb.direction = glm::vec3(0.0f, 0.0f, 1.0f);  // travels toward the camera: N·L < 0 on everything seen
    behind.lights.push_back(lb);
    front.lights.push_back(one.lights[0]);  // the key light twice: the work is done
    const auto [mb, mf] = measurePair(c, behind, front, reps);
    const auto [m1, m1b] = measurePair(c, one, behind, reps);
    row("a light behind every visible surface", "swatch, key + a light from behind",
        "swatch, key + a second front light", mb, mf, "key light alone: " + ms(m1.seconds) + " ms");
    (void)m1b;
  }
  // 5. Background pixels are not shaded.
  {
    Scene empty = sized(sw, size, spp);
    empty.objects.clear();
    Scene filled = sized(sw, size, spp);
    filled.camera.eye = glm::vec3(0.0f, 0.0f, 1.6f);  // the sphere covers the whole image
    const auto [ma, mb] = measurePair(c, empty, filled, reps);
    row("shading of background samples", "no objects (all background)", "sphere filling the image", ma, mb,
        std::to_string(ma.stats.shaded_samples) + " vs " + std::to_string(mb.stats.shaded_samples) +
            " shaded samples");
  }
  // 6. Ambient only: no light loop.
  {
    Scene a = sized(sw, size, spp), b = a;
    a.term_diffuse = a.term_specular = false;
    const auto [ma, mb] = measurePair(c, a, b, reps);
    row("light loop when only the ambient term is asked", "swatch, terms ambient", "swatch, all terms", ma,
        mb, "");
  }
  // 7. Mesh chunks skipped by a materials-only read.
  {
    const std::vector<uint8_t> big = makeBigFile(quick ? 4 : 10, 200, MaterialsAt::Start);
    Measured ma, mb;
    ma.ok = mb.ok = true;
    ma.seconds = timeMedian(
        reps, [&] { (void)read3ds(big, "big.3ds", ReadOptions::materialsOnly()); }, 1);
    mb.seconds = timeMedian(std::max(1, reps / 2), [&] { (void)read3ds(big, "big.3ds"); });
    row("mesh chunks when only materials are read", "read3ds materialsOnly()", "read3ds full", ma, mb,
        fmtFixed(static_cast<double>(big.size()) / 1e6, 1) +
            " MB generated file (see the parse part for 100 MB)");
  }
  // 8. A shading path chosen once per material, not per sample.
  {
    const Material m = figureBaseMaterial();
    const int n = quick ? 200000 : 2000000;
    volatile float sink = 0.0f;
    auto body = [&](bool per_sample) {
      const PreparedMaterial once = prepare(m);
      float acc_sum = 0.0f;
      for (int i = 0; i < n; ++i) {
        const float a = static_cast<float>(i) * 1e-5f;
        const glm::vec3 N(std::sin(a), std::cos(a) * 0.6f, 0.8f), V(0.0f, 0.0f, 1.0f);
        const PreparedMaterial pm = per_sample ? prepare(m) : once;
        const ShadingPoint sp = makeShadingPoint(N, V);
        LightAccum acc;
        accumulateLight(pm, sp, glm::vec3(-1.0f, 1.0f, 1.0f), glm::vec3(1.0f), acc);
        const ShadeResult r = finish(pm, baseColors(pm), acc, glm::vec3(0.1f));
        acc_sum += r.total.x;
      }
      sink = sink + acc_sum;
    };
    Measured ma, mb;
    ma.ok = mb.ok = true;
    ma.seconds = timeMedian(
        reps, [&] { body(false); }, 1);
    mb.seconds = timeMedian(
        reps, [&] { body(true); }, 1);
    row("choosing the shading path per sample", "prepare() once per material", "prepare() for every sample",
        ma, mb,
        std::to_string(n) + " evaluations of one light, " + fmtNum(ma.seconds / n * 1e9, 3) + " vs " +
            fmtNum(mb.seconds / n * 1e9, 3) + " ns each");
  }
  // 9. Libraries: a PNG swatch never loads OpenImageIO; an EXR one must.
  {
    const auto self = c.opt.self_exe.empty() ? selfExe() : c.opt.self_exe;
    const std::filesystem::path png = c.tmp / "skip_swatch.png", exr = c.tmp / "skip_swatch.exr",
                                ld = c.tmp / "ld";
    auto args = [&](const std::filesystem::path& out) {
      return std::vector<std::string>{self.string(), "swatch", "--params",  "specular_level=1,glossiness=0.3",
                                      "--size",      "64",     "--spp",     "1",
                                      "-q",          "-o",     out.string()};
    };
    const ProcessRun probe = runProcess(args(png));
    if (self.empty() || probe.status != 0) {
      t.notes.push_back("Library loading not measured: `phong3ds swatch` did not run (status " +
                        std::to_string(probe.status) + ").");
    } else {
      std::vector<double> tp, te;
      int se = 0;
      for (int k = 0; k < std::max(reps, 3); ++k) {
        tp.push_back(runProcess(args(png)).seconds);
        const ProcessRun r = runProcess(args(exr));
        te.push_back(r.seconds);
        se = r.status;
      }
      const ProcessRun dp = runProcess(args(png), {"LD_DEBUG=files", "LD_DEBUG_OUTPUT=" + ld.string()});
      const ProcessRun de = runProcess(args(exr), {"LD_DEBUG=files", "LD_DEBUG_OUTPUT=" + ld.string()});
      const LoadReport lp = ldFiles(ld, dp.pid), le = ldFiles(ld, de.pid);
      Measured ma, mb;
      ma.ok = mb.ok = true;
      ma.seconds = median(tp), mb.seconds = median(te);
      std::string ev = lp.ok && le.ok
                           ? "LD_DEBUG=files: " + std::to_string(lp.objects) +
                                 " objects initialised, OpenImageIO " + (lp.oiio ? "LOADED" : "not loaded") +
                                 " (PNG) vs " + std::to_string(le.objects) + ", OpenImageIO " +
                                 (le.oiio ? "loaded" : "not loaded") + " (EXR)"
                           : "LD_DEBUG output not found";
      if (se != 0) ev += "; the EXR run exited " + std::to_string(se);
      row("OpenImageIO for a PNG-only run (whole process)", "phong3ds swatch 64² 1 spp → PNG",
          "same → EXR (needs OpenImageIO)", ma, mb, ev);
      if (lp.ok && lp.oiio) {
        c.diag.warn("skips", "a PNG swatch loaded OpenImageIO");
      }
    }
  }
  t.notes.push_back("Renders: " + std::to_string(size) + "² at " + std::to_string(spp) +
                    " spp, one thread, A and B alternately after one warm-up run "
                    "each, median of " +
                    std::to_string(reps) + " runs of RenderStats::seconds (rendering only).");
  t.notes.push_back(
      std::string("In this bench process the OpenImageIO plugin is ") +
      (oiioPluginLoaded() ? "loaded" : "not loaded") +
      " at the end (figure 4's checker texture is read through it, so the texture row loads it).");
  po.headlines.push_back(std::to_string(t.rows.size()) + " skips measured (table skips.md)");
  po.tables.push_back(std::move(t));
  return ok;
}

}  // namespace p3ds::bench
