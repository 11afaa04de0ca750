// Which of the x86-64 micro-architecture levels the pair and list kernels are compiled for the CPU and its
// operating system run. Read from cpuid and xgetbv directly, the same under every compiler (GCC's
// __builtin_cpu_supports("x86-64-v3") has no clang spelling), and answering "no" on any other CPU.
#pragma once

namespace fpk {

struct X86Levels {
  bool v3 = false;  // x86-64-v3: AVX, AVX2, BMI1, BMI2, F16C, FMA, LZCNT, MOVBE, and the OS saves the YMM state
  bool v4 = false;  // x86-64-v4: v3 plus AVX512F, AVX512BW, AVX512CD, AVX512DQ, AVX512VL, and the ZMM state
};

// The levels the kernels may use: read once per process; all false where the CPU is not x86-64. The
// environment variable FPK_KERNEL_LEVEL=baseline or x86-64-v3 caps them below what the CPU runs (every level
// gives the same bits; the cap lets one machine verify that for each kernel). Other values are ignored.
const X86Levels& x86_levels();

// The levels the CPU and OS run, without the cap.
X86Levels x86_levels_of_this_cpu();

}  // namespace fpk
