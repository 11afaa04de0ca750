// scan_runs() (distance_kernels.h) with AVX-512, compiled for x86-64-v4 (CMake sets -march for this file): the
// distance, the body and range tests and the compaction of each run of candidates in a single pass, eight
// at a time, the accepted slots compressed in a register and stored as a whole vector. The same selects
// and products as run_distances (the selects skipped where they change no bit), so the list holds exactly
// the same pairs.
#include "neighbor/distance_kernels.h"

#if defined(FPK_ISA_X86_V4)
#include <immintrin.h>

#include <type_traits>

namespace fpk {

size_t scan_runs_x86_v4(const RunScan& r, const SlotRun* runs, size_t nruns, uint32_t* out) {
  const __m512d one = _mm512_set1_pd(1.0), half = _mm512_set1_pd(0.5), minus_half = _mm512_set1_pd(-0.5);
  const __m512d box2 = _mm512_set1_pd(r.box2);
  const __m512d sxi = _mm512_set1_pd(r.sxi), syi = _mm512_set1_pd(r.syi), szi = _mm512_set1_pd(r.szi);
  const __m512d cut2_one = _mm512_set1_pd(r.cut2[0]);
  const __m256i body_i = _mm256_set1_epi32(r.body_i);
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  // Locals, not r.*: the vector store may alias anything, so fields read through r would be reloaded.
  const double* const fx = r.fx;
  const double* const fy = r.fy;
  const double* const fz = r.fz;
  const int32_t* const body_of = r.body;
  const int32_t* const type_of = r.type;
  const double* const cut2_row = r.cut2;
  // d > 0.5 ? d - 1 : d, then d < -0.5 ? d + 1 : d (run_distances' nearest_image)
  auto nearest = [&](__m512d d) {
    d = _mm512_mask_sub_pd(d, _mm512_cmp_pd_mask(d, half, _CMP_GT_OQ), d, one);
    return _mm512_mask_add_pd(d, _mm512_cmp_pd_mask(d, minus_half, _CMP_LT_OQ), d, one);
  };
  size_t m = 0;
  // One loop per kind of run: with images, or without (SlotRun::image), where the selects change no bit.
  auto scan = [&](auto images, size_t lo, size_t count) __attribute__((always_inline)) {
    for (size_t k = 0; k < count; k += 8) {
      const size_t base = lo + k;
      const __mmask8 live = count - k >= 8 ? static_cast<__mmask8>(0xFF) : static_cast<__mmask8>((1u << (count - k)) - 1u);
      __m512d dx = _mm512_sub_pd(sxi, _mm512_maskz_loadu_pd(live, fx + base));
      __m512d dy = _mm512_sub_pd(syi, _mm512_maskz_loadu_pd(live, fy + base));
      __m512d dz = _mm512_sub_pd(szi, _mm512_maskz_loadu_pd(live, fz + base));
      if constexpr (decltype(images)::value) {
        dx = nearest(dx);
        dy = nearest(dy);
        dz = nearest(dz);
      }
      const __m512d r2 =
          _mm512_mul_pd(_mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)), _mm512_mul_pd(dz, dz)), box2);
      const __m256i body = _mm256_maskz_loadu_epi32(live, body_of + base);
      const __mmask8 other = _mm256_mask_cmpneq_epi32_mask(live, body, body_i);
      __m512d cut2 = cut2_one;
      if (type_of) {
        const __m256i type = _mm256_maskz_loadu_epi32(live, type_of + base);
        cut2 = _mm512_mask_i32gather_pd(_mm512_setzero_pd(), other, type, cut2_row, 8);
      }
      const __mmask8 in = _mm512_mask_cmp_pd_mask(other, r2, cut2, _CMP_LT_OQ);
      const __m256i slot = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(base)), lane);
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + m), _mm256_maskz_compress_epi32(in, slot));
      m += static_cast<size_t>(__builtin_popcount(static_cast<unsigned>(in)));
    }
  };
  for (size_t run = 0; run < nruns; ++run) {
    const size_t lo = runs[run].lo, count = runs[run].hi > lo ? runs[run].hi - lo : 0;
    if (runs[run].image) scan(std::true_type{}, lo, count);
    else scan(std::false_type{}, lo, count);
  }
  return m;
}

}  // namespace fpk
#endif
