#include "theory/root_find.h"

#include <cmath>
#include <limits>

#include "math/error.h"

namespace fpk {
namespace theory {

RootResult brent_root(const std::function<double(double)>& f, double a, double b, const RootOptions& opt) {
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  double fa = f(a), fb = f(b);
  if (!std::isfinite(fa) || !std::isfinite(fb)) throw Error("brent_root: f is not finite at a bracket end");
  if ((fa > 0.0 && fb > 0.0) || (fa < 0.0 && fb < 0.0)) throw Error("brent_root: f(a) and f(b) have the same sign");
  RootResult r;
  if (fa == 0.0) {
    r.root = a;
    r.converged = true;
    return r;
  }
  // b is the best estimate, a the previous one, c the other end of the bracket [b, c].
  double c = a, fc = fa;
  double d = b - a, e = d;
  for (int it = 1; it <= opt.max_iter; ++it) {
    r.iterations = it;
    if ((fb > 0.0 && fc > 0.0) || (fb < 0.0 && fc < 0.0)) {
      c = a;
      fc = fa;
      d = b - a;
      e = d;
    }
    if (std::fabs(fc) < std::fabs(fb)) {
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol = 2.0 * kEps * std::fabs(b) + 0.5 * opt.x_tol;
    const double m = 0.5 * (c - b);
    if (std::fabs(m) <= tol || fb == 0.0) {
      r.converged = true;
      break;
    }
    if (std::fabs(e) >= tol && std::fabs(fa) > std::fabs(fb)) {
      // Interpolation: secant if only two distinct points, inverse quadratic otherwise.
      double p, q;
      const double s = fb / fa;
      if (a == c) {
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {
        const double qq = fa / fc;
        const double rr = fb / fc;
        p = s * (2.0 * m * qq * (qq - rr) - (b - a) * (rr - 1.0));
        q = (qq - 1.0) * (rr - 1.0) * (s - 1.0);
      }
      if (p > 0.0)
        q = -q;
      else
        p = -p;
      if (2.0 * p < 3.0 * m * q - std::fabs(tol * q) && p < std::fabs(0.5 * e * q)) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = m;
      }
    } else {
      d = m;
      e = m;
    }
    a = b;
    fa = fb;
    if (std::fabs(d) > tol)
      b += d;
    else
      b += (m > 0.0 ? tol : -tol);
    fb = f(b);
    if (!std::isfinite(fb)) throw Error("brent_root: f is not finite inside the bracket");
  }
  r.root = b;
  r.f_root = fb;
  return r;
}

}  // namespace theory
}  // namespace fpk
