// Datasheet size distributions: each form's Q3 and quantiles against its closed form (std:: maths as the
// reference only), the fits through d10 / d50 / d90, and the errors bad input gets.
#include "model/size_distribution.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "math/error.h"

namespace fpk {
namespace {

using Form = SizeDistribution::Form;

void expect_error(void (*make)(), const std::string& part) {
  try {
    make();
    FAIL() << "no error; expected one containing '" << part << "'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(SizeDistribution, LogNormalMatchesItsClosedForm) {
  const double median = 25.0, gsd = 1.35, sigma = std::log(gsd);
  const SizeDistribution p = SizeDistribution::log_normal(median, gsd);
  EXPECT_EQ(p.cdf(median), 0.5);
  for (double d : {5.0, 12.0, 20.0, 25.0, 31.0, 60.0, 140.0}) {
    const double ref = 0.5 * std::erfc(-(std::log(d / median) / sigma) / std::sqrt(2.0));
    EXPECT_NEAR(p.cdf(d), ref, 1e-14 + 1e-13 * ref) << "d = " << d;
  }
  // d10 and d90 of a log-normal: median gsd^(-+1.2816)
  EXPECT_NEAR(p.quantile(0.1), median * std::pow(gsd, -1.2815515655446004), 1e-11 * median);
  EXPECT_NEAR(p.quantile(0.9), median * std::pow(gsd, 1.2815515655446004), 1e-11 * median);
  EXPECT_LT(p.cdf(p.smallest()), 1e-16);
  EXPECT_GT(p.cdf(p.largest() * 0.999), 1.0 - 1e-15);
}

TEST(SizeDistribution, RosinRammlerMatchesItsClosedForm) {
  const double dc = 40.0, n = 1.1;
  const SizeDistribution p = SizeDistribution::rosin_rammler(dc, n);
  EXPECT_NEAR(p.cdf(dc), 1.0 - std::exp(-1.0), 1e-15);  // 63.2 % finer than d'
  for (double q : {1e-6, 0.01, 0.1, 0.5, 0.9, 0.999}) {
    const double d = dc * std::pow(-std::log1p(-q), 1.0 / n);
    EXPECT_NEAR(p.quantile(q), d, 1e-11 * d) << "q = " << q;
    EXPECT_NEAR(p.cdf(d), q, 1e-13 * q) << "q = " << q;  // relative even in the fine tail
  }
}

TEST(SizeDistribution, PowerLawSpansItsBounds) {
  const SizeDistribution p = SizeDistribution::power_law(2.0, 50.0, 0.37);
  EXPECT_EQ(p.cdf(2.0), 0.0);
  EXPECT_EQ(p.cdf(50.0), 1.0);
  EXPECT_EQ(p.smallest(), 2.0);
  const double d = 10.0, ref = (std::pow(d, 0.37) - std::pow(2.0, 0.37)) / (std::pow(50.0, 0.37) - std::pow(2.0, 0.37));
  EXPECT_NEAR(p.cdf(d), ref, 1e-14);
  EXPECT_NEAR(p.quantile(ref), d, 1e-11 * d);
  // Andreasen's own form (d_min = 0): Q3 = (d / d_max)^q
  const SizeDistribution a = SizeDistribution::power_law(0.0, 50.0, 0.5);
  EXPECT_NEAR(a.cdf(12.5), 0.5, 1e-15);
}

TEST(SizeDistribution, TableIsLogUniformInsideEachBin) {
  // A laser-diffraction export: edges in micrometres, volume percent per bin (sums to 100.2: within 0.5).
  const SizeDistribution p = SizeDistribution::table({1, 2, 4, 8, 16}, {10.0, 40.1, 40.1, 10.0});
  EXPECT_EQ(p.cdf(1.0), 0.0);
  EXPECT_EQ(p.cdf(16.0), 1.0);
  EXPECT_NEAR(p.cdf(2.0), 10.0 / 100.2, 1e-15);
  EXPECT_NEAR(p.cdf(4.0), 50.1 / 100.2, 1e-15);
  EXPECT_NEAR(p.cdf(std::sqrt(8.0)), (10.0 + 0.5 * 40.1) / 100.2, 1e-14);  // halfway through bin 2 in ln d
  EXPECT_NEAR(p.quantile(0.5), 4.0, 1e-12);
}

TEST(SizeDistribution, QuantilesInvertTheDistribution) {
  const SizeDistribution forms[] = {SizeDistribution::log_normal(3.0, 2.0), SizeDistribution::rosin_rammler(3.0, 0.7),
                                    SizeDistribution::power_law(0.5, 30.0, 0.6),
                                    SizeDistribution::table({0.5, 1, 3, 9, 30}, {5, 30, 45, 20})};
  for (const SizeDistribution& p : forms)
    for (double q : {0.02, 0.1, 0.37, 0.5, 0.77, 0.9, 0.98}) EXPECT_NEAR(p.cdf(p.quantile(q)), q, 1e-12) << p.describe();
}

TEST(SizeDistribution, FitsThroughD10D50D90) {
  // The quantiles of a log-normal give it back, with no residual.
  const SizeDistribution truth = SizeDistribution::log_normal(25.0, 1.6);
  const QuantileFit f = fit_quantiles(truth.quantile(0.1), truth.quantile(0.5), truth.quantile(0.9), Form::LogNormal);
  EXPECT_NEAR(f.psd.a(), 25.0, 1e-9);
  EXPECT_NEAR(f.psd.b(), 1.6, 1e-9);
  EXPECT_LT(f.residual, 1e-12);
  // The same for a Rosin-Rammler.
  const SizeDistribution rr = SizeDistribution::rosin_rammler(18.0, 1.3);
  const QuantileFit g = fit_quantiles(rr.quantile(0.1), rr.quantile(0.5), rr.quantile(0.9), Form::RosinRammler);
  EXPECT_NEAR(g.psd.a(), 18.0, 1e-9);
  EXPECT_NEAR(g.psd.b(), 1.3, 1e-9);
  EXPECT_LT(g.residual, 1e-12);
  // A ground quartz's datasheet (d10 2.1, d50 9.5, d90 28 um): neither form passes through all three, and the
  // residual says by how much. The log-normal's misses are e, -2e, e in ln d (it keeps the mean of ln d and
  // the spread ln(d90 / d10)), so it misses d50 by sqrt(2) times the residual.
  const QuantileFit q = fit_quantiles(2.1, 9.5, 28.0, Form::LogNormal);
  EXPECT_GT(q.residual, 0.01);
  EXPECT_NEAR(std::fabs(std::log(q.d50_fit / 9.5)), std::sqrt(2.0) * q.residual, 1e-12);
  EXPECT_NEAR(q.d10_fit * q.d90_fit, q.d50_fit * q.d50_fit, 1e-9 * q.d50_fit * q.d50_fit);  // symmetric in ln d
}

TEST(SizeDistribution, BadInputIsNamed) {
  expect_error([] { SizeDistribution::log_normal(-1.0, 1.3); }, "median -1 is not a positive size");
  expect_error([] { SizeDistribution::log_normal(5.0, 1.0); }, "must be above 1");
  expect_error([] { SizeDistribution::rosin_rammler(5.0, 0.0); }, "spread");
  expect_error([] { SizeDistribution::power_law(10.0, 5.0, 0.4); }, "d_max 5 must be a size above d_min 10");
  expect_error([] { SizeDistribution::table({1, 2, 4}, {50, 49}); }, "sum to 99 %");
  expect_error([] { SizeDistribution::table({1, 4, 2}, {50, 50}); }, "edge 3 (2) does not exceed edge 2 (4)");
  expect_error([] { SizeDistribution::table({1, 2, 4}, {101, -1}); }, "bin 2 holds -1 %");
  expect_error([] { SizeDistribution::table({1, 2}, {50, 50}); }, "2 bins need 3 edges, got 2");
  expect_error([] { fit_quantiles(10.0, 9.0, 30.0, Form::LogNormal); }, "need 0 < d10 < d50 < d90");
  expect_error([] { SizeDistribution::log_normal(5.0, 1.5).quantile(1.0); }, "not in (0, 1)");
}

}  // namespace
}  // namespace fpk
