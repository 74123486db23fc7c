#include "core/file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace p3ds {

namespace {

struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

FileStatus fail(FileStatus::Kind kind, int sys_errno, std::vector<uint8_t>& out, uint64_t size = 0) {
  out.clear();
  return {kind, sys_errno, size};
}

}  // namespace

FileStatus readWholeFile(const std::filesystem::path& path, std::vector<uint8_t>& out, uint64_t max_bytes) {
  using Kind = FileStatus::Kind;
  out.clear();
  const Fd f{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (f.fd < 0) {
    const int e = errno;
    return fail(e == ENOENT ? Kind::NoSuchFile : e == EISDIR ? Kind::IsDirectory : Kind::CannotOpen, e, out);
  }
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) return fail(Kind::ReadFailed, errno, out);
  if (S_ISDIR(st.st_mode)) return fail(Kind::IsDirectory, EISDIR, out);
  const bool regular = S_ISREG(st.st_mode);
  if (regular) {
    const auto size = static_cast<uint64_t>(st.st_size);
    if (size > max_bytes) return fail(Kind::TooLarge, 0, out, size);
    out.resize(static_cast<size_t>(size));
  }
  size_t got = 0;
  for (;;) {
    if (got == out.size()) {
      if (regular) break;
      if (got >= max_bytes) {
        // One byte more than the limit tells a stream that ends exactly at it from a longer one.
        uint8_t probe;
        ssize_t n;
        do n = ::read(f.fd, &probe, 1);
        while (n < 0 && errno == EINTR);
        if (n < 0) return fail(Kind::ReadFailed, errno, out);
        if (n == 0) break;
        return fail(Kind::TooLarge, 0, out, got + 1);
      }
      out.resize(
          static_cast<size_t>(std::min<uint64_t>(std::max<size_t>(got * 2, size_t{1} << 16), max_bytes)));
    }
    const ssize_t n = ::read(f.fd, out.data() + got, out.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return fail(Kind::ReadFailed, errno, out);
    if (n == 0) {
      if (regular) return fail(Kind::ReadFailed, 0, out);  // shrank while being read
      break;
    }
    got += static_cast<size_t>(n);
  }
  out.resize(got);
  return {Kind::Ok, 0, got};
}

bool readFile(const std::filesystem::path& path, std::vector<uint8_t>& out, std::string& error,
              uint64_t max_bytes) {
  const FileStatus s = readWholeFile(path, out, max_bytes);
  switch (s.kind) {
    case FileStatus::Kind::Ok:
      return true;
    case FileStatus::Kind::IsDirectory:
      error = "is a directory";
      break;
    case FileStatus::Kind::NoSuchFile:
    case FileStatus::Kind::CannotOpen:
      error = std::string("cannot open: ") + std::strerror(s.sys_errno);
      break;
    case FileStatus::Kind::TooLarge:
      error = "file of " + std::to_string(s.size) + " bytes is larger than the limit of " +
              std::to_string(max_bytes);
      break;
    case FileStatus::Kind::ReadFailed:
      error = "cannot read";
      break;
  }
  return false;
}

}  // namespace p3ds
