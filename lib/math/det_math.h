// Transcendental functions that give bit-identical results on every platform.
// libm implementations differ between vendors and versions in the last bit,
// which breaks run-to-run reproducibility across machines; these are built
// only from + - * / sqrt and exact operations (floor, ldexp, frexp), so the
// result depends only on IEEE-754 double arithmetic. Compile without FMA
// contraction (-ffp-contract=off) and without -ffast-math.
#pragma once

namespace fpk {

// Relative error < 4e-16 on [-700, 700]. Overflows to +inf, underflows to 0.
double det_exp(double x);

// (e^x - 1) / x, accurate near 0 where the naive form cancels; 1 at x = 0.
double det_expm1_over_x(double x);

// Natural log; relative error < 4e-16. log(0) = -inf, x < 0 or NaN -> NaN.
double det_log(double x);

// x^y = exp(y log x) for x > 0 (x = 0 and x = +inf follow the limits, y = 0
// gives 1, x < 0 gives NaN). The rounding error of y*log(x) is magnified by
// |y log x|, so expect ~1e-16 * |y log x| relative error (~1e-14 when
// |y log x| ~ 100); use det_root or pow_int where exactness matters.
double det_pow(double x, double y);

// Absolute error < 2e-16 for |x| <= 1e5; accuracy degrades slowly beyond
// ~1e6 (the three-part pi/2 runs out of bits) but stays deterministic.
double det_sin(double x);
double det_cos(double x);
void det_sincos(double x, double* s, double* c);

// Relative error < 2e-15 (three argument halvings, then the series). atan(+-inf) = +-pi/2, NaN -> NaN.
double det_atan(double x);

// The angle of (x, y) in [-pi, pi], from det_atan of the smaller ratio; absolute error < 4e-15.
// (0, 0) gives +-0 or +-pi by the signs of the zeros, as C's atan2; a NaN gives NaN.
double det_atan2(double y, double x);

// acos(c) in [0, pi] for c in [-1, 1] as det_atan2(sqrt((1 - c)(1 + c)), c), which keeps its accuracy near
// c = +-1 where acos is steep; absolute error < 4e-15. Outside [-1, 1] or NaN -> NaN.
double det_acos(double c);

// Gamma(x) for x > 0: relative error < 1e-14 on (0, 50], ~2e-14 up to the
// overflow point 171.62. Gamma(0) = +inf, x < 0 or NaN -> NaN.
double det_gamma(double x);

// x^m for m < 2^bits by binary exponentiation in `bits` steps: step k multiplies the result by x^(2^k) where
// bit k of m is set and squares x^(2^k) where another step follows. The multiplications and their order depend
// only on m (the first factor is 1.0 * x, exact), so the result is reproducible; it is exact whenever x^m fits
// in 53 bits. The bit tests are selects, not branches, so that a loop over calls with any m vectorises; with
// bits a constant the loop unrolls, and with m a constant too the unused steps fold away.
// Internal linkage: the pair kernels, each compiled for its own instruction set, inline their own copies.
static constexpr inline __attribute__((always_inline)) double pow_bits(double x, unsigned m, int bits) {
  double r = 1.0;
  double b = x;
  for (int k = 0; k < bits; ++k) {
    const double rb = r * b;
    r = (m >> k) & 1u ? rb : r;
    if (k + 1 < bits) b *= b;
  }
  return r;
}

// x^n: pow_bits over the bits of |n|, so exactly its products. Negative n gives 1 / x^|n|.
static constexpr inline double pow_int(double x, int n) {
  const unsigned m = n < 0 ? 0u - static_cast<unsigned>(n) : static_cast<unsigned>(n);
  int bits = 0;
  for (unsigned rest = m; rest != 0; rest >>= 1) ++bits;
  const double r = pow_bits(x, m, bits);
  return n < 0 ? 1.0 / r : r;
}

// x^(1/n) for x >= 0, n >= 1; correctly rounded or within 1 ulp (n <= 1000).
// x < 0, NaN or n < 1 -> NaN.
double det_root(double x, int n);

// erf(x), relative error < 2e-15: below |x| = 2 the series 2/sqrt(pi) e^(-x^2) sum_n 2^n x^(2n+1) / (2n+1)!!,
// whose terms are all positive (no cancellation); above, 1 - erfc. NaN -> NaN.
double det_erf(double x);
// erfc(x) = 1 - erf(x), accurate relative to its own size in the upper tail: Laplace's continued fraction
// (60 levels, evaluated from the bottom) for x >= 2, relative error < 1e-14; 1 - the series below, error < 1e-15
// max(1, erfc); 2 - erfc(-x) for x < 0. NaN -> NaN.
double det_erfc(double x);

}  // namespace fpk
