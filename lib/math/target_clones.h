// FPK_CLONES: compile a function with plain loops for AVX-512, AVX2 and the baseline, and let the loader pick
// the widest the CPU runs (target_clones, on x86-64 Linux). Only for loops whose every lane does the same IEEE
// operations as the scalar code (no -ffast-math reassociation is ever allowed), so each clone gives the same bits.
// GCC gets the micro-architecture levels x86-64-v4 / x86-64-v3; clang 14 gets feature names, because its
// resolver tests an arch= clone against the CPU's model, not its features, and so runs the baseline clone on
// every CPU.
#pragma once

#if defined(__x86_64__) && defined(__linux__) && defined(__clang__) && __clang_major__ >= 14
#define FPK_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#elif defined(__x86_64__) && defined(__linux__) && defined(__GNUC__) && !defined(__clang__)
#define FPK_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define FPK_CLONES
#endif
