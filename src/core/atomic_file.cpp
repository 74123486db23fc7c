#include "core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace p3ds {
namespace fs = std::filesystem;

bool sameFile(const fs::path& a, const fs::path& b) {
  struct stat sa {}, sb {};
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
  std::string name = ".";
  name += dest_.filename().string();
  name += ".tmp-XXXXXX";
  std::string tmpl = (dir / name).string();
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  fd_ = ::mkstemp(buf.data());
  if (fd_ < 0) {
    error_ = "cannot create a file in " + dir.string() + ": " + std::strerror(errno);
    return;
  }
  temp_ = buf.data();
  ::fchmod(fd_, 0644);
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !temp_.empty()) ::unlink(temp_.c_str());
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
  return true;
}

std::string writeFileAtomic(const fs::path& path, std::span<const uint8_t> bytes, const std::vector<fs::path>& inputs) {
  AtomicFile f(path, inputs);
  if (!f.write(bytes) || !f.commit()) return f.error();
  return {};
}

std::string writeFileAtomic(const fs::path& path, const std::string& text, const std::vector<fs::path>& inputs) {
  return writeFileAtomic(path, std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text.data()), text.size()), inputs);
}

bool readFile(const fs::path& path, std::vector<uint8_t>& out, std::string& error, uint64_t max_bytes) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    error = "is a directory";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = std::string("cannot open: ") + std::strerror(errno);
    return false;
  }
  in.seekg(0, std::ios::end);
  std::streamoff size = in.tellg();
  if (size < 0) {
    error = "cannot read";
    return false;
  }
  if (static_cast<uint64_t>(size) > max_bytes) {
    error = "file of " + std::to_string(size) + " bytes is larger than the limit of " + std::to_string(max_bytes);
    return false;
  }
  in.seekg(0, std::ios::beg);
  out.resize(static_cast<size_t>(size));
  if (size > 0 && !in.read(reinterpret_cast<char*>(out.data()), size)) {
    error = "cannot read";
    return false;
  }
  return true;
}

}  // namespace p3ds
