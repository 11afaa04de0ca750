#include "force/pair_kernel.h"

namespace fpk {

PairRangeKernel pair_kernel_generic(int uniform_n, bool noise, bool one_type, bool offsets, bool energy);
#if defined(FPK_KERNEL_X86_V3)
PairRangeKernel pair_kernel_x86_v3(int uniform_n, bool noise, bool one_type, bool offsets, bool energy);
#endif
#if defined(FPK_KERNEL_X86_V4)
PairRangeKernel pair_kernel_x86_v4(int uniform_n, bool noise, bool one_type, bool offsets, bool energy);
#endif

namespace {

enum class Isa { Generic, X86V3, X86V4 };

Isa best_isa() {
#if defined(FPK_KERNEL_X86_V4)
  if (__builtin_cpu_supports("x86-64-v4")) return Isa::X86V4;
#endif
#if defined(FPK_KERNEL_X86_V3)
  if (__builtin_cpu_supports("x86-64-v3")) return Isa::X86V3;
#endif
  return Isa::Generic;
}

}  // namespace

PairRangeKernel pair_kernel_for(int uniform_n, bool noise, bool one_type, bool offsets, bool energy) {
  switch (best_isa()) {
#if defined(FPK_KERNEL_X86_V4)
    case Isa::X86V4:
      return pair_kernel_x86_v4(uniform_n, noise, one_type, offsets, energy);
#endif
#if defined(FPK_KERNEL_X86_V3)
    case Isa::X86V3:
      return pair_kernel_x86_v3(uniform_n, noise, one_type, offsets, energy);
#endif
    default:
      return pair_kernel_generic(uniform_n, noise, one_type, offsets, energy);
  }
}

const char* pair_kernel_isa() {
  switch (best_isa()) {
    case Isa::X86V4:
      return "x86-64-v4 (AVX-512)";
    case Isa::X86V3:
      return "x86-64-v3 (AVX2)";
    default:
      return "baseline";
  }
}

}  // namespace fpk
