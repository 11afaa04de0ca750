// The pair kernel compiled for the baseline instruction set.
#include <cmath>

#include "force/pair_kernel.h"
#include "math/compact_table.h"
#include "math/split_conversions.h"
#include "platform/loop_hints.h"
#include "rng/philox.h"

namespace {
#include "force/pair_kernel_impl.h"
}  // namespace

namespace fpk {
PairRangeKernel pair_kernel_generic(int uniform_n, bool noise, bool one_type, bool offsets, bool energy) {
  return kernel_for(uniform_n, noise, one_type, offsets, energy);
}
}  // namespace fpk
