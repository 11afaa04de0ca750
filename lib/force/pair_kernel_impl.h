// The inner pair loop, included by pair_kernel_variant.cpp, which is compiled once per
// instruction set (platform/isa_variant.h). Everything here has internal linkage
// (the includer wraps it in an anonymous namespace), so no function compiled for
// a wider ISA can stand in for the baseline one at link time.
//
// Three passes, so that the costly one has no branches and vectorises:
//   1. per sphere i, the separations to its list neighbours; the pairs inside their cutoff are
//      compacted (branch-free) into a batch that spans several spheres (AVX-512 with in-register
//      compression where the instruction set has it, scalar otherwise: separations());
//   2. for the batch: r, rhat, pair noise, the force law, fixed-point conversion and range
//      checks (vector: batch_forces);
//   3. the integer sums into the thread's buffers (scalar: batch_sums).
// The arithmetic of a pair is pair_terms() (pair_law.h) and pair_noise() (rng/philox.h) themselves, whose
// vector pass (AVX2) runs Philox's rounds on a vector word type, and the sums are integers, so the passes
// change no bit of the result; tests/force/test_pair_kernel.cpp checks that.
// The includer includes <cmath>, force/pair_kernel.h, math/compact_table.h, math/split_conversions.h,
// platform/loop_hints.h, rng/philox.h and (for AVX2 and AVX-512) <immintrin.h> before the anonymous
// namespace. The functions called here from those headers have internal linkage, so they too are compiled
// for this file's instruction set only.

inline void record_bad_pair(fpk::PairKernelState& ts, uint32_t a, uint32_t b, double r, double f) {
  const uint32_t i = a < b ? a : b, j = a < b ? b : a;
  if (!ts.failed || i < ts.bad_i || (i == ts.bad_i && j < ts.bad_j)) {
    ts.failed = true;
    ts.bad_i = i;
    ts.bad_j = j;
    ts.bad_r = r;
    ts.bad_f = f;
  }
}

// Where AVX2 lacks the vector double <-> int64 conversions (AVX-512DQ has them), the force loop converts with
// math/split_conversions.h: the same bits, and the loop vectorises.
#if defined(__AVX2__) && !defined(__AVX512DQ__)
constexpr bool kSplitConversions = true;
#else
constexpr bool kSplitConversions = false;
#endif

inline __attribute__((always_inline)) int64_t trunc_to_int64(double x) {
  return kSplitConversions ? fpk::trunc_to_int64_split(x) : static_cast<int64_t>(x);
}

// The pairs inside their cutoff, collected over several spheres i so that the force pass runs over enough
// of them to fill vectors (a sphere has only ~6 at the paper's densities, fewer than one AVX-512 vector).
struct Batch {
  uint32_t *i, *j, *c;
  double *dx, *dy, *dz, *r2;
  double* theta;                    // the noise of each pair, where batch_noise draws it
  int64_t *qx, *qy, *qz, *qw, *qe;  // fixed-point force components, virial and energy of each pair
  uint32_t *run_i, *run_end;        // run r: sphere run_i[r]'s pairs end at run_end[r] (one run per sphere i)
};

// One pair: its direction and the terms of the law.
struct PairEval {
  double ex, ey, ez;
  fpk::PairTerms law;
};

// The state a pair's force reads besides its separation (copied to locals so the vectoriser sees no aliasing).
struct PairReads {
  const double *vx, *vy, *vz;
  const uint32_t* id;
  uint64_t seed, step;
  double kappa, random_amplitude;
};

// theta: the pair's noise (fpk::pair_noise), 0 without friction.
template <int N>
inline __attribute__((always_inline)) PairEval eval_pair(const PairReads& a, const fpk::PairCoeff& c, uint32_t i,
                                                         uint32_t j, double dx, double dy, double dz, double r2,
                                                         double theta) {
  const double r = std::sqrt(r2);
  const double inv_r = 1.0 / r;
  const double ex = dx * inv_r, ey = dy * inv_r, ez = dz * inv_r;
  const double rv = ex * (a.vx[i] - a.vx[j]) + ey * (a.vy[i] - a.vy[j]) + ez * (a.vz[i] - a.vz[j]);
  return {ex, ey, ez, fpk::pair_terms<N>(c, r, inv_r, rv, theta, a.kappa, a.random_amplitude)};
}

#if defined(__AVX2__) && !defined(__AVX512F__)
// Without AVX-512, GCC vectorises the noise inside the force loop by packing the 32-bit counter words and
// unpacking them for every 64-bit product (and spills most of it): slower than scalar code. Here the noise of
// the batch gets a pass of its own, four pairs at a time with each counter word in a 64-bit lane, so that a
// product is one vpmuludq. pair_noise's rounds on those words (PhiloxLanes), with signed_odd_split for the
// conversion (exact: math/split_conversions.h): the same doubles.
constexpr bool kNoisePass = true;

// One counter or key word of four pairs, one pair per 64-bit lane, as a word type of Philox's rounds
// (rng/philox.h): a product is one vpmuludq, which reads the low 32 bits of each lane; the high ones may hold
// garbage until the end, where the words are masked. + adds 32-bit words (the key bumps).
struct PhiloxLanes {
  __m256i v;
  PhiloxLanes() = default;
  explicit PhiloxLanes(__m256i w) : v(w) {}
  explicit PhiloxLanes(uint32_t w) : v(_mm256_set1_epi64x(w)) {}
};

inline __attribute__((always_inline)) PhiloxLanes operator^(PhiloxLanes a, PhiloxLanes b) {
  return PhiloxLanes(_mm256_xor_si256(a.v, b.v));
}

inline __attribute__((always_inline)) PhiloxLanes operator+(PhiloxLanes a, PhiloxLanes b) {
  return PhiloxLanes(_mm256_add_epi32(a.v, b.v));
}

inline __attribute__((always_inline)) fpk::PhiloxProduct<PhiloxLanes> mul_hi_lo(uint32_t m, PhiloxLanes c) {
  const __m256i p = _mm256_mul_epu32(c.v, _mm256_set1_epi64x(m));
  return {PhiloxLanes(_mm256_srli_epi64(p, 32)), PhiloxLanes(p)};
}

inline void batch_noise(const fpk::PairKernelArgs& a, const Batch& b, size_t m) {
  const uint32_t* id = a.id;
  const PhiloxLanes k0(static_cast<uint32_t>(a.seed)), k1(static_cast<uint32_t>(a.seed >> 32));
  const PhiloxLanes step0(static_cast<uint32_t>(a.step)), step1(static_cast<uint32_t>(a.step >> 32));
  const __m256i low32 = _mm256_set1_epi64x(0xFFFFFFFF);
  const __m256i even = _mm256_setr_epi32(0, 2, 4, 6, 0, 2, 4, 6);
  const __m128i sign = _mm_set1_epi32(static_cast<int>(0x80000000u));
  auto counters = [&](size_t q) {
    const __m128i ia = _mm_setr_epi32(static_cast<int>(id[b.i[q]]), static_cast<int>(id[b.i[q + 1]]),
                                      static_cast<int>(id[b.i[q + 2]]), static_cast<int>(id[b.i[q + 3]]));
    const __m128i ja = _mm_setr_epi32(static_cast<int>(id[b.j[q]]), static_cast<int>(id[b.j[q + 1]]),
                                      static_cast<int>(id[b.j[q + 2]]), static_cast<int>(id[b.j[q + 3]]));
    return fpk::PhiloxCounter<PhiloxLanes>{step0, step1, PhiloxLanes(_mm256_cvtepu32_epi64(_mm_min_epu32(ia, ja))),
                                           PhiloxLanes(_mm256_cvtepu32_epi64(_mm_max_epu32(ia, ja)))};
  };
  // signed_odd_split(c0, c1): a = (c0 - 2^31) 2^22, b = 2 (c1 >> 11) + 1, from the words' low 32 bits.
  auto store_uniform = [&](const fpk::PhiloxCounter<PhiloxLanes>& v, size_t q) {
    const __m256i tail = _mm256_add_epi64(
        _mm256_slli_epi64(_mm256_srli_epi64(_mm256_and_si256(v.c1.v, low32), 11), 1), _mm256_set1_epi64x(1));
    const __m128i hi32 = _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(v.c0.v, even));
    const __m128i lo32 = _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(tail, even));
    const __m256d av = _mm256_mul_pd(_mm256_cvtepi32_pd(_mm_xor_si128(hi32, sign)), _mm256_set1_pd(0x1p22));
    const __m256d bv = _mm256_cvtepi32_pd(lo32);
    const __m256d u = _mm256_mul_pd(_mm256_mul_pd(_mm256_add_pd(av, bv), _mm256_set1_pd(fpk::kNoiseUnit)),
                                    _mm256_set1_pd(fpk::kNoiseSqrt3));
    _mm256_storeu_pd(b.theta + q, u);
  };
  const size_t m8 = m & ~size_t{7};
  for (size_t q = 0; q < m8; q += 8) {
    // Two groups of four pairs at once: a round's product waits on the one before (about five cycles on
    // Zen 3), so one group alone leaves the multipliers idle.
    fpk::PhiloxCounter<PhiloxLanes> s = counters(q), t = counters(q + 4);
    fpk::philox4x32_10_rounds(k0, k1, s, t);
    store_uniform(s, q);
    store_uniform(t, q + 4);
  }
  for (size_t q = m8; q < m; ++q) b.theta[q] = fpk::pair_noise(a.seed, a.step, id[b.i[q]], id[b.j[q]]);
}
#else
constexpr bool kNoisePass = false;
inline void batch_noise(const fpk::PairKernelArgs&, const Batch&, size_t) {}
#endif

// The virial of a pair that left the fixed-point range (no valid one is below -2^62): the flag that
// batch_sums looks for when a batch has such pairs, and takes out of the virial sum again.
constexpr int64_t kBadPair = INT64_MIN;

struct BatchCounts {
  int heavy = 0, bad = 0;
};

// The force law and its fixed-point conversion for pairs [0, m) of the batch: exactly pair_terms() of
// pair_law.h and the checks of fixed_point.h, lane by lane. A pair out of range is converted as zero (no
// out-of-range float -> integer conversion) and flagged by its virial (kBadPair); the flags are looked at only
// if there is one.
template <int N, bool kNoise, bool kOneType, bool kOffsets, bool kEnergy>
BatchCounts batch_forces(const fpk::PairKernelArgs& a, const Batch& b, size_t m) {
  const fpk::PairCoeff* coeff = a.coeff;
  const double* __restrict ox = a.ox;
  const double* __restrict oy = a.oy;
  const double* __restrict oz = a.oz;
  const uint32_t* __restrict BI = b.i;
  const uint32_t* __restrict BJ = b.j;
  const uint32_t* __restrict BC = b.c;
  const double* __restrict DX = b.dx;
  const double* __restrict DY = b.dy;
  const double* __restrict DZ = b.dz;
  const double* __restrict R2 = b.r2;
  const double* __restrict TH = b.theta;
  int64_t* __restrict QX = b.qx;
  int64_t* __restrict QY = b.qy;
  int64_t* __restrict QZ = b.qz;
  int64_t* __restrict QW = b.qw;
  int64_t* __restrict QE = b.qe;
  const PairReads reads{a.vx, a.vy, a.vz, a.id, a.seed, a.step, a.kappa, a.random_amplitude};
  const double to_fixed = a.force_to_fixed, e_to_fixed = a.energy_to_fixed;
  const double max_f = a.max_pair_force, heavy_f = a.heavy_pair_force, max_e = a.max_pair_energy;
  // 64-bit counts: the loop's narrowest type sets its vectorisation factor (one byte or int would make it 32 or
  // 8 pairs per iteration, each double spread over 8 or 2 registers, and the registers spill).
  int64_t heavy = 0, bad = 0;
FPK_IVDEP
  for (size_t q = 0; q < m; ++q) {
    const uint32_t i = BI[q], j = BJ[q];
    const fpk::PairCoeff& c = coeff[kOneType ? 0 : BC[q]];
    const double dx = DX[q], dy = DY[q], dz = DZ[q];
    const double theta = !kNoise     ? 0.0
                         : kNoisePass ? TH[q]
                                      : fpk::pair_noise(reads.seed, reads.step, reads.id[i], reads.id[j]);
    const PairEval e = eval_pair<N>(reads, c, i, j, dx, dy, dz, R2[q], theta);
    const double ex = e.ex, ey = e.ey, ez = e.ez, fc = e.law.conservative, total = e.law.total;
    const double fmag = std::fabs(total);
    const bool ok_f = fmag < max_f;  // false for NaN
    heavy += ok_f & (fmag > heavy_f);
    const double s = ok_f ? total * to_fixed : 0.0;
    QX[q] = trunc_to_int64(s * ex);
    QY[q] = trunc_to_int64(s * ey);
    QZ[q] = trunc_to_int64(s * ez);
    // Molecular virial: the conservative pair force dotted with the separation of the two body
    // centres. The DPD forces average to zero virial, but their instantaneous virial is white noise
    // (variance ~ 1/dt) that would kick the barostat with no matching friction on eta (they act on
    // peculiar velocities) and heat the system: 64 26-sphere cubes ran 9% hot with it.
    //
    // (R_a - R_b) = (r_a - r_b) - d_a + d_b rounds differently from the negation of (R_b - R_a): the pair is
    // taken from its lower sphere id a to the higher b, whichever slot comes first (slots are re-sorted at
    // every rebuild), so that the virial, like the forces (exact negations), depends on no slot order.
    double w;
    if (kOffsets) {
      const bool forward = reads.id[i] < reads.id[j];
      const double sgn = forward ? 1.0 : -1.0;  // exact negations
      const uint32_t lo = forward ? i : j, hi = forward ? j : i;
      const double ax = sgn * dx, ay = sgn * dy, az = sgn * dz;
      const double cx = ax - ox[lo] + ox[hi], cy = ay - oy[lo] + oy[hi], cz = az - oz[lo] + oz[hi];
      w = fc * (cx * (sgn * ex) + cy * (sgn * ey) + cz * (sgn * ez));
    } else {
      w = fc * (dx * ex + dy * ey + dz * ez);  // the same either way round: products of exact negations
    }
    const bool ok_w = ok_f & (std::fabs(w) < max_e);
    const int64_t qw = trunc_to_int64((ok_w ? w : 0.0) * e_to_fixed);
    bool ok = ok_w;
    if (kEnergy) {
      const double phi = e.law.energy;
      ok = ok_w & (phi < max_e);
      QE[q] = trunc_to_int64((ok ? phi : 0.0) * e_to_fixed);
    }
    QW[q] = ok ? qw : kBadPair;
    bad += !ok;
  }
  return {static_cast<int>(heavy), static_cast<int>(bad)};
}

// Where slot j's sums go (PairKernelState): kSpill false when the thread's pairs reach no slot outside its own.
template <bool kSpill>
inline int64_t* sums_of(const fpk::PairKernelState& ts, uint32_t j) {
  if (!kSpill) return ts.f + 3 * size_t{j};
  using K = fpk::PairKernelState;
  const bool own = j - ts.own_lo < ts.own_hi - ts.own_lo;
  return own ? ts.f + 3 * size_t{j}
             : ts.spill + 3 * (size_t{ts.spill_at[j >> K::kSpillBlockShift]} + (j & (K::kSpillBlock - 1)));
}

// The exact sum of v[0, m) for m < 2^32, in a loop that vectorises (AVX2 has no 128-bit adds): each
// v + 2^63, an unsigned 64-bit integer, is summed by its 32-bit halves, whose sums cannot wrap.
inline fpk::int128 exact_sum(const int64_t* __restrict v, size_t m) {
  uint64_t hi = 0, lo = 0;
  for (size_t q = 0; q < m; ++q) {
    const uint64_t u = static_cast<uint64_t>(v[q]) ^ (uint64_t{1} << 63);
    hi += u >> 32;
    lo += u & 0xFFFFFFFFu;
  }
  return (static_cast<fpk::int128>(hi) << 32) + static_cast<fpk::int128>(lo) - (static_cast<fpk::int128>(m) << 63);
}

// min(start, r2[0, m)) for non-negative, non-NaN doubles (the r^2 of pairs inside their cutoff; start >= 0 or
// +inf), whose order is that of their bit patterns: an integer minimum, which vectorises, with the same result.
inline double smallest(const double* __restrict r2, size_t m, double start) {
  int64_t best = __builtin_bit_cast(int64_t, start);
  for (size_t q = 0; q < m; ++q) {
    const int64_t bits = __builtin_bit_cast(int64_t, r2[q]);
    best = bits < best ? bits : best;
  }
  return __builtin_bit_cast(double, best);
}

// Whether every sphere of the batch's pairs [0, m) is the thread's own: then its sums skip the test per pair
// of where a slot's sums go (about two thirds of the first thread's batches at 32000 spheres on two, by perf;
// the rest reach the next thread's first cells or, through the boundary, the last). The runs' i are in order.
inline bool batch_is_own(const Batch& b, size_t m, size_t nr, const fpk::PairKernelState& ts) {
  if (nr == 0) return true;
  uint32_t lo = b.run_i[0], hi = b.run_i[nr - 1];
  for (size_t q = 0; q < m; ++q) {
    lo = b.j[q] < lo ? b.j[q] : lo;
    hi = b.j[q] > hi ? b.j[q] : hi;
  }
  return lo >= ts.own_lo && hi < ts.own_hi;
}

// Integer sums of pairs [0, m) of the batch, runs [0, nr) of them (Batch::run_i); the bad pairs are recorded
// (the caller reports the first).
template <int N, bool kNoise, bool kOneType, bool kEnergy, bool kSpill>
void batch_sums(const fpk::PairKernelArgs& a, const Batch& b, size_t m, size_t nr, const BatchCounts& counts,
                fpk::PairKernelState& ts) {
  double* min_r2 = ts.min_r2;
  // The reductions over the whole batch in passes that vectorise; the force sums below are scattered.
  ts.virial += exact_sum(b.qw, m);
  if (kEnergy) ts.energy += exact_sum(b.qe, m);
  if (kOneType) min_r2[0] = smallest(b.r2, m, min_r2[0]);
  // Sphere j's share is scattered pair by pair. Sphere i's, of a run of pairs, is the difference of running
  // sums at the run's two ends: the running sums overwrite the pairs' forces, and the sums of i follow run by
  // run, with no branch per pair on where a run ends (unsigned, so that a running sum may wrap: the
  // differences are the runs' sums, which the fixed-point bound keeps in range).
  uint64_t px = 0, py = 0, pz = 0;
  for (size_t q = 0; q < m; ++q) {
    const uint32_t j = b.j[q];
    const int64_t qx = b.qx[q], qy = b.qy[q], qz = b.qz[q];
    if (!kOneType) {
      const double r2 = b.r2[q];
      double& mc = min_r2[b.c[q]];
      mc = r2 < mc ? r2 : mc;
    }
    int64_t* fj = sums_of<kSpill>(ts, j);
    fj[0] -= qx;
    fj[1] -= qy;
    fj[2] -= qz;
    px += static_cast<uint64_t>(qx);
    py += static_cast<uint64_t>(qy);
    pz += static_cast<uint64_t>(qz);
    b.qx[q] = static_cast<int64_t>(px);
    b.qy[q] = static_cast<int64_t>(py);
    b.qz[q] = static_cast<int64_t>(pz);
  }
  uint64_t ex = 0, ey = 0, ez = 0;  // the running sums where the previous run ended
  for (size_t r = 0; r < nr; ++r) {
    int64_t* fi = sums_of<kSpill>(ts, b.run_i[r]);  // i is the thread's own, unless it took others' pairs
    const size_t last = b.run_end[r] - 1;
    const uint64_t nx = static_cast<uint64_t>(b.qx[last]), ny = static_cast<uint64_t>(b.qy[last]),
                   nz = static_cast<uint64_t>(b.qz[last]);
    fi[0] += static_cast<int64_t>(nx - ex);
    fi[1] += static_cast<int64_t>(ny - ey);
    fi[2] += static_cast<int64_t>(nz - ez);
    ex = nx;
    ey = ny;
    ez = nz;
  }
  ts.heavy += counts.heavy;
  if (counts.bad > 0)
    for (size_t q = 0; q < m; ++q)
      if (b.qw[q] == kBadPair) {
        ts.virial -= kBadPair;  // the flag entered exact_sum; a bad pair adds zero, as its forces do
        const uint32_t i = b.i[q], j = b.j[q];
        const fpk::PairCoeff& c = a.coeff[kOneType ? 0 : b.c[q]];
        const PairReads reads{a.vx, a.vy, a.vz, a.id, a.seed, a.step, a.kappa, a.random_amplitude};
        const double theta = kNoise ? fpk::pair_noise(a.seed, a.step, a.id[i], a.id[j]) : 0.0;
        const PairEval e = eval_pair<N>(reads, c, i, j, b.dx[q], b.dy[q], b.dz[q], b.r2[q], theta);
        record_bad_pair(ts, a.id[i], a.id[j], std::sqrt(b.r2[q]), e.law.total);
      }
}

// Pass 1 for sphere i: the separations to its list neighbours js[0, count) (minimum image as in the rest of the
// code), compacted onto the batch from its end m; returns the new end. Every candidate is written, the end
// advances only past those inside their cutoff (no branch); beyond its cutoff a pair contributes nothing.
// The batch has room for count + 8 more entries (PairKernelScratch::prepare).
template <bool kOneType>
inline size_t separations_scalar(const fpk::PairKernelArgs& a, const Batch& b, size_t m, uint32_t i,
                                 const uint32_t* js, size_t count) {
  const double box = a.box, inv_box = a.inv_box;
  const double* __restrict x = a.x;
  const double* __restrict y = a.y;
  const double* __restrict z = a.z;
  const double xi = x[i], yi = y[i], zi = z[i];
  const int row = a.type[i] * a.ntypes;
  const double cut2_one = a.coeff[0].r_cut2;
  for (size_t k = 0; k < count; ++k) {
    const uint32_t j = js[k];
    double dx = xi - x[j];
    double dy = yi - y[j];
    double dz = zi - z[j];
    dx -= box * std::floor(dx * inv_box + 0.5);
    dy -= box * std::floor(dy * inv_box + 0.5);
    dz -= box * std::floor(dz * inv_box + 0.5);
    const double r2 = dx * dx + dy * dy + dz * dz;
    const uint32_t c = kOneType ? 0u : static_cast<uint32_t>(row + a.type[j]);
    b.i[m] = i;
    b.j[m] = j;
    if (!kOneType) b.c[m] = c;
    b.dx[m] = dx;
    b.dy[m] = dy;
    b.dz[m] = dz;
    b.r2[m] = r2;
    m += r2 < (kOneType ? cut2_one : a.coeff[c].r_cut2);
  }
  return m;
}

#if defined(__AVX2__)
// The arrays a vector separation pass reads and writes, copied out of a and b into a local: the vector stores
// may alias anything (may_alias types), so fields read through a reference would be reloaded after every store.
struct SeparationArrays {
  const double *x, *y, *z;
  const int32_t* type;
  uint32_t *bi, *bj, *bc;
  double *dx, *dy, *dz, *r2;
  SeparationArrays(const fpk::PairKernelArgs& a, const Batch& b)
      : x(a.x), y(a.y), z(a.z), type(a.type), bi(b.i), bj(b.j), bc(b.c), dx(b.dx), dy(b.dy), dz(b.dz), r2(b.r2) {}
};
#endif

#if defined(__AVX512F__) && defined(__AVX512VL__)
// The same with AVX-512, eight candidates at a time: one gather per coordinate, the same IEEE operations lane
// by lane (floor is a rounding toward -inf, exact; the maskz form only because GCC 12 warns on the plain one
// under -Werror), the accepted lanes compressed in registers and stored as
// whole vectors (compress-to-memory is microcoded and slow on some CPUs); the lanes past the new end are
// scratch that the next store overwrites.
template <bool kOneType>
inline size_t separations(const fpk::PairKernelArgs& a, const Batch& b, size_t m, uint32_t i, const uint32_t* js,
                          size_t count) {
  static_assert(sizeof(fpk::PairCoeff) % sizeof(double) == 0, "the cutoff gather strides by doubles");
  constexpr int kCoeffStride = sizeof(fpk::PairCoeff) / sizeof(double);
  const __m512d box = _mm512_set1_pd(a.box), inv_box = _mm512_set1_pd(a.inv_box), half = _mm512_set1_pd(0.5);
  const __m512d xi = _mm512_set1_pd(a.x[i]), yi = _mm512_set1_pd(a.y[i]), zi = _mm512_set1_pd(a.z[i]);
  const __m512d cut2_one = _mm512_set1_pd(a.coeff[0].r_cut2);
  const __m256i vi = _mm256_set1_epi32(static_cast<int>(i));
  const __m256i row = _mm256_set1_epi32(a.type[i] * a.ntypes);
  const double* cut2_base = &a.coeff[0].r_cut2;
  const SeparationArrays p(a, b);
  auto nearest = [&](__m512d d) {
    const __m512d t = _mm512_add_pd(_mm512_mul_pd(d, inv_box), half);
    return _mm512_sub_pd(d, _mm512_mul_pd(box, _mm512_maskz_roundscale_pd(static_cast<__mmask8>(0xFF), t, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC)));
  };
  for (size_t k = 0; k < count; k += 8) {
    const __mmask8 live = count - k >= 8 ? static_cast<__mmask8>(0xFF) : static_cast<__mmask8>((1u << (count - k)) - 1u);
    const __m256i j = _mm256_maskz_loadu_epi32(live, js + k);
    const __m512d zero = _mm512_setzero_pd();
    const __m512d dx = nearest(_mm512_sub_pd(xi, _mm512_mask_i32gather_pd(zero, live, j, p.x, 8)));
    const __m512d dy = nearest(_mm512_sub_pd(yi, _mm512_mask_i32gather_pd(zero, live, j, p.y, 8)));
    const __m512d dz = nearest(_mm512_sub_pd(zi, _mm512_mask_i32gather_pd(zero, live, j, p.z, 8)));
    const __m512d r2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)), _mm512_mul_pd(dz, dz));
    __mmask8 in;
    if (kOneType) {
      in = _mm512_mask_cmp_pd_mask(live, r2, cut2_one, _CMP_LT_OQ);
    } else {
      const __m256i tj = _mm256_mmask_i32gather_epi32(_mm256_setzero_si256(), live, j, p.type, 4);
      const __m256i c = _mm256_add_epi32(row, tj);
      const __m256i c_index = _mm256_mullo_epi32(c, _mm256_set1_epi32(kCoeffStride));
      const __m512d cut2 = _mm512_mask_i32gather_pd(zero, live, c_index, cut2_base, 8);
      in = _mm512_mask_cmp_pd_mask(live, r2, cut2, _CMP_LT_OQ);
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(p.bc + m), _mm256_maskz_compress_epi32(in, c));
    }
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(p.bi + m), vi);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(p.bj + m), _mm256_maskz_compress_epi32(in, j));
    _mm512_storeu_pd(p.dx + m, _mm512_maskz_compress_pd(in, dx));
    _mm512_storeu_pd(p.dy + m, _mm512_maskz_compress_pd(in, dy));
    _mm512_storeu_pd(p.dz + m, _mm512_maskz_compress_pd(in, dz));
    _mm512_storeu_pd(p.r2 + m, _mm512_maskz_compress_pd(in, r2));
    m += static_cast<size_t>(__builtin_popcount(static_cast<unsigned>(in)));
  }
  return m;
}
#elif defined(__AVX2__)
// The same with AVX2, four candidates at a time: the same IEEE operations lane by lane (vroundpd toward -inf
// is floor), and the accepted lanes moved to the front by vpermd (math/compact_table.h) and stored as whole
// vectors; the lanes past the new end are scratch that the next store overwrites. The neighbours' coordinates
// come by scalar loads, not vgatherdpd: on Zen 3 (family 25) the three gathers made the pair loop 7% slower
// (alternating runs of spheres4000: pair / neighbour time 4.04 with gathers, 3.75 without), and gathers are
// slow under the Gather Data Sampling mitigation on Intel's AVX2 cores too.
template <bool kOneType>
inline size_t separations(const fpk::PairKernelArgs& a, const Batch& b, size_t m, uint32_t i, const uint32_t* js,
                          size_t count) {
  const __m256d box = _mm256_set1_pd(a.box), inv_box = _mm256_set1_pd(a.inv_box), half = _mm256_set1_pd(0.5);
  const __m256d xi = _mm256_set1_pd(a.x[i]), yi = _mm256_set1_pd(a.y[i]), zi = _mm256_set1_pd(a.z[i]);
  const __m256d cut2_one = _mm256_set1_pd(a.coeff[0].r_cut2);
  const __m128i vi = _mm_set1_epi32(static_cast<int>(i));
  const int row = a.type[i] * a.ntypes;
  const fpk::PairCoeff* coeff = a.coeff;
  const SeparationArrays p(a, b);
  auto nearest = [&](__m256d d) {
    const __m256d t = _mm256_add_pd(_mm256_mul_pd(d, inv_box), half);
    return _mm256_sub_pd(d, _mm256_mul_pd(box, _mm256_round_pd(t, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC)));
  };
  auto compact64 = [](__m256d v, const __m256i perm) {
    return _mm256_castsi256_pd(_mm256_permutevar8x32_epi32(_mm256_castpd_si256(v), perm));
  };
  auto compact32 = [](__m128i v, const __m256i perm) {
    return _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(_mm256_castsi128_si256(v), perm));
  };
  for (size_t k = 0; k < count; k += 4) {
    const int left = count - k >= 4 ? 4 : static_cast<int>(count - k);
    const __m128i live = _mm_cmpgt_epi32(_mm_set1_epi32(left), _mm_setr_epi32(0, 1, 2, 3));
    const __m256d live_d = _mm256_castsi256_pd(_mm256_cvtepi32_epi64(live));
    const __m128i j = _mm_maskload_epi32(reinterpret_cast<const int*>(js + k), live);
    // Dead lanes hold j = 0 (the masked load): a valid slot, whose lanes the mask drops.
    const uint32_t j0 = static_cast<uint32_t>(_mm_cvtsi128_si32(j)), j1 = static_cast<uint32_t>(_mm_extract_epi32(j, 1)),
                   j2 = static_cast<uint32_t>(_mm_extract_epi32(j, 2)), j3 = static_cast<uint32_t>(_mm_extract_epi32(j, 3));
    auto load4 = [&](const double* v) { return _mm256_setr_pd(v[j0], v[j1], v[j2], v[j3]); };
    const __m256d dx = nearest(_mm256_sub_pd(xi, load4(p.x)));
    const __m256d dy = nearest(_mm256_sub_pd(yi, load4(p.y)));
    const __m256d dz = nearest(_mm256_sub_pd(zi, load4(p.z)));
    const __m256d r2 =
        _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)), _mm256_mul_pd(dz, dz));
    __m256d in;
    __m128i c = _mm_setzero_si128();
    if (kOneType) {
      in = _mm256_and_pd(_mm256_cmp_pd(r2, cut2_one, _CMP_LT_OQ), live_d);
    } else {
      const int c0 = row + p.type[j0], c1 = row + p.type[j1], c2 = row + p.type[j2], c3 = row + p.type[j3];
      c = _mm_setr_epi32(c0, c1, c2, c3);
      const __m256d cut2 = _mm256_setr_pd(coeff[c0].r_cut2, coeff[c1].r_cut2, coeff[c2].r_cut2, coeff[c3].r_cut2);
      in = _mm256_and_pd(_mm256_cmp_pd(r2, cut2, _CMP_LT_OQ), live_d);
    }
    const int mask = _mm256_movemask_pd(in);
    const __m256i p64 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(fpk::kCompact4.w64[mask]));
    const __m256i p32 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(fpk::kCompact4.w32[mask]));
    if (!kOneType) _mm_storeu_si128(reinterpret_cast<__m128i*>(p.bc + m), compact32(c, p32));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p.bi + m), vi);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p.bj + m), compact32(j, p32));
    _mm256_storeu_pd(p.dx + m, compact64(dx, p64));
    _mm256_storeu_pd(p.dy + m, compact64(dy, p64));
    _mm256_storeu_pd(p.dz + m, compact64(dz, p64));
    _mm256_storeu_pd(p.r2 + m, compact64(r2, p64));
    m += static_cast<size_t>(__builtin_popcount(static_cast<unsigned>(mask)));
  }
  return m;
}
#else
template <bool kOneType>
inline size_t separations(const fpk::PairKernelArgs& a, const Batch& b, size_t m, uint32_t i, const uint32_t* js,
                          size_t count) {
  return separations_scalar<kOneType>(a, b, m, i, js, count);
}
#endif

// The loop reads the list as one stream, but among the gathers of a dozen arrays along five cell columns the
// hardware prefetcher does not follow it: at 10^6 spheres the list (~45 bytes per sphere) comes from memory.
// The loop asks for the list's line of the sphere kListAhead ahead. 10^6 spheres, one thread, with and without
// in one process (copies of the scene, interleaved): pair loop 86.0 -> 82.6 ns per sphere-step at 64 ahead;
// in a second run 83.8 at 64, 82.8 at 256; at 4000 spheres the list is in cache. Numbering the cells in strips
// (a smaller window of slots read ahead) gained nothing in the same test. A prefetch changes no value.
constexpr size_t kListAhead = 256;

// Where the list was built on cell-ordered slots, the pair loop reads a slot's data for the first time this step
// when its i is the lowest sphere of the slot's stencil, a fixed number of slots before it
// (VerletList::first_read_lead). At 10^6 spheres that data (position, velocity, id, force sums: 76 bytes) comes
// from memory, among the gathers of five cell columns that the hardware prefetcher does not follow. Every
// eighth sphere prefetches the lines of the eight slots kFirstReadMargin beyond its lead. 10^6 spheres, one
// thread, with and without in one process (copies of the scene in interleaved rounds, 16 or 10 of 3 s): pair
// loop 180.4 -> 173.3 and 139.4 -> 132.2 ns per sphere-step (mean of two copies each). The caller turns it off
// where the data fits in cache (pair_forces.cpp). (Prefetching only the leading cell column's lines gained
// nothing; this takes every array that a pair reads, the force sums too.) A prefetch changes no value.
constexpr size_t kFirstReadMargin = 64;

// Always inlined: GCC takes a function of nothing but prefetches for one without effect and drops its calls.
inline __attribute__((always_inline)) void prefetch_first_reads(const fpk::PairKernelArgs& a,
                                                                const fpk::PairKernelState& ts, size_t i) {
  const size_t s = i + a.lead + kFirstReadMargin;
  if (a.lead == 0 || (i & 7) != 0 || s + 8 > a.slots) return;
  __builtin_prefetch(a.x + s, 0, 3);
  __builtin_prefetch(a.y + s, 0, 3);
  __builtin_prefetch(a.z + s, 0, 3);
  __builtin_prefetch(a.vx + s, 0, 3);
  __builtin_prefetch(a.vy + s, 0, 3);
  __builtin_prefetch(a.vz + s, 0, 3);
  __builtin_prefetch(a.id + s, 0, 3);  // half a line: the next eighth sphere's covers the rest
  __builtin_prefetch(ts.f + 3 * s, 1, 3);  // eight slots' three sums: three lines
  __builtin_prefetch(ts.f + 3 * s + 8, 1, 3);
  __builtin_prefetch(ts.f + 3 * s + 16, 1, 3);
}

// N > 0: every pair has exponent N; N = 0: each pair its own. kOneType: a single sphere type, one coefficient.
template <int N, bool kNoise, bool kOneType, bool kOffsets, bool kEnergy>
void pair_kernel_range(const fpk::PairKernelArgs& a, size_t lo, size_t hi, fpk::PairKernelState& ts) {
  const Batch b{ts.bi,    ts.bj, ts.bc, ts.dx, ts.dy, ts.dz,  ts.r2,    ts.theta,
                ts.qx,    ts.qy, ts.qz, ts.qw, ts.qe, ts.run_i, ts.run_end};
  const size_t flush_at = ts.batch_capacity - ts.max_count;  // room for one more sphere's list
  size_t m = 0, nr = 0;
  for (size_t i = lo; i < hi; ++i) {
    if (i + kListAhead < hi) __builtin_prefetch(a.nbr + (a.offsets[i + kListAhead] - a.nbr_base), 0, 3);
    prefetch_first_reads(a, ts, i);
    const uint32_t* js = a.nbr + (a.offsets[i] - a.nbr_base);
    const size_t count = a.offsets[i + 1] - a.offsets[i];
    const size_t begin = m;
    m = separations<kOneType>(a, b, m, static_cast<uint32_t>(i), js, count);
    b.run_i[nr] = static_cast<uint32_t>(i);
    b.run_end[nr] = static_cast<uint32_t>(m);
    nr += m != begin;
    if (m >= flush_at || i + 1 == hi) {
      if (kNoise && kNoisePass) batch_noise(a, b, m);
      const BatchCounts counts = batch_forces<N, kNoise, kOneType, kOffsets, kEnergy>(a, b, m);
      if (ts.spill && !batch_is_own(b, m, nr, ts)) batch_sums<N, kNoise, kOneType, kEnergy, true>(a, b, m, nr, counts, ts);
      else batch_sums<N, kNoise, kOneType, kEnergy, false>(a, b, m, nr, counts, ts);
      m = nr = 0;
    }
  }
}

template <int N, bool kNoise, bool kOneType>
fpk::PairRangeKernel pick_kernel(bool offsets, bool energy) {
  if (offsets)
    return energy ? pair_kernel_range<N, kNoise, kOneType, true, true> : pair_kernel_range<N, kNoise, kOneType, true, false>;
  return energy ? pair_kernel_range<N, kNoise, kOneType, false, true> : pair_kernel_range<N, kNoise, kOneType, false, false>;
}

template <int N>
fpk::PairRangeKernel pick_kernel(bool noise, bool one_type, bool offsets, bool energy) {
  if (noise) return one_type ? pick_kernel<N, true, true>(offsets, energy) : pick_kernel<N, true, false>(offsets, energy);
  return one_type ? pick_kernel<N, false, true>(offsets, energy) : pick_kernel<N, false, false>(offsets, energy);
}

// The paper's exponent gets its own instance (pow unrolled to four multiplications); any other goes through
// pow_bits's kExponentBits steps (pair_law.h).
inline fpk::PairRangeKernel kernel_for(int uniform_n, bool noise, bool one_type, bool offsets, bool energy) {
  return uniform_n == 12 ? pick_kernel<12>(noise, one_type, offsets, energy)
                         : pick_kernel<0>(noise, one_type, offsets, energy);
}
