// Philox4x32-10 counter-based RNG (Salmon, Moraes, Dror, Shaw, SC11).
// Counter-based: a draw is a pure function of (counter, key), so noise for a
// given (seed, step, pair) is identical regardless of thread count, domain
// decomposition or evaluation order. Integer-only, so bit-identical everywhere.
//
// The round is written once, over a word type W: uint32_t, or a vector type of the pair kernel whose lanes
// each hold one word (lib/force/pair_kernel_impl.h). The pair kernels, each compiled for its own instruction
// set, draw the noise inside their loops: everything here is inlined and has internal linkage, so that no
// wider-ISA copy can stand in for another at link time.
#pragma once

#include <array>
#include <cstdint>

#include "math/split_conversions.h"

namespace fpk {

struct Philox4x32 {
  std::array<uint32_t, 4> ctr;
  std::array<uint32_t, 2> key;
};

namespace philox_detail {

constexpr uint32_t kM0 = 0xD2511F53u;
constexpr uint32_t kM1 = 0xCD9E8D57u;
constexpr uint32_t kW0 = 0x9E3779B9u;  // golden ratio
constexpr uint32_t kW1 = 0xBB67AE85u;  // sqrt(3) - 1

}  // namespace philox_detail

// The four counter words of one stream, or of one stream per lane of a vector word type.
template <class W>
struct PhiloxCounter {
  W c0, c1, c2, c3;
};

// The high and low words of the 64-bit product of a multiplier and a counter word.
template <class W>
struct PhiloxProduct {
  W hi, lo;
};

static inline __attribute__((always_inline)) PhiloxProduct<uint32_t> mul_hi_lo(uint32_t m, uint32_t c) {
  const uint64_t p = static_cast<uint64_t>(m) * c;
  return {static_cast<uint32_t>(p >> 32), static_cast<uint32_t>(p)};
}

// One round. W needs mul_hi_lo(uint32_t, W) (a vector type's is found by argument-dependent lookup), ^ and,
// for the key bumps below, + and a broadcast W(uint32_t). The key words are xor-ed with c1 and c3 first: off
// the chain of products, where vector code waits on them.
template <class W>
static inline __attribute__((always_inline)) void philox_round(PhiloxCounter<W>& c, const W& k0, const W& k1) {
  const PhiloxProduct<W> p0 = mul_hi_lo(philox_detail::kM0, c.c0);
  const PhiloxProduct<W> p1 = mul_hi_lo(philox_detail::kM1, c.c2);
  c = {p1.hi ^ (c.c1 ^ k0), p1.lo, p0.hi ^ (c.c3 ^ k1), p0.lo};
}

// The ten rounds, the key bumped between them, on one or more counters under the same key, round by round:
// a round's products wait on the one before, so vector code interleaves counters to keep the multipliers busy.
// Unrolled, as a loop left in the pair kernels' force loops stops GCC from vectorising them.
template <class W, class... Counter>
static inline __attribute__((always_inline)) void philox4x32_10_rounds(W k0, W k1, Counter&... c) {
#pragma GCC unroll 10
  for (int r = 0; r < 10; ++r) {
    if (r > 0) {
      k0 = k0 + W(philox_detail::kW0);
      k1 = k1 + W(philox_detail::kW1);
    }
    (philox_round<W>(c, k0, k1), ...);
  }
}

static inline std::array<uint32_t, 4> philox4x32_10(std::array<uint32_t, 4> ctr, std::array<uint32_t, 2> key) {
  PhiloxCounter<uint32_t> c{ctr[0], ctr[1], ctr[2], ctr[3]};
  philox4x32_10_rounds(key[0], key[1], c);
  return {c.c0, c.c1, c.c2, c.c3};
}

static inline std::array<uint32_t, 4> philox4x32_10(const Philox4x32& s) { return philox4x32_10(s.ctr, s.key); }

// pair_noise's scale factors, which the pair kernel's vector pass applies too: 2^-53, then sqrt(3).
constexpr double kNoiseUnit = 0x1p-53;
constexpr double kNoiseSqrt3 = 1.7320508075688772;

// DPD pair noise theta with zero mean and unit variance: uniform on
// [-sqrt(3), sqrt(3)]. Ordering the ids makes it symmetric, so both members
// of a pair (possibly on different ranks) see the same value and momentum is
// conserved.
static inline __attribute__((always_inline)) double pair_noise(uint64_t seed, uint64_t step, uint32_t id_a,
                                                               uint32_t id_b) {
  PhiloxCounter<uint32_t> c{static_cast<uint32_t>(step), static_cast<uint32_t>(step >> 32),
                            id_a < id_b ? id_a : id_b, id_a < id_b ? id_b : id_a};
  philox4x32_10_rounds(static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32), c);
  // k has 53 random bits; u = (k + 1/2) / 2^53 lies in (0, 1). 2u - 1 is the odd integer j = 2k + 1 - 2^53
  // over 2^53: exact, symmetric about 0, never +-1.
  return signed_odd_direct(c.c0, c.c1) * kNoiseUnit * kNoiseSqrt3;
}

}  // namespace fpk
