// Effective diameters and virial coefficients of a spherical pair potential, by quadrature (SPEC section 3;
// docs/theory.md). For setup and analysis only: these use the library's det_math functions but are not part
// of the deterministic time step.
//
//   Barker-Henderson diameter   d  = int_0^inf (1 - exp(-beta phi(r))) dr
//   second virial coefficient   B2 = 2 pi int_0^inf (1 - exp(-beta phi(r))) r^2 dr
//   third virial coefficient    B3 = -(8 pi^2 / 3) int int int_triangle r s t f(r) f(s) f(t) dr ds dt,
//                               f = exp(-beta phi) - 1 (the Mayer function), the (r, s, t) forming a triangle.
//
// The exact power-law diameter is fpk::bh_diameter (model/sizes.h) and the paper's expansion
// fpk::bh_diameter_paper; this header adds the general potential and the virial coefficients.
#pragma once

#include <functional>
#include <vector>

#include "math/quadrature.h"

namespace fpk {
namespace theory {

// A spherical pair potential phi(r) in energy units; may return +inf (hard core).
using PairPotential = std::function<double(double)>;

// epsilon (sigma / r)^n (integer power by multiplication).
PairPotential power_law_potential(double sigma, double epsilon, int n);

// phi(r) for r < r_c, else 0; `shifted` subtracts phi(r_c) inside the cutoff. Pass r_c as a breakpoint.
PairPotential truncated_potential(PairPotential phi, double r_c, bool shifted);

// A potential given as a table r_0 < r_1 < ... < r_{m-1} (m >= 3), interpolated by a natural cubic spline
// through (r_i, phi_i); +inf (a hard core) below r_0 and 0 beyond r_{m-1}. The table must start where
// beta phi is large (1 - exp(-beta phi(r_0)) ~ 1) and end where phi is negligible; the interpolation error is
// O(h^4 phi'''') and is the user's to control.
class TabulatedPotential {
 public:
  TabulatedPotential(std::vector<double> r, std::vector<double> phi);
  double operator()(double r) const;
  const std::vector<double>& nodes() const { return r_; }
  // As a PairPotential (copies the table).
  PairPotential function() const;

 private:
  std::vector<double> r_, phi_, m_;  // m_: second derivatives at the nodes
};

// Options for the integrals below: quadrature tolerances, the length scale L of the semi-infinite map
// (take the particle size; 1 in reduced units) and the potential's non-smooth points (cutoffs, tables).
struct VirialOptions {
  double rel_tol = 1e-13;
  double scale = 1.0;
  std::vector<double> breakpoints;
  int max_intervals = 4000;
};

// 1 - exp(-x), accurate for small |x| (no cancellation), 1 for x = +inf.
double one_minus_exp_neg(double x);

// Barker-Henderson diameter of phi at temperature kT (value, error estimate, convergence).
QuadResult bh_diameter_integral(const PairPotential& phi, double kT, const VirialOptions& opt = {});
QuadResult bh_diameter_integral(const TabulatedPotential& phi, double kT, VirialOptions opt = {});

// B2 by quadrature; needs phi to decay faster than r^-3.
QuadResult b2_integral(const PairPotential& phi, double kT, const VirialOptions& opt = {});
QuadResult b2_integral(const TabulatedPotential& phi, double kT, VirialOptions opt = {});

// B2 of the power law in closed form: (2 pi / 3) sigma^3 (beta eps)^(3/n) Gamma(1 - 3/n), n > 3.
double b2_power_law(double sigma, double epsilon, int n, double kT);

// The B2-equivalent diameter (3 B2 / 2 pi)^(1/3) of the power law: sigma (beta eps)^(1/n) Gamma(1 - 3/n)^(1/3).
double b2_diameter_power_law(double sigma, double epsilon, int n, double kT);

// The paper's diameter expansion to second order: sigma (beta eps)^(1/n) [1 + gamma_E/n + (gamma_E^2/2 +
// pi^2/12)/n^2] (REFERENCES section 1; for comparison with the first-order fpk::bh_diameter_paper).
double bh_diameter_second_order(double sigma, double epsilon, int n, double kT);

// B3 by nested quadrature, B3 = -16 pi^2 int_0^inf dr r f(r) int_{r/2}^r ds s f(s) [G(s) - G(r - s)],
// G(u) = int_0^u t f(t) dt (the triangle integral ordered t <= s <= r). The error field is the outer
// quadrature's estimate only; the inner integrals run at rel_tol / 10. Needs phi to decay faster than r^-3.
// Breakpoints b_i of phi are propagated to the kinks of the nested integrands (b_i, 2 b_i, b_i + b_j).
QuadResult b3_integral(const PairPotential& phi, double kT, const VirialOptions& opt = {});

// B3 of the power law: B3*(n) sigma^6 (beta eps)^(6/n), with B3*(n) = b3_integral of r^-n at kT = 1.
// Hard spheres (n -> inf): B3 = (5/8) B2^2 = 5 pi^2 sigma^6 / 18.
double b3_power_law(double sigma, double epsilon, int n, double kT);

}  // namespace theory
}  // namespace fpk
