// The client of the p3ds-texconv helper (see texconv.h): posix_spawn (no fork of a process that
// may run conversion threads), one pipe for the helper's stdout, read to its end, then parsed.
#include "image/texconv.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/companion.h"

extern char** environ;

namespace fs = std::filesystem;

namespace p3ds {
namespace {

// P3DS_TEXCONV_REL_DIR (the helper relative to the installed executables) and
// P3DS_TEXCONV_BUILD_DIR (where the build puts it) come from src/image/CMakeLists.txt.
constexpr const char* kHelperFile = "p3ds-texconv";

bool executable(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

}  // namespace

fs::path texconvHelper(std::string* why) {
  const std::vector<fs::path> candidates =
      companionCandidates("P3DS_TEXCONV", kHelperFile, P3DS_TEXCONV_REL_DIR, P3DS_TEXCONV_BUILD_DIR);
  std::string tried;
  for (const fs::path& c : candidates) {
    if (executable(c)) return c;
    tried += (tried.empty() ? "" : ", ") + c.string();
  }
  if (why)
    *why = std::string("the image converter ") + kHelperFile + " was not found (looked at " + tried +
           "; set P3DS_TEXCONV to its path)";
  return {};
}

std::vector<TexconvResult> convertTexturesWithHelper(const std::vector<fs::path>& files) {
  std::vector<TexconvResult> results(files.size());
  if (files.empty()) return results;
  auto failAll = [&](const std::string& why) {
    for (TexconvResult& r : results)
      if (!r.ok && r.error.empty()) r.error = why;
    return results;
  };
  std::string why;
  const fs::path helper = texconvHelper(&why);
  if (helper.empty()) return failAll(why);

  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    return failAll(std::string("cannot create a pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);  // dup2 clears FD_CLOEXEC
  std::vector<std::string> args = {helper.string()};
  for (const fs::path& f : files) args.push_back(f.string());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, helper.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  if (rc != 0) {
    ::close(fds[0]);
    return failAll("cannot start " + helper.string() + ": " + std::strerror(rc));
  }
  std::vector<uint8_t> out;
  uint8_t buf[65536];
  for (;;) {
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    out.insert(out.end(), buf, buf + n);
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }

  size_t pos = 0;
  auto line = [&](std::string& l) {
    const auto* nl = static_cast<const uint8_t*>(std::memchr(out.data() + pos, '\n', out.size() - pos));
    if (!nl) return false;
    const size_t end = static_cast<size_t>(nl - out.data());
    l.assign(reinterpret_cast<const char*>(out.data()) + pos, end - pos);
    pos = end + 1;
    return true;
  };
  for (TexconvResult& r : results) {
    std::string l;
    if (pos >= out.size() || !line(l)) break;
    if (l.rfind("error ", 0) == 0) {
      r.error = l.substr(6);
      continue;
    }
    if (l.rfind("ok ", 0) != 0) break;
    char* end = nullptr;
    const unsigned long long bytes = std::strtoull(l.c_str() + 3, &end, 10);
    if (!end || *end != ' ' || bytes > out.size() - pos) break;
    const std::string rest = end + 1;
    const size_t tab = rest.find('\t');
    r.format = rest.substr(0, tab);
    r.warning = tab == std::string::npos ? std::string() : rest.substr(tab + 1);
    r.png.assign(out.begin() + static_cast<std::ptrdiff_t>(pos),
                 out.begin() + static_cast<std::ptrdiff_t>(pos + bytes));
    pos += static_cast<size_t>(bytes);
    r.ok = true;
  }
  const bool exited_ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  return failAll(helper.string() + (exited_ok ? " gave no answer for this file"
                                    : WIFSIGNALED(status)
                                        ? " was killed by signal " + std::to_string(WTERMSIG(status))
                                        : " failed (exit " + std::to_string(WEXITSTATUS(status)) + ")"));
}

}  // namespace p3ds
