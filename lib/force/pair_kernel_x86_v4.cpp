// The pair kernel compiled for x86-64-v4 (CMake sets -march for this file on x86-64).
#include <cmath>

#if defined(FPK_KERNEL_X86_V4)
#include <immintrin.h>
#endif

#include "force/pair_kernel.h"
#include "math/compact_table.h"
#include "math/split_conversions.h"
#include "platform/loop_hints.h"
#include "rng/philox.h"

#if defined(FPK_KERNEL_X86_V4)
namespace {
#include "force/pair_kernel_impl.h"
}  // namespace

namespace fpk {
PairRangeKernel pair_kernel_x86_v4(int uniform_n, bool noise, bool one_type, bool offsets, bool energy) {
  return kernel_for(uniform_n, noise, one_type, offsets, energy);
}
}  // namespace fpk
#endif
