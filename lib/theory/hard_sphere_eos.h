// Hard-sphere equations of state (SPEC sections 3 and 7; docs/theory.md) for the low-pressure validation:
// Carnahan-Starling for one component and Boublik-Mansoori-Carnahan-Starling-Leland (BMCSL) for mixtures of
// any number of components, with the van der Waals one-fluid reduced pressure p* = beta p sum_k x_k d_k^3.
//
// Notation: eta (= xi_3) is the packing fraction, rho the total number density, x_k mole fractions (normalised
// here; they need not sum to 1 on input, but must be >= 0 with a positive sum), d_k > 0 hard-sphere (e.g.
// Barker-Henderson) diameters. The solvers bracket the root in eta in (0, 1) and use Brent's method
// (theory/root_find.h); results are good to a few ulps of eta (round trips p* -> eta -> p* to ~1e-15).
#pragma once

#include <array>
#include <vector>

namespace fpk {
namespace theory {

// Carnahan-Starling Z = beta p / rho = (1 + eta + eta^2 - eta^3) / (1 - eta)^3, 0 <= eta < 1.
double cs_compressibility(double eta);

// p* = beta p d^3 = (6 / pi) eta Z(eta).
double cs_reduced_pressure(double eta);

// The packing fraction with cs_reduced_pressure(eta) = p_star (p_star >= 0).
double cs_packing_fraction(double p_star);

// Moments xi_k = (pi / 6) rho sum_i x_i d_i^k, k = 0..3.
std::array<double, 4> bmcsl_moments(double rho, const std::vector<double>& x, const std::vector<double>& d);

// beta p = (6 / pi) [xi0 / (1 - xi3) + 3 xi1 xi2 / (1 - xi3)^2 + (3 - xi3) xi2^3 / (1 - xi3)^3].
double bmcsl_beta_p(double rho, const std::vector<double>& x, const std::vector<double>& d);

// Z = beta p / rho.
double bmcsl_compressibility(double rho, const std::vector<double>& x, const std::vector<double>& d);

// <d^3> = sum_k x_k d_k^3 (the van der Waals one-fluid size volume).
double mean_d3(const std::vector<double>& x, const std::vector<double>& d);

// p* = beta p <d^3> at packing fraction eta (0 <= eta < 1).
double bmcsl_reduced_pressure(double eta, const std::vector<double>& x, const std::vector<double>& d);

// Inverse: the packing fraction eta at which bmcsl_reduced_pressure(eta) = p_star.
double bmcsl_packing_fraction(double p_star, const std::vector<double>& x, const std::vector<double>& d);

// The same from the moments m_k = <d^k> (k = 0..3, number-weighted; m_0 = 1) of any diameter distribution,
// discrete or continuous: BMCSL depends on the distribution only through m_1 m_2 / m_3 and m_2^3 / m_3^2.
double bmcsl_packing_fraction_from_moments(double p_star, const std::array<double, 4>& m);

// The number-weighted moments <d^k>, k = 0..3, of the particles of a log-normal VOLUME distribution (median d50
// of the volume, sigma_ln = ln of the geometric standard deviation): the number distribution is log-normal with
// the same sigma_ln and median d50 e^(-3 sigma_ln^2), so <d^k> = d50^k e^(-3 k sigma_ln^2 + k^2 sigma_ln^2 / 2).
std::array<double, 4> log_normal_number_moments(double volume_median, double sigma_ln);

// Inverses in terms of beta p: the number density and the packing fraction at which bmcsl_beta_p = beta_p.
double bmcsl_number_density(double beta_p, const std::vector<double>& x, const std::vector<double>& d);
double bmcsl_packing_fraction_from_beta_p(double beta_p, const std::vector<double>& x, const std::vector<double>& d);

// Packing fraction <-> number density: eta = (pi / 6) rho <d^3>.
double packing_fraction_from_density(double rho, const std::vector<double>& x, const std::vector<double>& d);
double density_from_packing_fraction(double eta, const std::vector<double>& x, const std::vector<double>& d);

}  // namespace theory
}  // namespace fpk
