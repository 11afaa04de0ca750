#include "theory/hard_sphere_eos.h"

#include <cmath>
#include <string>

#include "math/error.h"
#include "theory/root_find.h"

namespace fpk {
namespace theory {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Mixture moments <d^k> (k = 0..3) of the normalised composition.
std::array<double, 4> size_moments(const std::vector<double>& x, const std::vector<double>& d) {
  if (x.empty() || x.size() != d.size()) throw Error("BMCSL: need one mole fraction per diameter (and >= 1)");
  double sx = 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] >= 0.0) || !std::isfinite(x[i])) throw Error("BMCSL: mole fractions must be finite and >= 0");
    if (!(d[i] > 0.0) || !std::isfinite(d[i])) throw Error("BMCSL: diameters must be finite and > 0");
    sx += x[i];
  }
  if (!(sx > 0.0)) throw Error("BMCSL: mole fractions must have a positive sum");
  std::array<double, 4> m{0.0, 0.0, 0.0, 0.0};
  for (size_t i = 0; i < x.size(); ++i) {
    const double w = x[i] / sx;
    m[0] += w;
    m[1] += w * d[i];
    m[2] += w * d[i] * d[i];
    m[3] += w * d[i] * d[i] * d[i];
  }
  return m;
}

void check_eta(double eta) {
  if (!(eta >= 0.0) || !(eta < 1.0)) throw Error("hard-sphere EOS: packing fraction must lie in [0, 1)");
}

// p*(eta) = (6/pi) [eta/(1-eta) + 3 A eta^2/(1-eta)^2 + (3-eta) B eta^3/(1-eta)^3],
// A = <d><d^2>/<d^3>, B = <d^2>^3/<d^3>^2 (A = B = 1 for one size: Carnahan-Starling).
double reduced_pressure_ab(double eta, double A, double B) {
  const double u = 1.0 - eta;
  return 6.0 / kPi * (eta / u + 3.0 * A * eta * eta / (u * u) + (3.0 - eta) * B * eta * eta * eta / (u * u * u));
}

// eta with reduced_pressure_ab(eta) = p_star: bracket [0, 1 - 2^-k], then Brent.
double solve_eta(double p_star, double A, double B) {
  if (!(p_star >= 0.0) || !std::isfinite(p_star)) throw Error("hard-sphere EOS: p* must be finite and >= 0");
  if (p_star == 0.0) return 0.0;
  const auto g = [&](double eta) { return reduced_pressure_ab(eta, A, B) - p_star; };
  double hi = 0.5;
  for (int k = 2; g(hi) < 0.0; ++k) {
    if (k > 60) throw Error("hard-sphere EOS: p* too large to bracket");
    hi = 1.0 - std::ldexp(1.0, -k);
  }
  const RootResult r = brent_root(g, 0.0, hi);
  if (!r.converged) throw Error("hard-sphere EOS: root finder did not converge at p* = " + std::to_string(p_star));
  return r.root;
}

}  // namespace

double cs_compressibility(double eta) {
  check_eta(eta);
  const double u = 1.0 - eta;
  return (1.0 + eta + eta * eta - eta * eta * eta) / (u * u * u);
}

double cs_reduced_pressure(double eta) { return 6.0 / kPi * eta * cs_compressibility(eta); }

double cs_packing_fraction(double p_star) { return solve_eta(p_star, 1.0, 1.0); }

std::array<double, 4> bmcsl_moments(double rho, const std::vector<double>& x, const std::vector<double>& d) {
  if (!(rho >= 0.0) || !std::isfinite(rho)) throw Error("BMCSL: density must be finite and >= 0");
  const std::array<double, 4> m = size_moments(x, d);
  const double c = kPi / 6.0 * rho;
  return {c * m[0], c * m[1], c * m[2], c * m[3]};
}

double bmcsl_beta_p(double rho, const std::vector<double>& x, const std::vector<double>& d) {
  const std::array<double, 4> xi = bmcsl_moments(rho, x, d);
  check_eta(xi[3]);
  const double u = 1.0 - xi[3];
  return 6.0 / kPi *
         (xi[0] / u + 3.0 * xi[1] * xi[2] / (u * u) + (3.0 - xi[3]) * xi[2] * xi[2] * xi[2] / (u * u * u));
}

double bmcsl_compressibility(double rho, const std::vector<double>& x, const std::vector<double>& d) {
  if (rho == 0.0) {
    size_moments(x, d);
    return 1.0;
  }
  return bmcsl_beta_p(rho, x, d) / rho;
}

double mean_d3(const std::vector<double>& x, const std::vector<double>& d) { return size_moments(x, d)[3]; }

double bmcsl_reduced_pressure(double eta, const std::vector<double>& x, const std::vector<double>& d) {
  check_eta(eta);
  const std::array<double, 4> m = size_moments(x, d);
  return reduced_pressure_ab(eta, m[1] * m[2] / m[3], m[2] * m[2] * m[2] / (m[3] * m[3]));
}

double bmcsl_packing_fraction(double p_star, const std::vector<double>& x, const std::vector<double>& d) {
  const std::array<double, 4> m = size_moments(x, d);
  return solve_eta(p_star, m[1] * m[2] / m[3], m[2] * m[2] * m[2] / (m[3] * m[3]));
}

double bmcsl_packing_fraction_from_moments(double p_star, const std::array<double, 4>& m) {
  if (!(m[1] > 0 && m[2] > 0 && m[3] > 0)) throw Error("BMCSL: the diameter moments must be > 0");
  return solve_eta(p_star, m[1] * m[2] / m[3], m[2] * m[2] * m[2] / (m[3] * m[3]));
}

std::array<double, 4> log_normal_number_moments(double volume_median, double sigma_ln) {
  std::array<double, 4> m{};
  for (int k = 0; k < 4; ++k)
    m[k] = std::pow(volume_median, k) * std::exp(-3.0 * k * sigma_ln * sigma_ln + 0.5 * k * k * sigma_ln * sigma_ln);
  return m;
}

double bmcsl_packing_fraction_from_beta_p(double beta_p, const std::vector<double>& x, const std::vector<double>& d) {
  return bmcsl_packing_fraction(beta_p * mean_d3(x, d), x, d);
}

double bmcsl_number_density(double beta_p, const std::vector<double>& x, const std::vector<double>& d) {
  return density_from_packing_fraction(bmcsl_packing_fraction_from_beta_p(beta_p, x, d), x, d);
}

double packing_fraction_from_density(double rho, const std::vector<double>& x, const std::vector<double>& d) {
  return kPi / 6.0 * rho * mean_d3(x, d);
}

double density_from_packing_fraction(double eta, const std::vector<double>& x, const std::vector<double>& d) {
  return 6.0 * eta / (kPi * mean_d3(x, d));
}

}  // namespace theory
}  // namespace fpk
