#include "theory/virial.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <string>
#include <utility>

#include "math/det_math.h"
#include "math/error.h"
#include "model/sizes.h"

namespace fpk {
namespace theory {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kEulerGamma = 0.57721566490153286061;
constexpr double kInf = std::numeric_limits<double>::infinity();

void check_kT(double kT) {
  if (!(kT > 0.0) || !std::isfinite(kT)) throw Error("virial: kT must be > 0 and finite");
}

QuadOptions quad_options(const VirialOptions& v) {
  QuadOptions q;
  q.rel_tol = v.rel_tol;
  q.scale = v.scale;
  q.breakpoints = v.breakpoints;
  q.max_intervals = v.max_intervals;
  return q;
}

VirialOptions with_table_nodes(VirialOptions opt, const TabulatedPotential& t) {
  opt.breakpoints.insert(opt.breakpoints.end(), t.nodes().begin(), t.nodes().end());
  opt.max_intervals = std::max(opt.max_intervals, 4 * static_cast<int>(t.nodes().size()) + 64);
  return opt;
}

// G(u) = int_0^u t f(t) dt, from a table of cumulative integrals on a grid of spacing h plus one short
// adaptive integral; beyond the grid it continues from the last grid point.
class FirstMoment {
 public:
  FirstMoment(RealFunction tf, double scale, std::vector<double> bps, double rel_tol)
      : tf_(std::move(tf)), h_(scale / 32.0), bps_(std::move(bps)) {
    opt_.rel_tol = rel_tol;
    opt_.abs_tol = 1e-19 * scale * scale;
    opt_.max_intervals = 2000;
    const int cells = 32 * 64;  // the grid covers [0, 64 L]
    grid_.assign(cells + 1, 0.0);
    for (int k = 0; k < cells; ++k) grid_[k + 1] = grid_[k] + piece(k * h_, (k + 1) * h_);
  }
  double operator()(double u) const {
    if (u <= 0.0) return 0.0;
    const double last = (static_cast<double>(grid_.size()) - 1.0) * h_;
    if (u >= last) return grid_.back() + piece(last, u);
    const size_t k = static_cast<size_t>(u / h_);
    const double uk = static_cast<double>(k) * h_;
    return grid_[k] + piece(uk, u);
  }

 private:
  double piece(double a, double b) const {
    if (b <= a) return 0.0;
    QuadOptions o = opt_;
    for (double x : bps_)
      if (x > a && x < b) o.breakpoints.push_back(x);
    return integrate(tf_, a, b, o).value;
  }
  RealFunction tf_;
  double h_;
  std::vector<double> bps_;
  QuadOptions opt_;
  std::vector<double> grid_;
};

}  // namespace

PairPotential power_law_potential(double sigma, double epsilon, int n) {
  if (!(sigma > 0.0) || !(epsilon >= 0.0) || n < 1) throw Error("power_law_potential: sigma > 0, epsilon >= 0, n >= 1");
  return [sigma, epsilon, n](double r) { return epsilon * pow_int(sigma / r, n); };
}

PairPotential truncated_potential(PairPotential phi, double r_c, bool shifted) {
  if (!(r_c > 0.0)) throw Error("truncated_potential: r_c must be > 0");
  const double shift = shifted ? phi(r_c) : 0.0;
  return [phi = std::move(phi), r_c, shift](double r) { return r < r_c ? phi(r) - shift : 0.0; };
}

TabulatedPotential::TabulatedPotential(std::vector<double> r, std::vector<double> phi)
    : r_(std::move(r)), phi_(std::move(phi)) {
  const size_t m = r_.size();
  if (m < 3 || phi_.size() != m) throw Error("TabulatedPotential: need >= 3 points and as many phi as r");
  for (size_t i = 0; i < m; ++i) {
    if (!std::isfinite(r_[i]) || !std::isfinite(phi_[i])) throw Error("TabulatedPotential: values must be finite");
    if (i > 0 && !(r_[i] > r_[i - 1])) throw Error("TabulatedPotential: r must increase strictly");
  }
  if (!(r_[0] >= 0.0)) throw Error("TabulatedPotential: r must be >= 0");
  // Natural cubic spline: second derivatives m_i with m_0 = m_{m-1} = 0 (tridiagonal solve, Thomas).
  m_.assign(m, 0.0);
  std::vector<double> c(m, 0.0), rhs(m, 0.0);
  for (size_t i = 1; i + 1 < m; ++i) {
    const double h0 = r_[i] - r_[i - 1], h1 = r_[i + 1] - r_[i];
    const double diag = 2.0 * (h0 + h1);
    const double s = 6.0 * ((phi_[i + 1] - phi_[i]) / h1 - (phi_[i] - phi_[i - 1]) / h0);
    const double denom = diag - h0 * c[i - 1];
    c[i] = h1 / denom;
    rhs[i] = (s - h0 * rhs[i - 1]) / denom;
  }
  for (size_t i = m - 2; i >= 1; --i) {
    m_[i] = rhs[i] - c[i] * m_[i + 1];
    if (i == 1) break;
  }
}

double TabulatedPotential::operator()(double r) const {
  if (r < r_.front()) return kInf;
  if (r > r_.back()) return 0.0;
  size_t k = static_cast<size_t>(std::upper_bound(r_.begin(), r_.end(), r) - r_.begin());
  if (k >= r_.size()) k = r_.size() - 1;
  if (k == 0) k = 1;
  const size_t i = k - 1;
  const double h = r_[k] - r_[i];
  const double a = (r_[k] - r) / h, b = (r - r_[i]) / h;
  return a * phi_[i] + b * phi_[k] + ((a * a * a - a) * m_[i] + (b * b * b - b) * m_[k]) * (h * h) / 6.0;
}

PairPotential TabulatedPotential::function() const {
  TabulatedPotential copy = *this;
  return [copy](double r) { return copy(r); };
}

double one_minus_exp_neg(double x) {
  if (x != x) return x;
  if (x >= 745.0) return 1.0;
  return x * det_expm1_over_x(-x);
}

QuadResult bh_diameter_integral(const PairPotential& phi, double kT, const VirialOptions& opt) {
  check_kT(kT);
  const RealFunction g = [&](double r) { return one_minus_exp_neg(phi(r) / kT); };
  return integrate_to_infinity(g, 0.0, quad_options(opt));
}

QuadResult bh_diameter_integral(const TabulatedPotential& phi, double kT, VirialOptions opt) {
  return bh_diameter_integral(phi.function(), kT, with_table_nodes(std::move(opt), phi));
}

QuadResult b2_integral(const PairPotential& phi, double kT, const VirialOptions& opt) {
  check_kT(kT);
  const RealFunction g = [&](double r) { return r * r * one_minus_exp_neg(phi(r) / kT); };
  QuadResult q = integrate_to_infinity(g, 0.0, quad_options(opt));
  q.value *= 2.0 * kPi;
  q.error *= 2.0 * kPi;
  return q;
}

QuadResult b2_integral(const TabulatedPotential& phi, double kT, VirialOptions opt) {
  return b2_integral(phi.function(), kT, with_table_nodes(std::move(opt), phi));
}

double b2_power_law(double sigma, double epsilon, int n, double kT) {
  if (n <= 3) throw Error("b2_power_law: B2 diverges for n <= 3 (got n = " + std::to_string(n) + ")");
  const double c = contact_length(sigma, epsilon, n, kT);
  return 2.0 * kPi / 3.0 * c * c * c * det_gamma(1.0 - 3.0 / n);
}

double b2_diameter_power_law(double sigma, double epsilon, int n, double kT) {
  if (n <= 3) throw Error("b2_diameter_power_law: B2 diverges for n <= 3");
  return contact_length(sigma, epsilon, n, kT) * det_pow(det_gamma(1.0 - 3.0 / n), 1.0 / 3.0);
}

double bh_diameter_second_order(double sigma, double epsilon, int n, double kT) {
  const double inv = 1.0 / n;
  return contact_length(sigma, epsilon, n, kT) *
         (1.0 + kEulerGamma * inv + (0.5 * kEulerGamma * kEulerGamma + kPi * kPi / 12.0) * inv * inv);
}

QuadResult b3_integral(const PairPotential& phi, double kT, const VirialOptions& opt) {
  check_kT(kT);
  const double L = opt.scale;
  if (!(L > 0.0)) throw Error("b3_integral: scale must be > 0");
  const RealFunction f = [&](double r) { return -one_minus_exp_neg(phi(r) / kT); };
  const RealFunction tf = [&](double t) { return t * f(t); };
  const double inner_tol = opt.rel_tol * 0.1;
  std::vector<double> bps;
  for (double b : opt.breakpoints)
    if (b > 0.0 && std::isfinite(b)) bps.push_back(b);
  const FirstMoment G(tf, L, bps, inner_tol);

  const RealFunction outer = [&](double r) {
    const double fr = f(r);
    if (fr == 0.0) return 0.0;
    QuadOptions qi;
    qi.rel_tol = inner_tol;
    qi.abs_tol = 1e-20 * L * L * L * L;
    qi.max_intervals = 2000;
    for (double b : bps) {
      if (b > 0.5 * r && b < r) qi.breakpoints.push_back(b);
      if (r - b > 0.5 * r && r - b < r) qi.breakpoints.push_back(r - b);
    }
    const RealFunction inner = [&](double s) { return s * f(s) * (G(s) - G(r - s)); };
    return r * fr * integrate(inner, 0.5 * r, r, qi).value;
  };
  QuadOptions qo = quad_options(opt);
  qo.breakpoints.clear();
  for (size_t i = 0; i < bps.size(); ++i) {
    for (size_t j = i; j < bps.size(); ++j) qo.breakpoints.push_back(bps[i] + bps[j]);
    qo.breakpoints.push_back(bps[i]);
  }
  QuadResult q = integrate_to_infinity(outer, 0.0, qo);
  q.value *= -16.0 * kPi * kPi;
  q.error *= 16.0 * kPi * kPi;
  return q;
}

double b3_power_law(double sigma, double epsilon, int n, double kT) {
  if (n <= 3) throw Error("b3_power_law: B3 diverges for n <= 3");
  static std::mutex mutex;
  static std::map<int, double> reduced;  // B3*(n), computed once per n
  double b3 = 0.0;
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto it = reduced.find(n);
    if (it == reduced.end()) {
      VirialOptions o;
      o.rel_tol = 1e-12;
      const QuadResult q = b3_integral(power_law_potential(1.0, 1.0, n), 1.0, o);
      if (!q.converged) throw Error("b3_power_law: quadrature did not converge for n = " + std::to_string(n));
      it = reduced.emplace(n, q.value).first;
    }
    b3 = it->second;
  }
  const double c = contact_length(sigma, epsilon, n, kT);
  const double c3 = c * c * c;
  return b3 * c3 * c3;
}

}  // namespace theory
}  // namespace fpk
