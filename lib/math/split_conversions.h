// Conversions between doubles and 64-bit integers from 32-bit pieces and bit operations only. AVX2 has no
// vector instructions for these (AVX-512DQ has), so a loop that converts with static_cast does not vectorise
// there; these give exactly the bits of the static_cast they stand for (tests/math/test_split_conversions.cpp).
// Internal linkage: each kernel translation unit, compiled for its own instruction set, keeps its own copy.
#pragma once

#include <cmath>
#include <cstdint>

namespace fpk {

// static_cast<int64_t>(x) for |x| < 2^63: t = trunc(x) = hi 2^32 + lo with |hi| < 2^31 and |lo| < 2^32, every
// step exact in double; an integer y with |y| < 2^51 is the low bits of y + 1.5 2^52 less those of 1.5 2^52.
static inline __attribute__((always_inline)) int64_t trunc_to_int64_split(double x) {
  constexpr double kMagic = 0x1.8p52;
  const double t = std::trunc(x);
  const double hi = std::trunc(t * 0x1p-32);
  const double lo = t - hi * 0x1p32;
  const uint64_t h = __builtin_bit_cast(uint64_t, hi + kMagic) - __builtin_bit_cast(uint64_t, kMagic);
  const uint64_t l = __builtin_bit_cast(uint64_t, lo + kMagic) - __builtin_bit_cast(uint64_t, kMagic);
  return static_cast<int64_t>((h << 32) + l);
}

// The signed odd integer j = 2 k + 1 - 2^53 of k = ((c0 << 32) | c1) >> 11 (the 53 top bits of a Philox
// output), as a double: j = a + b with a = (c0 - 2^31) 2^22 and b = 2 (c1 >> 11) + 1, both exact in double
// from 32-bit integers, and so is their sum (|j| < 2^53): the same double as static_cast<double>(j).
static inline __attribute__((always_inline)) double signed_odd_split(uint32_t c0, uint32_t c1) {
  const double a = static_cast<double>(static_cast<int32_t>(c0 ^ 0x80000000u)) * 0x1p22;
  const double b = static_cast<double>(static_cast<int32_t>(2 * (c1 >> 11) + 1));
  return a + b;
}

static inline double signed_odd_direct(uint32_t c0, uint32_t c1) {
  const uint64_t k = ((static_cast<uint64_t>(c0) << 32) | c1) >> 11;
  return static_cast<double>(static_cast<int64_t>(2 * k + 1) - (int64_t{1} << 53));
}

}  // namespace fpk
