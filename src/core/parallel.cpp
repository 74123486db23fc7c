#include "core/parallel.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#define P3DS_HAVE_MM_PAUSE 1
#endif

namespace p3ds {

int resolveThreads(int requested) {
  const int n = requested > 0 ? requested : static_cast<int>(std::thread::hardware_concurrency());
  return std::clamp(n, 1, 256);
}

struct WorkerPool::Impl {
  static constexpr std::chrono::microseconds kSpin{1000};

  std::vector<std::thread> threads;
  std::mutex m;
  std::condition_variable start, done;
  const std::function<void(int)>* job = nullptr;  // guarded by m
  int in_job = 0;                                 // guarded by m
  bool open = false;                              // guarded by m: the current job may be entered
  std::atomic<uint64_t> generation{0};            // written under m, polled without it
  std::atomic<bool> stop{false};

  void loop(int tid) {
    uint64_t seen = 0;
    for (;;) {
      // Poll first: a job that follows within kSpin is taken without a sleep and a wake-up.
      const auto until = std::chrono::steady_clock::now() + kSpin;
      for (int i = 0;
           generation.load(std::memory_order_acquire) == seen && !stop.load(std::memory_order_relaxed); ++i) {
#ifdef P3DS_HAVE_MM_PAUSE
        _mm_pause();
#endif
        if ((i & 63) == 63 && std::chrono::steady_clock::now() > until) break;
      }
      const std::function<void(int)>* j;
      {
        std::unique_lock<std::mutex> lock(m);
        start.wait(lock, [&] { return stop.load() || generation.load() != seen; });
        if (stop.load()) return;
        seen = generation.load();
        if (!open) continue;
        j = job;
        ++in_job;
      }
      (*j)(tid);
      std::lock_guard<std::mutex> lock(m);
      if (--in_job == 0) done.notify_one();
    }
  }
};

WorkerPool::WorkerPool(int threads) : threads_(std::max(threads, 1)) {
  if (threads_ == 1) return;
  impl_ = std::make_unique<Impl>();
  Impl& I = *impl_;
  for (int t = 1; t < threads_; ++t) I.threads.emplace_back([&I, t] { I.loop(t); });
}

WorkerPool::~WorkerPool() {
  if (!impl_) return;
  Impl& I = *impl_;
  {
    std::lock_guard<std::mutex> lock(I.m);
    I.stop.store(true);
  }
  I.start.notify_all();
  for (auto& th : I.threads) th.join();
}

void WorkerPool::run(const std::function<void(int)>& job) {
  if (!impl_) {
    job(0);
    return;
  }
  Impl& I = *impl_;
  {
    std::lock_guard<std::mutex> lock(I.m);
    I.job = &job;
    I.open = true;
    I.generation.fetch_add(1, std::memory_order_release);
  }
  I.start.notify_all();
  job(0);
  std::unique_lock<std::mutex> lock(I.m);
  I.open = false;  // from now on a worker that wakes up skips this job
  I.done.wait(lock, [&I] { return I.in_job == 0; });
  I.job = nullptr;
}

void WorkerPool::parallelFor(size_t n, size_t chunk, const std::function<void(size_t, size_t)>& body) {
  chunk = std::max<size_t>(chunk, 1);
  if (threads_ == 1 || n <= chunk) {
    if (n > 0) body(0, n);
    return;
  }
  std::atomic<size_t> next{0};
  const std::function<void(int)> job = [&](int) {
    for (;;) {
      const size_t b = next.fetch_add(chunk, std::memory_order_relaxed);
      if (b >= n) break;
      body(b, std::min(n, b + chunk));
    }
  };
  run(job);
}

}  // namespace p3ds
