#include "core/progress.h"

#include <unistd.h>

#include <cstdio>

namespace p3ds {

Progress::Progress(std::string label, size_t total, bool quiet)
    : label_(std::move(label)), total_(total), enabled_(!quiet && ::isatty(STDERR_FILENO) && total > 0) {}

Progress::~Progress() { finish(); }

void Progress::advance(size_t n) {
  done_.fetch_add(n, std::memory_order_relaxed);
  if (enabled_) draw();
}

void Progress::draw() {
  std::lock_guard<std::mutex> lock(mu_);
  if (finished_) return;
  size_t done = done_.load(std::memory_order_relaxed);
  int permille = static_cast<int>(done >= total_ ? 1000 : done * 1000 / total_);
  if (permille == last_permille_) return;
  last_permille_ = permille;
  constexpr int kWidth = 30;
  int filled = permille * kWidth / 1000;
  std::string bar(static_cast<size_t>(filled), '#');
  bar.append(static_cast<size_t>(kWidth - filled), '.');
  std::fprintf(stderr, "\r%s [%s] %3d%% (%zu/%zu)", label_.c_str(), bar.c_str(), permille / 10, done, total_);
  std::fflush(stderr);
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mu_);
  if (enabled_ && !finished_ && last_permille_ >= 0) std::fprintf(stderr, "\n");
  finished_ = true;
}

}  // namespace p3ds
