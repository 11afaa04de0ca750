// Kernels built once per instruction set, picked once per process: the one way fillerpack uses SIMD beyond
// the baseline (docs/architecture.md, "Instruction sets").
//
// A per-ISA source (FPK_PER_ISA_SOURCES in lib/CMakeLists.txt) is compiled for the baseline and, on x86-64,
// again for each level the compiler knows, with -march=x86-64-v3 or -v4 and FPK_ISA_X86_V3 or FPK_ISA_X86_V4
// defined. It exports one function per compilation, named by FPK_ISA_NAME (name_baseline, name_x86_v3, name_x86_v4),
// which returns the kernels of that compilation; everything else in it has internal linkage and it calls no
// inline function of external linkage (a copy compiled for a wider level could stand in for the baseline's
// at link time: CTest isa_variants_share_no_symbols checks the objects). Its caller takes the widest built
// one the CPU runs with FPK_WIDEST_ISA, so FPK_KERNEL_LEVEL (platform/cpu_features.h) caps every kernel at
// once and one machine runs them all in tests.
#pragma once

#include "platform/cpu_features.h"

#if defined(FPK_ISA_X86_V4)
#define FPK_ISA_NAME(name) name##_x86_v4
#elif defined(FPK_ISA_X86_V3)
#define FPK_ISA_NAME(name) name##_x86_v3
#else
#define FPK_ISA_NAME(name) name##_baseline
#endif

// FPK_BUILT_X86_V3 / FPK_BUILT_X86_V4: the core's per-ISA sources were also compiled for that level.
#if defined(FPK_BUILT_X86_V4)
#define FPK_IF_BUILT_X86_V4(...) __VA_ARGS__
#else
#define FPK_IF_BUILT_X86_V4(...)
#endif
#if defined(FPK_BUILT_X86_V3)
#define FPK_IF_BUILT_X86_V3(...) __VA_ARGS__
#else
#define FPK_IF_BUILT_X86_V3(...)
#endif

// Declares the per-ISA functions `Type name_<level>()` that were built.
#define FPK_DECLARE_PER_ISA(Type, name) \
  Type name##_baseline();               \
  FPK_IF_BUILT_X86_V3(Type name##_x86_v3();) FPK_IF_BUILT_X86_V4(Type name##_x86_v4();)

// The value of the widest built name_<level>() that x86_levels() allows.
#define FPK_WIDEST_ISA(name)                                                            \
  ([] {                                                                                 \
    FPK_IF_BUILT_X86_V4(if (::fpk::x86_levels().v4) return name##_x86_v4();)          \
    FPK_IF_BUILT_X86_V3(if (::fpk::x86_levels().v3) return name##_x86_v3();)          \
    return name##_baseline();                                                           \
  }())
