// Adaptive Gauss-Kronrod quadrature (7-point Gauss, 15-point Kronrod; the QUADPACK QAG scheme with
// global bisection of the interval of largest error) for setup and analysis, never the time step. In lib/math
// because set-up uses it (the union volumes that give beta p): only + - * / sqrt, the same bits on every CPU.
//
// Accuracy: the error estimate of each interval is the QUADPACK one,
//   err = resasc * min(1, (200 |K15 - G7| / resasc)^1.5),
// which is pessimistic once the rule resolves the integrand; the loop stops when the summed estimate is
// <= max(abs_tol, rel_tol |I|). With the default rel_tol = 1e-13 the BH and B2 integrals of smooth potentials
// agree with GSL's QAGIU to ~1e-15 relative (tests/theory/gsl). An interval whose estimate is at the
// rounding floor (50 eps * integral of |f| over it) or too short to bisect is not split further; if the
// target is still missed when max_intervals is reached, `converged` is false.
//
// Semi-infinite ranges [a, inf) use r = a + L (1 - t) / t, t in (0, 1]: choose the length scale L as the
// range where the integrand changes (e.g. the size of the particle); L = 1 is right for reduced units.
// Discontinuities of the integrand or of its low derivatives belong in `breakpoints`.
#pragma once

#include <functional>
#include <vector>

namespace fpk {

using RealFunction = std::function<double(double)>;

struct QuadOptions {
  double rel_tol = 1e-13;
  double abs_tol = 0.0;
  int max_intervals = 4000;
  double scale = 1.0;               // L of the semi-infinite map (> 0)
  std::vector<double> breakpoints;  // points inside the range where the integrand is not smooth
};

struct QuadResult {
  double value = 0.0;
  double error = 0.0;    // estimated absolute error
  int evaluations = 0;   // integrand calls
  int intervals = 0;     // intervals at the end
  bool converged = false;
};

// integral_a^b f(x) dx for finite a, b (b < a gives the negative).
QuadResult integrate(const RealFunction& f, double a, double b, const QuadOptions& opt = {});

// integral_a^inf f(x) dx.
QuadResult integrate_to_infinity(const RealFunction& f, double a, const QuadOptions& opt = {});

// One G7-K15 rule on [a, b]: the Kronrod value; *gauss (if given) gets the Gauss value. For tests.
double gauss_kronrod_15(const RealFunction& f, double a, double b, double* gauss = nullptr);

}  // namespace fpk
