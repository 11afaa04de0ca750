// The sphere slots in a new order (the neighbour list's cell order): every per-slot array is permuted alike.
#pragma once

#include <cstdint>
#include <vector>

#include "parallel/thread_pool.h"

namespace fpk {

// Slot k of v takes what slot order[k] held. scratch is any vector of the same type: it is left with v's old
// storage, so that one scratch serves a run of arrays without allocating for each.
template <class T>
void reorder_slots(std::vector<T>& v, const std::vector<uint32_t>& order, std::vector<T>& scratch, ThreadPool* pool) {
  const size_t n = order.size();
  scratch.resize(n);
  parallel_ranges(pool, n, [&](size_t lo, size_t hi) {
    for (size_t k = lo; k < hi; ++k) scratch[k] = v[order[k]];
  });
  v.swap(scratch);
}

}  // namespace fpk
