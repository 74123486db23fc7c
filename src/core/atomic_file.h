#pragma once
// Output files that appear whole or not at all.
//
// AtomicFile writes to a temporary file in the destination's folder and renames it into place
// on commit(); destroyed without commit() it removes the temporary, so an interrupted or failed
// run leaves the old file (or none). It refuses a destination that is the same file as one of
// the inputs it was told about (an output never overwrites an input). SIGINT, SIGTERM and SIGHUP
// (unless the process ignores or handles them itself) remove every temporary still open before
// the process dies, so an interrupted run leaves no ".name.tmp-PID-N" behind either.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace p3ds {

class AtomicFile {
 public:
  // Creates "<dir>/.<name>.tmp-<pid>-<n>" (mode 0644 less the umask). On failure ok() is false and error()
  // says why.
  explicit AtomicFile(std::filesystem::path destination,
                      const std::vector<std::filesystem::path>& inputs = {});
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  bool ok() const { return fd_ >= 0 && error_.empty(); }
  const std::string& error() const { return error_; }
  const std::filesystem::path& tempPath() const { return temp_; }
  const std::filesystem::path& destination() const { return dest_; }

  bool write(std::span<const uint8_t> bytes);
  bool write(const std::string& text);
  // Closes and renames over the destination (no fsync: the rename is atomic for readers; a
  // power cut may still lose the new data). Returns false (and removes the temporary) if
  // anything failed.
  bool commit();

 private:
  std::filesystem::path dest_, temp_;
  int fd_ = -1;
  int slot_ = -1;  // entry in the signal handler's table of live temporaries (-1: none)
  bool committed_ = false;
  std::string error_;
};

// Writes bytes to path atomically. Returns an empty string on success, else a one-line reason.
std::string writeFileAtomic(const std::filesystem::path& path, std::span<const uint8_t> bytes,
                            const std::vector<std::filesystem::path>& inputs = {});
std::string writeFileAtomic(const std::filesystem::path& path, const std::string& text,
                            const std::vector<std::filesystem::path>& inputs = {});

// True when a and b name the same existing file (same device and inode).
bool sameFile(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace p3ds
