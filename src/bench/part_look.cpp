// Part "look": per material of every corpus file, CIEDE2000 between the Phong swatch (the sample
// slot under 3ds Max's law, maps off) and three.js' renders of glTF conversions of the file,
// read from a folder of renders (tests/js/look_render.mjs, driven by tests/bench/bench_look.sh;
// docs/GLTF.md §10):
//   RENDERS/<variant>/<file's path below the corpus>/look.json and its PNGs,
// variant fitted (3ds2gltf), formulas (3ds2gltf --pbr formulas), assimp (assimp export -f gltf2).
// Materials are matched by name (the k-th material of a name in the .3ds with the k-th of that
// name in the glTF). The Phong side is rendered here at the renders' size, one sample at each
// pixel's centre as the rasteriser samples, with the specular term image for the highlight
// region (Phong specular term > 0.05 in any channel). The tracer's own glTF-BRDF render of the
// fitted factors (what `phong3ds compare` shades) is measured beside them, and three.js' fitted
// render against it (the agreement of docs/GLTF.md §10).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "bench/parts.h"
#include "core/file.h"
#include "figures/gltf_compare.h"
#include "gltf/gltf_writer.h"
#include "image/color_difference.h"
#include "import/material.h"
#include "reader/reader.h"
#include "scene/default_view.h"
#include "schema/json_text.h"
#include "tracer/render.h"

namespace p3ds::bench {

namespace {

namespace fs = std::filesystem;

const char* const kVariants[] = {"fitted", "formulas", "assimp"};

struct Side {  // one material against one render
  bool measured = false;
  double mean = 0, p95 = 0, hl_mean = 0;
  double body_mean = 0;  // outside the highlight region
  std::string png;       // the render read (relative to RENDERS)
};

struct MaterialRow {
  std::string file, name;  // file: relative path below the corpus
  size_t index = 0;        // in the .3ds
  Material m;
  size_t hl_pixels = 0;
  Side tracer, agreement;  // Phong vs the tracer's glTF BRDF; three (fitted) vs the tracer
  std::map<std::string, Side> by;
};

std::string rgb8(glm::vec3 c) {
  auto b = [](float v) { return std::to_string(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  return "(" + b(c.x) + ", " + b(c.y) + ", " + b(c.z) + ")";
}

// Statistics of ΔE over the masked pixels, and its mean over the highlight region.
Side measure(const ImageF& phong, const ImageF& other, const std::vector<uint8_t>& mask,
             const std::vector<uint8_t>& highlight) {
  DeltaEImage d;
  Side s;
  if (!deltaEImages(phong, other, &mask, d)) return s;
  s.measured = true;
  s.mean = d.mean;
  s.p95 = d.p95;
  double sum = 0, body = 0;
  size_t n = 0, nb = 0;
  for (size_t k = 0; k < d.delta.size(); ++k) {
    if (highlight[k])
      sum += d.delta[k], ++n;
    else if (mask[k])
      body += d.delta[k], ++nb;
  }
  s.hl_mean = n ? sum / static_cast<double>(n) : 0.0;
  s.body_mean = nb ? body / static_cast<double>(nb) : 0.0;
  return s;
}

double quantile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  return percentileNearestRank(v, p);
}

std::string why(const MaterialRow& r, const Side& s) {
  const Material& m = r.m;
  std::string w;
  auto add = [&](const std::string& x) { w += (w.empty() ? "" : "; ") + x; };
  if (r.hl_pixels == 0) {
    add("no highlight region: display-space Phong against linear glTF shading of the diffuse");
  } else if (s.hl_mean > 2.0 * s.body_mean) {
    if (m.glossiness >= 0.8f)
      add("sharp highlight (glossiness ≥ 0.8): GGX's peak is not Phong's");
    else if (m.glossiness < 0.5f)
      add("broad highlight (glossiness < 0.5): GGX's lobe is dimmer or wider");
    else
      add("highlight shape");
    if (m.specular_level > 1.0f) add("level > 1: the Phong highlight clips");
  } else {
    add("body: display-space Phong against linear glTF shading of the diffuse");
  }
  if (m.soften > 0.0f && r.hl_pixels) add("soften " + fmtFixed(m.soften, 2));
  if (m.opacity < 1.0f) add("translucent (opacity " + fmtFixed(m.opacity, 2) + ")");
  if (m.self_illum > 0.0f || m.self_illum_color) add("self-illuminated");
  return w;
}

bool readJson(const fs::path& p, nlohmann::json& j, std::string& err) {
  std::vector<uint8_t> bytes;
  if (!readFile(p, bytes, err)) return false;
  j = nlohmann::json::parse(bytes.begin(), bytes.end(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    err = "not a look.json (invalid JSON or not an object)";
    return false;
  }
  return true;
}

}  // namespace

bool partLook(Context& c, PartOutput& po) {
  const BenchOptions& opt = c.opt;
  if (opt.renders_dir.empty()) {
    c.diag.error("look", "needs --renders DIR (three.js renders: tests/bench/bench_look.sh)");
    return false;
  }
  std::error_code ec;
  if (!fs::is_directory(opt.renders_dir, ec)) {
    c.diag.error(opt.renders_dir.string(), "no such folder (three.js renders: tests/bench/bench_look.sh)");
    return false;
  }
  const fs::path corpus = corpusDir(opt);
  const std::vector<fs::path> files = corpusFiles(corpus);
  if (files.empty()) {
    c.diag.error("look", "no .3ds files in the corpus folder '" + corpus.string() + "'");
    return false;
  }
  std::vector<std::string> variants;
  for (const char* v : kVariants)
    if (fs::is_directory(opt.renders_dir / v, ec)) variants.push_back(v);
  if (variants.empty()) {
    c.diag.error(opt.renders_dir.string(), "holds none of fitted/, formulas/, assimp/");
    return false;
  }
  const fs::path phong_dir = c.out / "look_phong";
  bool ok = true;
  std::vector<MaterialRow> rows;
  std::map<std::string, std::vector<std::string>> not_rendered, unmatched;  // variant → "file: why"
  std::map<std::string, size_t> extra;                                      // glTF materials no .3ds one took
  size_t files_used = 0;
  const auto t0 = std::chrono::steady_clock::now();
  double render_s = 0;
  int size_seen = 256;
  for (const fs::path& f : files) {
    const std::string rel = fs::relative(f, corpus, ec).generic_string();
    Diagnostics fd(f.string());
    ReadResult rr = read3dsFile(f, ReadOptions::materialsOnly());
    if (!rr.ok || rr.file.materials.empty()) continue;  // nothing to compare (compare refuses it too)
    ++files_used;
    // The renders of each variant: look.json and its materials by name.
    struct Rendered {
      bool have = false;
      fs::path dir;
      std::vector<std::pair<std::string, std::string>> materials;  // name, png
      std::vector<bool> taken;
    };
    std::map<std::string, Rendered> rendered;
    for (const auto& v : variants) {
      Rendered& r = rendered[v];
      r.dir = opt.renders_dir / v / rel;
      const fs::path lj = r.dir / "look.json";
      nlohmann::json j;
      std::string err;
      if (!fs::exists(lj, ec)) {
        c.diag.error(lj.string(), "missing render (no look.json for " + rel + ")");
        ok = false;
        continue;
      }
      if (!readJson(lj, j, err)) {
        c.diag.error(lj.string(), err);
        ok = false;
        continue;
      }
      if (j.contains("error") && j["error"].is_string()) {
        not_rendered[v].push_back(rel + ": " + j["error"].get<std::string>());
        continue;
      }
      if (!j.contains("materials") || !j["materials"].is_array()) {
        c.diag.error(lj.string(), "no \"materials\" array");
        ok = false;
        continue;
      }
      for (const auto& m : j["materials"]) {
        if (!m.is_object() || !m.contains("file") || !m["file"].is_string()) {
          c.diag.error(lj.string(), "a material without a \"file\"");
          ok = false;
          continue;
        }
        const std::string name =
            m.contains("name") && m["name"].is_string() ? m["name"].get<std::string>() : "";
        r.materials.emplace_back(name, m["file"].get<std::string>());
      }
      r.taken.assign(r.materials.size(), false);
      r.have = true;
    }
    for (size_t i = 0; i < rr.file.materials.size(); ++i) {
      MaterialRow row;
      row.file = rel;
      row.index = i;
      row.m = mapMaterial(rr.file.materials[i], fd);
      row.name = row.m.name;
      for (auto& map : row.m.maps) map.reset();
      // The renders this material has, by name (glTF names are UTF-8: our writer's jsonText).
      std::map<std::string, fs::path> pngs;
      const std::string want = jsonText(row.name);
      for (auto& [v, r] : rendered) {
        if (!r.have) continue;
        size_t k = 0;
        while (k < r.materials.size() && (r.taken[k] || r.materials[k].first != want)) ++k;
        if (k == r.materials.size()) {
          unmatched[v].push_back(rel + ": " + want);
          continue;
        }
        r.taken[k] = true;
        pngs[v] = r.dir / r.materials[k].second;
      }
      // Every render this material has, read once; an unreadable one is an error and its variant
      // is left out. The Phong swatch (with its specular term) and the tracer's glTF swatch are
      // made at the first render's size.
      std::map<std::string, ImageF> images;
      for (const auto& [v, p] : pngs) {
        std::vector<uint8_t> bytes;
        std::string err;
        ImageF img;
        if (!readFile(p, bytes, err) || !(err = decodePng(bytes, img)).empty()) {
          c.diag.error(p.string(), "unreadable render: " + err);
          ok = false;
          if (p == pngs.begin()->second) break;  // no size to render at: the material is left out
          continue;
        }
        images.emplace(v, std::move(img));
      }
      if (!pngs.empty() && !images.count(pngs.begin()->first)) continue;
      int size = 256;
      if (!images.empty()) {
        size = images.at(pngs.begin()->first).width;
        size_seen = size;
      }
      SwatchOptions so;
      so.size = size;
      so.spp = 1;
      RenderOptions ro;
      ro.threads = opt.threads;
      ro.terms = true;
      RenderResult phong, tracer;
      const Scene phong_scene = swatchScene(row.m, so);
      RenderOptions rg = ro;
      rg.terms = false;
      if (!render(phong_scene, ro, phong, c.diag) ||
          !render(writtenGltfScene(phong_scene), rg, tracer, c.diag)) {
        ok = false;
        continue;
      }
      render_s += phong.stats.seconds + tracer.stats.seconds;
      std::vector<uint8_t> mask(static_cast<size_t>(size) * static_cast<size_t>(size)), hl(mask.size());
      for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
          const size_t k = static_cast<size_t>(y) * static_cast<size_t>(size) + static_cast<size_t>(x);
          mask[k] = swatchPixelOnSphere(size, x, y) ? 1 : 0;
          const glm::vec3 s = phong.specular.at(x, y);
          hl[k] =
              mask[k] && static_cast<double>(std::max({s.x, s.y, s.z})) > figures::kHighlightAbove ? 1 : 0;
          row.hl_pixels += hl[k];
        }
      const fs::path phong_png = phong_dir / rel / (std::to_string(i) + ".png");
      fs::create_directories(phong_png.parent_path(), ec);
      if (const std::string e = writePng(phong_png, phong.image); !e.empty()) {
        c.diag.error(phong_png.string(), e);
        c.write_failed = true;
        return false;
      }
      row.tracer = measure(phong.image, tracer.image, mask, hl);
      for (const auto& [v, p] : pngs) {
        const auto found = images.find(v);
        if (found == images.end()) continue;  // unreadable: said above
        const ImageF& img = found->second;
        if (img.width != size || img.height != size) {
          c.diag.error(p.string(), "render is " + std::to_string(img.width) + "x" +
                                       std::to_string(img.height) + ", not " + std::to_string(size) + "x" +
                                       std::to_string(size));
          ok = false;
          continue;
        }
        Side s = measure(phong.image, img, mask, hl);
        s.png = fs::relative(p, opt.renders_dir, ec).generic_string();
        row.by[v] = s;
        if (v == "fitted") row.agreement = measure(tracer.image, img, mask, hl);
      }
      rows.push_back(std::move(row));
    }
    for (auto& [v, r] : rendered)
      for (size_t k = 0; k < r.materials.size(); ++k) extra[v] += r.taken[k] ? 0 : 1;
  }

  // Summary: per variant, the corpus statistics of the per-material numbers.
  Table t;
  t.title = "look: CIEDE2000 between the Phong swatch and each glTF render, per material (maps off)";
  t.columns = {"render",         "materials",        "unmatched",     "median of means", "p90 of means",
               "median of p95s", "highlight median", "highlight max", "with highlight"};
  auto summarise = [&](const std::string& label, auto side, size_t unmatched_n) {
    std::vector<double> means, p95s, hls;
    for (const auto& r : rows) {
      const Side* s = side(r);
      if (!s || !s->measured) continue;
      means.push_back(s->mean);
      p95s.push_back(s->p95);
      if (r.hl_pixels) hls.push_back(s->hl_mean);
    }
    const double hl_max = hls.empty() ? 0.0 : *std::max_element(hls.begin(), hls.end());
    t.rows.push_back({label, std::to_string(means.size()), std::to_string(unmatched_n),
                      fmtFixed(quantile(means, 50), 2), fmtFixed(quantile(means, 90), 2),
                      fmtFixed(quantile(p95s, 50), 2), fmtFixed(quantile(hls, 50), 2), fmtFixed(hl_max, 2),
                      std::to_string(hls.size())});
    return means.empty() ? -1.0 : quantile(means, 50);
  };
  const char* labels[] = {"(a) three.js: 3ds2gltf (fitted)", "(b) three.js: 3ds2gltf --pbr formulas",
                          "(c) three.js: assimp export -f gltf2"};
  std::map<std::string, double> medians;
  for (size_t vi = 0; vi < 3; ++vi) {
    const std::string v = kVariants[vi];
    if (std::find(variants.begin(), variants.end(), v) == variants.end()) continue;
    medians[v] = summarise(
        labels[vi],
        [&](const MaterialRow& r) -> const Side* {
          auto it = r.by.find(v);
          return it == r.by.end() ? nullptr : &it->second;
        },
        unmatched[v].size());
  }
  summarise(
      "tracer: glTF BRDF on the fitted factors (phong3ds compare)",
      [](const MaterialRow& r) -> const Side* { return &r.tracer; }, 0);
  t.notes.push_back(
      "Per material: mean and 95th percentile (nearest rank) of ΔE00 over the pixels wholly on "
      "the sphere; highlight: the mean over the pixels where the Phong specular term exceeds " +
      fmtFixed(figures::kHighlightAbove, 2) + ". Columns: the corpus median and 90th percentile of the " +
      "per-material means, the median of the p95s, the median and maximum of the highlight means " +
      "(over the materials that have a highlight region).");
  t.notes.push_back(
      "Both sides sampled at each pixel's centre (three.js without antialiasing, the tracer at 1 "
      "spp), at the renders' size (" +
      std::to_string(size_seen) + "²).");
  for (const auto& v : variants) {
    if (!unmatched[v].empty())
      t.notes.push_back(v + ": " + std::to_string(unmatched[v].size()) +
                        " .3ds material(s) have no glTF material of their name and are left out (first: " +
                        unmatched[v].front() + ")");
    if (!not_rendered[v].empty())
      t.notes.push_back(v + ": " + std::to_string(not_rendered[v].size()) +
                        " file(s) not rendered (first: " + not_rendered[v].front() + ")");
    if (extra[v])
      t.notes.push_back(v + ": " + std::to_string(extra[v]) + " glTF material(s) no .3ds material took");
  }
  po.tables.push_back(t);

  // Agreement: three.js (fitted) against the tracer's glTF BRDF of the same factors.
  {
    std::vector<double> means, p95s;
    for (const auto& r : rows)
      if (r.agreement.measured) means.push_back(r.agreement.mean), p95s.push_back(r.agreement.p95);
    Table a;
    a.title = "look: agreement, three.js (fitted) against the tracer's glTF BRDF";
    a.columns = {"materials", "median mean", "max mean", "median p95", "max p95"};
    if (!means.empty())
      a.rows.push_back({std::to_string(means.size()), fmtFixed(quantile(means, 50), 3),
                        fmtFixed(*std::max_element(means.begin(), means.end()), 3),
                        fmtFixed(quantile(p95s, 50), 3),
                        fmtFixed(*std::max_element(p95s.begin(), p95s.end()), 3)});
    po.tables.push_back(a);
  }

  // The five worst materials of each variant, with their parameters and the likely cause.
  for (size_t vi = 0; vi < 3; ++vi) {
    const std::string v = kVariants[vi];
    std::vector<const MaterialRow*> ranked;
    for (const auto& r : rows)
      if (r.by.count(v) && r.by.at(v).measured) ranked.push_back(&r);
    if (ranked.empty()) continue;
    std::sort(ranked.begin(), ranked.end(), [&](const MaterialRow* a, const MaterialRow* b) {
      return a->by.at(v).mean > b->by.at(v).mean;
    });
    Table w;
    w.title = std::string("look: the five worst materials, ") + labels[vi];
    w.columns = {"file",  "material", "mean",    "p95",      "highlight", "glossiness",
                 "level", "soften",   "diffuse", "specular", "why"};
    for (size_t k = 0; k < std::min<size_t>(5, ranked.size()); ++k) {
      const MaterialRow& r = *ranked[k];
      const Side& s = r.by.at(v);
      w.rows.push_back({r.file, jsonText(r.name), fmtFixed(s.mean, 2), fmtFixed(s.p95, 2),
                        r.hl_pixels ? fmtFixed(s.hl_mean, 2) : "-", fmtFixed(r.m.glossiness, 2),
                        fmtFixed(r.m.specular_level, 2), fmtFixed(r.m.soften, 2), rgb8(r.m.diffuse),
                        rgb8(r.m.specular), why(r, s)});
    }
    w.notes.push_back(
        "shader Phong for every .3ds material (MAT_SHADING 1-4 map to it, import/material.cpp); "
        "colours are the display values ×255.");
    if (v == "assimp")
      w.notes.push_back(
          "why is read from the Phong material; Assimp's own step adds to it: it writes the display value of "
          "the diffuse colour as baseColorFactor (no sRGB decoding), and three.js r187 does not read its "
          "KHR_materials_pbrSpecularGlossiness (docs/GLTF.md §10).");
    po.tables.push_back(w);
  }

  // Every material: the numbers the tables summarise, with the files they came from.
  std::string tsv =
      "file\tindex\tmaterial\trender\tmean\tp95\thighlight_mean\thighlight_pixels\tphong_png\trender_png\n";
  for (const auto& r : rows) {
    auto line = [&](const std::string& what, const Side& s) {
      tsv += r.file + "\t" + std::to_string(r.index) + "\t" + jsonText(r.name) + "\t" + what + "\t" +
             fmtFixed(s.mean, 4) + "\t" + fmtFixed(s.p95, 4) + "\t" + fmtFixed(s.hl_mean, 4) + "\t" +
             std::to_string(r.hl_pixels) + "\tlook_phong/" + r.file + "/" + std::to_string(r.index) +
             ".png\t" + (s.png.empty() ? "-" : s.png) + "\n";
    };
    line("tracer", r.tracer);
    for (const auto& [v, s] : r.by) line(v, s);
  }
  c.write(po, "look_materials.tsv", tsv);
  po.files.push_back("look_phong/");

  const double sec = secondsSince(t0);
  po.headlines.push_back(std::to_string(rows.size()) + " materials of " + std::to_string(files_used) +
                         " files; median of the per-material mean ΔE00: " +
                         [&] {
                           std::string s;
                           for (const auto& [v, m] : medians)
                             s += (s.empty() ? "" : ", ") + v + " " +
                                  (m < 0 ? std::string("-") : fmtFixed(m, 2));
                           return s;
                         }() +
                         " (" + fmtFixed(sec, 1) + " s, tracer " + fmtFixed(render_s, 1) + " s)");
  return ok && !rows.empty();
}

}  // namespace p3ds::bench
