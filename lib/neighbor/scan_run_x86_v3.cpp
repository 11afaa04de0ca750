// scan_runs() (distance_kernels.h) with AVX2, compiled for x86-64-v3 (CMake sets -march for this file): as
// scan_run_x86_v4.cpp, four candidates at a time, the accepted slots moved to the front by vpermd
// (math/compact_table.h) and stored as a whole vector. The same selects and products as run_distances (the
// selects skipped where they change no bit), so the list holds exactly the same pairs.
#include "neighbor/distance_kernels.h"

#if defined(FPK_ISA_X86_V3)
#include <immintrin.h>

#include <type_traits>

#include "math/compact_table.h"

namespace fpk {

size_t scan_runs_x86_v3(const RunScan& r, const SlotRun* runs, size_t nruns, uint32_t* out) {
  const __m256d one = _mm256_set1_pd(1.0), half = _mm256_set1_pd(0.5), minus_half = _mm256_set1_pd(-0.5);
  const __m256d box2 = _mm256_set1_pd(r.box2);
  const __m256d sxi = _mm256_set1_pd(r.sxi), syi = _mm256_set1_pd(r.syi), szi = _mm256_set1_pd(r.szi);
  const __m256d cut2_one = _mm256_set1_pd(r.cut2[0]);
  const __m128i body_i = _mm_set1_epi32(r.body_i);
  const __m128i lane = _mm_setr_epi32(0, 1, 2, 3);
  // Locals, not r.*: the vector store may alias anything, so fields read through r would be reloaded.
  const double* const fx = r.fx;
  const double* const fy = r.fy;
  const double* const fz = r.fz;
  const int32_t* const body_of = r.body;
  const int32_t* const type_of = r.type;
  const double* const cut2_row = r.cut2;
  // d > 0.5 ? d - 1 : d, then d < -0.5 ? d + 1 : d (run_distances' nearest_image)
  auto nearest = [&](__m256d d) {
    d = _mm256_blendv_pd(d, _mm256_sub_pd(d, one), _mm256_cmp_pd(d, half, _CMP_GT_OQ));
    return _mm256_blendv_pd(d, _mm256_add_pd(d, one), _mm256_cmp_pd(d, minus_half, _CMP_LT_OQ));
  };
  size_t m = 0;
  // One loop per kind of run: with images, or without (SlotRun::image), where the selects change no bit.
  auto scan = [&](auto images, size_t lo, size_t count) __attribute__((always_inline)) {
    for (size_t k = 0; k < count; k += 4) {
      const size_t base = lo + k;
      const int left = count - k >= 4 ? 4 : static_cast<int>(count - k);
      const __m128i live = _mm_cmpgt_epi32(_mm_set1_epi32(left), lane);
      const __m256i live64 = _mm256_cvtepi32_epi64(live);
      __m256d dx = _mm256_sub_pd(sxi, _mm256_maskload_pd(fx + base, live64));
      __m256d dy = _mm256_sub_pd(syi, _mm256_maskload_pd(fy + base, live64));
      __m256d dz = _mm256_sub_pd(szi, _mm256_maskload_pd(fz + base, live64));
      if constexpr (decltype(images)::value) {
        dx = nearest(dx);
        dy = nearest(dy);
        dz = nearest(dz);
      }
      const __m256d sum =
          _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)), _mm256_mul_pd(dz, dz));
      const __m256d r2 = _mm256_mul_pd(sum, box2);
      const __m128i body = _mm_maskload_epi32(body_of + base, live);
      const __m128i other = _mm_andnot_si128(_mm_cmpeq_epi32(body, body_i), live);
      const __m256d other64 = _mm256_castsi256_pd(_mm256_cvtepi32_epi64(other));
      __m256d cut2 = cut2_one;
      if (type_of) {
        const __m128i type = _mm_maskload_epi32(type_of + base, other);
        cut2 = _mm256_mask_i32gather_pd(_mm256_setzero_pd(), cut2_row, type, other64, 8);
      }
      const int in = _mm256_movemask_pd(_mm256_and_pd(_mm256_cmp_pd(r2, cut2, _CMP_LT_OQ), other64));
      const __m256i perm = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(kCompact4.w32[in]));
      const __m128i slot = _mm_add_epi32(_mm_set1_epi32(static_cast<int>(base)), lane);
      const __m128i kept = _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(_mm256_castsi128_si256(slot), perm));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(out + m), kept);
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
