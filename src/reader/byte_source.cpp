#include "reader/byte_source.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace p3ds {

bool ByteSource::readAt(uint64_t pos, size_t n, uint8_t* dst) {
  size_t got = 0;
  while (got < n) {
    const ssize_t k = ::pread(fd_, dst + got, n - got, static_cast<off_t>(pos + got));
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) {  // an I/O error, or the file is shorter than when it was opened
      failed_ = true;
      return false;
    }
    got += static_cast<size_t>(k);
  }
  return true;
}

bool ByteSource::load(uint64_t pos, size_t n) {
  const size_t len = static_cast<size_t>(std::min<uint64_t>(std::max(n, kWindow), size_ - pos));
  win_.resize(len);
  wbase_ = pos;
  if (readAt(pos, len, win_.data())) return true;
  win_.clear();
  return false;
}

bool ByteSource::copy(uint64_t pos, size_t n, void* dst) {
  if (n == 0) return true;
  if (pos > size_ || n > size_ - pos) return false;
  if (in_memory_) {
    std::memcpy(dst, mem_.data() + pos, n);
    return true;
  }
  if (pos >= wbase_ && pos + n <= wbase_ + win_.size()) {
    std::memcpy(dst, win_.data() + (pos - wbase_), n);
    return true;
  }
  if (n >= kWindow) return readAt(pos, n, static_cast<uint8_t*>(dst));
  const uint8_t* p = at(pos, n);
  if (!p) return false;
  std::memcpy(dst, p, n);
  return true;
}

}  // namespace p3ds
