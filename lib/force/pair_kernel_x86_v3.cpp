// The pair kernel compiled for x86-64-v3 (CMake sets -march for this file on x86-64).
#include <cmath>

#include "force/pair_kernel.h"
#include "math/compact_table.h"
#include "math/split_conversions.h"
#include "platform/loop_hints.h"
#include "rng/philox.h"

#if defined(FPK_KERNEL_X86_V3)
#include <immintrin.h>
#endif

#if defined(FPK_KERNEL_X86_V3)
namespace {
#include "force/pair_kernel_impl.h"
}  // namespace

namespace fpk {
PairRangeKernel pair_kernel_x86_v3(int uniform_n, bool noise, bool one_type, bool offsets, bool energy) {
  return kernel_for(uniform_n, noise, one_type, offsets, energy);
}
}  // namespace fpk
#endif
