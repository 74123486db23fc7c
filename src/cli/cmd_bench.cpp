// phong3ds bench [--quick] [-o DIR] [parts...] (docs/CLI.md, docs/PERFORMANCE.md).
#include <cstdio>
#include <string>
#include <vector>

#ifdef P3DS_HAVE_BENCH
#include "bench/bench.h"
#endif
#include "cli/command.h"
#include "core/diag.h"

namespace p3ds::cli {
namespace {

constexpr const char* kHelp =
    "usage: phong3ds bench [--quick] [-o DIR] [PART...]\n"
    "       phong3ds bench look --renders DIR [--corpus DIR] [-o DIR]\n"
    "\n"
    "Measures speed against accuracy and writes tables (Markdown, TSV) and plots (SVG, and PNG\n"
    "when rsvg-convert or Chromium is installed) into DIR, with everything in DIR/summary.md.\n"
    "Parts (default: all; 31.5 s measured on the idle 2-core machine, see docs/PERFORMANCE.md; --quick: ~5 "
    "s):\n"
    "  render   time against error at 1…256 spp, uniform stratified vs adaptive sampling, for\n"
    "           the swatch and one scene of each figure; error against a 4096-spp reference\n"
    "  parse    materials-only vs full parse: a >= 100 MB generated file and the corpus, MB/s\n"
    "  convert  3ds2gltf vs `assimp export IN OUT -f gltf2`, per corpus file\n"
    "  rays     rays per second: tracer, Embree 1- and 16-wide, analytic floor\n"
    "  skips    the gain of each computation skipped when a scene does not need it\n"
    "  look     (only when named) CIEDE2000 of each corpus material's Phong swatch against three.js'\n"
    "           renders of its glTF (fitted, --pbr formulas, Assimp) made by tests/bench/bench_look.sh\n"
    "\n"
    "  -o DIR           output folder (default bench-out; created)\n"
    "  --quick          small sizes and few repetitions (a smoke test, not the documented figures)\n"
    "  --corpus DIR     .3ds files for parse/convert (default ../shared/corpus when it exists)\n"
    "  --scenes DIR     figure scene files (default: the copies built into phong3ds)\n"
    "  --converter EXE  the 3ds2gltf program (default: next to phong3ds, the build tree, PATH)\n"
    "  --assimp EXE     the Assimp tool (default assimp on PATH)\n"
    "  --threads N      render threads for the render part (default: every core)\n"
    "  --size N         render part: longer image side of every scene (default 256 swatch, 128 figures)\n"
    "  --ref-spp N      render part: reference samples per pixel (default 4096)\n"
    "  --renders DIR    look part: the three.js renders (DIR/<fitted|formulas|assimp>/<file>/look.json)\n"
    "  --scene NAME     render part: only this scene (repeatable): swatch, fig1_all, fig4_checker_100,\n"
    "                   fig5_level_200, fig6_gloss_075, fig7_soften_030\n"
    "  -q               no progress lines or summary on the terminal\n"
    "  --help           this text\n"
    "\n"
    "exit codes: 0 ok, 1 usage error, 2 a part could not be measured (see the messages),\n"
    "            3 benchmarks not built (-DP3DS_BENCH=OFF), 4 output not written\n";

#ifndef P3DS_HAVE_BENCH
int run(const std::vector<std::string>& args) {
  for (const auto& a : args)
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return kExitOk;
    }
  std::fprintf(stderr, "phong3ds bench: benchmarks were not built (configure with -DP3DS_BENCH=ON)\n");
  return kExitUnsupported;
}
#else
int run(const std::vector<std::string>& args) {
  bench::BenchOptions o;
  o.command_line = "phong3ds bench";
  for (const auto& a : args) o.command_line += " " + a;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string& out) { return nextArg(args, i, out); };
    std::string v;
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return kExitOk;
    } else if (a == "--quick") {
      o.quick = true;
    } else if (a == "-o") {
      if (!value(v) || v.empty()) return usageError("phong3ds bench", "-o needs a folder");
      o.out_dir = v;
    } else if (a == "--corpus") {
      if (!value(v)) return usageError("phong3ds bench", "--corpus needs a folder");
      o.corpus_dir = v;
    } else if (a == "--scenes") {
      if (!value(v)) return usageError("phong3ds bench", "--scenes needs a folder");
      o.scenes_dir = v;
    } else if (a == "--converter") {
      if (!value(v)) return usageError("phong3ds bench", "--converter needs a program");
      o.converter = v;
    } else if (a == "--assimp") {
      if (!value(v)) return usageError("phong3ds bench", "--assimp needs a program");
      o.assimp = v;
    } else if (a == "--threads") {
      if (!value(v)) return usageError("phong3ds bench", "--threads needs a number");
      if (!parseInt(v, 1, 256, o.threads))
        return usageError("phong3ds bench", "--threads needs an integer 1-256");
    } else if (a == "--size" || a == "--ref-spp") {
      int n = 0;
      if (!value(v) || !parseInt(v, 1, 4096, n))
        return usageError("phong3ds bench", a + " needs an integer 1-4096");
      (a == "--size" ? o.render_size : o.reference_spp) = n;
    } else if (a == "--renders") {
      if (!value(v) || v.empty()) return usageError("phong3ds bench", "--renders needs a folder");
      o.renders_dir = v;
    } else if (a == "--scene") {
      if (!value(v)) return usageError("phong3ds bench", "--scene needs a name");
      o.render_scenes.push_back(v);
    } else if (a == "-q") {
      o.quiet = true;
    } else if (a == "-v") {
      o.verbose = true;
    } else if (!a.empty() && a[0] == '-') {
      return usageError("phong3ds bench", "unknown option '" + a + "'");
    } else {
      o.parts.push_back(a);
    }
  }
  for (const auto& p : o.parts) {
    bool known = false;
    for (const auto& n : bench::partNames()) known = known || n == p;
    if (!known)
      return usageError("phong3ds bench",
                        "unknown part '" + p + "' (render, parse, convert, rays, skips, look)");
  }
  Diagnostics diag("bench");
  const int code = bench::runBench(o, diag);
  for (const auto& d : diag.items())
    if (d.severity != Severity::Info && !(o.quiet && d.severity == Severity::Warning))
      std::fprintf(stderr, "phong3ds bench: %s\n", d.str().c_str());
  return code;
}
#endif

const Registrar reg({"bench",
                     "benchmarks: time against error, parse/convert throughput, rays/s, skipped work", run});

}  // namespace
}  // namespace p3ds::cli
