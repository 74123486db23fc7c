// phong3ds swatch IN.3ds [--material NAME] -o OUT.png|OUT.exr, or --params for an inline
// material (docs/CLI.md): the 3ds Max Material Editor sample slot (scene/default_view.h).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/command.h"
#include "cli/file_names.h"
#include "cli/render_output.h"
#include "core/diag.h"
#include "core/heap.h"
#include "import/material.h"
#include "reader/reader.h"
#include "scene/default_view.h"
#include "schema/phong_json.h"
#include "tracer/adaptive.h"
#include "tracer/render.h"

namespace p3ds::cli {
namespace {

using nlohmann::json;

constexpr const char* kHelp =
    "usage: phong3ds swatch IN.3ds [--material NAME] -o OUT.png|OUT.exr [options]\n"
    "       phong3ds swatch --params 'specular_level=2,glossiness=0.1' -o OUT.png [options]\n"
    "\n"
    "Renders the 3ds Max Material Editor sample slot: a sphere filling 90 % of a square image,\n"
    "key light from the upper left front, back light from the lower right behind, grey 0.2 or\n"
    "checkered background. A .3ds/.mli with several materials and no --material gives one\n"
    "image per material, OUT_<material>.png, or with --sheet one contact sheet with names.\n"
    "\n"
    "  -o FILE          output image, .png or .exr\n"
    "  --material NAME  only this material of IN.3ds\n"
    "  --params LIST    material keys of extras.phong, 'key=value,...' (values as JSON:\n"
    "                   diffuse=[0.1,0.55,0.1], shader=blinn); over the material of IN.3ds, or\n"
    "                   over a new 3ds Max Standard material without IN.3ds\n"
    "  --size N         image side in pixels, 8-4096 (default 256)\n"
    "  --spp N          samples per pixel, 1-4096 (default 16; with --adaptive the cap, default 256)\n"
    "  --adaptive       adaptive sampling: more samples only where the image varies, until each\n"
    "                   pixel's standard error is below 1/1024 or it has the cap (docs/PERFORMANCE.md)\n"
    "  --checker        checkered background (the slot's Background button)\n"
    "  --no-backlight   no back light (the slot's Backlight button off)\n"
    "  --sheet          one contact sheet of every material, names under each swatch\n"
    "  --threads N      worker threads (default: every core)\n"
    "  --texture-path DIR  another folder for texture maps (repeatable)\n"
    "  -v               one line of statistics on stderr\n"
    "  -q               nothing on stderr but a fatal error\n"
    "  --help           this text\n"
    "\n"
    "exit codes: 0 ok, 1 usage error, 2 unreadable or invalid input (or no such material),\n"
    "            4 output not written\n";

// 'a=1,b=[1,2,3],shader=blinn' → {"a": 1, "b": [1,2,3], "shader": "blinn"}; commas inside
// brackets do not split. Returns false with a reason on a malformed item.
bool parseParams(const std::string& text, json& out, std::string& err) {
  out = json::object();
  std::vector<std::string> items;
  std::string cur;
  int depth = 0;
  for (char c : text) {
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') --depth;
    if (c == ',' && depth == 0) {
      items.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  items.push_back(cur);
  for (const auto& item : items) {
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) {
      err = "'" + item + "' is not key=value";
      return false;
    }
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    json v = json::parse(value, nullptr, false);
    out[key] = v.is_discarded() ? json(value) : v;
  }
  return true;
}

int run(const std::vector<std::string>& args) {
  std::string input, output, only, params;
  bool have_material = false, have_params = false, sheet = false, verbose = false, quiet = false;
  bool adaptive = false, spp_given = false;
  SwatchOptions so;
  int threads = 0;
  std::vector<std::filesystem::path> texture_dirs;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string& out) { return nextArg(args, i, out); };
    std::string v;
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return kExitOk;
    } else if (a == "-o" || a == "--output") {
      if (!value(output)) return usageError("phong3ds swatch", "-o needs a file name");
    } else if (a == "--material") {
      if (!value(only)) return usageError("phong3ds swatch", "--material needs a name");
      have_material = true;
    } else if (a == "--params") {
      if (!value(params)) return usageError("phong3ds swatch", "--params needs 'key=value,...'");
      have_params = true;
    } else if (a == "--size") {
      if (!value(v) || !parseInt(v, 8, 4096, so.size))
        return usageError("phong3ds swatch", "--size needs an integer 8-4096");
    } else if (a == "--spp") {
      if (!value(v) || !parseInt(v, 1, 4096, so.spp))
        return usageError("phong3ds swatch", "--spp needs an integer 1-4096");
      spp_given = true;
    } else if (a == "--adaptive") {
      adaptive = true;
    } else if (a == "--threads") {
      if (!value(v) || !parseInt(v, 1, 256, threads))
        return usageError("phong3ds swatch", "--threads needs an integer 1-256");
    } else if (a == "--texture-path") {
      if (!value(v)) return usageError("phong3ds swatch", "--texture-path needs a folder");
      texture_dirs.emplace_back(v);
    } else if (a == "--checker") {
      so.checker = true;
    } else if (a == "--no-backlight") {
      so.backlight = false;
    } else if (a == "--sheet") {
      sheet = true;
    } else if (a == "-v" || a == "--verbose") {
      verbose = true;
    } else if (a == "-q" || a == "--quiet") {
      quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      return usageError("phong3ds swatch", "unknown option '" + a + "'");
    } else if (input.empty()) {
      input = a;
    } else {
      return usageError("phong3ds swatch", "more than one input ('" + input + "', '" + a + "')");
    }
  }
  if (input.empty() && !have_params) return usageError("phong3ds swatch", "give IN.3ds or --params");
  if (output.empty()) return usageError("phong3ds swatch", "no output file (-o OUT.png|OUT.exr)");
  if (imageFormatFor(output) == ImageFormat::Unknown)
    return usageError("phong3ds swatch", "output '" + output + "' must end in .png or .exr");
  if (have_material && input.empty()) return usageError("phong3ds swatch", "--material needs IN.3ds");
  AdaptiveOptions ao;
  if (adaptive) {
    if (spp_given) ao.max_spp = so.spp;
    const int floor_spp = ao.batch_spp * ao.min_batches;
    if (ao.max_spp < floor_spp)
      return usageError("phong3ds swatch", "--adaptive needs --spp of at least " + std::to_string(floor_spp) +
                                               " (its first batches)");
    so.spp = ao.max_spp;  // the image metadata's spp: the cap
  }

  Diagnostics diag(input.empty() ? "--params" : input);
  std::vector<Material> materials;
  std::string source_dir = ".";
  if (!input.empty()) {
    ReadResult rr = read3dsFile(input, ReadOptions::materialsOnly());
    diag.append(rr.diagnostics);
    if (!rr.ok) {
      printDiagnostics("swatch", diag, false);
      if (!diag.hasErrors())
        std::fprintf(stderr, "phong3ds swatch: %s: not a .3ds/.mli file\n", input.c_str());
      return kExitBadInput;
    }
    for (const auto& raw : rr.file.materials) materials.push_back(mapMaterial(raw, diag));
    const auto dir = std::filesystem::path(input).parent_path();
    source_dir = dir.empty() ? "." : dir.string();
    if (have_material) {
      std::vector<Material> pick;
      for (const auto& m : materials)
        if (m.name == only) {
          pick.push_back(m);
          break;
        }
      if (pick.empty()) {
        std::string names;
        for (const auto& m : materials) names += (names.empty() ? "" : ", ") + ("\"" + m.name + "\"");
        std::fprintf(stderr, "phong3ds swatch: %s: no material named \"%s\" (it has: %s)\n", input.c_str(),
                     only.c_str(), names.empty() ? "none" : names.c_str());
        return kExitBadInput;
      }
      materials = pick;
    }
    if (materials.empty()) {
      std::fprintf(stderr, "phong3ds swatch: %s: the file has no materials\n", input.c_str());
      return kExitBadInput;
    }
  } else {
    Material m;
    m.name = "params";
    materials.push_back(m);
  }
  if (have_params) {
    json p;
    std::string err;
    if (!parseParams(params, p, err)) return usageError("phong3ds swatch", "--params: " + err);
    for (auto& m : materials) {
      json j = materialToJson(m);
      // The exponent is derived from glossiness unless it was set directly: drop it so a new
      // glossiness is not taken for an override.
      if (!m.exponent_override || p.contains("glossiness") || p.contains("shader")) j.erase("exponent");
      j.erase("exponent_override");
      for (auto it = p.begin(); it != p.end(); ++it) j[it.key()] = it.value();
      Diagnostics pd("--params");
      Material merged = materialFromJson(j, pd, "--params");
      if (pd.hasErrors()) {
        printDiagnostics("swatch", pd, false);
        return kExitUsage;
      }
      diag.append(pd);
      merged.name = m.name;
      m = merged;
    }
  }

  RenderOptions opt;
  opt.threads = threads;
  opt.texture_dirs.emplace_back(source_dir);
  for (const auto& d : texture_dirs) opt.texture_dirs.push_back(d);
  // An output never replaces an input: the .3ds and (added after rendering) every texture read.
  std::vector<std::filesystem::path> inputs =
      input.empty() ? std::vector<std::filesystem::path>{} : std::vector<std::filesystem::path>{input};
  const std::filesystem::path out_path(output);
  const std::string stem = (out_path.parent_path() / out_path.stem()).string();
  const std::string ext = out_path.extension().string();

  // The float images of every material (and the sheet), the 8-bit rows, PNG and zlib buffers:
  // taken in one call instead of a page fault at a time (core/heap.h; ~3 ms of a 256² swatch).
  {
    const size_t px = static_cast<size_t>(so.size) * static_cast<size_t>(so.size);
    prefaultHeap((materials.size() + (sheet ? 2 : 0)) * px * 12 + px * 4 + (size_t{512} << 10));
  }
  double render_ms = 0.0;
  std::vector<RenderResult> results(materials.size());
  std::vector<Scene> scenes;
  for (size_t i = 0; i < materials.size(); ++i) {
    scenes.push_back(swatchScene(materials[i], so));
    AdaptiveStats st;
    if (adaptive ? !renderAdaptive(scenes.back(), opt, ao, results[i], st, diag)
                 : !render(scenes.back(), opt, results[i], diag)) {
      printDiagnostics("swatch", diag, quiet);
      return kExitBadInput;
    }
    render_ms += results[i].stats.seconds * 1e3;
    inputs.insert(inputs.end(), results[i].textures_read.begin(), results[i].textures_read.end());
  }
  printDiagnostics("swatch", diag, quiet);

  if (sheet || materials.size() == 1) {
    RenderResult combined;
    if (!sheet) {
      combined = std::move(results[0]);
    } else {
      const int n = static_cast<int>(materials.size());
      const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
      const int rows = (n + cols - 1) / cols;
      const int label = std::max(14, so.size / 9);
      combined.image = ImageF(cols * so.size, rows * (so.size + label), glm::vec3(0.12f));
      combined.stats = results[0].stats;
      bool names_ok = true;
      std::string why;
      for (int k = 0; k < n; ++k) {
        const int ox = (k % cols) * so.size, oy = (k / cols) * (so.size + label);
        for (int y = 0; y < so.size; ++y)
          for (int x = 0; x < so.size; ++x)
            combined.image.set(ox + x, oy + y, results[static_cast<size_t>(k)].image.at(x, y));
        if (names_ok) {
          // Names through the OpenImageIO plugin (loaded for the sheet only).
          // Cut to what fits the cell (DejaVu Sans capitals are ~0.7 em wide).
          const int font = std::max(10, label * 3 / 4);
          const size_t fit = static_cast<size_t>(std::max(3.0, (so.size - 4) / (0.72 * font)));
          std::string name = materials[static_cast<size_t>(k)].name;
          if (name.size() > fit) name = name.substr(0, fit - 1) + "~";
          const std::string e =
              drawText(combined.image, ox + 3, oy + so.size + label - label / 4, name, font, glm::vec3(0.9f));
          if (!e.empty()) {
            names_ok = false;
            why = e;
          }
        }
      }
      if (!names_ok && !quiet)
        std::fprintf(stderr, "phong3ds swatch: warning: names left out of the sheet: %s\n", why.c_str());
    }
    const std::string e =
        writeRender(output, combined, renderMetadata(scenes[0], opt, combined.stats), inputs);
    if (!e.empty()) {
      std::fprintf(stderr, "phong3ds swatch: cannot write %s\n", e.c_str());
      return kExitWriteFailed;
    }
  } else {
    std::vector<std::string> names;
    for (const auto& m : materials) names.push_back(m.name);
    const std::vector<std::string> files = distinctFileNames(names);
    for (size_t i = 0; i < materials.size(); ++i) {
      const std::filesystem::path path = stem + "_" + files[i] + ext;
      const std::string e =
          writeRender(path, results[i], renderMetadata(scenes[i], opt, results[i].stats), inputs);
      if (!e.empty()) {
        std::fprintf(stderr, "phong3ds swatch: cannot write %s\n", e.c_str());
        return kExitWriteFailed;
      }
      if (verbose && !quiet) std::fprintf(stderr, "phong3ds swatch: wrote %s\n", path.string().c_str());
    }
  }
  if (verbose && !quiet)
    std::fprintf(stderr, "phong3ds swatch: %zu material(s), %d² at %d spp, render %.2f ms on %d threads\n",
                 materials.size(), so.size, so.spp, render_ms,
                 results.empty() ? 0 : results[0].stats.threads);
  return kExitOk;
}

const Registrar kSwatch{
    Command{"swatch", "render a material sample slot (3ds Max Material Editor) to PNG/EXR", run}};

}  // namespace
}  // namespace p3ds::cli
