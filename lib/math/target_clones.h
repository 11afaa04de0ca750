// FPK_CLONES: compile a function with plain loops for x86-64-v4 (AVX-512), x86-64-v3 (AVX2) and the baseline,
// and let the loader pick the widest the CPU runs (GCC target_clones). Only for loops whose every lane does the
// same IEEE operations as the scalar code (no -ffast-math reassociation is ever allowed), so each clone gives
// the same bits.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__)
#define FPK_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define FPK_CLONES
#endif
