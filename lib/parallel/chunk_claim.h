// Work stealing for loops split between threads: one thread's share of a loop in chunks [0, count), taken by
// its owner from the front and, once they have finished their own, by the other threads from the back. A
// thread slowed for a moment (the host's other work, an interrupt) then holds up the others by one chunk at
// most. Which thread runs a chunk never changes a result: the loops that use it sum in integers or write
// each element once.
#pragma once

#include <atomic>
#include <cstdint>

namespace fpk {

// The untaken chunks [front, back) of one share, packed front << 32 | back; on a cache line of its own, since
// the owner and the thieves write it.
class alignas(64) ChunkClaim {
 public:
  // Before the threads start (their start orders it before their takes).
  void reset(uint32_t count) { range_.store(count, std::memory_order_relaxed); }
  // The next chunk from the front, or -1 when none is left.
  long take_front() {
    uint64_t s = range_.load(std::memory_order_relaxed);
    while ((s >> 32) < (s & 0xFFFFFFFFu))
      if (range_.compare_exchange_weak(s, s + (uint64_t{1} << 32), std::memory_order_relaxed))
        return static_cast<long>(s >> 32);
    return -1;
  }
  // The last untaken chunk, or -1 when none is left.
  long take_back() {
    uint64_t s = range_.load(std::memory_order_relaxed);
    while ((s >> 32) < (s & 0xFFFFFFFFu))
      if (range_.compare_exchange_weak(s, s - 1, std::memory_order_relaxed))
        return static_cast<long>((s & 0xFFFFFFFFu) - 1);
    return -1;
  }

 private:
  std::atomic<uint64_t> range_{0};
};

}  // namespace fpk
