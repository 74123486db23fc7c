// `phong3ds bench` driver: runs the parts, writes their tables, the machine and summary.md.
#include "bench/bench.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include "bench/parts.h"
#include "core/atomic_file.h"

#if defined(P3DS_BENCH_HAVE_FIGURES)
#include "figures/rasterize.h"
#endif

extern char** environ;

namespace p3ds::bench {

const std::vector<std::string>& partNames() {
  static const std::vector<std::string> names = {"render", "parse", "convert", "rays", "skips", "look"};
  return names;
}

const std::vector<std::string>& defaultPartNames() {
  static const std::vector<std::string> names = {"render", "parse", "convert", "rays", "skips"};
  return names;
}

void Context::say(const std::string& line) const {
  if (!opt.quiet) std::fprintf(stderr, "bench: %s\n", line.c_str());
}

bool Context::write(PartOutput& po, const std::string& name, const std::string& text) const {
  const std::string e = writeFileAtomic(out / name, text);
  if (!e.empty()) {
    diag.error(name, e);
    write_failed = true;
    return false;
  }
  po.files.push_back(name);
  return true;
}

double timeMedian(int reps, const std::function<void()>& f, int warmup) {
  for (int i = 0; i < warmup; ++i) f();
  std::vector<double> t;
  for (int i = 0; i < std::max(reps, 1); ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    t.push_back(secondsSince(t0));
  }
  return median(t);
}

std::vector<std::filesystem::path> corpusFiles(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> out;
  std::error_code ec;
  if (dir.empty() || !std::filesystem::is_directory(dir, ec)) return out;
  for (auto it = std::filesystem::recursive_directory_iterator(dir, ec);
       !ec && it != std::filesystem::end(it); it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    std::string ext = it->path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    if (ext == ".3ds") out.push_back(it->path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::filesystem::path corpusDir(const BenchOptions& opt) {
  std::error_code ec;
  if (!opt.corpus_dir.empty())
    return std::filesystem::is_directory(opt.corpus_dir, ec) ? opt.corpus_dir : std::filesystem::path();
  const std::filesystem::path d = "../shared/corpus";
  return std::filesystem::is_directory(d, ec) ? d : std::filesystem::path();
}

ProcessRun runProcess(const std::vector<std::string>& argv, const std::vector<std::string>& extra_env,
                      const std::filesystem::path& stderr_file) {
  ProcessRun r;
  if (argv.empty()) return r;
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::vector<std::string> env_store;
  for (char** e = environ; e && *e; ++e) env_store.emplace_back(*e);
  for (const auto& e : extra_env) env_store.push_back(e);
  std::vector<char*> env;
  for (auto& e : env_store) env.push_back(e.data());
  env.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  if (stderr_file.empty())
    posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  else
    posix_spawn_file_actions_addopen(&fa, 2, stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), env.data());
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) return r;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return r;
  }
  r.seconds = secondsSince(t0);
  r.pid = pid;
  if (WIFEXITED(status))
    r.status = WEXITSTATUS(status);
  else if (WIFSIGNALED(status))
    r.status = 128 + WTERMSIG(status);
  return r;
}

std::filesystem::path selfExe() {
  std::error_code ec;
  auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : p;
}

std::filesystem::path onPath(const std::string& program) {
  if (program.find('/') != std::string::npos) return access(program.c_str(), X_OK) == 0 ? program : "";
  const char* path = std::getenv("PATH");
  if (!path) return {};
  std::stringstream ss(path);
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    if (dir.empty()) continue;
    const std::filesystem::path p = std::filesystem::path(dir) / program;
    if (access(p.c_str(), X_OK) == 0) return p;
  }
  return {};
}

std::string svgToPng(const std::filesystem::path& svg, const std::filesystem::path& png, int w, int h,
                     std::string& why) {
#if defined(P3DS_BENCH_HAVE_FIGURES)
  const auto r = figures::rasterizeSvg(svg, png, w, h);
  if (!r.error.empty()) {
    why = r.error;
    return "";
  }
  return r.tool;
#else
  (void)svg, (void)png, (void)w, (void)h;
  why = "built without the figures module: SVG only";
  return "";
#endif
}

namespace {

std::string firstLine(const std::string& path, const std::string& key) {
  std::ifstream f(path);
  std::string line;
  while (std::getline(f, line))
    if (line.rfind(key, 0) == 0) {
      const auto c = line.find(':');
      if (c != std::string::npos) {
        std::string v = line.substr(c + 1);
        v.erase(0, v.find_first_not_of(" \t"));
        return v;
      }
    }
  return "";
}

std::string machineText() {
  std::string s = "## Machine\n\n";
  s += "- CPU: " + firstLine("/proc/cpuinfo", "model name") + " (" +
       std::to_string(std::thread::hardware_concurrency()) + " hardware threads)\n";
  const std::string flags = firstLine("/proc/cpuinfo", "flags");
  std::string simd;
  for (const char* f : {"avx2", "avx512f", "fma"})
    if ((" " + flags + " ").find(std::string(" ") + f + " ") != std::string::npos)
      simd += std::string(simd.empty() ? "" : ", ") + f;
  s += "- SIMD: " + (simd.empty() ? std::string("none of avx2/avx512f/fma") : simd) + "\n";
  s += "- Memory: " + firstLine("/proc/meminfo", "MemTotal") + "\n";
  std::ifstream la("/proc/loadavg");
  std::string load;
  std::getline(la, load);
  s += "- Load average at the end of the run: " + load + "\n";
#if defined(__VERSION__)
  s += std::string("- Compiler: ") + __VERSION__ + "\n";
#endif
  return s + "\n";
}

}  // namespace

int runBench(const BenchOptions& opt, Diagnostics& diag) {
  std::vector<std::string> parts = opt.parts.empty() ? defaultPartNames() : opt.parts;
  for (const auto& p : parts)
    if (std::find(partNames().begin(), partNames().end(), p) == partNames().end()) {
      diag.error("parts", "unknown part '" + p + "' (render, parse, convert, rays, skips, look)");
      return kExitUsage;
    }
  std::error_code ec;
  std::filesystem::create_directories(opt.out_dir, ec);
  if (ec || !std::filesystem::is_directory(opt.out_dir)) {
    diag.error(opt.out_dir.string(), "cannot create the output folder: " + ec.message());
    return kExitWriteFailed;
  }
  const std::filesystem::path tmp = opt.out_dir / ".bench-tmp";
  std::filesystem::create_directories(tmp, ec);
  Context c{opt, opt.out_dir, tmp, diag};
  const auto t_all = std::chrono::steady_clock::now();
  std::string summary = "# phong3ds bench results\n\n";
  summary += "Command: `" + (opt.command_line.empty() ? std::string("phong3ds bench") : opt.command_line) +
             "`" + (opt.quick ? " (quick mode: reduced sizes, not the documented figures)" : "") + "\n\n";
  std::vector<std::string> headlines;
  bool all_ok = true;
  PartOutput summary_files;
  for (const auto& p : parts) {
    PartOutput po;
    const auto t0 = std::chrono::steady_clock::now();
    c.say("part " + p + " ...");
    bool ok = false;
    if (p == "render")
      ok = partRender(c, po);
    else if (p == "parse")
      ok = partParse(c, po);
    else if (p == "convert")
      ok = partConvert(c, po);
    else if (p == "rays")
      ok = partRays(c, po);
    else if (p == "skips")
      ok = partSkips(c, po);
    else if (p == "look")
      ok = partLook(c, po);
    const double sec = secondsSince(t0);
    all_ok = all_ok && ok;
    std::string md, tsv;
    for (const auto& t : po.tables) {
      md += t.markdown();
      tsv += "# " + t.title + "\n" + t.tsv() + "\n";
    }
    if (!po.tables.empty()) {
      c.write(po, p + ".md", md);
      c.write(po, p + ".tsv", tsv);
    }
    summary += "## " + p + (ok ? "" : " (FAILED: see the messages)") + " — " + fmtFixed(sec, 1) + " s\n\n";
    for (const auto& h : po.headlines) summary += "- " + h + "\n";
    if (!po.headlines.empty()) summary += "\n";
    summary += md;
    if (!po.files.empty()) {
      summary += "Files:";
      for (const auto& f : po.files) summary += " `" + f + "`";
      summary += "\n\n";
    }
    for (const auto& h : po.headlines) headlines.push_back(p + ": " + h);
    c.say("part " + p + (ok ? " done" : " FAILED") + " in " + fmtFixed(sec, 1) + " s");
  }
  const double total = secondsSince(t_all);
  summary += machineText();
  summary += "Total bench time: " + fmtFixed(total, 1) + " s\n";
  c.write(summary_files, "summary.md", summary);
  std::filesystem::remove_all(tmp, ec);
  if (!opt.quiet) {
    for (const auto& h : headlines) std::printf("%s\n", h.c_str());
    std::printf("bench: %.1f s, results in %s\n", total, (opt.out_dir / "summary.md").string().c_str());
  }
  if (c.write_failed) return kExitWriteFailed;
  return all_ok && !diag.hasErrors() ? kExitOk : kExitBadInput;
}

}  // namespace p3ds::bench
