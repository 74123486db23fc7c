// phong3ds figures -o DIR: the paper's figures and index.html (docs/CLI.md, src/figures/figures.h).
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli/command.h"
#include "core/diag.h"
#include "figures/figures.h"

namespace {

const char* kHelp =
    "usage: phong3ds figures -o DIR [options]\n"
    "\n"
    "Renders the figures of \"Illumination models: Phong analysis\" into DIR: labelled strips\n"
    "fig1.png, fig4.png-fig7.png and fig9.png (each panel alone in figN/, figure 1 also as EXR),\n"
    "figure 8: fig8_fig5.png and fig8_fig6.png (figure 5's and 6's materials under the Phong law,\n"
    "under the glTF BRDF of the factors 3ds2gltf writes, and the CIEDE2000 maps between; each\n"
    "alone in fig8/), figure 9's error maps fig9_error.png (per-vertex and per-pixel lighting of\n"
    "tessellated spheres against the analytic sphere), the cos^n plot fig2.svg and fig2.png, the\n"
    "parameter table fig3.html and fig3.md, the scene files rendered (scenes/), and index.html\n"
    "showing them all.\n"
    "Existing files of the same names are replaced.\n"
    "\n"
    "options:\n"
    "  -o, --output DIR   output folder (created if missing)\n"
    "  --scenes DIR       read the scene files from DIR/figN/*.json (e.g. samples/figures)\n"
    "                     instead of the copies compiled into phong3ds\n"
    "  --only LIST        only these figures, e.g. 1,5 (index.html lists only them)\n"
    "  --size PX          render every panel with its longer side PX pixels (aspect kept)\n"
    "  --spp N            samples per pixel of every panel (default: the scene files', 16)\n"
    "  --threads N        render threads (default: all cores)\n"
    "  -q, --quiet        no progress, no warnings\n"
    "  -v, --verbose      one line of statistics on stderr\n"
    "  -h, --help         this help\n"
    "\n"
    "fig2.png needs rsvg-convert (Debian librsvg2-bin) or chromium on PATH; without either it is\n"
    "skipped with a warning. Exit: 0 ok, 1 usage, 2 invalid scene file, 3 render or text\n"
    "rendering unavailable, 4 output not written.\n";

int run(const std::vector<std::string>& args) {
  using p3ds::cli::nextArg;
  using p3ds::cli::parseInt;
  using p3ds::cli::usageError;
  p3ds::figures::FiguresOptions opt;
  bool verbose = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string& out) { return nextArg(args, i, out); };
    std::string v;
    if (a == "-h" || a == "--help") {
      std::fputs(kHelp, stdout);
      return p3ds::kExitOk;
    } else if (a == "-q" || a == "--quiet") {
      opt.quiet = true;
    } else if (a == "-v" || a == "--verbose") {
      verbose = true;
    } else if (a == "-o" || a == "--output") {
      if (!value(v) || v.empty()) return usageError("phong3ds figures", a + " needs a folder");
      opt.out_dir = v;
    } else if (a == "--scenes") {
      if (!value(v) || v.empty()) return usageError("phong3ds figures", "--scenes needs a folder");
      opt.scenes_dir = v;
    } else if (a == "--threads") {
      if (!value(v) || !parseInt(v, 1, 1024, opt.threads))
        return usageError("phong3ds figures", "--threads needs 1..1024");
    } else if (a == "--size") {
      if (!value(v) || !parseInt(v, 8, 4096, opt.panel_size))
        return usageError("phong3ds figures", "--size needs 8..4096");
    } else if (a == "--spp") {
      if (!value(v) || !parseInt(v, 1, 4096, opt.spp))
        return usageError("phong3ds figures", "--spp needs 1..4096");
    } else if (a == "--only") {
      if (!value(v)) return usageError("phong3ds figures", "--only needs a list such as 1,5");
      size_t start = 0;
      while (start <= v.size()) {
        size_t end = v.find(',', start);
        if (end == std::string::npos) end = v.size();
        int n = 0;
        if (!parseInt(v.substr(start, end - start), 1, 99, n) || !p3ds::figures::findFigure(n))
          return usageError("phong3ds figures", "--only: '" + v + "' is not a list of figure numbers (1-9)");
        opt.only.push_back(n);
        start = end + 1;
      }
    } else {
      return usageError("phong3ds figures", "unknown argument '" + a + "'");
    }
  }
  if (opt.out_dir.empty()) return usageError("phong3ds figures", "missing -o DIR");

  p3ds::Diagnostics diag;
  p3ds::figures::FiguresStats stats;
  const int rc = p3ds::figures::runFigures(opt, stats, diag);
  p3ds::cli::printDiagnostics("figures", diag, opt.quiet);
  if (verbose)
    std::fprintf(stderr,
                 "phong3ds figures: %d panels, %lld samples, render %.2f s, total %.2f s, %d files written, "
                 "fig2.png by %s\n",
                 stats.panels, stats.samples, stats.render_seconds, stats.total_seconds, stats.files_written,
                 stats.rasterizer.empty() ? "(none)" : stats.rasterizer.c_str());
  return rc;
}

const p3ds::cli::Registrar kRegistrar({"figures", "the paper's figures as PNG/SVG/HTML with an index.html",
                                       run});

}  // namespace
