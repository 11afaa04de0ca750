// ThreadPool::run_stealing and run_chunks: every chunk runs once, whichever thread takes them, and a thread that
// finishes its own share takes the others' (work stealing).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "parallel/thread_pool.h"

namespace fpk {
namespace {

TEST(ThreadPool, ChunksCoverEveryElementOnceOnAnyThreadCount) {
  for (int threads : {1, 2, 3}) {
    ThreadPool pool(threads);
    for (size_t n : {size_t{0}, size_t{1}, size_t{5}, size_t{1000}}) {
      std::vector<int> seen(n, 0);
      std::atomic<bool> bad_thread{false};
      pool.run_chunks(n, [&](size_t lo, size_t hi, int t) {
        if (t < 0 || t >= threads || lo >= hi || hi > n) bad_thread = true;
        for (size_t i = lo; i < hi; ++i) ++seen[i];  // chunks are disjoint: no two threads touch one element
      });
      EXPECT_FALSE(bad_thread) << threads << " threads, n " << n;
      EXPECT_EQ(seen, std::vector<int>(n, 1)) << threads << " threads, n " << n;
    }
  }
}

TEST(ThreadPool, StealingRunsEveryChunkOfEveryOwnerOnce) {
  for (int threads : {1, 2, 3}) {
    ThreadPool pool(threads);
    for (uint32_t per_thread : {0u, 1u, 7u}) {
      std::vector<std::atomic<int>> seen(static_cast<size_t>(threads) * per_thread);
      std::atomic<bool> bad{false};
      pool.run_stealing(per_thread, [&](int owner, uint32_t c, int t) {
        if (owner < 0 || owner >= threads || c >= per_thread || t < 0 || t >= threads) bad = true;
        else ++seen[static_cast<size_t>(owner) * per_thread + c];
      });
      EXPECT_FALSE(bad) << threads << " threads, " << per_thread << " per thread";
      for (size_t k = 0; k < seen.size(); ++k) EXPECT_EQ(seen[k].load(), 1) << threads << " threads, chunk " << k;
    }
  }
}

// Thread 0's chunks are slow: the other thread must take some of them once its own are done (tried a few
// times: on a loaded machine the second thread may not get a core during one 32 ms pass).
TEST(ThreadPool, AThreadThatFinishesFirstTakesTheOthersChunks) {
  ThreadPool pool(2);
  const size_t n = 2 * ThreadPool::kChunks * 10;
  size_t first_half_by_1 = 0;
  for (int attempt = 0; attempt < 20 && first_half_by_1 == 0; ++attempt) {
    std::vector<int> by(n, -1);
    pool.run_chunks(n, [&](size_t lo, size_t hi, int t) {
      if (lo < n / 2) std::this_thread::sleep_for(std::chrono::milliseconds(2));
      for (size_t i = lo; i < hi; ++i) by[i] = t;
    });
    for (size_t i = 0; i < n / 2; ++i) first_half_by_1 += by[i] == 1;
    EXPECT_EQ(by[0], 0);  // the owner starts at the front of its share
    for (int t : by) ASSERT_GE(t, 0);
  }
  EXPECT_GT(first_half_by_1, 0u);
}

}  // namespace
}  // namespace fpk
