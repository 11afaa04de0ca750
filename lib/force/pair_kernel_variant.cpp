// The pair kernel of one instruction set (platform/isa_variant.h): compiled for the baseline and for each
// x86-64 level, each compilation exporting only its own pair_kernels_<level>(). pair_kernel_impl.h sits in an
// anonymous namespace, so nothing compiled here for a wider level can stand in for the baseline's.
#include <cmath>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include "force/pair_kernel.h"
#include "math/compact_table.h"
#include "math/split_conversions.h"
#include "platform/isa_variant.h"
#include "platform/loop_hints.h"
#include "rng/philox.h"

namespace {
#include "force/pair_kernel_impl.h"
}  // namespace

namespace fpk {
PairKernelPicker FPK_ISA_NAME(pair_kernels)() { return kernel_for; }
}  // namespace fpk
