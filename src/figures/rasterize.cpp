// Runs rsvg-convert or headless Chromium without a shell (posix_spawn, argv as given), with a
// time limit, and moves the result into place atomically.
#include "figures/rasterize.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string_view>
#include <thread>
#include <vector>

#include "core/atomic_file.h"
#include "core/file.h"

extern char** environ;

namespace p3ds::figures {

namespace fs = std::filesystem;

std::string findOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  const std::string_view p = path ? path : "/usr/bin:/bin";
  size_t start = 0;
  while (start <= p.size()) {
    size_t end = p.find(':', start);
    if (end == std::string_view::npos) end = p.size();
    // An empty PATH entry means the current folder.
    const fs::path dir = end > start ? fs::path(p.substr(start, end - start)) : fs::path(".");
    const fs::path candidate = dir / program;
    std::error_code ec;
    if (::access(candidate.c_str(), X_OK) == 0 && fs::is_regular_file(candidate, ec))
      return candidate.string();
    start = end + 1;
  }
  return {};
}

std::string availableSvgRasterizer() {
  const char* forced = std::getenv("P3DS_SVG_RASTERIZER");
  if (forced && *forced) {
    const std::string f = forced;
    if (f == "none") return {};
    return findOnPath(f).empty() ? std::string() : f;
  }
  if (!findOnPath("rsvg-convert").empty()) return "rsvg-convert";
  if (!findOnPath("chromium").empty()) return "chromium";
  return {};
}

namespace {

// Runs argv with stdout to `stdout_file` (or /dev/null) and stderr to /dev/null. Returns "" when
// the program exited 0 within `timeout`.
std::string run(const std::vector<std::string>& argv, const std::string& stdout_file,
                std::chrono::seconds timeout) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, stdout_file.empty() ? "/dev/null" : stdout_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) return argv[0] + ": could not start";
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  for (;;) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0) return argv[0] + ": wait failed";
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return argv[0] + ": timed out";
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return argv[0] + ": failed (exit status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
           ")";
  return {};
}

// A private temporary folder (removed by the destructor).
struct TempDir {
  fs::path path;
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "p3ds-raster-XXXXXX").string();
    if (::mkdtemp(tmpl.data())) path = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    if (!path.empty()) fs::remove_all(path, ec);
  }
};

bool looksLikePng(const std::vector<uint8_t>& b) {
  static const uint8_t sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return b.size() > 8 && std::equal(sig, sig + 8, b.begin());
}

}  // namespace

RasterizeResult rasterizeSvg(const fs::path& svg, const fs::path& png, int width, int height) {
  RasterizeResult res;
  res.tool = availableSvgRasterizer();
  if (res.tool.empty()) {
    res.error = "no SVG renderer found (install rsvg-convert from Debian librsvg2-bin, or chromium)";
    return res;
  }
  TempDir tmp;
  if (tmp.path.empty()) {
    res.error = "cannot create a temporary folder";
    return res;
  }
  std::error_code ec;
  const fs::path abs_svg = fs::absolute(svg, ec);
  const fs::path out = tmp.path / "out.png";
  std::string err;
  if (res.tool == "rsvg-convert") {
    err = run({"rsvg-convert", "--format=png", "--output=" + out.string(), abs_svg.string()}, {},
              std::chrono::seconds(60));
  } else {
    // Chromium renders the SVG document at the window size; a fresh profile keeps it stateless.
    const fs::path profile = tmp.path / "profile";
    err = run({"chromium", "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
               "--disable-background-networking", "--disable-component-update", "--disable-sync",
               "--hide-scrollbars", "--user-data-dir=" + profile.string(),
               "--window-size=" + std::to_string(width) + "," + std::to_string(height),
               "--screenshot=" + out.string(), "file://" + abs_svg.string()},
              {}, std::chrono::seconds(90));
  }
  if (!err.empty()) {
    res.error = err + " rendering " + svg.string();
    return res;
  }
  std::vector<uint8_t> bytes;
  std::string read_err;
  if (!readFile(out, bytes, read_err) || !looksLikePng(bytes)) {
    res.error = res.tool + " produced no PNG for " + svg.string();
    return res;
  }
  if (auto e = writeFileAtomic(png, bytes, {svg}); !e.empty()) res.error = e;
  return res;
}

}  // namespace p3ds::figures
