#pragma once
// Where the reader's bytes come from: a span in memory (read3ds: the fuzzers, the tests, any
// caller holding the bytes), or an open file read on demand with pread (read3dsFile).
//
// From a file, the reader asks only for what it decodes: a chunk header, a small chunk, an array.
// Headers and small fields come through a window of kWindow bytes read at the position asked
// for (one pread serves the headers and small chunks that follow); an array of kWindow bytes or
// more goes straight from the file into its destination vector, so a full read copies each byte
// once and a materials-only read of a 100 MB file reads a few dozen windows. Reading a file this
// way instead of mapping it: on the VMs this project runs on, the first access to each 4 KB page
// of a mapping costs ~9 µs (and a page-cache fault maps up to 16 pages at once, ~0.2 ms), while
// a pread of one window costs ~3 µs (docs/PERFORMANCE.md, "Scale"). A file that shrinks while it
// is read makes failed() true (the reader then reports a read error); no signal, no overrun.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace p3ds {

class ByteSource {
 public:
  static constexpr size_t kWindow = 4096;

  explicit ByteSource(std::span<const uint8_t> bytes) : mem_(bytes), size_(bytes.size()), in_memory_(true) {}
  // fd stays owned by the caller; size is the file's size when opened (fstat).
  ByteSource(int fd, uint64_t size) : fd_(fd), size_(size) {}

  uint64_t size() const { return size_; }
  bool failed() const { return failed_; }

  // A pointer to the n bytes at pos, valid until the next call; null when they lie past the end
  // or cannot be read (then failed() is true).
  const uint8_t* at(uint64_t pos, size_t n) {
    if (pos > size_ || n > size_ - pos) return nullptr;
    if (in_memory_) return mem_.data() + pos;
    if (pos < wbase_ || pos + n > wbase_ + win_.size()) {
      if (!load(pos, n)) return nullptr;
    }
    return win_.data() + (pos - wbase_);
  }
  // Copies the n bytes at pos into dst; false when they lie past the end or cannot be read.
  bool copy(uint64_t pos, size_t n, void* dst);

 private:
  bool load(uint64_t pos, size_t n);
  bool readAt(uint64_t pos, size_t n, uint8_t* dst);

  std::span<const uint8_t> mem_;
  int fd_ = -1;
  uint64_t size_ = 0;
  bool in_memory_ = false;
  bool failed_ = false;
  std::vector<uint8_t> win_;  // the file's bytes [wbase_, wbase_ + win_.size())
  uint64_t wbase_ = 0;
};

}  // namespace p3ds
