#pragma once
// `phong3ds bench`: the measurements of docs/PERFORMANCE.md.
//
// Parts (each writes <part>.md and <part>.tsv, plus plots, into the output folder):
//   render   time against error: swatch and figure scenes at 1…256 spp, uniform stratified and
//            adaptive (tracer/adaptive.h), RMSE and max error against a 4096-spp reference;
//            log-log plots (SVG; PNG when an SVG rasteriser exists, figures/rasterize.h)
//   parse    materials-only against full parse: a ≥ 100 MB file built in memory with writer3ds,
//            and every .3ds of the corpus folder, in MB/s
//   convert  3ds2gltf against `assimp export IN OUT -f gltf2`, wall time of each executable per
//            corpus file, as a ratio
//   rays     rays per second: the tracer's render(), Embree through the tracer's MeshAccel
//            (1-wide and 16-wide packets), and an analytic intersection loop (the floor)
//   skips    work skipped when a scene does not need it, each as an A/B pair of scene variants
//            (or processes), with its measured gain
//   look     (only when named; needs renders_dir) per corpus material, CIEDE2000 between the Phong
//            swatch and three.js' renders of its glTF conversions (tests/bench/bench_look.sh makes
//            them): corpus median and 90th percentile, highlight region, the five worst; and
//            three.js against the tracer's glTF BRDF (docs/GLTF.md §10)
// All parts write summary.md (every table, the machine, the command line).
// --quick shrinks every part (smaller images, fewer repetitions, fewer files) for CI.
#include <filesystem>
#include <string>
#include <vector>

#include "core/diag.h"

namespace p3ds::bench {

struct BenchOptions {
  bool quick = false;
  std::filesystem::path out_dir = "bench-out";
  std::vector<std::string> parts;    // empty: all, in the order above
  std::filesystem::path corpus_dir;  // "" → ../shared/corpus when it exists
  std::filesystem::path scenes_dir;  // figure scenes; "" → the copies compiled into figures
  std::filesystem::path converter;   // 3ds2gltf; "" → next to this program, the build tree, PATH
  std::string assimp = "assimp";     // the Assimp command-line tool
  std::filesystem::path self_exe;    // phong3ds itself (process start-up); "" → /proc/self/exe
  int threads = 0;                   // render threads; 0 = every core
  // Render part overrides (0 / empty: the defaults of docs/PERFORMANCE.md).
  int render_size = 0;                     // longer image side of every render scene
  int reference_spp = 0;                   // spp of the reference renders (≤ 4096)
  std::vector<std::string> render_scenes;  // only these scenes ("swatch", "fig5_level_200", ...)
  // Look part: RENDERS/<fitted|formulas|assimp>/<corpus-relative .3ds path>/look.json + PNGs.
  std::filesystem::path renders_dir;
  bool verbose = false, quiet = false;
  std::string command_line;  // recorded in summary.md
};

// Names of the parts in their order, and those run when none is named (all but look).
const std::vector<std::string>& partNames();
const std::vector<std::string>& defaultPartNames();

// Runs the parts; returns an ExitCode. Errors (unwritable folder, a part that failed) go to diag.
int runBench(const BenchOptions& options, Diagnostics& diag);

}  // namespace p3ds::bench
