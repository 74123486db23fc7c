#pragma once
// Internal: the benchmark's parts and what they share (bench.cpp drives them).
#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "bench/bench.h"
#include "bench/metrics.h"
#include "core/diag.h"

namespace p3ds::bench {

struct PartOutput {
  std::vector<Table> tables;
  std::vector<std::string> files;      // written into the output folder (relative names)
  std::vector<std::string> headlines;  // one-line results for the console and summary.md
};

struct Context {
  const BenchOptions& opt;
  std::filesystem::path out;  // output folder (exists)
  std::filesystem::path tmp;  // scratch folder inside it (exists; removed at the end)
  Diagnostics& diag;
  mutable bool write_failed = false;
  void say(const std::string& line) const;  // progress line on stderr unless quiet
  // Writes out/name atomically; records it in po.files; false (with an error in diag) on failure.
  bool write(PartOutput& po, const std::string& name, const std::string& text) const;
};

bool partRender(Context& c, PartOutput& po);
bool partParse(Context& c, PartOutput& po);
bool partConvert(Context& c, PartOutput& po);
bool partRays(Context& c, PartOutput& po);
bool partSkips(Context& c, PartOutput& po);
bool partLook(Context& c, PartOutput& po);

// ---- shared helpers ---------------------------------------------------------------------

inline double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Median wall time of `reps` calls of f (≥ 1), after `warmup` unmeasured calls.
double timeMedian(int reps, const std::function<void()>& f, int warmup = 0);

// Every .3ds file (any case) under dir, sorted; empty when dir does not exist.
std::vector<std::filesystem::path> corpusFiles(const std::filesystem::path& dir);
// The corpus folder to use ("" when none).
std::filesystem::path corpusDir(const BenchOptions& opt);

// Runs argv[0] with arguments (no shell), stdout/stderr to /dev/null or to the given files,
// extra environment entries "K=V" added. Returns the exit status (−1 when it could not start,
// 128+signal when killed) and the wall time in seconds.
struct ProcessRun {
  int status = -1;
  double seconds = 0.0;
  long pid = 0;
};
ProcessRun runProcess(const std::vector<std::string>& argv, const std::vector<std::string>& extra_env = {},
                      const std::filesystem::path& stderr_file = {});

// This program's path (/proc/self/exe) and a program found on PATH ("" when absent).
std::filesystem::path selfExe();
std::filesystem::path onPath(const std::string& program);

// SVG → PNG next to it when a rasteriser exists (figures/rasterize.h); returns the tool used or
// "" (and why in `why`).
std::string svgToPng(const std::filesystem::path& svg, const std::filesystem::path& png, int w, int h,
                     std::string& why);

}  // namespace p3ds::bench
