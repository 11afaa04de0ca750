// The pair force law of the model (SPEC section 2), for spheres i, j of
// different bodies at separation r_ij = r_i - r_j, r = |r_ij| < r_c:
//   conservative  F^C = (n eps / sigma) (sigma / r)^(n+1) rhat   (phi = eps (sigma/r)^n, truncated, not shifted)
//   dissipative   F^D = -kappa (1 - r/r_c)^2 (rhat . v_ij) rhat
//   random        F^R = lambda (1 - r/r_c) theta_ij dt^(-1/2) rhat,   lambda^2 = 2 kappa k_B T
// The force on i is f rhat with the scalar f returned here; j gets -f rhat.
// (sigma/r)^n is a product of squarings fixed by n: no pow().
#pragma once

#include "math/det_math.h"

namespace fpk {

struct PairCoeff {
  double sigma = 1.0;
  double epsilon = 1.0;
  int n = 12;
  double r_cut = 2.0;
  double r_cut2 = 4.0;
  double inv_r_cut = 0.5;
};

struct PairTerms {
  double conservative;  // scalar along rhat
  double total;         // conservative + dissipative + random, along rhat
  double energy;        // phi(r)
};

// The exponents the law takes: 0 <= n < 2^kExponentBits (the model allows 6..400), so that (sigma/r)^n is
// pow_bits in a fixed number of steps, the same for every pair.
constexpr int kExponentBits = 9;

// The law of one pair: inv_r = 1 / r, rhat_dot_v = rhat . (v_i - v_j), theta of zero mean and unit variance,
// random_amplitude = lambda / sqrt(dt). N > 0: the exponent is N, fixed at compile time (the products of
// (sigma/r)^N fold to a fixed few); N = 0: c.n at run time.
// The pair kernels evaluate it inside their vector loops, each compiled for its own instruction set: always
// inlined, and with internal linkage so that no wider-ISA copy can stand in for another at link time.
template <int N = 0>
static inline __attribute__((always_inline)) PairTerms pair_terms(const PairCoeff& c, double r, double inv_r,
                                                                  double rhat_dot_v, double theta, double kappa,
                                                                  double random_amplitude) {
  const int n = N > 0 ? N : c.n;
  const double sr_n = pow_bits(c.sigma * inv_r, static_cast<unsigned>(n), kExponentBits);
  const double fc = n * c.epsilon * sr_n * inv_r;
  const double w_r = 1.0 - r * c.inv_r_cut;
  const double fd = -kappa * w_r * w_r * rhat_dot_v;
  const double fr = random_amplitude * w_r * theta;
  return {fc, fc + fd + fr, c.epsilon * sr_n};
}

}  // namespace fpk
