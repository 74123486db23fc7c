// 3ds2gltf: .3ds / .mli → glTF 2.0 (docs/CLI.md). One file, or a whole tree in parallel.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "cli/args.h"
#include "converters/3ds2gltf/convert.h"
#include "core/atomic_file.h"
#include "core/diag.h"
#include "core/heap.h"
#include "core/parallel.h"
#include "core/paths.h"
#include "core/progress.h"
#include "p3ds/version.h"

namespace fs = std::filesystem;
using namespace p3ds;

namespace {

void printHelp() {
  std::printf(
      "3ds2gltf %s — convert 3D Studio .3ds / .mli files to glTF 2.0\n\n"
      "usage: 3ds2gltf IN.3ds -o OUT.gltf|OUT.glb [options]\n"
      "       3ds2gltf DIR -o OUTDIR [--glb] [options]     (every .3ds/.mli below DIR, in parallel)\n\n"
      "  -o PATH             output file (.gltf + .bin + copied images, or a self-contained .glb)\n"
      "                      or output folder (tree mode; the tree's layout is kept)\n"
      "  --texture-path DIR  also look for textures in DIR (repeatable; after the model's folder)\n"
      "  --glb               tree mode: write .glb files instead of .gltf\n"
      "  -j N                tree mode: N files at a time (default: all cores)\n"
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
  bool glb = false, verbose = false, quiet = false;
  int jobs = 0;  // -j; 0: every core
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

// Page faults were a quarter of a large conversion's time (perf on the corpus's 1.4 MB
// apollo.3ds: ~2400 faults of 4 KB, each a trip through the VM's fault path). The heap that
// conversion needs grows with the input (peak RSS measured at ~7× the file size, plus ~1.5 MB of
// program), so for a large input grow the heap once to that size, ask for transparent huge
// pages on it (one fault per 2 MB; no effect where THP is off) and populate it in one call
// (Linux ≥ 5.14; older kernels just fault as before), then give it back to malloc: with the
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

bool convertible(const fs::path& p) {
  std::string e = p.extension().string();
  return equalsNoCase(e, ".3ds") || equalsNoCase(e, ".mli");
}

int runTree(const Args& a) {
  std::error_code ec;
  fs::create_directories(a.out, ec);
  if (ec) {
    std::fprintf(stderr, "error: %s: cannot create output folder: %s\n", a.out.string().c_str(),
                 ec.message().c_str());
    return kExitWriteFailed;
  }
  const fs::path out_canon = fs::weakly_canonical(a.out, ec);
  struct Job {
    fs::path in, out;
  };
  std::vector<Job> jobs;
  std::set<std::string> taken;
  fs::recursive_directory_iterator it(a.in, fs::directory_options::skip_permission_denied, ec), end;
  std::vector<fs::path> inputs;
  for (; !ec && it != end; it.increment(ec)) {
    if (it->is_directory() && fs::weakly_canonical(it->path()) == out_canon) {
      it.disable_recursion_pending();  // never descend into our own output
      continue;
    }
    if (it->is_regular_file() && convertible(it->path())) inputs.push_back(it->path());
  }
  std::sort(inputs.begin(), inputs.end());
  const std::string ext = a.glb ? ".glb" : ".gltf";
  for (const fs::path& p : inputs) {
    fs::path rel = fs::relative(p, a.in);
    fs::path o = a.out / rel.parent_path() / (rel.stem().string() + ext);
    std::string key = o.string();
    std::transform(key.begin(), key.end(), key.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (!taken.insert(key).second) {  // "a.3ds" and "a.mli": keep the full name
      o = a.out / rel.parent_path() / (rel.filename().string() + ext);
      taken.insert(o.string());
    }
    jobs.push_back({p, o});
  }
  if (jobs.empty()) {
    std::fprintf(stderr, "error: %s: no .3ds or .mli files found\n", a.in.string().c_str());
    return kExitBadInput;
  }
  const auto t0 = std::chrono::steady_clock::now();
  Progress progress("3ds2gltf", jobs.size(), a.quiet);
  std::atomic<size_t> failed{0}, warnings{0}, textures_missing{0};
  ConvertOptions conv = a.conv;
  conv.texture_tree = a.in;  // step (d) of the texture lookup (core/paths.h)
  std::mutex print_mu;
  std::vector<std::string> failures;
  const int n = static_cast<int>(std::min<size_t>(static_cast<size_t>(resolveThreads(a.jobs)), jobs.size()));
  WorkerPool pool(n);
  pool.parallelFor(jobs.size(), 1, [&](size_t first, size_t last) {
    for (size_t i = first; i < last; ++i) {
      const Job& j = jobs[i];
      std::error_code e2;
      fs::create_directories(j.out.parent_path(), e2);
      ConvertResult r = convertFile(j.in, j.out, conv);
      warnings += r.diagnostics.count(Severity::Warning);
      textures_missing += r.gltf_stats.missing_names.size();
      {
        std::lock_guard<std::mutex> lock(print_mu);
        if (r.code != kExitOk) {
          ++failed;
          // The reader's errors already name the input; a write error names the output only.
          failures.push_back(r.error.rfind(j.in.string(), 0) == 0 ? r.error : j.in.string() + ": " + r.error);
        }
        if (a.verbose) {
          printDiagnostics(r.diagnostics, true, false);
          if (r.code == kExitOk) printStats(j.in, j.out, r);
        }
      }
      progress.advance();
    }
  });
  progress.finish();
  std::sort(failures.begin(), failures.end());
  for (const std::string& f : failures) std::fprintf(stderr, "failed: %s\n", f.c_str());
  double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!a.quiet || failed > 0)
    std::fprintf(
        stderr,
        "3ds2gltf: %zu of %zu files converted, %zu failed, %zu warnings, %zu textures missing, %.2f s "
        "(%d threads)\n",
        jobs.size() - failed.load(), jobs.size(), failed.load(), warnings.load(), textures_missing.load(),
        secs, n);
  return failed > 0 ? kExitBadInput : kExitOk;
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
    return runTree(a);
  }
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
