#pragma once
// The project's one worker pool: threads started once and reused for any number of jobs (the
// tracer's rows and the adaptive sampler's per-pixel loops, 3ds2gltf's files in tree mode).
//
// A job is run on the calling thread (index 0) and on every worker (1 … threads − 1) that
// enters it; each takes work from a shared counter until none is left, so a worker that enters
// late, or not at all, leaves nothing undone. run() returns when every thread that entered the
// job has left it: a worker that wakes only after the caller has finished (its core was busy)
// skips that job, so a late worker never delays a short job on a loaded machine. Between jobs a
// worker polls for the next one for up to 1 ms, then sleeps on a condition variable: jobs that
// follow each other within a few hundred microseconds (adaptive passes) start without a wake-up,
// which takes far longer than that for a sleeping vCPU in a VM.
#include <cstddef>
#include <functional>
#include <memory>

namespace p3ds {

// The thread count for a request: `requested` if > 0, else every core
// (std::thread::hardware_concurrency, 1 if unknown); clamped to [1, 256].
int resolveThreads(int requested);

class WorkerPool {
 public:
  // `threads` ≥ 1 threads in all, the caller's included: threads − 1 workers are started.
  explicit WorkerPool(int threads);
  ~WorkerPool();  // stops and joins the workers (no job may be running)
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return threads_; }

  // job(thread index) on the caller (index 0) and on each worker that enters the job; returns
  // when all that entered are done. Not reentrant: one job at a time, from one thread.
  void run(const std::function<void(int thread)>& job);

  // body(begin, end) over disjoint chunks of `chunk` items (the last one shorter) covering
  // [0, n), taken in order from a shared counter by the threads that enter; returns when all
  // are done. Runs body(0, n) on the caller alone when there is one thread or n ≤ chunk.
  void parallelFor(size_t n, size_t chunk, const std::function<void(size_t begin, size_t end)>& body);

 private:
  struct Impl;
  int threads_ = 1;
  std::unique_ptr<Impl> impl_;  // null with one thread
};

}  // namespace p3ds
