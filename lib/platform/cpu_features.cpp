#include "platform/cpu_features.h"

#include <cstdlib>
#include <cstring>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <cpuid.h>
#endif

namespace fpk {

namespace {

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))

bool bit(unsigned reg, int k) { return (reg >> k) & 1u; }

// XCR0, the register state the OS saves on a context switch: without it, wide registers may not be used even
// where cpuid lists them. xgetbv as an instruction, so no -mxsave is needed to name it.
unsigned long long xcr0() {
  unsigned lo = 0, hi = 0;
  __asm__ volatile("xgetbv" : "=a"(lo), "=d"(hi) : "c"(0));
  return (static_cast<unsigned long long>(hi) << 32) | lo;
}

X86Levels read_levels() {
  X86Levels l;
  // __get_cpuid and __get_cpuid_count return 0 (and leave the registers alone) for a leaf the CPU lacks.
  unsigned a = 0, b = 0, c1 = 0, d = 0;
  if (!__get_cpuid(1, &a, &b, &c1, &d)) return l;
  unsigned b7 = 0, c7 = 0, d7 = 0;
  if (!__get_cpuid_count(7, 0, &a, &b7, &c7, &d7)) return l;
  unsigned c81 = 0;
  if (!__get_cpuid(0x80000001u, &a, &b, &c81, &d)) return l;
  // x86-64-v2: SSE3, SSSE3, SSE4.1, SSE4.2, POPCNT, CMPXCHG16B, LAHF/SAHF.
  const bool v2 = bit(c1, 0) && bit(c1, 9) && bit(c1, 19) && bit(c1, 20) && bit(c1, 23) && bit(c1, 13) && bit(c81, 0);
  const bool osxsave = bit(c1, 27);
  const unsigned long long xcr = osxsave ? xcr0() : 0;
  const bool ymm_state = (xcr & 0x6u) == 0x6u;     // SSE and AVX state
  const bool zmm_state = (xcr & 0xe6u) == 0xe6u;   // and opmask, ZMM_Hi256, Hi16_ZMM
  const bool avx = bit(c1, 28), fma = bit(c1, 12), movbe = bit(c1, 22), f16c = bit(c1, 29);
  const bool bmi1 = bit(b7, 3), avx2 = bit(b7, 5), bmi2 = bit(b7, 8), lzcnt = bit(c81, 5);
  l.v3 = v2 && osxsave && ymm_state && avx && avx2 && bmi1 && bmi2 && f16c && fma && lzcnt && movbe;
  const bool avx512f = bit(b7, 16), avx512dq = bit(b7, 17), avx512cd = bit(b7, 28), avx512bw = bit(b7, 30),
             avx512vl = bit(b7, 31);
  l.v4 = l.v3 && zmm_state && avx512f && avx512bw && avx512cd && avx512dq && avx512vl;
  return l;
}

#else

X86Levels read_levels() { return X86Levels(); }

#endif

}  // namespace

X86Levels x86_levels_of_this_cpu() { return read_levels(); }

const X86Levels& x86_levels() {
  static const X86Levels levels = [] {
    X86Levels l = read_levels();
    const char* cap = std::getenv("FPK_KERNEL_LEVEL");
    if (cap && std::strcmp(cap, "baseline") == 0) l.v3 = l.v4 = false;
    if (cap && std::strcmp(cap, "x86-64-v3") == 0) l.v4 = false;
    return l;
  }();
  return levels;
}

}  // namespace fpk
