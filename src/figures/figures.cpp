// The `figures` pipeline: scene files → panels (tracer) → strips, plot, tables → index.html.
// Every output goes through core/atomic_file.h (directly, or via image/'s writers which use it).
#include "figures/figures.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/atomic_file.h"
#include "core/file.h"
#include "core/html_text.h"
#include "core/progress.h"
#include "figures/checker.h"
#include "figures/gallery.h"
#include "figures/gltf_compare.h"
#include "figures/plot.h"
#include "figures/rasterize.h"
#include "figures/shading_error.h"
#include "figures/strip.h"
#include "figures/tables.h"
#include "gltf/gltf_writer.h"
#include "scene/scene_json.h"
#include "viewer/viewer.h"

namespace p3ds::figures {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

bool wanted(const FiguresOptions& opt, int number) {
  return opt.only.empty() || std::find(opt.only.begin(), opt.only.end(), number) != opt.only.end();
}

std::string sceneFolder(const PanelDef& p) {
  const auto slash = p.scene.find('/');
  return slash == std::string::npos ? std::string() : p.scene.substr(0, slash);
}

// Folders are created as needed; a failure is reported once by the caller's write.
void makeDirs(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
}

struct Writer {
  Diagnostics& diag;
  FiguresStats& stats;
  bool failed = false;
  void check(const std::string& err, const fs::path& what) {
    if (err.empty()) {
      ++stats.files_written;
    } else {
      diag.error(what.string(), err);
      failed = true;
    }
  }
};

// Figure 9's second row and table: each mesh panel against the analytic one (panel 0,
// figures/shading_error.h). Writes fig9/<stem>_error.png and fig9_error.png; "" or the reason
// the strip could not be drawn.
std::string writeShadingErrors(const FigureDef& fig, const std::vector<PanelImages>& panels, const Scene& ref,
                               const fs::path& out, Writer& w, GallerySection& sec) {
  if (panels.size() != fig.panels.size() || ref.objects.empty() ||
      ref.objects[0].type != ObjectDesc::Type::Sphere)
    return "figure 9 needs the analytic sphere as its first panel";
  const ObjectDesc& sphere = ref.objects[0];
  std::vector<ImageF> maps;
  std::vector<std::string> labels;
  std::ostringstream table;
  table << "<table class=\"p3ds-fig9\">\n<thead><tr><th>panel</th><th>pixels compared</th>"
           "<th>mean |&Delta;| (display)</th><th>max |&Delta;|</th><th>peak specular</th>"
           "<th>peak position error</th></tr></thead>\n<tbody>\n";
  for (size_t i = 0; i < panels.size(); ++i) {
    ImageF map;
    const ShadingError e =
        compareShading(panels[0], panels[i], ref.camera, sphere.center, sphere.radius, &map);
    char row[512];
    std::snprintf(
        row, sizeof row,
        "<tr><td>%s</td><td>%ld</td><td>%.4f</td><td>%.3f</td><td>%.3f</td><td>%.1f&deg;</td></tr>\n",
        htmlEscape(fig.panels[i].label).c_str(), e.pixels, e.mean_abs, e.max_abs, e.peak_value,
        e.peak_error_deg);
    table << row;
    // The reference against itself (all black) keeps the strip's columns under figure 9's.
    char label[64];
    std::snprintf(label, sizeof label, "%s %.4f", i == 0 ? "Analytic" : fig.panels[i].label.c_str(),
                  e.mean_abs);
    labels.emplace_back(label);
    if (i > 0) {
      const std::string stem = panelStem(fig.panels[i]) + "_error";
      const fs::path png = out / fig.id / (stem + ".png");
      w.check(writePng(png, map,
                       {{"phong3ds:figure", "9"},
                        {"phong3ds:error_map", "4 x max channel |panel - analytic| in display values"}}),
              png);
      sec.links.push_back({fig.id + "/" + stem + ".png", fig.panels[i].label + " error map (PNG)"});
    }
    maps.push_back(std::move(map));
  }
  table << "</tbody>\n</table>\n";
  ImageF strip;
  if (auto e = composeStrip(maps, labels, "Figure 9: difference from the analytic sphere, mean |d|", strip);
      !e.empty())
    return e;
  const fs::path strip_png = out / (fig.id + "_error.png");
  w.check(writePng(strip_png, strip, {{"phong3ds:figure", "9"}}), strip_png);
  sec.images.push_back(
      GalleryImage{fig.id + "_error.png", "Figure 9: error maps", strip.width, strip.height});
  sec.html += table.str();
  return {};
}

// Renders one panel's scene and counts it in `stats`; false (an error naming `where` in diag)
// when the tracer fails.
bool renderCounted(const Scene& scene, const std::string& where, int threads, FiguresStats& stats,
                   PanelImages& img, Diagnostics& diag) {
  const auto tr = Clock::now();
  if (auto e = renderPanel(scene, threads, img); !e.empty()) {
    diag.error(where, "render failed: " + e);
    return false;
  }
  stats.render_seconds += secondsSince(tr);
  stats.samples += static_cast<long long>(scene.image.width) * scene.image.height * scene.image.spp;
  ++stats.panels;
  return true;
}

// The largest red value of an image: a term image's peak (figure 8's materials have a grey
// specular colour and a green diffuse, so red is where the specular term shows most).
double maxRed(const ImageF& img) {
  double m = 0.0;
  for (size_t k = 0; k < img.rgb.size(); k += 3) m = std::max(m, double{img.rgb[k]});
  return m;
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// A GltfBeside figure (figure 8): per panel the Phong render (`rendered` holds its total,
// specular term and coverage when a strip of this run made it), the render of writtenGltfScene, and their
// ΔE00 map, written as <id>/<stem>_phong.png, _gltf.png, _delta.png; per folder of panels one strip
// <id>_<folder>.png whose columns stack the three; the table of factors and ΔE. Returns an
// ExitCode.
int writeGltfBeside(const FigureDef& fig, const FiguresOptions& opt, const fs::path& out,
                    const std::map<std::string, PanelImages>& rendered, Progress& progress,
                    FiguresStats& stats, Writer& w, GallerySection& sec) {
  struct Group {
    std::string folder;
    std::vector<ImageF> columns;
    std::vector<std::string> labels;
  };
  std::vector<Group> groups;
  std::ostringstream table;
  table << "<table class=\"params p3ds-fig8\">\n<thead><tr><th>panel</th><th>roughness</th>"
           "<th>specularFactor</th><th>specularColorFactor</th><th>pixels compared</th>"
           "<th>mean &Delta;E<sub>00</sub></th><th>p95 &Delta;E<sub>00</sub></th>"
           "<th>max &Delta;E<sub>00</sub></th><th>highlight pixels</th>"
           "<th>mean &Delta;E<sub>00</sub> in the highlight</th><th>peak specular, Phong</th>"
           "<th>peak specular, glTF</th></tr></thead>\n<tbody>\n";
  makeDirs(out / fig.id);
  for (const auto& p : fig.panels) {
    Scene scene;
    const fs::path scene_dir = out / "scenes" / sceneFolder(p);
    if (!loadPanelScene(p, out / "scenes", scene_dir, scene, w.diag)) return kExitBadInput;
    overrideImage(scene, opt.panel_size, opt.spp);
    PanelImages phong, gltf;
    if (auto it = rendered.find(p.scene); it != rendered.end()) {
      phong = it->second;
    } else if (!renderCounted(scene, p.scene, opt.threads, stats, phong, w.diag)) {
      return kExitUnsupported;
    }
    const Scene gltf_scene = writtenGltfScene(scene);
    if (!renderCounted(gltf_scene, p.scene + " (glTF BRDF)", opt.threads, stats, gltf, w.diag))
      return kExitUnsupported;
    progress.advance();
    const DeltaEImage d = panelDeltaE(phong, gltf), dh = highlightDeltaE(d, phong, gltf);
    const ImageF grey = deltaEGrey(d);
    const std::string stem = panelStem(p);
    const GltfPbr* pbr = gltf_scene.materials.empty() ? nullptr : &*gltf_scene.materials[0].gltf;
    std::string factors = "no material";
    if (pbr)
      factors = "roughness " + fixed(pbr->roughness, 4) + ", specularFactor " + fixed(pbr->specular, 4) +
                ", specularColorFactor (" + fixed(pbr->specular_color.x, 4) + ", " +
                fixed(pbr->specular_color.y, 4) + ", " + fixed(pbr->specular_color.z, 4) + ")";
    const struct {
      const char* kind;
      const char* what;
      const ImageF* image;
      std::string shading;
    } files[3] = {{"phong", "Phong law", &phong.total, "3ds Max Phong law, display space"},
                  {"gltf", "glTF BRDF", &gltf.total,
                   "glTF 2.0 BRDF on the written factors (" + factors + "), sRGB-encoded"},
                  {"delta", "CIEDE2000 map", &grey, "CIEDE2000 per pixel, grey min(dE, 20)/20"}};
    for (const auto& f : files) {
      const std::string name = stem + "_" + f.kind + ".png";
      const fs::path png = out / fig.id / name;
      w.check(writePng(png, *f.image,
                       {{"phong3ds:scene", "scenes/" + p.scene},
                        {"phong3ds:panel", p.label},
                        {"phong3ds:shading", f.shading},
                        {"phong3ds:spp", std::to_string(scene.image.spp)}}),
              png);
      sec.links.push_back({fig.id + "/" + name, p.label + ", " + f.what + " (PNG)"});
    }
    sec.links.push_back({"scenes/" + p.scene, p.label + " (scene file)"});
    const std::string folder = sceneFolder(p);
    if (groups.empty() || groups.back().folder != folder) groups.push_back({folder, {}, {}});
    groups.back().columns.push_back(stackPanels({phong.total, gltf.total, grey}, 4));
    groups.back().labels.push_back(p.label + ": dE " + fixed(d.mean, 1));
    table << "<tr><td>" << htmlEscape(p.label) << "</td>";
    if (pbr)
      table << "<td>" << fixed(pbr->roughness, 4) << "</td><td>" << fixed(pbr->specular, 4) << "</td><td>("
            << fixed(pbr->specular_color.x, 3) << ", " << fixed(pbr->specular_color.y, 3) << ", "
            << fixed(pbr->specular_color.z, 3) << ")</td>";
    else
      table << "<td></td><td></td><td></td>";
    table << "<td>" << d.counted << "</td><td>" << fixed(d.mean, 2) << "</td><td>" << fixed(d.p95, 2)
          << "</td><td>" << fixed(d.max, 2) << "</td><td>" << dh.counted << "</td><td>"
          << (dh.counted ? fixed(dh.mean, 2) : std::string("&ndash;")) << "</td><td>"
          << fixed(maxRed(phong.specular), 3) << "</td><td>" << fixed(maxRed(gltf.specular), 3)
          << "</td></tr>\n";
  }
  table << "</tbody>\n</table>\n";
  for (const Group& g : groups) {
    // "Figure 8, figure 5's materials (Specular Level): ..." (the source figure's title after its
    // number).
    std::string title = "Figure " + std::to_string(fig.number) + ", " + g.folder;
    for (const auto& src : figureCatalog())
      if (src.id == g.folder) {
        const size_t colon = src.title.find(": ");
        title = "Figure " + std::to_string(fig.number) + ", figure " + std::to_string(src.number) +
                "'s materials" + (colon == std::string::npos ? "" : " (" + src.title.substr(colon + 2) + ")");
      }
    title += ": Phong law (top), glTF BRDF (middle), dE00 0-20 (bottom)";
    const std::string name = fig.id + "_" + g.folder + ".png";
    ImageF strip;
    if (auto e = composeStrip(g.columns, g.labels, title, strip); !e.empty()) {
      w.diag.error(name, e);
      return kExitUnsupported;
    }
    w.check(writePng(out / name, strip, {{"phong3ds:figure", std::to_string(fig.number)}}), out / name);
    sec.images.push_back(GalleryImage{name, title, strip.width, strip.height});
  }
  sec.html += table.str();
  return kExitOk;
}

}  // namespace

std::string panelStem(const PanelDef& panel) { return fs::path(panel.scene).stem().string(); }

bool panelSceneText(const PanelDef& panel, const fs::path& scenes_dir, std::string& text, Diagnostics& diag) {
  if (scenes_dir.empty()) {
    auto t = embeddedScene(panel.scene);
    if (!t) {
      diag.error(panel.scene, "scene file is not compiled into this program");
      return false;
    }
    text.assign(t->begin(), t->end());
    return true;
  }
  std::vector<uint8_t> bytes;
  std::string err;
  const fs::path path = scenes_dir / panel.scene;
  if (!readFile(path, bytes, err, uint64_t{64} << 20)) {
    diag.error(path.string(), err);
    return false;
  }
  text.assign(bytes.begin(), bytes.end());
  return true;
}

bool loadPanelScene(const PanelDef& panel, const fs::path& scenes_dir, const fs::path& base_dir, Scene& scene,
                    Diagnostics& diag) {
  std::string text;
  if (!panelSceneText(panel, scenes_dir, text, diag)) return false;
  Diagnostics d(scenes_dir.empty() ? panel.scene : (scenes_dir / panel.scene).string());
  const bool ok = sceneFromJsonText(text, base_dir, scene, d);
  diag.append(d);
  return ok;
}

void overrideImage(Scene& scene, int size, int spp) {
  if (size > 0) {
    const int w = scene.image.width, h = scene.image.height;
    if (w >= h) {
      scene.image.width = size;
      scene.image.height = std::max(1, static_cast<int>(std::lround(static_cast<double>(size) * h / w)));
    } else {
      scene.image.height = size;
      scene.image.width = std::max(1, static_cast<int>(std::lround(static_cast<double>(size) * w / h)));
    }
  }
  if (spp > 0) scene.image.spp = spp;
}

std::string writeChecker(const fs::path& dir) {
  makeDirs(dir);
  return writePng(dir / "checker.png", makeChecker(),
                  {{"phong3ds:generator", "figures/checker.h makeChecker()"}});
}

bool collectMaterialRows(const fs::path& scenes_dir, const fs::path& base_dir, std::vector<MaterialRow>& rows,
                         Diagnostics& diag) {
  std::vector<MaterialRow> all;
  for (const auto& fig : figureCatalog()) {
    for (const auto& p : fig.panels) {
      Scene scene;
      if (!loadPanelScene(p, scenes_dir, base_dir, scene, diag)) return false;
      for (const auto& m : scene.materials) all.push_back({m, {fig.id + ": " + p.label}});
    }
  }
  rows = mergeRows(all);
  return true;
}

int runFigures(const FiguresOptions& opt, FiguresStats& stats, Diagnostics& diag) {
  const auto t0 = Clock::now();
  const fs::path& out = opt.out_dir;
  {
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec || !fs::is_directory(out)) {
      diag.error(out.string(), "cannot create the output folder: " + (ec ? ec.message() : "not a folder"));
      return kExitWriteFailed;
    }
  }
  Writer w{diag, stats};
  const auto& catalog = figureCatalog();

  // 1. Scene files (copied verbatim; all of them, since figure 3 tabulates every material) and
  // the checker texture.
  bool bad_input = false;
  std::set<std::string> copied;  // figure 8 renders figure 5's and 6's files again
  for (const auto& fig : catalog) {
    for (const auto& p : fig.panels) {
      if (!copied.insert(p.scene).second) continue;
      std::string text;
      if (!panelSceneText(p, opt.scenes_dir, text, diag)) {
        bad_input = true;
        continue;
      }
      makeDirs(out / "scenes" / sceneFolder(p));
      w.check(writeFileAtomic(out / "scenes" / p.scene, text), out / "scenes" / p.scene);
    }
  }
  if (bad_input) return kExitBadInput;
  w.check(writeChecker(out / "scenes" / "fig4"), out / "scenes/fig4/checker.png");
  if (w.failed) return kExitWriteFailed;

  // 2. Panels: load, render, write. Materials are gathered for figure 3.
  // A panel a GltfBeside figure shows again is kept from its strip's render (figures run in
  // catalogue order: 5 and 6 before 8).
  size_t total_panels = 0;
  std::set<std::string> shown_again;
  for (const auto& fig : catalog)
    if (wanted(opt, fig.number)) {
      total_panels += fig.panels.size();
      if (fig.kind == FigureKind::GltfBeside)
        for (const auto& p : fig.panels) shown_again.insert(p.scene);
    }
  std::map<std::string, PanelImages> rendered;
  Progress progress("figures", total_panels, opt.quiet);
  std::vector<GallerySection> sections;
  for (const auto& fig : catalog) {
    if (!wanted(opt, fig.number)) continue;
    if (fig.kind == FigureKind::GltfBeside) {
      GallerySection sec{fig.id, fig.title, fig.caption, {}, {}, {}};
      if (const int rc = writeGltfBeside(fig, opt, out, rendered, progress, stats, w, sec); rc != kExitOk)
        return rc;
      sections.push_back(std::move(sec));
      continue;
    }
    if (fig.kind != FigureKind::Strip) continue;
    std::vector<ImageF> finals;
    std::vector<std::string> labels;
    GallerySection sec{fig.id, fig.title, fig.caption, {}, {}, {}};
    Scene live_scene;  // the middle panel's scene, for the live panel (figures 5–7)
    Scene ref_scene;   // figure 9: the analytic sphere's scene, the reference of the error maps
    std::vector<PanelImages> fig9_panels;
    for (const auto& p : fig.panels) {
      Scene scene;
      const fs::path scene_dir = out / "scenes" / sceneFolder(p);
      if (!loadPanelScene(p, out / "scenes", scene_dir, scene, diag)) return kExitBadInput;
      overrideImage(scene, opt.panel_size, opt.spp);
      PanelImages img;
      if (!renderCounted(scene, p.scene, opt.threads, stats, img, diag)) return kExitUnsupported;
      progress.advance();
      if (shown_again.count(p.scene)) rendered[p.scene] = {img.total, {}, {}, img.specular, img.coverage};
      const std::string stem = panelStem(p);
      makeDirs(out / fig.id);
      const fs::path png = out / fig.id / (stem + ".png");
      const ImageMetadata meta = {{"phong3ds:scene", "scenes/" + p.scene},
                                  {"phong3ds:panel", p.label},
                                  {"phong3ds:spp", std::to_string(scene.image.spp)}};
      w.check(writePng(png, img.total, meta), png);
      sec.links.push_back({fig.id + "/" + stem + ".png", p.label + " (PNG)"});
      if (fig.number == 1) {
        const fs::path exr = out / fig.id / (stem + ".exr");
        w.check(writeExr(exr, img.total, meta), exr);
        sec.links.push_back({fig.id + "/" + stem + ".exr", p.label + " (EXR, before the clamp)"});
      }
      sec.links.push_back({"scenes/" + p.scene, p.label + " (scene file)"});
      if (&p == &fig.panels[fig.panels.size() / 2]) live_scene = scene;
      if (fig.number == 9) {
        if (&p == &fig.panels.front()) ref_scene = scene;
        fig9_panels.push_back(img);
      }
      finals.push_back(std::move(img.total));
      labels.push_back(p.label);
    }
    ImageF strip;
    if (auto e = composeStrip(finals, labels, fig.title, strip); !e.empty()) {
      diag.error(fig.id + ".png", e);
      return kExitUnsupported;
    }
    const fs::path strip_png = out / (fig.id + ".png");
    w.check(writePng(strip_png, strip, {{"phong3ds:figure", std::to_string(fig.number)}}), strip_png);
    sec.images.insert(sec.images.begin(),
                      GalleryImage{fig.id + ".png", fig.title, strip.width, strip.height});
    if (fig.number == 4) {
      const ImageF checker = makeChecker();
      sec.images.push_back({"scenes/fig4/checker.png", "The generated checker texture", checker.width,
                            checker.height, checker.width / 2});
      sec.links.push_back({"scenes/fig4/checker.png", "checker texture (generated)"});
    }
    if (fig.number == 9) {
      std::string err = writeShadingErrors(fig, fig9_panels, ref_scene, out, w, sec);
      if (!err.empty()) {
        diag.error(fig.id + "_error.png", err);
        return kExitUnsupported;
      }
    }
    // Figures 5–7 sweep one parameter: a live panel (viewer/) lets the reader drag it.
    static const char* const kSwept[] = {"specular_level", "glossiness", "soften"};
    if (fig.number >= 5 && fig.number <= 7)
      sec.html += viewer::livePanelHtml(live_scene, fig.title + " — live", kSwept[fig.number - 5]);
    sections.push_back(std::move(sec));
  }
  progress.finish();

  // 3. Figure 2: the plot.
  if (wanted(opt, 2)) {
    const FigureDef& fig = *findFigure(2);
    const CosPowerPlot plot = makeCosPowerPlot();
    const fs::path svg = out / "fig2.svg";
    w.check(writeFileAtomic(svg, plot.svg), svg);
    GallerySection sec{fig.id, fig.title, fig.caption, {}, {}, {}};
    sec.images.push_back({"fig2.svg", "Plot of cos^n theta (SVG)", plot.width, plot.height});
    sec.links.push_back({"fig2.svg", "plot (SVG)"});
    if (!w.failed) {
      const RasterizeResult r = rasterizeSvg(svg, out / "fig2.png", plot.width, plot.height);
      if (r.error.empty()) {
        ++stats.files_written;
        stats.rasterizer = r.tool;
        sec.images.push_back(
            {"fig2.png", "The same plot as PNG (thumbnail)", plot.width, plot.height, plot.width / 4});
        sec.links.push_back({"fig2.png", "plot (PNG, rendered by " + r.tool + ")"});
      } else {
        diag.warn("fig2.png", "not written: " + r.error);
      }
    }
    sections.insert(sections.begin() + std::min<ptrdiff_t>(1, static_cast<ptrdiff_t>(sections.size())),
                    std::move(sec));
  }

  // 4. Figure 3: the parameter table.
  if (wanted(opt, 3)) {
    const FigureDef& fig = *findFigure(3);
    std::vector<MaterialRow> merged;
    if (!collectMaterialRows(out / "scenes", out / "scenes" / "fig4", merged, diag)) return kExitBadInput;
    w.check(writeFileAtomic(out / "fig3.md", materialTableMarkdown(merged, fig.caption)), out / "fig3.md");
    w.check(writeFileAtomic(out / "fig3.html", materialTableHtml(merged, fig.caption)), out / "fig3.html");
    GallerySection sec{fig.id,
                       fig.title,
                       fig.caption,
                       {},
                       materialTableHtmlFragment(merged),
                       {{"fig3.html", "table (HTML)"}, {"fig3.md", "table (Markdown)"}}};
    // Keep the paper's order: 1, 2, 3, 4, …
    auto pos = std::find_if(sections.begin(), sections.end(),
                            [](const GallerySection& s) { return s.id != "fig1" && s.id != "fig2"; });
    sections.insert(pos, std::move(sec));
  }

  // 5. index.html.
  const std::string intro =
      "The figures of \"Illumination models: Phong analysis\" (E. Gonz\u00E1lez Monta\u00F1a, 2007), "
      "rendered by "
      "phong3ds with the 3ds Max Phong law (n = 2^(10\u00B7glossiness), Specular Level a linear factor, "
      "Soften "
      "inside the power). Every panel links to the scene file that produced it.";
  w.check(writeFileAtomic(out / "index.html", galleryHtml(sections, intro)), out / "index.html");
  stats.total_seconds = secondsSince(t0);
  return w.failed ? kExitWriteFailed : kExitOk;
}

}  // namespace p3ds::figures
