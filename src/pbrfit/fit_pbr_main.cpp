// p3ds-fit-pbr: regenerates the fitted PBR table (src/gltf/pbr_fit_table.inc), and measures
// the Phong-against-glTF difference of real files' materials in both --pbr modes
// (docs/GLTF.md §2.1). A developer's program: built, not installed.
//
//   p3ds-fit-pbr -o src/gltf/pbr_fit_table.inc [--threads N]
//   p3ds-fit-pbr --measure FILE.3ds...
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/diag.h"
#include "core/parallel.h"
#include "gltf/gltf_writer.h"
#include "import/material.h"
#include "pbrfit/fit.h"
#include "reader/reader.h"

using namespace p3ds;

namespace {

constexpr const char* kHelp =
    "usage: p3ds-fit-pbr -o TABLE.inc [--threads N]\n"
    "       p3ds-fit-pbr --measure FILE.3ds... [--size N]\n"
    "\n"
    "-o: fits every cell of the PBR table (docs/GLTF.md 2.1) and writes it as C++ (the checked-in\n"
    "    src/gltf/pbr_fit_table.inc). --measure: per material of each file (maps off), the mean\n"
    "    CIEDE2000 between the Phong and the glTF sample slot over the sphere and over the\n"
    "    highlight region (Phong specular term > 0.05), --pbr formulas and fitted, then the\n"
    "    corpus median, 90th percentile and maximum.\n";

std::string num(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", static_cast<double>(v));
  std::string s = buf;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s + "f";
}

std::string axis(const char* name, const std::vector<float>& v) {
  std::string s = "inline constexpr float " + std::string(name) + "[] = {";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
  return s + "};\n";
}

int writeTable(const std::string& out, int threads) {
  const PbrFitGrid grid = defaultPbrFitGrid();
  const size_t ng = grid.glossiness.size(), nl = grid.level.size(), ns = grid.soften.size();
  std::vector<PbrFitCell> cells(2 * ng * nl * ns);
  std::vector<FitObjective::Value> fitted(cells.size()), formulas(cells.size());
  const auto index = [&](size_t sh, size_t g, size_t l, size_t s) {
    return ((sh * ng + g) * nl + l) * ns + s;
  };
  // Level 0 has no highlight: one fit per shader serves every glossiness and soften.
  std::vector<size_t> todo;
  for (size_t sh = 0; sh < 2; ++sh)
    for (size_t g = 0; g < ng; ++g)
      for (size_t l = 0; l < nl; ++l)
        for (size_t s = 0; s < ns; ++s)
          if (grid.level[l] > 0.0f || (g == 0 && s == 0)) todo.push_back(index(sh, g, l, s));
  const auto t0 = std::chrono::steady_clock::now();
  std::atomic<size_t> done{0};
  WorkerPool pool(resolveThreads(threads));
  // The level-0 cells first: their base scale is every other cell's of the shader.
  float base_scale[2] = {1.0f, 1.0f};
  pool.parallelFor(2, 1, [&](size_t b, size_t e) {
    for (size_t sh = b; sh < e; ++sh) {
      const size_t i = index(sh, 0, 0, 0);
      cells[i] = fitCell(static_cast<int>(sh), grid.glossiness[0], 0.0f, grid.soften[0], 1.0f, {}, &fitted[i],
                         &formulas[i]);
      base_scale[sh] = cells[index(sh, 0, 0, 0)].f.base_scale;
    }
  });
  todo.erase(std::remove_if(todo.begin(), todo.end(), [&](size_t i) { return (i / ns) % nl == 0; }),
             todo.end());
  pool.parallelFor(todo.size(), 1, [&](size_t b, size_t e) {
    for (size_t k = b; k < e; ++k) {
      size_t i = todo[k];
      const size_t s = i % ns, l = (i / ns) % nl, g = (i / (ns * nl)) % ng, sh = i / (ns * nl * ng);
      cells[i] = fitCell(static_cast<int>(sh), grid.glossiness[g], grid.level[l], grid.soften[s],
                         base_scale[sh], {}, &fitted[i], &formulas[i]);
      const size_t d = ++done;
      if (d % 20 == 0) std::fprintf(stderr, "p3ds-fit-pbr: %zu / %zu cells\n", d, todo.size());
    }
  });
  for (size_t sh = 0; sh < 2; ++sh)
    for (size_t g = 0; g < ng; ++g)
      for (size_t s = 0; s < ns; ++s) {
        // Level 0: the base scale of its fit; the next level's roughness (it acts on nothing at
        // level 0 and keeps the interpolation toward it smooth); no highlight: a = f0 = 0.
        PbrFitCell c = cells[index(sh, 0, 0, 0)];
        const PbrFitCell& next = cells[index(sh, g, 1, s)];
        c.f.roughness = next.f.roughness;
        c.f.specular_factor = 0.0f;
        c.f.f0 = 0.0f;
        cells[index(sh, g, 0, s)] = c;
        fitted[index(sh, g, 0, s)] = fitted[index(sh, 0, 0, 0)];
        formulas[index(sh, g, 0, s)] = formulas[index(sh, 0, 0, 0)];
      }
  // The residual per region of the table (docs/GLTF.md 2.1), on stdout.
  struct Band {
    const char* name;
    float lo, hi;
  };
  const Band gb[] = {{"g 0-0.3", 0.0f, 0.3f}, {"g 0.4-0.7", 0.4f, 0.7f}, {"g 0.8-1", 0.8f, 1.0f}};
  const Band lb[] = {{"level 0", 0.0f, 0.0f}, {"level 0.25-1", 0.25f, 1.0f}, {"level 2-9.99", 2.0f, 9.99f}};
  std::printf("%-6s %-10s %-13s %9s %9s %9s %9s\n", "shader", "glossiness", "level", "mean fml", "mean fit",
              "hl fml", "hl fit");
  for (size_t sh = 0; sh < 2; ++sh)
    for (const Band& bg : gb)
      for (const Band& bl : lb) {
        double v[4] = {0, 0, 0, 0};
        size_t n = 0;
        for (size_t g = 0; g < ng; ++g)
          for (size_t l = 0; l < nl; ++l)
            for (size_t s = 0; s < ns; ++s) {
              if (grid.glossiness[g] < bg.lo - 1e-4f || grid.glossiness[g] > bg.hi + 1e-4f) continue;
              if (grid.level[l] < bl.lo || grid.level[l] > bl.hi) continue;
              const size_t i = index(sh, g, l, s);
              v[0] += formulas[i].mean, v[1] += fitted[i].mean, v[2] += formulas[i].highlight,
                  v[3] += fitted[i].highlight, ++n;
            }
        if (n == 0) continue;
        std::printf("%-6s %-10s %-13s %9.2f %9.2f %9.2f %9.2f\n", sh ? "Blinn" : "Phong", bg.name + 2,
                    bl.name, v[0] / static_cast<double>(n), v[1] / static_cast<double>(n),
                    v[2] / static_cast<double>(n), v[3] / static_cast<double>(n));
      }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::string t;
  t += "// Generated by p3ds-fit-pbr (src/pbrfit/fit_pbr_main.cpp); do not edit. Regenerate with\n";
  t += "//   build/src/pbrfit/p3ds-fit-pbr -o src/gltf/pbr_fit_table.inc\n";
  t += "// The fitted PBR factors per (shader, glossiness, specular level, soften) and the objective\n";
  t += "// they reach beside the formulas' (docs/GLTF.md 2.1); read by gltf/pbr_fit.cpp.\n";
  t += axis("kPbrFitGlossiness", grid.glossiness);
  t += axis("kPbrFitLevel", grid.level);
  t += axis("kPbrFitSoften", grid.soften);
  t += "// {{roughness, a, f0, base colour scale}, objective,\n";
  t += "//  formulas' objective}, index ((shader · glossiness) · level) · soften; shader 0 Phong, 1 Blinn.\n";
  t += "inline constexpr PbrFitCell kPbrFitCells[] = {\n";
  for (size_t sh = 0; sh < 2; ++sh)
    for (size_t g = 0; g < ng; ++g)
      for (size_t l = 0; l < nl; ++l)
        for (size_t s = 0; s < ns; ++s) {
          const PbrFitCell& c = cells[index(sh, g, l, s)];
          t += "    {{" + num(c.f.roughness) + ", " + num(c.f.specular_factor) + ", " + num(c.f.f0) + ", " +
               num(c.f.base_scale) + "}, " + num(c.objective) + ", " + num(c.objective_formulas) + "},  // " +
               (sh ? "Blinn" : "Phong") + " g " + num(grid.glossiness[g]) + " level " + num(grid.level[l]) +
               " soften " + num(grid.soften[s]) + "\n";
        }
  t += "};\n";
  if (const std::string e = writeFileAtomic(out, t, {}); !e.empty()) {
    std::fprintf(stderr, "p3ds-fit-pbr: cannot write %s: %s\n", out.c_str(), e.c_str());
    return kExitWriteFailed;
  }
  std::fprintf(stderr, "p3ds-fit-pbr: %zu cells fitted in %.1f s on %d threads, %s written\n",
               todo.size() + 2, secs, pool.threads(), out.c_str());
  return kExitOk;
}

struct Measured {
  std::string where;
  double mean[2] = {0, 0}, highlight[2] = {0, 0};
  bool has_highlight = false;
  double floor = 0.0;  // level 0 only: the least mean over base scales, fitted factors otherwise
  double best_scale = 1.0;
};

void printStats(const char* what, std::vector<double> v) {
  if (v.empty()) return;
  const double med = percentileNearestRank(v, 50.0), p90 = percentileNearestRank(v, 90.0),
               mx = percentileNearestRank(v, 100.0);
  std::printf("%-34s n %4zu  median %6.2f  p90 %6.2f  max %6.2f\n", what, v.size(), med, p90, mx);
}

int measure(const std::vector<std::string>& files, int size) {
  const std::vector<SwatchPixel> px = swatchPixels(size);
  const SwatchLighting slot = slotLighting();
  std::vector<Measured> rows;
  for (const std::string& f : files) {
    ReadResult rr = read3dsFile(f, ReadOptions::materialsOnly());
    if (!rr.ok) {
      std::fprintf(stderr, "p3ds-fit-pbr: %s: not read\n", f.c_str());
      continue;
    }
    Diagnostics diag(f);
    for (const auto& raw : rr.file.materials) {
      Material m = mapMaterial(raw, diag);
      for (auto& map : m.maps) map.reset();
      Measured r;
      r.where = f + ": " + m.name;
      const std::vector<PhongPixel> ph = phongSwatch(m, px, slot);
      std::vector<Lab> lab(ph.size());
      for (size_t i = 0; i < ph.size(); ++i) lab[i] = labFromSrgb(ph[i].display);
      for (int mode = 0; mode < 2; ++mode) {
        GltfPbr g = writtenGltfPbr(m, mode == 0 ? PbrMode::Formulas : PbrMode::Fitted);
        const std::vector<glm::dvec3> gl = gltfSwatch(g, px, slot);
        double s = 0.0, sh = 0.0;
        size_t nh = 0;
        for (size_t i = 0; i < px.size(); ++i) {
          const double d = deltaE2000(lab[i], labFromSrgb(gl[i]));
          s += d;
          if (ph[i].specular > 0.05) sh += d, ++nh;
        }
        r.mean[mode] = s / static_cast<double>(px.size());
        r.has_highlight = nh > 0;
        r.highlight[mode] = nh ? sh / static_cast<double>(nh) : 0.0;
      }
      // The base scale's floor for this material: the best scale of its own (golden section), the
      // other factors fitted.
      {
        const PbrApprox p0 = pbrApproximation(m, PbrMode::Fitted);
        auto at = [&](double b) {
          GltfPbr g = writtenGltfPbr(m, PbrMode::Fitted);
          for (int c = 0; c < 3; ++c)
            g.base_color[c] = std::min(static_cast<float>(b) * p0.base_color[c], 1.0f);
          const std::vector<glm::dvec3> gl = gltfSwatch(g, px, slot);
          double s = 0.0;
          for (size_t i = 0; i < px.size(); ++i) s += deltaE2000(lab[i], labFromSrgb(gl[i]));
          return s / static_cast<double>(px.size());
        };
        const double q = (std::sqrt(5.0) - 1.0) / 2.0;
        double a = 0.2, b = 1.5, c = b - q * (b - a), d = a + q * (b - a), fc = at(c), fd = at(d);
        for (int it = 0; it < 30; ++it) {
          if (fc < fd)
            b = d, d = c, fd = fc, c = b - q * (b - a), fc = at(c);
          else
            a = c, c = d, fc = fd, d = a + q * (b - a), fd = at(d);
        }
        r.floor = std::min(fc, fd);
        r.best_scale = fc < fd ? c : d;
      }
      std::printf("%7.2f %7.2f  %7.2f %7.2f  %7.2f (x%.2f)  %s\n", r.mean[0], r.mean[1], r.highlight[0],
                  r.highlight[1], r.floor, r.best_scale, r.where.c_str());
      rows.push_back(r);
    }
  }
  std::printf("(columns: mean formulas, mean fitted, highlight formulas, highlight fitted)\n");
  for (int mode = 0; mode < 2; ++mode) {
    std::vector<double> mean, hl;
    for (const Measured& r : rows) {
      mean.push_back(r.mean[mode]);
      if (r.has_highlight) hl.push_back(r.highlight[mode]);
    }
    const std::string name = mode == 0 ? "formulas" : "fitted";
    printStats((name + ": per-material mean dE").c_str(), mean);
    printStats((name + ": highlight-region mean dE").c_str(), hl);
  }
  std::vector<double> fl;
  for (const Measured& r : rows) fl.push_back(r.floor);
  printStats("fitted, own base scale: mean dE", fl);
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out;
  std::vector<std::string> files;
  bool do_measure = false;
  int threads = 0, size = 256;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return kExitOk;
    } else if (a == "-o" && i + 1 < argc) {
      out = argv[++i];
    } else if (a == "--threads" && i + 1 < argc) {
      threads = std::atoi(argv[++i]);
    } else if (a == "--size" && i + 1 < argc) {
      size = std::atoi(argv[++i]);
    } else if (a == "--measure") {
      do_measure = true;
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "p3ds-fit-pbr: unknown option '%s'\n%s", a.c_str(), kHelp);
      return kExitUsage;
    } else {
      files.push_back(a);
    }
  }
  if (do_measure) return measure(files, size < 8 ? 256 : size);
  if (out.empty()) {
    std::fputs(kHelp, stderr);
    return kExitUsage;
  }
  return writeTable(out, threads);
}
