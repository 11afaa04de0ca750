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
#include <memory>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "parallel/chunk_claim.h"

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

  // Thread t's part [first, second) of a job over n elements: n t / T .. n (t + 1) / T, or, for a job over as
  // many elements as the split last given to prefer_split() covers, that split. The pair loop's split (by its
  // threads' measured speeds) is the simulation's preferred one: every pass over the spheres then gives each
  // thread the spheres whose forces and list it wrote, and a line that the other core wrote costs several times
  // one from the thread's own cache (32000 spheres, 2 threads: with the two halves of those passes swapped
  // between the threads, the drift took three times as long on both).
  std::pair<size_t, size_t> range(size_t n, int t) const {
    if (preferred_.size() == workers_.size() + 2 && preferred_.back() == n) return {preferred_[t], preferred_[t + 1]};
    const size_t parts = workers_.size() + 1, k = static_cast<size_t>(t);
    return {n * k / parts, n * (k + 1) / parts};
  }
  // bounds[0] = 0 <= bounds[1] <= ... <= bounds[size()] = n, one range per thread; called between run()s.
  void prefer_split(const std::vector<size_t>& bounds) { preferred_ = bounds; }

  // fn(owner, c, t) on thread t, once for each chunk c < per_thread of each thread owner's share: a thread takes
  // its own chunks from the front, then the others' from the back once its own are done (chunk_claim.h).
  void run_stealing(uint32_t per_thread, const std::function<void(int, uint32_t, int)>& fn);

  // fn(lo, hi, t) on thread t for non-empty chunks that cover [0, n) once: each thread's range(n, t) in kChunks
  // chunks, taken as in run_stealing. For passes over independent elements whose per-thread results are exact
  // (integer sums, maxima, flags).
  void run_chunks(size_t n, const std::function<void(size_t, size_t, int)>& fn);
  static constexpr uint32_t kChunks = 16;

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
  std::vector<size_t> preferred_;
  std::unique_ptr<ChunkClaim[]> claims_;
};

// fn(lo, hi) on each thread's ThreadPool::range of [0, n) (all of [0, n) without a pool). The same ranges call
// after call, so a thread keeps touching the same data from phase to phase.
template <class F>
void parallel_ranges(ThreadPool* pool, size_t n, const F& fn) {
  if (!pool || pool->size() == 1) {
    fn(size_t{0}, n);
    return;
  }
  pool->run([&](int t) {
    const std::pair<size_t, size_t> r = pool->range(n, t);
    fn(r.first, r.second);
  });
}

// A per-thread partial result on a cache line of its own: the threads update theirs chunk by chunk.
template <class T>
struct alignas(64) OnOwnLine {
  T value;
};

// fn(lo, hi, t) over chunks of [0, n) on the pool's threads, with work stealing (ThreadPool::run_chunks); all of
// [0, n) on thread 0 without a pool.
template <class F>
void parallel_chunks(ThreadPool* pool, size_t n, const F& fn) {
  if (pool) pool->run_chunks(n, fn);
  else if (n > 0) fn(size_t{0}, n, 0);
}

}  // namespace fpk
