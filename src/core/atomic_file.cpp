#include "core/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <mutex>

namespace p3ds {
namespace fs = std::filesystem;

namespace {

// Temporaries that exist right now, for the signal handler: a fixed table (no allocation, no
// lock in the handler; unlink() is async-signal-safe). A slot is 0 free, 1 being filled,
// 2 live; the handler removes the live ones. Paths longer than the buffer, or more than
// kSlots temporaries at once, are not covered (they are still removed on a normal exit path).
constexpr int kSlots = 256;
struct TempSlot {
  std::atomic<int> state{0};
  char path[PATH_MAX] = {};
};
// Constant-initialised (zero pages in .bss, no start-up code): untouched pages cost nothing.
constinit TempSlot g_slots[kSlots];

extern "C" void removeTemporariesAndReraise(int sig) {
  const int saved = errno;
  for (TempSlot& s : g_slots)
    if (s.state.load(std::memory_order_acquire) == 2) ::unlink(s.path);
  errno = saved;
  // The default action, so that the exit status still says "killed by SIGTERM".
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

// On the first temporary: SIGINT, SIGTERM and SIGHUP remove every live temporary and then
// take their default action. A signal the process ignores (nohup) or already handles is left
// alone.
void installCleanupHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction old {};
      if (::sigaction(sig, nullptr, &old) != 0 || (old.sa_flags & SA_SIGINFO) || old.sa_handler != SIG_DFL)
        continue;
      struct sigaction sa {};
      sa.sa_handler = removeTemporariesAndReraise;
      sigemptyset(&sa.sa_mask);
      for (int other : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&sa.sa_mask, other);
      ::sigaction(sig, &sa, nullptr);
    }
  });
}

int registerTemporary(const std::string& path) {
  if (path.size() >= PATH_MAX) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (g_slots[i].state.compare_exchange_strong(expected, 1, std::memory_order_acq_rel)) {
      std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
      g_slots[i].state.store(2, std::memory_order_release);
      return i;
    }
  }
  return -1;
}

void releaseTemporary(int slot) {
  if (slot >= 0) g_slots[slot].state.store(0, std::memory_order_release);
}

}  // namespace

bool sameFile(const fs::path& a, const fs::path& b) {
  struct stat sa {
  }, sb{};
  if (::stat(a.c_str(), &sa) != 0 || ::stat(b.c_str(), &sb) != 0) return false;
  return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

AtomicFile::AtomicFile(fs::path destination, const std::vector<fs::path>& inputs)
    : dest_(std::move(destination)) {
  for (const auto& in : inputs) {
    if (sameFile(in, dest_)) {
      error_ = "refusing to overwrite the input " + in.string();
      return;
    }
  }
  fs::path dir = dest_.parent_path();
  if (dir.empty()) dir = ".";
  // The handler must know the temporary before it exists: a signal between creating the file
  // and registering its name would leave it behind. So the name is chosen here (the process id
  // and a per-process counter make it unique among live processes), registered, and only then
  // created with O_EXCL. A signal in between unlinks a name that does not exist yet: harmless.
  // An existing file of that name can only be a leftover of a dead process with the same id;
  // the next counter value is tried.
  installCleanupHandlers();
  static std::atomic<unsigned> counter{0};
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string name = ".";
    name += dest_.filename().string();
    name += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter.fetch_add(1));
    temp_ = dir / name;
    slot_ = registerTemporary(temp_.string());
    fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd_ >= 0) return;
    const int err = errno;
    releaseTemporary(slot_);
    slot_ = -1;
    if (err != EEXIST) {
      temp_.clear();
      error_ = "cannot create a file in " + dir.string() + ": " + std::strerror(err);
      return;
    }
  }
  temp_.clear();
  error_ = "cannot create a file in " + dir.string() + ": every temporary name is taken";
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !temp_.empty()) ::unlink(temp_.c_str());
  releaseTemporary(slot_);
}

bool AtomicFile::write(std::span<const uint8_t> bytes) {
  if (!ok()) return false;
  const uint8_t* p = bytes.data();
  size_t left = bytes.size();
  while (left > 0) {
    ssize_t n = ::write(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      error_ = "cannot write " + dest_.string() + ": " + std::strerror(errno);
      return false;
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  return true;
}

bool AtomicFile::write(const std::string& text) {
  return write(std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

bool AtomicFile::commit() {
  if (!ok()) return false;
  if (::close(fd_) != 0) {
    fd_ = -1;
    error_ = "cannot write " + dest_.string() + ": " + std::strerror(errno);
    return false;
  }
  fd_ = -1;
  if (::rename(temp_.c_str(), dest_.c_str()) != 0) {
    error_ = "cannot write " + dest_.string() + ": " + std::strerror(errno);
    return false;
  }
  committed_ = true;
  // A signal between the rename and here unlinks a name that no longer exists: harmless.
  releaseTemporary(slot_);
  slot_ = -1;
  return true;
}

std::string writeFileAtomic(const fs::path& path, std::span<const uint8_t> bytes,
                            const std::vector<fs::path>& inputs) {
  AtomicFile f(path, inputs);
  if (!f.write(bytes) || !f.commit()) return f.error();
  return {};
}

std::string writeFileAtomic(const fs::path& path, const std::string& text,
                            const std::vector<fs::path>& inputs) {
  return writeFileAtomic(
      path, std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text.data()), text.size()), inputs);
}

}  // namespace p3ds
