// phong3ds compare IN.3ds -o DIR (docs/CLI.md): each material's sample-slot swatch shaded with
// 3ds Max's Phong law and with the glTF BRDF on the factors our glTF writer gives it
// (gltf/gltf_writer.h writtenGltfPbr), the CIEDE2000 difference per pixel (image/
// color_difference.h, docs/MODEL.md §16), and index.html with the table.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "cli/command.h"
#include "cli/file_names.h"
#include "cli/render_output.h"
#include "core/atomic_file.h"
#include "core/diag.h"
#include "core/html_text.h"
#include "gltf/gltf_writer.h"
#include "image/color_difference.h"
#include "import/material.h"
#include "reader/reader.h"
#include "scene/default_view.h"
#include "schema/json_text.h"
#include "tracer/render.h"

namespace p3ds::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kHelp =
    "usage: phong3ds compare IN.3ds -o DIR [options]\n"
    "\n"
    "For each material of IN.3ds (or .mli), renders the Material Editor sample slot (the scene of\n"
    "'phong3ds swatch') twice: with 3ds Max's Phong law, and with the glTF 2.0 BRDF on the PBR\n"
    "factors 3ds2gltf writes for the material, as a glTF viewer shades them (linear, sRGB output).\n"
    "Writes DIR/<material>.phong.png, .gltf.png, .delta.png (the CIEDE2000 difference per pixel:\n"
    "0 black, 20 or more white, linear between) and DIR/index.html with mean, 95th percentile and\n"
    "maximum over the pixels wholly on the sphere; prints the same table on stdout. Materials\n"
    "with maps are compared colour-only (maps off). DIR is created if missing; a DIR that holds\n"
    "anything is kept unless --force (which replaces the files of the same names).\n"
    "\n"
    "  -o DIR          output folder\n"
    "  --force         write into a DIR that is not empty\n"
    "  --size N        swatch side in pixels, 8-4096 (default 256)\n"
    "  --spp N         samples per pixel, 1-4096 (default 16)\n"
    "  --no-backlight  no back light (the slot's Backlight button off)\n"
    "  --pbr fitted|formulas\n"
    "                  the glTF factors: fitted (default, as 3ds2gltf writes them) or the\n"
    "                  closed-form formulas (3ds2gltf --pbr formulas)\n"
    "  --threads N     worker threads (default: every core)\n"
    "  -v              one line of statistics on stderr\n"
    "  -q              nothing on stderr but a fatal error\n"
    "  --help          this text\n"
    "\n"
    "exit codes: 0 ok, 1 usage error, 2 unreadable or invalid input (or no materials),\n"
    "            4 output not written (or DIR not empty without --force)\n";

// The heat map's scale: ΔE00 0 → black, ≥ kDeltaWhite → white (image/color_difference.h).
constexpr double kDeltaWhite = kDeltaEWhite;

struct Row {
  std::string name, file;
  bool had_maps = false;
  GltfPbr pbr;
  RenderResult phong, gltf;
  DeltaEImage delta;
  ImageF heat;
};

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string rgbText(glm::vec3 c) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f, %.3f)", static_cast<double>(c.x), static_cast<double>(c.y),
                static_cast<double>(c.z));
  return buf;
}

// The page is UTF-8: names that are not are read as Latin-1 (schema/json_text.h), as in JSON.
std::string page(const std::string& input, const SwatchOptions& so, PbrMode pbr,
                 const std::vector<Row>& rows) {
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  h += "<title>phong3ds compare: " + htmlEscape(jsonText(input)) + "</title>\n";
  h += "<style>body{font-family:sans-serif;background:#222;color:#ddd;margin:1.5em}"
       "table{border-collapse:collapse}td,th{border:1px solid #555;padding:4px 8px;vertical-align:middle}"
       "td.num{text-align:right;font-variant-numeric:tabular-nums}img{display:block}"
       "p{max-width:60em}small{color:#aaa}</style>\n</head>\n<body>\n";
  h += "<h1>Phong law against the glTF BRDF: " + htmlEscape(jsonText(input)) + "</h1>\n";
  h += "<p>Each material's sample slot (a unit sphere filling 90 % of a " + std::to_string(so.size) +
       "² image, " + std::to_string(so.spp) + " samples per pixel, key light from the upper left front" +
       std::string(so.backlight ? ", back light from the lower right behind" : "") +
       ", ambient 0.1, background grey 0.2) rendered with 3ds Max's Phong law in display space, and with the "
       "glTF 2.0 BRDF (GGX, height-correlated Smith, Schlick Fresnel; KHR_materials_specular) on the PBR "
       "factors 3ds2gltf writes for the material (" +
       std::string(pbr == PbrMode::Fitted ? "fitted to the Phong swatch, --pbr fitted"
                                          : "the closed-form formulas, --pbr formulas") +
       "), shaded linearly and encoded to sRGB as a glTF viewer shows it without tone mapping.</p>\n";
  h += "<p>ΔE is CIEDE2000 (k<sub>L</sub> = k<sub>C</sub> = k<sub>H</sub> = 1) between the two 8-bit "
       "PNGs, pixel by pixel, each taken as sRGB (D65) → CIELAB. Mean, 95th percentile (nearest rank) "
       "and maximum are over the pixels wholly inside the sphere's silhouette. The ΔE image is grey: "
       "ΔE 0 is black, " +
       fixed(kDeltaWhite, 0) + " or more is white, linear between (byte = round(255 · min(ΔE, " +
       fixed(kDeltaWhite, 0) + ") / " + fixed(kDeltaWhite, 0) +
       ")). Materials with texture maps are compared colour-only: both renders leave every map out "
       "(marked “maps off”).</p>\n";
  h += "<table>\n<tr><th>material</th><th>mean ΔE</th><th>95th pct. ΔE</th><th>max ΔE</th>"
       "<th>Phong law</th><th>glTF BRDF</th><th>ΔE (0–" +
       fixed(kDeltaWhite, 0) + ")</th></tr>\n";
  for (const Row& r : rows) {
    h += "<tr data-file=\"" + htmlEscape(r.file) + "\"><td class=\"name\">" + htmlEscape(jsonText(r.name));
    if (r.had_maps) h += "<br><small>maps off</small>";
    h += "<br><small>base " + rgbText(r.pbr.base_color) + ", roughness " + fixed(r.pbr.roughness, 3) +
         ", specular " + fixed(r.pbr.specular, 3) + "</small></td>";
    h += "<td class=\"num mean\">" + fixed(r.delta.mean, 3) + "</td>";
    h += "<td class=\"num p95\">" + fixed(r.delta.p95, 3) + "</td>";
    h += "<td class=\"num max\">" + fixed(r.delta.max, 3) + "</td>";
    for (const char* kind : {"phong", "gltf", "delta"}) {
      const std::string src = htmlEscape(r.file + "." + kind + ".png");
      h += "<td><img src=\"" + src + "\" width=\"" + std::to_string(so.size) + "\" height=\"" +
           std::to_string(so.size) + "\" alt=\"" + kind + "\"></td>";
    }
    h += "</tr>\n";
  }
  h += "</table>\n</body>\n</html>\n";
  return h;
}

// The files one run writes: removed again if a later one fails, with DIR when the run made it,
// so a failed run leaves no partial set behind.
struct Output {
  fs::path dir;
  bool made_dir = false;
  std::vector<fs::path> written;
  void undo() {
    std::error_code ec;
    for (const auto& p : written) fs::remove(p, ec);
    if (made_dir) fs::remove(dir, ec);  // only when empty
  }
};

int run(const std::vector<std::string>& args) {
  std::string input, out_dir;
  bool verbose = false, quiet = false, force = false;
  SwatchOptions so;
  PbrMode pbr = PbrMode::Fitted;
  int threads = 0;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    std::string v;
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return kExitOk;
    } else if (a == "-o" || a == "--output") {
      if (!nextArg(args, i, out_dir) || out_dir.empty())
        return usageError("phong3ds compare", "-o needs a folder");
    } else if (a == "--size") {
      if (!nextArg(args, i, v) || !parseInt(v, 8, 4096, so.size))
        return usageError("phong3ds compare", "--size needs an integer 8-4096");
    } else if (a == "--spp") {
      if (!nextArg(args, i, v) || !parseInt(v, 1, 4096, so.spp))
        return usageError("phong3ds compare", "--spp needs an integer 1-4096");
    } else if (a == "--threads") {
      if (!nextArg(args, i, v) || !parseInt(v, 1, 256, threads))
        return usageError("phong3ds compare", "--threads needs an integer 1-256");
    } else if (a == "--force") {
      force = true;
    } else if (a == "--pbr") {
      if (!nextArg(args, i, v) || (v != "fitted" && v != "formulas"))
        return usageError("phong3ds compare", "--pbr needs 'fitted' or 'formulas'");
      pbr = v == "fitted" ? PbrMode::Fitted : PbrMode::Formulas;
    } else if (a == "--no-backlight") {
      so.backlight = false;
    } else if (a == "-v" || a == "--verbose") {
      verbose = true;
    } else if (a == "-q" || a == "--quiet") {
      quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      return usageError("phong3ds compare", "unknown option '" + a + "'");
    } else if (input.empty()) {
      input = a;
    } else {
      return usageError("phong3ds compare", "more than one input ('" + input + "', '" + a + "')");
    }
  }
  if (input.empty()) return usageError("phong3ds compare", "no input file (IN.3ds)");
  if (out_dir.empty()) return usageError("phong3ds compare", "no output folder (-o DIR)");
  const auto t0 = std::chrono::steady_clock::now();

  // Everything is read and rendered before DIR is touched: bad input leaves no folder behind.
  Diagnostics diag(input);
  ReadResult rr = read3dsFile(input, ReadOptions::materialsOnly());
  diag.append(rr.diagnostics);
  if (!rr.ok) {
    printDiagnostics("compare", diag, false);
    if (!diag.hasErrors())
      std::fprintf(stderr, "phong3ds compare: %s: not a .3ds/.mli file\n", input.c_str());
    return kExitBadInput;
  }
  if (rr.file.materials.empty()) {
    printDiagnostics("compare", diag, quiet);
    std::fprintf(stderr, "phong3ds compare: %s: the file has no materials\n", input.c_str());
    return kExitBadInput;
  }
  // A folder that holds anything is another run's or the user's: kept unless --force (as
  // `phong3ds view` keeps an existing page), checked before the renders.
  {
    std::error_code ec;
    if (!force && fs::is_directory(out_dir, ec) && !fs::is_empty(out_dir, ec)) {
      std::fprintf(stderr, "phong3ds compare: %s: not empty (use --force to replace its files)\n",
                   out_dir.c_str());
      return kExitWriteFailed;
    }
  }
  std::vector<Row> rows(rr.file.materials.size());
  std::vector<std::string> names;
  RenderOptions opt;
  opt.threads = threads;
  double render_s = 0.0;
  int used_threads = 0;
  std::vector<uint8_t> mask(static_cast<size_t>(so.size) * static_cast<size_t>(so.size));
  for (int y = 0; y < so.size; ++y)
    for (int x = 0; x < so.size; ++x)
      mask[static_cast<size_t>(y) * static_cast<size_t>(so.size) + static_cast<size_t>(x)] =
          swatchPixelOnSphere(so.size, x, y) ? 1 : 0;
  for (size_t i = 0; i < rows.size(); ++i) {
    Row& row = rows[i];
    Material m = mapMaterial(rr.file.materials[i], diag);
    row.name = m.name;
    names.push_back(m.name);
    for (auto& map : m.maps)
      if (map) {
        row.had_maps = true;
        map.reset();
      }
    // The glTF side: the material a reader of our file gets and the slot's lights as the
    // converter writes lights (gltf/gltf_writer.h writtenGltfScene).
    const Scene phong_scene = swatchScene(m, so), gltf_scene = writtenGltfScene(phong_scene, pbr);
    row.pbr = *gltf_scene.materials[0].gltf;
    if (!render(phong_scene, opt, row.phong, diag) || !render(gltf_scene, opt, row.gltf, diag)) {
      printDiagnostics("compare", diag, quiet);
      return kExitBadInput;
    }
    render_s += row.phong.stats.seconds + row.gltf.stats.seconds;
    used_threads = row.phong.stats.threads;
    deltaEImages(row.phong.image, row.gltf.image, &mask, row.delta);  // same size: cannot fail
    row.heat = deltaEGrey(row.delta);
  }
  printDiagnostics("compare", diag, quiet);
  const std::vector<std::string> files = distinctFileNames(names);
  for (size_t i = 0; i < rows.size(); ++i) rows[i].file = files[i];

  Output out;
  out.dir = out_dir;
  {
    std::error_code ec;
    if (fs::exists(out.dir, ec) && !fs::is_directory(out.dir, ec)) {
      std::fprintf(stderr, "phong3ds compare: cannot write %s: not a folder\n", out_dir.c_str());
      return kExitWriteFailed;
    }
    out.made_dir = !fs::exists(out.dir, ec);
    fs::create_directories(out.dir, ec);
    if (ec) {
      std::fprintf(stderr, "phong3ds compare: cannot create %s: %s\n", out_dir.c_str(), ec.message().c_str());
      return kExitWriteFailed;
    }
  }
  const std::vector<fs::path> inputs = {input};
  auto fail = [&](const std::string& why) {
    out.undo();
    std::fprintf(stderr, "phong3ds compare: cannot write %s\n", why.c_str());
    return kExitWriteFailed;
  };
  const Scene meta_scene = swatchScene(Material{}, so);  // the metadata's spp
  for (size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    const struct {
      const char* kind;
      const ImageF* image;
      ImageMetadata meta;
    } images[3] = {{"phong", &r.phong.image, renderMetadata(meta_scene, opt, r.phong.stats)},
                   {"gltf", &r.gltf.image, renderMetadata(meta_scene, opt, r.gltf.stats)},
                   {"delta", &r.heat, {{"phong3ds:delta_e_white", fixed(kDeltaWhite, 0)}}}};
    for (const auto& im : images) {
      const fs::path path = out.dir / (r.file + "." + im.kind + ".png");
      const std::string e = writePng(path, *im.image, im.meta, inputs);
      if (!e.empty()) return fail(path.string() + ": " + e);
      out.written.push_back(path);
    }
  }
  const fs::path index = out.dir / "index.html";
  if (const std::string e = writeFileAtomic(index, page(input, so, pbr, rows), inputs); !e.empty())
    return fail(index.string() + ": " + e);

  std::printf("%8s %8s %8s  %s\n", "mean", "p95", "max", "material (CIEDE2000, Phong law vs glTF BRDF)");
  for (const Row& r : rows)
    std::printf("%8.3f %8.3f %8.3f  %s%s\n", r.delta.mean, r.delta.p95, r.delta.max,
                escapeControl(r.name).c_str(), r.had_maps ? " (maps off)" : "");
  if (verbose && !quiet) {
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(
        stderr,
        "phong3ds compare: %zu material(s), 2 renders each at %d² %d spp, render %.2f s on %d threads, "
        "total %.2f s, %zu files in %s\n",
        rows.size(), so.size, so.spp, render_s, used_threads, total, out.written.size() + 1, out_dir.c_str());
  }
  return kExitOk;
}

const Registrar kCompare{
    Command{"compare",
            "each material's swatch with the Phong law and the glTF BRDF, CIEDE2000 maps and a table", run}};

}  // namespace
}  // namespace p3ds::cli
