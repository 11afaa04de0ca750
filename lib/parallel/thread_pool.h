// A fixed set of std::thread workers that run one task per thread and wait for
// all of them. Work is partitioned by the caller into index ranges (the pair loop's
// by the threads' measured speeds), and all shared sums are integers, so neither
// the number of threads nor the split ever changes a result.
//
// A step calls run() several times, each a few tens of microseconds of work at
// N = 4000: waking a worker through a condition variable costs about as much.
// Workers therefore spin on an atomic generation counter for a while (with a
// pause instruction) before they fall back to sleeping on the condition variable.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace fpk {

class ThreadPool {
 public:
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  // Calls task(t) for t = 0 .. size()-1, t = 0 on the calling thread; returns when all are done.
  // The task must not throw (record errors and report them after run()).
  void run(const std::function<void(int)>& task);

 private:
  void worker_loop(int index);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_cv_;
  const std::function<void(int)>* task_ = nullptr;
  std::atomic<unsigned long> generation_{0};
  std::atomic<int> pending_{0};
  std::atomic<int> sleepers_{0};
  std::atomic<bool> stop_{false};
};

// fn(lo, hi) on n * t / T .. n * (t + 1) / T for each of the T threads (all of [0, n) without a pool). The same
// ranges every call, so a thread keeps touching the same data from phase to phase.
template <class F>
void parallel_ranges(ThreadPool* pool, size_t n, const F& fn) {
  if (!pool || pool->size() == 1) {
    fn(size_t{0}, n);
    return;
  }
  const size_t parts = static_cast<size_t>(pool->size());
  pool->run([&](int t) {
    const size_t k = static_cast<size_t>(t);
    fn(n * k / parts, n * (k + 1) / parts);
  });
}

}  // namespace fpk
