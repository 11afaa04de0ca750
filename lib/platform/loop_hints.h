// Loop hints in each compiler's spelling. They only tell the vectoriser that a loop's iterations do not
// depend on each other through memory; no IEEE operation changes (no reassociation), so no result does.
#pragma once

#if defined(__clang__)
#define FPK_IVDEP _Pragma("clang loop vectorize(assume_safety)")
#elif defined(__GNUC__)
#define FPK_IVDEP _Pragma("GCC ivdep")
#else
#define FPK_IVDEP
#endif
