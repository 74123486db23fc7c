#pragma once
// A progress bar on stderr, drawn only when stderr is a terminal and not quiet.
#include <atomic>
#include <cstddef>
#include <mutex>
#include <string>

namespace p3ds {

class Progress {
 public:
  Progress(std::string label, size_t total, bool quiet);
  ~Progress();
  void advance(size_t n = 1);  // thread-safe
  void finish();

 private:
  void draw();
  std::string label_;
  size_t total_;
  std::atomic<size_t> done_{0};
  bool enabled_;
  bool finished_ = false;
  std::mutex mu_;
  int last_permille_ = -1;
};

}  // namespace p3ds
