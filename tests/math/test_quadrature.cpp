#include "math/quadrature.h"

#include <gtest/gtest.h>

#include <cmath>

#include "math/error.h"
#include "theory/root_find.h"

namespace fpk {
namespace theory {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The Kronrod rule is exact for polynomials of degree <= 22, the embedded Gauss rule for degree <= 13: this
// pins every node and weight to double precision.
TEST(GaussKronrod15, PolynomialExactness) {
  for (int k = 0; k <= 22; ++k) {
    const RealFunction f = [k](double x) { return std::pow(x, k); };
    double g = 0.0;
    const double v = gauss_kronrod_15(f, 0.0, 1.0, &g);
    const double exact = 1.0 / (k + 1);
    EXPECT_NEAR(v, exact, 4e-16) << "Kronrod, degree " << k;
    if (k <= 13) {
      EXPECT_NEAR(g, exact, 4e-16) << "Gauss, degree " << k;
    }
  }
  // ... and no further: Kronrod fails at degree 24, Gauss at degree 14.
  EXPECT_GT(std::fabs(gauss_kronrod_15([](double x) { return std::pow(x, 24); }, -1.0, 1.0) - 2.0 / 25), 1e-12);
  double g = 0.0;
  gauss_kronrod_15([](double x) { return std::pow(x, 14); }, -1.0, 1.0, &g);
  EXPECT_GT(std::fabs(g - 2.0 / 15), 1e-12);
}

TEST(Integrate, SmoothAndSingular) {
  QuadResult r = integrate([](double x) { return std::exp(x); }, 0.0, 1.0);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.value, std::exp(1.0) - 1.0, 1e-15);
  r = integrate([](double x) { return std::sqrt(x); }, 0.0, 1.0);  // endpoint singularity in f'
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.value, 2.0 / 3.0, 1e-13);
  r = integrate([](double x) { return 1.0 / std::sqrt(x); }, 0.0, 1.0);  // integrable singularity
  EXPECT_NEAR(r.value, 2.0, 1e-9);
  r = integrate([](double x) { return std::sin(x); }, kPi, 0.0);  // reversed limits
  EXPECT_NEAR(r.value, -2.0, 1e-14);
  EXPECT_EQ(integrate([](double) { return 1.0; }, 2.0, 2.0).value, 0.0);
}

TEST(Integrate, BreakpointsResolveJumps) {
  const RealFunction step = [](double x) { return x < 0.3 ? 1.0 : 0.25; };
  QuadOptions o;
  o.breakpoints = {0.3};
  QuadResult r = integrate(step, 0.0, 1.0, o);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.value, 0.3 + 0.25 * 0.7, 1e-15);
  EXPECT_EQ(r.evaluations, 2 * 15);
  // Without the breakpoint bisection still gets there, at a cost.
  QuadResult s = integrate(step, 0.0, 1.0);
  EXPECT_NEAR(s.value, 0.475, 1e-12);
  EXPECT_GT(s.evaluations, r.evaluations);
}

TEST(Integrate, ToInfinity) {
  QuadResult r = integrate_to_infinity([](double x) { return std::exp(-x); }, 0.0);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.value, 1.0, 1e-14);
  r = integrate_to_infinity([](double x) { return 1.0 / (1.0 + x * x); }, 0.0);
  EXPECT_NEAR(r.value, kPi / 2.0, 1e-14);
  r = integrate_to_infinity([](double x) { return std::exp(-x * x); }, 0.0);
  EXPECT_NEAR(r.value, std::sqrt(kPi) / 2.0, 1e-14);
  QuadOptions o;
  o.scale = 1e-3;  // a small length scale: the map follows it
  r = integrate_to_infinity([](double x) { return std::exp(-(x - 2.0) / 1e-3); }, 2.0, o);
  EXPECT_NEAR(r.value / 1e-3, 1.0, 1e-13);
  EXPECT_TRUE(r.converged);
}

TEST(Integrate, ReportsFailureAndBadArguments) {
  QuadOptions o;
  o.max_intervals = 3;
  const QuadResult r = integrate([](double x) { return std::sin(1.0 / (x + 1e-3)); }, 0.0, 1.0, o);
  EXPECT_FALSE(r.converged);
  EXPECT_LE(r.intervals, 3);
  EXPECT_THROW(integrate([](double x) { return x; }, 0.0, INFINITY), Error);
  QuadOptions bad;
  bad.scale = 0.0;
  EXPECT_THROW(integrate_to_infinity([](double x) { return std::exp(-x); }, 0.0, bad), Error);
  bad = QuadOptions{};
  bad.rel_tol = -1.0;
  EXPECT_THROW(integrate([](double x) { return x; }, 0.0, 1.0, bad), Error);
}

TEST(BrentRoot, FindsRootsToRounding) {
  RootResult r = brent_root([](double x) { return std::cos(x) - x; }, 0.0, 1.0);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.root, 0.7390851332151607, 2e-16);
  r = brent_root([](double x) { return x * x * x - 2.0; }, 0.0, 2.0);
  EXPECT_NEAR(r.root, std::cbrt(2.0), 4e-16);
  r = brent_root([](double x) { return (x - 1.0) * (x - 1.0) * (x - 1.0); }, -3.0, 2.0);  // flat triple root
  EXPECT_NEAR(r.root, 1.0, 1e-5);
  r = brent_root([](double x) { return x - 0.25; }, 0.25, 3.0);  // root at an end
  EXPECT_EQ(r.root, 0.25);
  r = brent_root([](double x) { return x < 0.4 ? -1.0 : 1.0; }, 0.0, 1.0);  // a jump: bisection fallback
  EXPECT_NEAR(r.root, 0.4, 1e-15);
  RootOptions loose;
  loose.x_tol = 1e-3;
  r = brent_root([](double x) { return std::exp(x) - 2.0; }, 0.0, 1.0, loose);
  EXPECT_NEAR(r.root, std::log(2.0), 1e-3);
}

TEST(BrentRoot, RejectsBadBrackets) {
  EXPECT_THROW(brent_root([](double x) { return x * x + 1.0; }, -1.0, 1.0), Error);
  EXPECT_THROW(brent_root([](double x) { return std::log(x); }, 0.0, 2.0), Error);
}

}  // namespace
}  // namespace theory
}  // namespace fpk
