// Sums over bodies that do not depend on the order of the terms (the kinetic energies behind the pressure
// and the temperatures). Each non-negative term is converted once to a fixed point of resolution
// unit * 2^-64 (truncated) and added as an unsigned 128-bit integer: integer sums are associative, so the
// threads may split the bodies any way and the bodies may sit in any order in memory, and the sum is the same
// bit for bit. The resolution is finer than a double's rounding of the sum (for unit = k_B T, 5e-20 k_B T per
// term), so nothing is lost against a floating-point sum in a fixed order.
//
// Range: a term must be below 2^30 units (1e9 k_B T for one body's kinetic energy); with fewer than 2^31 terms
// the sum is then below 2^125 and cannot wrap. A term out of range (or NaN, or negative) makes the sum NaN,
// which the guards then report as a non-finite barostat or temperature.
#pragma once

#include <cstdint>
#include <limits>

namespace fpk {

// The vectorisable form of ExactSum::add: floor(x) for x = term * to_fixed() split into three 32-bit limbs,
// each summed in 64 bits (no 128-bit lanes; fewer than 2^31 terms of < 2^32 cannot wrap). Every step is exact
// in double: x 2^-64 and x 2^-32 are power-of-two scalings, and subtracting the truncated top part of x only
// removes bits of x. A term out of range (or NaN, or negative) sets bad and adds nothing, as in ExactSum::add.
struct ExactLimbs {
  uint64_t low = 0, mid = 0, high = 0;
  bool bad = false;
};

// Always inlined: the per-ISA free-sphere passes call it (integrate/point_loops.cpp).
inline __attribute__((always_inline)) void add_to_limbs(double x, uint64_t& low, uint64_t& mid, uint64_t& high,
                                                        uint32_t& bad) {
  const bool ok = (x >= 0.0) & (x < 0x1p94);
  bad |= static_cast<uint32_t>(!ok);
  const double v = ok ? x : 0.0;  // no conversion of an out-of-range double
  const int64_t h = static_cast<int64_t>(v * 0x1p-64);
  const double rest = v - static_cast<double>(h) * 0x1p64;
  const int64_t m = static_cast<int64_t>(rest * 0x1p-32);
  const int64_t l = static_cast<int64_t>(rest - static_cast<double>(m) * 0x1p32);
  high += static_cast<uint64_t>(h);
  mid += static_cast<uint64_t>(m);
  low += static_cast<uint64_t>(l);
}

class ExactSum {
 public:
  explicit ExactSum(double unit) : to_fixed_(0x1p64 / unit), from_fixed_(unit * 0x1p-64) {}

  void add(double term) {
    const double x = term * to_fixed_;
    if (!(x >= 0.0 && x < 0x1p94)) {  // also catches NaN; below 2^94, high fits an int64
      bad_ = true;
      return;
    }
    // floor(x) = high 2^32 + low with high = trunc(x 2^-32) < 2^62 and low = trunc(x - high 2^32) < 2^32: every
    // step is exact in double, and both conversions are the signed ones every x86-64 has in one instruction.
    const int64_t high = static_cast<int64_t>(x * 0x1p-32);
    const int64_t low = static_cast<int64_t>(x - static_cast<double>(high) * 0x1p32);
    acc_ += (static_cast<unsigned __int128>(high) << 32) + static_cast<uint64_t>(low);
  }
  // The terms of a loop that kept floor(term / unit 2^64) in limbs (add_to_limbs): the same bits as adding
  // those terms one by one.
  void add(const ExactLimbs& l) {
    acc_ += (static_cast<unsigned __int128>(l.high) << 64) + (static_cast<unsigned __int128>(l.mid) << 32) + l.low;
    bad_ = bad_ || l.bad;
  }
  double to_fixed() const { return to_fixed_; }
  void add(const ExactSum& other) {
    acc_ += other.acc_;
    bad_ = bad_ || other.bad_;
  }
  double value() const {
    return bad_ ? std::numeric_limits<double>::quiet_NaN() : static_cast<double>(acc_) * from_fixed_;
  }

 private:
  double to_fixed_, from_fixed_;
  unsigned __int128 acc_ = 0;
  bool bad_ = false;
};

}  // namespace fpk
