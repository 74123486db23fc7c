// 3ds2gltf: .3ds / .mli → glTF 2.0 (docs/CLI.md). One file, or a whole tree in parallel.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "cli/args.h"
#include "converters/3ds2gltf/tree.h"
#include "core/atomic_file.h"
#include "core/diag.h"
#include "core/heap.h"
#include "core/name_match.h"
#include "core/parallel.h"
#include "core/progress.h"
#include "p3ds/version.h"

namespace fs = std::filesystem;
using namespace p3ds;

namespace {

void printHelp() {
  std::printf(
      "3ds2gltf %s — convert 3D Studio .3ds / .mli files to glTF 2.0\n\n"
      "usage: 3ds2gltf IN.3ds -o OUT.gltf|OUT.glb [options]\n"
      "       3ds2gltf DIR -o OUTDIR [--glb] [--shard K/N] [--list] [options]\n"
      "                                          (every .3ds/.mli below DIR, in parallel)\n\n"
      "  -o PATH             output file (.gltf + .bin + copied images, or a self-contained .glb)\n"
      "                      or output folder (tree mode; the tree's layout is kept)\n"
      "  --texture-path DIR  also look for textures in DIR (repeatable; after the model's folder)\n"
      "  --glb               tree mode: write .glb files instead of .gltf\n"
      "  -j N                tree mode: N files at a time (default: all cores)\n"
      "  --shard K/N         tree mode: only the K-th (0 <= K < N) of N disjoint parts of the tree,\n"
      "                      by a hash of each file's relative path (docs/SCALE.md)\n"
      "  --list              tree mode: print the input files that would be converted, convert none\n"
      "  --fps N             frames per second of the keyframer's animation (default 30)\n"
      "  --pbr fitted|formulas\n"
      "                      PBR factors fitted to the Phong swatch (default), or the closed-form\n"
      "                      formulas alone (docs/GLTF.md §2)\n"
      "  -v                  statistics per file, and info messages\n"
      "  -q                  quiet: errors only\n"
      "  --help, --version\n\n"
      "Materials: PBR approximation + KHR_materials_specular + KHR_texture_transform, the exact\n"
      "3ds Max Phong material in material.extras.phong (docs/GLTF.md).\n"
      "exit codes: 0 ok, 1 usage, 2 unreadable or invalid input (tree: any file failed), 4 output not "
      "written\n",
      P3DS_VERSION);
}

int usage(const std::string& msg) { return cli::usageError("3ds2gltf", msg); }

struct Args {
  fs::path in, out;
  ConvertOptions conv;
  bool glb = false, verbose = false, quiet = false, list = false, sharded = false;
  int jobs = 0;  // -j; 0: every core
  uint64_t shard = 0, shards = 1;
};

// A damaged file can hold a problem every few bytes: without -v at most kMaxShown lines are
// printed per file, then one line counting the rest, so a run over thousands of files stays
// readable.
constexpr size_t kMaxShown = 10;

// Returns true if one of the printed errors reads exactly `error` (the caller then does not print
// it a second time).
bool printDiagnostics(const Diagnostics& d, bool verbose, bool quiet, const std::string& error = {}) {
  cli::DiagnosticsStyle style;
  style.quiet = quiet;
  style.info = verbose;
  if (!verbose) style.max_shown = kMaxShown;
  return cli::printDiagnostics(d, style, error);
}

void printStats(const fs::path& in, const fs::path& out, const ConvertResult& r) {
  std::fprintf(stderr,
               "%s -> %s: %zu materials, %zu meshes, %zu primitives, %zu triangles, %zu vertices, %zu images "
               "(%zu missing), %zu degenerate faces dropped, %llu bytes, %.2f ms\n",
               in.string().c_str(), out.string().c_str(), r.gltf_stats.materials, r.gltf_stats.meshes,
               r.gltf_stats.primitives, r.gltf_stats.triangles, r.gltf_stats.vertices, r.gltf_stats.images,
               r.gltf_stats.textures_missing, r.scene_stats.faces_degenerate,
               static_cast<unsigned long long>(r.gltf_stats.bytes), r.seconds * 1000.0);
  if (const std::string t = textureSummary(r.gltf_stats); !t.empty())
    std::fprintf(stderr, "%s: %s\n", in.string().c_str(), t.c_str());
}

// Without this, page faults are a quarter of a large conversion's time (perf on the corpus's
// 1.4 MB apollo.3ds: ~2400 faults of 4 KB, each a trip through the VM's fault path). The heap that
// conversion needs grows with the input (peak RSS measured at ~7× the file size, plus ~1.5 MB of
// program), so for a large input grow the heap once to that size, ask for transparent huge
// pages on it (one fault per 2 MB; no effect where THP is off) and populate it in one call
// (Linux ≥ 5.14; older kernels fault its pages in one by one), then give it back to malloc: with the
// thresholds set in main it stays mapped and is reused by the conversion's vectors (core/heap.h).
// Only for a file that starts like a 3DS or MLI file (first chunk id, little-endian 0x4D4D or
// 0x3DAA), so a large file of anything else costs no memory; at most 256 MB.
void prefaultForInput(const fs::path& in, uintmax_t input_bytes) {
  constexpr uintmax_t kMin = 32 << 10, kMax = uintmax_t{256} << 20;
  if (input_bytes < kMin) return;  // small files: a few dozen faults at most
  unsigned char magic[2] = {0, 0};
  FILE* f = std::fopen(in.c_str(), "rb");
  if (!f) return;
  const size_t n = std::fread(magic, 1, 2, f);
  std::fclose(f);
  if (n != 2 || !((magic[0] == 0x4D && magic[1] == 0x4D) || (magic[0] == 0xAA && magic[1] == 0x3D))) return;
  prefaultHeap(static_cast<size_t>(std::min(input_bytes * 8, kMax)));
}

}  // namespace

int main(int argc, char** argv) {
  // Big vectors (a mesh's points, vertices, the glTF buffer) are allocated and freed in turn;
  // by default glibc maps each one afresh and every page faults again (measured: a quarter of
  // the time on a 70k-face file in a VM). Keep them on the heap so the pages are reused.
  keepHeapMapped();
  Args a;
  const std::vector<std::string> args(argv + 1, argv + argc);
  std::vector<std::string> pos;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& s = args[i];
    std::string v;
    if (s == "--help" || s == "-h") {
      printHelp();
      return kExitOk;
    } else if (s == "--version") {
      std::printf("3ds2gltf %s\n", P3DS_VERSION);
      return kExitOk;
    } else if (s == "-o") {
      if (!cli::nextArg(args, i, v)) return usage("-o needs a path");
      a.out = v;
    } else if (s == "--texture-path") {
      if (!cli::nextArg(args, i, v)) return usage("--texture-path needs a folder");
      a.conv.texture_paths.emplace_back(v);
    } else if (s == "-j") {
      if (!cli::nextArg(args, i, v) || !cli::parseInt(v, 1, INT_MAX, a.jobs))
        return usage("-j needs a positive number");
    } else if (s == "--shard") {
      if (!cli::nextArg(args, i, v) || !parseShard(v, a.shard, a.shards))
        return usage("--shard needs K/N with 0 <= K < N");
      a.sharded = true;
    } else if (s == "--list") {
      a.list = true;
    } else if (s == "--fps") {
      int fps = 0;
      if (!cli::nextArg(args, i, v) || !cli::parseInt(v, 1, 1000, fps))
        return usage("--fps needs a number of frames per second from 1 to 1000");
      a.conv.fps = fps;
    } else if (s == "--pbr") {
      if (!cli::nextArg(args, i, v) || (v != "fitted" && v != "formulas"))
        return usage("--pbr needs 'fitted' or 'formulas'");
      a.conv.pbr = v == "fitted" ? PbrMode::Fitted : PbrMode::Formulas;
    } else if (s == "--glb") {
      a.glb = true;
    } else if (s == "-v") {
      a.verbose = true;
    } else if (s == "-q") {
      a.quiet = true;
    } else if (!s.empty() && s[0] == '-' && s != "-") {
      return usage("unknown option '" + s + "'");
    } else {
      pos.push_back(s);
    }
  }
  if (pos.size() != 1) return usage(pos.empty() ? "no input given" : "exactly one input expected");
  if (a.out.empty()) return usage("no output given (-o)");
  a.in = pos[0];
  std::error_code ec;
  if (fs::is_directory(a.in, ec)) {
    if (fs::exists(a.out, ec) && !fs::is_directory(a.out, ec))
      return usage("-o must be a folder when the input is a folder");
    TreeOptions t;
    t.in = a.in;
    t.out = a.out;
    t.conv = a.conv;
    t.glb = a.glb;
    t.list = a.list;
    t.verbose = a.verbose;
    t.quiet = a.quiet;
    t.jobs = a.jobs;
    t.shard = a.shard;
    t.shards = a.shards;
    TreeFileReport report;
    if (a.verbose)
      report = [](const fs::path& in, const fs::path& out, const ConvertResult& r) {
        printDiagnostics(r.diagnostics, true, false);
        if (r.code == kExitOk) printStats(in, out, r);
      };
    return convertTree(t, report);
  }
  if (a.sharded || a.list) return usage("--shard and --list need a folder as input");
  if (!fs::exists(a.in, ec)) {
    std::fprintf(stderr, "error: %s: no such file\n", a.in.string().c_str());
    return kExitBadInput;
  }
  std::string ext = a.out.extension().string();
  if (!equalsNoCase(ext, ".gltf") && !equalsNoCase(ext, ".glb"))
    return usage("output must end in .gltf or .glb");
  if (sameFile(a.in, a.out)) {
    std::fprintf(stderr, "error: %s: output is the input; refusing to overwrite it\n",
                 a.out.string().c_str());
    return kExitWriteFailed;
  }
  if (const uintmax_t size = fs::file_size(a.in, ec); !ec) prefaultForInput(a.in, size);
  ConvertResult r = convertFile(a.in, a.out, a.conv);
  const bool said = printDiagnostics(r.diagnostics, a.verbose, a.quiet, r.error);
  if (r.code != kExitOk) {
    // A reader error is both the last diagnostic and r.error: one line, not two.
    if (!said) std::fprintf(stderr, "error: %s\n", r.error.c_str());
    return r.code;
  }
  if (a.verbose) printStats(a.in, a.out, r);
  return kExitOk;
}
