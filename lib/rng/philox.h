// Philox4x32-10 counter-based RNG (Salmon, Moraes, Dror, Shaw, SC11).
// Counter-based: a draw is a pure function of (counter, key), so noise for a
// given (seed, step, pair) is identical regardless of thread count, domain
// decomposition or evaluation order. Integer-only, so bit-identical everywhere.
#pragma once

#include <array>
#include <cstdint>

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

inline std::array<uint32_t, 4> one_round(const std::array<uint32_t, 4>& c,
                                         const std::array<uint32_t, 2>& k) {
  const uint64_t p0 = static_cast<uint64_t>(kM0) * c[0];
  const uint64_t p1 = static_cast<uint64_t>(kM1) * c[2];
  const uint32_t hi0 = static_cast<uint32_t>(p0 >> 32), lo0 = static_cast<uint32_t>(p0);
  const uint32_t hi1 = static_cast<uint32_t>(p1 >> 32), lo1 = static_cast<uint32_t>(p1);
  return {hi1 ^ c[1] ^ k[0], lo1, hi0 ^ c[3] ^ k[1], lo0};
}

}  // namespace philox_detail

inline std::array<uint32_t, 4> philox4x32_10(std::array<uint32_t, 4> ctr,
                                              std::array<uint32_t, 2> key) {
  for (int r = 0; r < 10; ++r) {
    if (r > 0) {
      key[0] += philox_detail::kW0;
      key[1] += philox_detail::kW1;
    }
    ctr = philox_detail::one_round(ctr, key);
  }
  return ctr;
}

inline std::array<uint32_t, 4> philox4x32_10(const Philox4x32& s) {
  return philox4x32_10(s.ctr, s.key);
}

// DPD pair noise theta with zero mean and unit variance: uniform on
// [-sqrt(3), sqrt(3)]. Ordering the ids makes it symmetric, so both members
// of a pair (possibly on different ranks) see the same value and momentum is
// conserved.
inline double pair_noise(uint64_t seed, uint64_t step, uint32_t id_a, uint32_t id_b) {
  const uint32_t lo = id_a < id_b ? id_a : id_b;
  const uint32_t hi = id_a < id_b ? id_b : id_a;
  const std::array<uint32_t, 2> key = {static_cast<uint32_t>(seed),
                                       static_cast<uint32_t>(seed >> 32)};
  const std::array<uint32_t, 4> ctr = {static_cast<uint32_t>(step),
                                       static_cast<uint32_t>(step >> 32), lo, hi};
  const std::array<uint32_t, 4> out = philox4x32_10(ctr, key);
  // k has 53 random bits; u = (k + 1/2) / 2^53 lies in (0, 1). 2u - 1 is the
  // odd integer 2k + 1 - 2^53 over 2^53: exact, symmetric about 0, never +-1.
  const uint64_t k = ((static_cast<uint64_t>(out[0]) << 32) | out[1]) >> 11;
  const int64_t j = static_cast<int64_t>(2 * k + 1) - (int64_t{1} << 53);
  constexpr double kSqrt3 = 1.7320508075688772;
  return static_cast<double>(j) * 0x1p-53 * kSqrt3;
}

}  // namespace fpk
