// Barker-Henderson diameters and virial coefficients (lib/theory/virial.h) against closed forms and the worked
// values of the project's reference notes (REFERENCES.md section 1).
#include "theory/virial.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "math/error.h"
#include "model/sizes.h"

namespace fpk {
namespace theory {
namespace {

constexpr double kPi = 3.14159265358979323846;

double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

// REFERENCES.md section 1, table at beta eps = 1: n, Gamma(1-1/n), 1+gamma/n, (approx-exact)/exact in %,
// 2nd-order series, d_B2/sigma (6 decimals; the error column to its printed digits).
struct BhRow {
  int n;
  double exact, first, err_pct, second, d_b2;
};
const BhRow kBhTable[] = {
    {6, 1.128787, 1.096203, -2.89, 1.123676, 1.210203},   {9, 1.077759, 1.064135, -1.26, 1.076346, 1.106332},
    {12, 1.055547, 1.048101, -0.705, 1.054970, 1.070109}, {18, 1.035286, 1.032068, -0.311, 1.035120, 1.041208},
    {24, 1.025836, 1.024051, -0.174, 1.025768, 1.029033}, {36, 1.016817, 1.016034, -0.077, 1.016797, 1.018183},
    {48, 1.012463, 1.012025, -0.043, 1.012455, 1.013217}, {72, 1.008210, 1.008017, -0.019, 1.008208, 1.008539},
    {100, 1.005872, 1.005772, -0.0099, 1.005871, 1.006041}, {200, 1.002911, 1.002886, -0.0025, 1.002911, 1.002953},
};

TEST(BarkerHenderson, ReferenceTable) {
  for (const BhRow& row : kBhTable) {
    const int n = row.n;
    const double exact = bh_diameter(1.0, 1.0, n, 1.0);
    EXPECT_NEAR(exact, row.exact, 5e-7) << n;
    EXPECT_NEAR(bh_diameter_paper(1.0, 1.0, n, 1.0), row.first, 5e-7) << n;
    const double err_pct = 100.0 * (bh_diameter_paper(1.0, 1.0, n, 1.0) - exact) / exact;
    const double digits = row.err_pct <= -1.0 ? 5e-3 : (row.err_pct <= -0.01 ? 5e-4 : 5e-5);
    EXPECT_NEAR(err_pct, row.err_pct, digits) << n;
    EXPECT_NEAR(bh_diameter_second_order(1.0, 1.0, n, 1.0), row.second, 5e-7) << n;
    EXPECT_NEAR(b2_diameter_power_law(1.0, 1.0, n, 1.0), row.d_b2, 5e-7) << n;
    // The first-order form always underestimates; the error is ~ -(pi^2/12 + gamma^2/2) / n^2.
    EXPECT_LT(bh_diameter_paper(1.0, 1.0, n, 1.0), exact);
    EXPECT_NEAR(err_pct / 100.0 * n * n, -0.989, n >= 24 ? 0.06 : 0.25) << n;
  }
}

TEST(BarkerHenderson, QuadratureMatchesClosedForm) {
  for (int n : {6, 7, 9, 12, 18, 24, 48, 100, 200, 400}) {
    for (double kT : {0.5, 1.0, 2.0}) {
      const QuadResult q = bh_diameter_integral(power_law_potential(1.3, 0.8, n), kT, {1e-13, 1.3, {}, 4000});
      EXPECT_TRUE(q.converged);
      EXPECT_LT(rel(q.value, bh_diameter(1.3, 0.8, n, kT)), 1e-13) << "n " << n << " kT " << kT;
      EXPECT_LT(q.error, 1e-12 * q.value);
    }
  }
  EXPECT_NEAR(bh_diameter_integral(power_law_potential(1.0, 1.0, 12), 1.0).value, 1.0555465648, 5e-11);
}

TEST(BarkerHenderson, TemperatureDependence) {  // d ~ T^(-1/n); REFERENCES: n = 12 at kT = eps/2 and 2 eps
  EXPECT_NEAR(bh_diameter(1.0, 1.0, 12, 0.5), 1.11831, 5e-6);
  EXPECT_NEAR(bh_diameter(1.0, 1.0, 12, 2.0), 0.99630, 5e-6);
  EXPECT_NEAR(bh_diameter(1.0, 1.0, 12, 0.5) / bh_diameter(1.0, 1.0, 12, 2.0), std::pow(4.0, 1.0 / 12), 1e-14);
}

TEST(BarkerHenderson, TruncatedPotentials) {  // REFERENCES: n = 12, kT = eps
  const PairPotential phi = power_law_potential(1.0, 1.0, 12);
  struct Case {
    double rc;
    bool shifted;
    double d;
  };
  for (const Case& c : {Case{1.5, false, 1.054497}, Case{1.5, true, 1.051051}, Case{2.5, true, 1.055519}}) {
    VirialOptions o;
    o.breakpoints = {c.rc};
    const QuadResult q = bh_diameter_integral(truncated_potential(phi, c.rc, c.shifted), 1.0, o);
    EXPECT_TRUE(q.converged);
    EXPECT_NEAR(q.value, c.d, 5e-7) << c.rc << " " << c.shifted;
  }
  // Unshifted truncation removes exactly int_rc^inf (1 - exp(-beta phi)).
  VirialOptions o;
  o.breakpoints = {1.5};
  const double cut = bh_diameter_integral(truncated_potential(phi, 1.5, false), 1.0, o).value;
  QuadOptions qo;
  const double tail = integrate_to_infinity([&](double r) { return one_minus_exp_neg(phi(r)); }, 1.5, qo).value;
  EXPECT_NEAR(cut + tail, bh_diameter(1.0, 1.0, 12, 1.0), 1e-14);
}

TEST(BarkerHenderson, AdditiveMixingRule) {
  // Common eps and n, sigma_ij = (sigma_i + sigma_j)/2: d_ij = (d_i + d_j)/2 exactly (REFERENCES section 1).
  const double s1 = 1.0, s2 = 3.5;
  const double d12 = bh_diameter_integral(power_law_potential(0.5 * (s1 + s2), 1.0, 12), 1.0, {1e-13, 2.0, {}, 4000}).value;
  EXPECT_NEAR(d12, 0.5 * (bh_diameter(s1, 1.0, 12, 1.0) + bh_diameter(s2, 1.0, 12, 1.0)), 1e-13 * d12);
}

TEST(BarkerHenderson, TabulatedPotential) {
  std::vector<double> r, phi;
  for (int i = 0; i <= 2500; ++i) {
    r.push_back(0.5 + 0.001 * i);
    phi.push_back(std::pow(r.back(), -12));
  }
  const TabulatedPotential t(r, phi);
  EXPECT_DOUBLE_EQ(t(0.75), std::pow(0.75, -12));  // a node
  EXPECT_NEAR(t(1.0005), std::pow(1.0005, -12), 5e-10);  // spline error ~ (5/384) h^4 max|phi|
  EXPECT_TRUE(std::isinf(t(0.4)));
  EXPECT_EQ(t(3.5), 0.0);
  const QuadResult q = bh_diameter_integral(t, 1.0);
  EXPECT_TRUE(q.converged);
  // The table ends at 3.0: the truncated tail int_3^inf r^-12 ~ 3^-11 / 11 is the only physics missing.
  const double tail = std::pow(3.0, -11) / 11.0;
  EXPECT_NEAR(q.value + tail, bh_diameter(1.0, 1.0, 12, 1.0), 1e-10);
  const QuadResult b = b2_integral(t, 1.0);
  EXPECT_NEAR(b.value + 2.0 * kPi * std::pow(3.0, -9) / 9.0, b2_power_law(1.0, 1.0, 12, 1.0), 1e-9);
  // A linear table is reproduced exactly by the natural spline.
  const TabulatedPotential lin({0.0, 1.0, 2.0, 3.0}, {3.0, 2.0, 1.0, 0.0});
  EXPECT_NEAR(lin(1.7), 1.3, 1e-15);
  EXPECT_THROW(TabulatedPotential({0.0, 1.0}, {1.0, 0.0}), Error);
  EXPECT_THROW(TabulatedPotential({0.0, 2.0, 1.0}, {1.0, 0.0, 0.0}), Error);
}

TEST(BarkerHenderson, NonPowerLawPotentials) {
  // A hard core of diameter 1: d = 1. Exponential repulsion A exp(-r/l), beta A = e^(c/l): d = c + l E_1-type
  // closed form d = l [ln(beta A) + gamma_E + E_1(beta A)] (E_1 negligible for beta A >> 1).
  VirialOptions o;
  o.breakpoints = {1.0};
  EXPECT_NEAR(bh_diameter_integral([](double r) { return r < 1.0 ? INFINITY : 0.0; }, 1.0, o).value, 1.0, 1e-15);
  const double l = 0.05, betaA = std::exp(1.0 / l);
  const QuadResult q = bh_diameter_integral([&](double r) { return betaA * std::exp(-r / l); }, 1.0);
  EXPECT_TRUE(q.converged);
  EXPECT_NEAR(q.value, l * (std::log(betaA) + 0.57721566490153286061), 1e-13);
}

TEST(SecondVirial, ClosedFormAndQuadrature) {
  for (int n : {4, 6, 9, 12, 24, 48, 200, 400}) {
    const double b2 = b2_power_law(1.0, 1.0, n, 1.0);
    const QuadResult q = b2_integral(power_law_potential(1.0, 1.0, n), 1.0);
    EXPECT_TRUE(q.converged);
    EXPECT_LT(rel(q.value, b2), n > 4 ? 1e-13 : 1e-11) << n;
    EXPECT_NEAR(std::cbrt(3.0 * b2 / (2.0 * kPi)), b2_diameter_power_law(1.0, 1.0, n, 1.0), 1e-14);
  }
  // Scaling: sigma^3 (beta eps)^(3/n).
  EXPECT_NEAR(b2_power_law(2.0, 3.0, 12, 1.5) / b2_power_law(1.0, 1.0, 12, 1.0), 8.0 * std::pow(2.0, 0.25), 1e-14);
  // Hard spheres: B2 = 2 pi sigma^3 / 3; attractive square well: B2 = b0 [1 - (lambda^3 - 1)(e^(beta eps) - 1)].
  const double b0 = 2.0 * kPi / 3.0;
  VirialOptions o;
  o.breakpoints = {1.0, 1.5};
  const double be = 0.7;
  const QuadResult sw = b2_integral([&](double r) { return r < 1.0 ? INFINITY : (r < 1.5 ? -be : 0.0); }, 1.0, o);
  EXPECT_NEAR(sw.value, b0 * (1.0 - (1.5 * 1.5 * 1.5 - 1.0) * (std::exp(be) - 1.0)), 1e-14);
  EXPECT_THROW(b2_power_law(1.0, 1.0, 3, 1.0), Error);
}

// Kihara's closed form for the square well (lambda <= 2), b0 = 2 pi sigma^3 / 3, x = e^(beta eps) - 1.
double square_well_b3(double lam, double x) {
  const double b0 = 2.0 * kPi / 3.0;
  const double l2 = lam * lam, l3 = l2 * lam, l4 = l2 * l2, l6 = l3 * l3;
  return b0 * b0 / 8.0 *
         (5.0 - (l6 - 18.0 * l4 + 32.0 * l3 - 15.0) * x - (2.0 * l6 - 36.0 * l4 + 32.0 * l3 + 18.0 * l2 - 16.0) * x * x -
          (6.0 * l6 - 18.0 * l4 + 18.0 * l2 - 6.0) * x * x * x);
}

TEST(ThirdVirial, HardSpheresAndSquareWells) {
  VirialOptions o;
  o.breakpoints = {1.0};
  EXPECT_NEAR(b3_integral([](double r) { return r < 1.0 ? INFINITY : 0.0; }, 1.0, o).value, 5.0 * kPi * kPi / 18.0,
              1e-14);
  for (double lam : {1.2, 1.5, 1.8, 2.0}) {
    for (double be : {0.3, 1.0}) {
      VirialOptions w;
      w.breakpoints = {1.0, lam};
      const QuadResult q = b3_integral([&](double r) { return r < 1.0 ? INFINITY : (r < lam ? -be : 0.0); }, 1.0, w);
      EXPECT_TRUE(q.converged);
      EXPECT_LT(rel(q.value, square_well_b3(lam, std::exp(be) - 1.0)), 1e-13) << lam << " " << be;
    }
  }
}

TEST(ThirdVirial, PowerLaw) {
  // Tan, Schultz & Kofke, Mol. Phys. 109, 123 (2011), Table 1, via SklogWiki "Soft sphere potential":
  // B3 at sigma = 1, beta eps = 1 is 3.79106644 (n = 12) and 5.55199919 (n = 6). The same table prints
  // 4.27563423 for n = 9, where this quadrature (and the GSL one in tests/theory/gsl) gives 4.2756423;
  // n = 9 is pinned to our value.
  EXPECT_NEAR(b3_power_law(1.0, 1.0, 12, 1.0), 3.79106644, 5e-9);
  EXPECT_NEAR(b3_power_law(1.0, 1.0, 6, 1.0), 5.55199919, 5e-9);
  EXPECT_NEAR(b3_power_law(1.0, 1.0, 9, 1.0), 4.275642295, 5e-9);
  // Scaling sigma^6 (beta eps)^(6/n), and the hard-sphere limit B3 / B2^2 -> 5/8 from below, monotonically.
  EXPECT_NEAR(b3_power_law(1.5, 2.0, 12, 0.5) / b3_power_law(1.0, 1.0, 12, 1.0), std::pow(1.5, 6) * 2.0, 1e-13);
  double last = 0.0;
  for (int n : {6, 9, 12, 24, 48, 100, 200, 400}) {
    const double b2 = b2_power_law(1.0, 1.0, n, 1.0);
    const double ratio = b3_power_law(1.0, 1.0, n, 1.0) / (b2 * b2);
    EXPECT_GT(ratio, last) << n;
    EXPECT_LT(ratio, 0.625) << n;
    last = ratio;
  }
  EXPECT_NEAR(last, 0.625, 1e-4);
}

}  // namespace
}  // namespace theory
}  // namespace fpk
