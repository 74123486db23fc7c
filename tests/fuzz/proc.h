#pragma once
// Runs a program with stdin from /dev/null and stdout/stderr to files, killing it after a
// timeout (posix_spawn + waitpid polling). For the executable mutation test and the hardening
// tests.
#include <filesystem>
#include <string>
#include <vector>

namespace p3ds::fuzz {

struct RunResult {
  int exit_code = -1;      // -1 when killed by a signal or not started
  int signal = 0;          // the signal that ended it, 0 if it exited
  bool timed_out = false;  // killed (SIGKILL) after the timeout
  bool started = false;
  double seconds = 0;
  std::string describe() const;  // "exit 2", "signal 6", "timeout"
};

// argv[0] must be a path. `kill_after` > 0 sends SIGTERM after that many seconds (to test an
// interrupted run); the timeout then sends SIGKILL.
RunResult runProcess(const std::vector<std::string>& argv, const std::filesystem::path& out,
                     const std::filesystem::path& err, double timeout, double kill_after = 0);

size_t countLines(const std::filesystem::path& p, std::string* first = nullptr);
std::string slurpText(const std::filesystem::path& p);

}  // namespace p3ds::fuzz
