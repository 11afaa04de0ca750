// The std:: functions serve as references only; lib/ must not call them.
#include "math/det_math.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace fpk {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Uniform doubles from raw engine bits, so sample points do not depend on the
// standard library's distribution implementation.
class Sampler {
 public:
  explicit Sampler(uint64_t seed) : g_(seed) {}
  double uniform(double a, double b) {
    return a + (b - a) * (static_cast<double>(g_() >> 11) * 0x1p-53);
  }

 private:
  std::mt19937_64 g_;
};

double rel_err(double got, double ref) { return std::fabs(got - ref) / std::fabs(ref); }

TEST(DetMath, ExpMatchesStd) {
  Sampler s(1);
  double worst = 0.0, worst_x = 0.0;
  for (int i = 0; i < 400000; ++i) {
    double x = i % 4 == 0 ? s.uniform(-2.0, 2.0) : s.uniform(-700.0, 700.0);
    if (i % 8 == 1) x = s.uniform(-1e-6, 1e-6);
    double e = rel_err(det_exp(x), std::exp(x));
    if (e > worst) { worst = e; worst_x = x; }
  }
  EXPECT_LT(worst, 4e-16) << "at x = " << worst_x;
}

TEST(DetMath, ExpSpecialValues) {
  EXPECT_EQ(det_exp(0.0), 1.0);
  EXPECT_EQ(det_exp(-0.0), 1.0);
  EXPECT_EQ(det_exp(710.0), kInf);
  EXPECT_EQ(det_exp(kInf), kInf);
  EXPECT_EQ(det_exp(-746.0), 0.0);
  EXPECT_EQ(det_exp(-kInf), 0.0);
  EXPECT_TRUE(std::isnan(det_exp(kNaN)));
  EXPECT_LT(rel_err(det_exp(709.78), std::exp(709.78)), 4e-16);
  EXPECT_LT(rel_err(det_exp(1.0), 2.718281828459045), 4e-16);
}

TEST(DetMath, Expm1OverX) {
  EXPECT_EQ(det_expm1_over_x(0.0), 1.0);
  EXPECT_EQ(det_expm1_over_x(1e-300), 1.0);
  EXPECT_EQ(det_expm1_over_x(kInf), kInf);
  EXPECT_EQ(det_expm1_over_x(-kInf), 0.0);
  Sampler s(2);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    double x = i % 2 == 0 ? s.uniform(-1.0, 1.0) : s.uniform(-40.0, 40.0);
    if (i % 10 == 3) x = s.uniform(-1e-8, 1e-8);
    if (x == 0.0) continue;
    worst = std::fmax(worst, rel_err(det_expm1_over_x(x), std::expm1(x) / x));
  }
  EXPECT_LT(worst, 1e-15);
}

TEST(DetMath, LogMatchesStd) {
  Sampler s(3);
  double worst = 0.0, worst_x = 0.0;
  for (int i = 0; i < 400000; ++i) {
    double x = std::exp(s.uniform(-740.0, 709.0));
    if (i % 3 == 0) x = s.uniform(0.5, 2.0);
    if (i % 5 == 0) x = 1.0 + s.uniform(-1e-7, 1e-7);
    if (x == 1.0) continue;
    double e = rel_err(det_log(x), std::log(x));
    if (e > worst) { worst = e; worst_x = x; }
  }
  EXPECT_LT(worst, 4e-16) << "at x = " << worst_x;
}

TEST(DetMath, LogSpecialValues) {
  EXPECT_EQ(det_log(1.0), 0.0);
  EXPECT_EQ(det_log(0.0), -kInf);
  EXPECT_EQ(det_log(kInf), kInf);
  EXPECT_TRUE(std::isnan(det_log(-1.0)));
  EXPECT_TRUE(std::isnan(det_log(kNaN)));
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_LT(rel_err(det_log(tiny), std::log(tiny)), 4e-16);
  EXPECT_LT(rel_err(det_log(2.0), 0.6931471805599453), 4e-16);
}

TEST(DetMath, PowMatchesStd) {
  Sampler s(4);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    double x = std::exp(s.uniform(-10.0, 10.0));
    double y = s.uniform(-5.0, 5.0);  // |y log x| <= 50
    worst = std::fmax(worst, rel_err(det_pow(x, y), std::pow(x, y)));
  }
  EXPECT_LT(worst, 1e-14);
  EXPECT_EQ(det_pow(3.0, 0.0), 1.0);
  EXPECT_EQ(det_pow(0.0, 2.0), 0.0);
  EXPECT_EQ(det_pow(0.0, -2.0), kInf);
  EXPECT_EQ(det_pow(kInf, -1.0), 0.0);
  EXPECT_TRUE(std::isnan(det_pow(-2.0, 2.0)));
}

TEST(DetMath, SinCosMatchStd) {
  Sampler s(5);
  double worst_s = 0.0, worst_c = 0.0;
  auto check = [&](double x) {
    double sn, cs;
    det_sincos(x, &sn, &cs);
    ASSERT_EQ(sn, det_sin(x));
    ASSERT_EQ(cs, det_cos(x));
    worst_s = std::fmax(worst_s, std::fabs(sn - std::sin(x)));
    worst_c = std::fmax(worst_c, std::fabs(cs - std::cos(x)));
  };
  for (int i = 0; i < 400000; ++i) check(i % 3 == 0 ? s.uniform(-10.0, 10.0) : s.uniform(-1e5, 1e5));
  // Near multiples of pi/2, where the reduction cancels hardest.
  for (int k = -63000; k <= 63000; k += 7) {
    double x = k * 1.5707963267948966;
    check(x);
    check(std::nextafter(x, kInf));
  }
  EXPECT_LT(worst_s, 2e-16);
  EXPECT_LT(worst_c, 2e-16);
}

TEST(DetMath, SinCosSpecialValues) {
  EXPECT_EQ(det_sin(0.0), 0.0);
  EXPECT_EQ(det_cos(0.0), 1.0);
  EXPECT_EQ(det_sin(1e-300), 1e-300);
  EXPECT_TRUE(std::isnan(det_sin(kInf)));
  EXPECT_TRUE(std::isnan(det_cos(-kInf)));
  EXPECT_TRUE(std::isnan(det_sin(kNaN)));
  // Far outside the accurate range the result must still be a valid sine.
  for (double x : {1e7, -3e9, 1e15, 1e300}) {
    EXPECT_LE(std::fabs(det_sin(x)), 1.0) << x;
    EXPECT_LE(std::fabs(det_cos(x)), 1.0) << x;
  }
}

TEST(DetMath, AtanMatchesStd) {
  Sampler s(6);
  double worst = 0.0;
  auto check = [&](double x) {
    worst = std::fmax(worst, rel_err(det_atan(x), std::atan(x)));
    ASSERT_EQ(det_atan(-x), -det_atan(x)) << x;
  };
  for (int i = 0; i < 200000; ++i) check(i % 2 ? s.uniform(-2.0, 2.0) : std::ldexp(s.uniform(0.5, 1.0), i % 120 - 60));
  for (double x : {1.0, std::nextafter(1.0, 0.0), std::nextafter(1.0, 2.0), 1e-300, 1e300}) check(x);
  EXPECT_LT(worst, 2e-15);
}

TEST(DetMath, Atan2MatchesStdInEveryQuadrant) {
  Sampler s(7);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double y = s.uniform(-3.0, 3.0), x = i % 7 == 0 ? 1e-9 * s.uniform(-1.0, 1.0) : s.uniform(-3.0, 3.0);
    worst = std::fmax(worst, std::fabs(det_atan2(y, x) - std::atan2(y, x)));
  }
  EXPECT_LT(worst, 4e-15);
  for (double y : {0.0, -0.0, 1.0, -1.0, kInf, -kInf})
    for (double x : {0.0, -0.0, 2.0, -2.0, kInf, -kInf}) {
      EXPECT_NEAR(det_atan2(y, x), std::atan2(y, x), 4e-15) << y << " " << x;
      EXPECT_EQ(std::signbit(det_atan2(y, x)), std::signbit(std::atan2(y, x))) << y << " " << x;
    }
  EXPECT_TRUE(std::isnan(det_atan2(kNaN, 1.0)));
  EXPECT_TRUE(std::isnan(det_atan2(1.0, kNaN)));
}

TEST(DetMath, AcosMatchesStdUpToTheEnds) {
  Sampler s(8);
  double worst = 0.0;
  auto check = [&](double c) { worst = std::fmax(worst, std::fabs(det_acos(c) - std::acos(c))); };
  for (int i = 0; i < 200000; ++i) check(s.uniform(-1.0, 1.0));
  for (int k = 1; k < 50; ++k) check(1.0 - std::ldexp(1.0, -k)), check(-1.0 + std::ldexp(1.0, -k));
  EXPECT_LT(worst, 4e-15);
  EXPECT_EQ(det_acos(1.0), 0.0);
  EXPECT_NEAR(det_acos(-1.0), 3.14159265358979323846, 4e-16);
  EXPECT_NEAR(det_acos(0.0), 1.57079632679489661923, 4e-16);
  EXPECT_TRUE(std::isnan(det_acos(1.0 + 1e-15)));
  EXPECT_TRUE(std::isnan(det_acos(kNaN)));
}

TEST(DetMath, GammaKnownValues) {
  const double pi = 3.141592653589793;
  EXPECT_LT(rel_err(det_gamma(0.5), std::sqrt(pi)), 1e-15);
  EXPECT_LT(rel_err(det_gamma(1.0 - 1.0 / 12.0), 1.0555465648134663), 1e-15);
  EXPECT_LT(rel_err(det_gamma(1.5), 0.5 * std::sqrt(pi)), 1e-15);
  double fact = 1.0;  // (n-1)!, exact in double through 22!
  for (int n = 1; n <= 23; ++n) {
    EXPECT_EQ(det_gamma(n), fact) << "n = " << n;
    fact *= n;
  }
  EXPECT_LT(rel_err(det_gamma(51.0), 3.0414093201713378e64), 1e-14);
  EXPECT_EQ(det_gamma(0.0), kInf);
  EXPECT_EQ(det_gamma(172.0), kInf);
  EXPECT_TRUE(std::isnan(det_gamma(-1.5)));
  EXPECT_TRUE(std::isnan(det_gamma(kNaN)));
}

TEST(DetMath, GammaMatchesStd) {
  Sampler s(6);
  double worst = 0.0, worst_x = 0.0;
  for (int i = 0; i < 200000; ++i) {
    double x = i % 4 == 0 ? s.uniform(0.0, 3.0) : s.uniform(0.0, 50.0);
    if (i % 16 == 5) x = s.uniform(0.0, 1e-5);
    if (x == 0.0) continue;
    double e = rel_err(det_gamma(x), std::tgamma(x));
    if (e > worst) { worst = e; worst_x = x; }
  }
  EXPECT_LT(worst, 1e-14) << "at x = " << worst_x;
}

TEST(DetMath, PowIntExact) {
  static_assert(pow_int(2.0, 10) == 1024.0, "pow_int must be usable in constant expressions");
  EXPECT_EQ(pow_int(7.5, 0), 1.0);
  EXPECT_EQ(pow_int(-2.0, 5), -32.0);
  EXPECT_EQ(pow_int(0.5, 3), 0.125);
  EXPECT_EQ(pow_int(2.0, -3), 0.125);
  EXPECT_EQ(pow_int(2.0, 1023), std::ldexp(1.0, 1023));
  for (int b = 2; b <= 9; ++b) {
    uint64_t exact = 1;
    for (int n = 0; exact < (uint64_t{1} << 53); ++n) {
      ASSERT_EQ(pow_int(b, n), static_cast<double>(exact)) << b << "^" << n;
      exact *= static_cast<uint64_t>(b);
    }
  }
}

TEST(DetMath, RootBasics) {
  EXPECT_EQ(det_root(8.0, 3), 2.0);
  EXPECT_EQ(det_root(0.0, 5), 0.0);
  EXPECT_EQ(det_root(kInf, 3), kInf);
  EXPECT_EQ(det_root(5.0, 1), 5.0);
  EXPECT_TRUE(std::isnan(det_root(-8.0, 3)));
  EXPECT_TRUE(std::isnan(det_root(8.0, 0)));
  double r = det_root(2.0, 12);
  EXPECT_LT(rel_err(pow_int(r, 12), 2.0), 1e-15);
  EXPECT_LT(rel_err(r, 1.0594630943592953), 2.3e-16);
  // Perfect powers come back exactly.
  for (int k = 1; k <= 60; ++k) {
    for (int n = 3; n <= 8; ++n) {
      double x = pow_int(k, n);
      if (x < 0x1p53) {
        EXPECT_EQ(det_root(x, n), k) << k << "^" << n;
      }
    }
  }
}

// Within 1 ulp means the true root lies strictly between the neighbours of y,
// checked in long double, whose 64-bit significand resolves the gap easily.
TEST(DetMath, RootWithinOneUlp) {
  if (std::numeric_limits<long double>::digits < 64) GTEST_SKIP() << "needs extended long double";
  Sampler s(7);
  for (int i = 0; i < 100000; ++i) {
    double x = std::exp(s.uniform(-740.0, 709.0));
    int n = 3 + i % 30;
    double y = det_root(x, n);
    long double lo = std::nextafter(y, 0.0), hi = std::nextafter(y, kInf);
    long double plo = 1.0L, phi = 1.0L;
    for (int k = 0; k < n; ++k) { plo *= lo; phi *= hi; }
    ASSERT_TRUE(plo < x && x < phi) << "x = " << x << ", n = " << n;
  }
}

TEST(DetMath, ErfMatchesStd) {
  Sampler s(31);
  for (int k = 0; k < 20000; ++k) {
    const double x = s.uniform(-7.0, 7.0);
    const double ref = std::erf(x);
    if (ref == 0.0) continue;
    EXPECT_LT(rel_err(det_erf(x), ref), 2e-15) << "x = " << x;
  }
  EXPECT_EQ(det_erf(0.0), 0.0);
  EXPECT_EQ(det_erf(-0.0), 0.0);
  EXPECT_EQ(det_erf(kInf), 1.0);
  EXPECT_EQ(det_erf(-kInf), -1.0);
  EXPECT_TRUE(std::isnan(det_erf(kNaN)));
}

TEST(DetMath, ErfcKeepsItsTailAccurate) {
  Sampler s(32);
  for (int k = 0; k < 20000; ++k) {
    const double x = s.uniform(-3.0, 26.0);
    const double ref = std::erfc(x), got = det_erfc(x);
    if (x >= 2.0) EXPECT_LT(rel_err(got, ref), 1e-14) << "x = " << x;
    else EXPECT_LT(std::fabs(got - ref), 1e-15 * std::max(1.0, ref)) << "x = " << x;
  }
  EXPECT_EQ(det_erfc(kInf), 0.0);
  EXPECT_EQ(det_erfc(-kInf), 2.0);
  EXPECT_TRUE(std::isnan(det_erfc(kNaN)));
}

}  // namespace
}  // namespace fpk
