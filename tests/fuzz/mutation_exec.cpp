// Mutation test, executable half (tests/fuzz/README.md, "Mutation test").
// Runs deterministic mutants (mutate.h) of the writer3ds fixtures and the corpus through the
// real programs:
//   phong3ds dump MUTANT.3ds --json          (even mutants)
//   3ds2gltf MUTANT.3ds -o OUT/out.gltf      (odd mutants; every 4th one to .glb)
// and requires of each run:
//   - it exits normally with 0 or 2 (no signal, no other code),
//   - within --timeout seconds (killed otherwise),
//   - with at most --max-stderr-lines lines on stderr,
//   - dump: exit 0 prints one JSON document on stdout; 3ds2gltf: exit 0 leaves the output,
//     any other exit leaves the output folder empty (no output, no temporary, no .bin).
// usage: fuzz_mutation_exec --phong3ds EXE --3ds2gltf EXE [--corpus DIR] [--count N]
//          [--seed S] [--timeout SEC] [--max-stderr-lines L] [--work DIR]
// Prints a summary (exit codes per program, slowest run, most stderr lines); exits 1 on any
// failure, listing at most 20 of them with the mutant's seed (replayable with the same args).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mutate.h"
#include "proc.h"
#include "seeds.h"

namespace {
namespace fs = std::filesystem;
using p3ds::fuzz::countLines;
using p3ds::fuzz::runProcess;
using p3ds::fuzz::RunResult;
using p3ds::fuzz::slurpText;

}  // namespace

int main(int argc, char** argv) {
  std::string phong3ds, gltf, corpus, work;
  size_t count = 600, max_lines = 20;
  uint64_t seed = 1;
  double timeout = 10;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(1);
      }
      return argv[++i];
    };
    if (a == "--phong3ds")
      phong3ds = next();
    else if (a == "--3ds2gltf")
      gltf = next();
    else if (a == "--corpus")
      corpus = next();
    else if (a == "--count")
      count = std::stoul(next());
    else if (a == "--seed")
      seed = std::stoull(next());
    else if (a == "--timeout")
      timeout = std::stod(next());
    else if (a == "--max-stderr-lines")
      max_lines = std::stoul(next());
    else if (a == "--work")
      work = next();
    else {
      std::fprintf(stderr, "unknown argument %s\n", a.c_str());
      return 1;
    }
  }
  if (phong3ds.empty() && gltf.empty()) {
    std::fprintf(stderr,
                 "usage: fuzz_mutation_exec --phong3ds EXE --3ds2gltf EXE [--corpus DIR] [--count N] ...\n");
    return 1;
  }
  std::vector<p3ds::fuzz::Seed> seeds = p3ds::fuzz::writerFixtures();
  // Corpus files up to 256 KiB: the big ones cost start-up time per run, not coverage.
  auto c = p3ds::fuzz::corpusFiles(corpus, size_t{256} << 10);
  seeds.insert(seeds.end(), c.begin(), c.end());

  fs::path dir = work.empty() ? fs::temp_directory_path() / ("p3ds_mutation_exec_" + std::to_string(getpid()))
                              : fs::path(work);
  fs::remove_all(dir);
  fs::create_directories(dir / "out");
  const fs::path in = dir / "mutant.3ds", so = dir / "stdout.txt", se = dir / "stderr.txt";

  struct Tally {
    size_t runs = 0;
    std::map<std::string, size_t> codes;
    double slowest = 0;
    size_t most_lines = 0;
  };
  std::map<std::string, Tally> tally;
  std::vector<std::string> failures;
  size_t nfail = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (size_t i = 0; i < count; ++i) {
    const auto& s = seeds[i % seeds.size()];
    const uint64_t mseed = seed * 1000003u + i;
    p3ds::fuzz::Mutant m = p3ds::fuzz::mutate(s.bytes, mseed);
    {
      std::ofstream f(in, std::ios::binary | std::ios::trunc);
      f.write(reinterpret_cast<const char*>(m.bytes.data()), static_cast<std::streamsize>(m.bytes.size()));
    }
    const bool use_dump = (i % 2 == 0 && !phong3ds.empty()) || gltf.empty();
    std::string prog = use_dump ? "phong3ds dump" : "3ds2gltf";
    fs::path out_file = dir / "out" / ((i % 4 == 3) ? "out.glb" : "out.gltf");
    std::vector<std::string> cmd = use_dump
                                       ? std::vector<std::string>{phong3ds, "dump", in.string(), "--json"}
                                       : std::vector<std::string>{gltf, in.string(), "-o", out_file.string()};
    RunResult r = runProcess(cmd, so, se, timeout);
    if (!r.started) {
      std::fprintf(stderr, "cannot start %s\n", cmd[0].c_str());
      return 1;
    }
    std::string first;
    size_t lines = countLines(se, &first);
    Tally& t = tally[prog];
    ++t.runs;
    t.slowest = std::max(t.slowest, r.seconds);
    t.most_lines = std::max(t.most_lines, lines);
    std::string code = r.timed_out
                           ? "timeout"
                           : (r.signal ? "signal " + std::to_string(r.signal) : std::to_string(r.exit_code));
    ++t.codes[code];
    std::string why;
    if (r.timed_out)
      why = "no exit within " + std::to_string(timeout) + " s";
    else if (r.signal)
      why = "killed by signal " + std::to_string(r.signal);
    else if (r.exit_code != 0 && r.exit_code != 2)
      why = "exit code " + std::to_string(r.exit_code);
    else if (lines > max_lines)
      why = std::to_string(lines) + " stderr lines (bound " + std::to_string(max_lines) + ")";
    if (why.empty() && use_dump && r.exit_code == 0) {
      if (!nlohmann::json::accept(slurpText(so))) why = "exit 0 but stdout is not one JSON document";
    }
    size_t left = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir / "out")) ++left;
    if (why.empty() && !use_dump) {
      if (r.exit_code != 0 && left != 0)
        why = "failed (exit " + std::to_string(r.exit_code) + ") but left " + std::to_string(left) +
              " file(s) in the output folder";
      if (r.exit_code == 0 && !fs::exists(out_file)) why = "exit 0 without the output file";
    }
    if (!why.empty()) {
      ++nfail;
      if (failures.size() < 20)
        failures.push_back(prog + " on " + s.name + " mutant seed " + std::to_string(mseed) + " (" +
                           m.describe() + "): " + why +
                           (first.empty() ? "" : "; stderr: " + first.substr(0, 200)));
      if (failures.size() <= 5) {  // keep the first crashers for replay
        fs::copy_file(in, dir / ("failure_" + std::to_string(failures.size()) + ".3ds"),
                      fs::copy_options::overwrite_existing);
      }
    }
    for (const auto& e : fs::directory_iterator(dir / "out")) fs::remove_all(e.path());
  }
  const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "[mutation-exec] %zu mutants of %zu inputs through the executables in %.1f s (%.1f ms per run)\n",
      count, seeds.size(), el, 1000.0 * el / static_cast<double>(std::max<size_t>(count, 1)));
  for (const auto& [prog, t] : tally) {
    std::printf("[mutation-exec]   %-14s %zu runs, slowest %.3f s, most stderr lines %zu, exit codes:",
                prog.c_str(), t.runs, t.slowest, t.most_lines);
    for (const auto& [code, n] : t.codes) std::printf(" %s×%zu", code.c_str(), n);
    std::printf("\n");
  }
  for (const auto& f : failures) std::printf("FAIL %s\n", f.c_str());
  if (nfail) {
    std::printf("[mutation-exec] %zu failures; first inputs kept in %s\n", nfail, dir.string().c_str());
    return 1;
  }
  fs::remove_all(dir);
  std::printf(
      "[mutation-exec] all %zu runs exited 0 or 2 within %.0f s, with at most %zu stderr lines, and left no "
      "output on failure\n",
      count, timeout, max_lines);
  return 0;
}
