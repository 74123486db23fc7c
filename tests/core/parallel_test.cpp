// core/parallel.h: every item of a parallelFor is done exactly once, on any thread count, over
// many jobs in a row (the adaptive sampler's pattern), and run() includes the caller.
#include "core/parallel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace p3ds {
namespace {

TEST(Parallel, ResolveThreads) {
  EXPECT_EQ(resolveThreads(3), 3);
  EXPECT_EQ(resolveThreads(1000), 256);
  const unsigned hw = std::thread::hardware_concurrency();
  EXPECT_EQ(resolveThreads(0), hw == 0 ? 1 : std::min<int>(static_cast<int>(hw), 256));
  EXPECT_EQ(resolveThreads(-5), resolveThreads(0));
}

TEST(Parallel, EveryItemOnceOnAnyThreadCount) {
  for (int threads : {1, 2, 4, 7}) {
    WorkerPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    for (size_t n : {size_t{0}, size_t{1}, size_t{5}, size_t{1000}, size_t{100003}}) {
      for (size_t chunk : {size_t{1}, size_t{7}, size_t{4096}}) {
        std::vector<std::atomic<int>> seen(n);
        pool.parallelFor(n, chunk, [&](size_t b, size_t e) {
          ASSERT_LT(b, e);
          ASSERT_LE(e, n);
          if (threads > 1) {  // one thread: body(0, n) at once
            ASSERT_LE(e - b, chunk);
          }
          for (size_t i = b; i < e; ++i) seen[i].fetch_add(1);
        });
        for (size_t i = 0; i < n; ++i)
          ASSERT_EQ(seen[i].load(), 1)
              << threads << " threads, n " << n << ", chunk " << chunk << ", item " << i;
      }
    }
  }
}

TEST(Parallel, ManyShortJobsInARow) {
  WorkerPool pool(3);
  std::atomic<long> sum{0};
  for (int j = 0; j < 2000; ++j)
    pool.parallelFor(64, 1, [&](size_t b, size_t e) { sum += static_cast<long>(e - b); });
  EXPECT_EQ(sum.load(), 2000L * 64);
}

TEST(Parallel, RunIncludesTheCallerAndDistinctIndices) {
  WorkerPool pool(4);
  std::vector<std::atomic<int>> by_index(4);
  std::atomic<bool> caller_was_zero{false};
  const auto me = std::this_thread::get_id();
  pool.run([&](int t) {
    ASSERT_GE(t, 0);
    ASSERT_LT(t, 4);
    by_index[static_cast<size_t>(t)].fetch_add(1);
    if (t == 0 && std::this_thread::get_id() == me) caller_was_zero = true;
  });
  EXPECT_TRUE(caller_was_zero.load());
  EXPECT_EQ(by_index[0].load(), 1);
  for (int t = 1; t < 4; ++t)
    EXPECT_LE(by_index[static_cast<size_t>(t)].load(), 1);  // a late worker may skip a job
}

}  // namespace
}  // namespace p3ds
