#include "parallel/thread_pool.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace fpk {

namespace {

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#else
  std::this_thread::yield();
#endif
}

// About 100 us of spinning (then as long again yielding) before a worker sleeps: longer than the gap
// between the run() calls of one step, short enough that an idle pool does not burn a core.
constexpr int kSpinRounds = 20000;

}  // namespace

ThreadPool::ThreadPool(int threads) : claims_(new ChunkClaim[threads > 1 ? threads : 1]) {
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this, i] { worker_loop(i); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_.store(true);
    generation_.fetch_add(1);
  }
  start_cv_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ThreadPool::run(const std::function<void(int)>& task) {
  if (workers_.empty()) {
    task(0);
    return;
  }
  task_ = &task;
  pending_.store(static_cast<int>(workers_.size()), std::memory_order_relaxed);
  {
    // The lock orders the publication against a worker that is about to sleep (it re-checks the
    // generation under the same lock), so no wake-up is lost.
    std::lock_guard<std::mutex> lock(mutex_);
    generation_.fetch_add(1, std::memory_order_release);
  }
  if (sleepers_.load(std::memory_order_acquire) > 0) start_cv_.notify_all();
  task(0);
  // Spin, then yield: on a machine with more runnable threads than cores a descheduled worker must get
  // the core back instead of watching this thread spin.
  for (int spins = 0; pending_.load(std::memory_order_acquire) != 0; ++spins) {
    if (spins < kSpinRounds) cpu_relax();
    else std::this_thread::yield();
  }
  task_ = nullptr;
}

void ThreadPool::run_stealing(uint32_t per_thread, const std::function<void(int, uint32_t, int)>& fn) {
  const int parts = size();
  if (parts == 1) {
    for (uint32_t c = 0; c < per_thread; ++c) fn(0, c, 0);
    return;
  }
  for (int t = 0; t < parts; ++t) claims_[t].reset(per_thread);
  run([&](int t) {
    for (long c; (c = claims_[t].take_front()) >= 0;) fn(t, static_cast<uint32_t>(c), t);
    for (int u = (t + 1) % parts; u != t; u = (u + 1) % parts)
      for (long c; (c = claims_[u].take_back()) >= 0;) fn(u, static_cast<uint32_t>(c), t);
  });
}

void ThreadPool::run_chunks(size_t n, const std::function<void(size_t, size_t, int)>& fn) {
  if (size() == 1) {
    if (n > 0) fn(0, n, 0);
    return;
  }
  run_stealing(kChunks, [&](int owner, uint32_t c, int t) {
    const auto [lo, hi] = range(n, owner);
    const size_t from = lo + (hi - lo) * c / kChunks, to = lo + (hi - lo) * (c + 1) / kChunks;
    if (from < to) fn(from, to, t);
  });
}

void ThreadPool::worker_loop(int index) {
  unsigned long seen = 0;
  for (;;) {
    for (int spins = 0; generation_.load(std::memory_order_acquire) == seen && spins < 2 * kSpinRounds; ++spins) {
      if (spins < kSpinRounds) cpu_relax();
      else std::this_thread::yield();
    }
    if (generation_.load(std::memory_order_acquire) == seen) {
      std::unique_lock<std::mutex> lock(mutex_);
      sleepers_.fetch_add(1);
      start_cv_.wait(lock, [&] { return generation_.load(std::memory_order_acquire) != seen; });
      sleepers_.fetch_sub(1);
    }
    seen = generation_.load(std::memory_order_acquire);
    if (stop_.load()) return;
    (*task_)(index);
    pending_.fetch_sub(1, std::memory_order_acq_rel);
  }
}

}  // namespace fpk
