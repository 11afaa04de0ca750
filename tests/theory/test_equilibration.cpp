// MSER equilibration cut (lib/analysis/equilibration.h) on synthetic series from a deterministic generator.
#include "analysis/equilibration.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "math/det_math.h"
#include "math/error.h"
#include "rng/philox.h"

namespace fpk {
namespace {

// Standard normal deviates by Box-Muller from Philox4x32-10 (counter = draw index, key = seed).
class Normal {
 public:
  explicit Normal(uint64_t seed) : key_{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32)} {}
  double next() {
    const std::array<uint32_t, 4> o =
        philox4x32_10({static_cast<uint32_t>(count_), static_cast<uint32_t>(count_ >> 32), 0x5eedu, 0u}, key_);
    ++count_;
    const double u1 = ((((static_cast<uint64_t>(o[0]) << 32) | o[1]) >> 11) + 0.5) * 0x1p-53;
    const double u2 = ((((static_cast<uint64_t>(o[2]) << 32) | o[3]) >> 11) + 0.5) * 0x1p-53;
    return std::sqrt(-2.0 * det_log(u1)) * det_cos(6.283185307179586 * u2);
  }

 private:
  std::array<uint32_t, 2> key_;
  uint64_t count_ = 0;
};

// mu + A exp(-i / tau) + e_i, e stationary AR(1) with coefficient phi and unit variance.
std::vector<double> series(uint64_t seed, size_t n, double mu, double A, double tau, double phi) {
  Normal g(seed);
  std::vector<double> x(n);
  double e = g.next();
  const double innovation = std::sqrt(1.0 - phi * phi);
  for (size_t i = 0; i < n; ++i) {
    if (i > 0) e = phi * e + innovation * g.next();
    x[i] = mu + A * det_exp(-static_cast<double>(i) / tau) + e;
  }
  return x;
}

constexpr size_t kN = 20000;
constexpr double kMu = 3.0, kA = 10.0, kTau = 200.0, kPhi = 0.9;
constexpr double kT975 = 2.262157;  // Student t, 9 degrees of freedom (10 blocks)

TEST(Mser, RemovesTransientAndErrorBarsCover) {
  int covered = 0, biased_uncut = 0;
  for (uint64_t s = 0; s < 200; ++s) {
    const std::vector<double> x = series(1000 + s, kN, kMu, kA, kTau, kPhi);
    const EquilibratedMean r = equilibrated_average(x, 10, 5);
    EXPECT_FALSE(r.cut.at_limit) << s;
    EXPECT_EQ(r.cut.discarded % 5, 0u);
    EXPECT_EQ(r.kept, kN - r.cut.discarded);
    // The transient is gone: at least one decay time is cut, and the bias left in the mean is below one error bar.
    EXPECT_GE(r.cut.discarded, static_cast<size_t>(kTau)) << s;
    const double d = static_cast<double>(r.cut.discarded);
    const double bias = kA * kTau * std::exp(-d / kTau) / (kN - d);
    EXPECT_LT(bias, r.stat.error) << s;
    EXPECT_LT(r.cut.discarded, kN / 5) << s;
    if (std::fabs(r.stat.mean - kMu) < kT975 * r.stat.error) ++covered;
    // Without the cut the transient shifts the mean by A tau / N = 0.1, about three error bars.
    if (block_average(x, 10).mean - kMu > 2.0 * r.stat.error) ++biased_uncut;
  }
  // 95 % intervals: binomial(200, 0.95) lies in [178, 198] with probability > 0.999.
  EXPECT_GE(covered, 178);
  EXPECT_LE(covered, 198);
  EXPECT_GT(biased_uncut, 150);  // P(shift > 2 error bars) ~ 0.85 per seed
}

TEST(Mser, StationarySeriesLosesLittle) {
  std::vector<size_t> cuts;
  int covered = 0;
  for (uint64_t s = 0; s < 200; ++s) {
    const std::vector<double> x = series(5000 + s, kN, kMu, 0.0, 1.0, kPhi);
    const EquilibratedMean r = equilibrated_average(x, 10, 5);
    cuts.push_back(r.cut.discarded);
    if (std::fabs(r.stat.mean - kMu) < kT975 * r.stat.error) ++covered;
  }
  std::sort(cuts.begin(), cuts.end());
  EXPECT_LE(cuts[100], kN / 100);  // median below 1 %
  EXPECT_LE(cuts[199], kN / 20);   // never more than 5 %
  EXPECT_GE(covered, 178);
}

TEST(Mser, SmallCases) {
  // Plain MSER on a step: the first 30 samples are offset; the cut lands exactly on the step.
  std::vector<double> x(200, 0.0);
  for (size_t i = 0; i < x.size(); ++i) x[i] = (i % 2 == 0 ? 0.1 : -0.1) + (i < 30 ? 5.0 : 0.0);
  EXPECT_EQ(mser_cut(x, 1).discarded, 30u);
  EXPECT_EQ(mser_cut(x, 5).discarded, 30u);
  EXPECT_EQ(mser_cut(x, 5).batch, 5u);
  // A series that drifts throughout has its minimum at the search limit.
  std::vector<double> ramp(100);
  for (size_t i = 0; i < ramp.size(); ++i) ramp[i] = -static_cast<double>(i);
  const EquilibrationCut c = mser_cut(ramp, 1);
  EXPECT_TRUE(c.at_limit);
  EXPECT_EQ(c.discarded, 50u);
  // Too short: nothing discarded, NaN statistic.
  const EquilibrationCut s = mser_cut({1.0, 2.0, 3.0}, 1);
  EXPECT_EQ(s.discarded, 0u);
  EXPECT_TRUE(std::isnan(s.mser));
  const EquilibratedMean e = equilibrated_average({1.0, 2.0, 3.0}, 10, 1);
  EXPECT_DOUBLE_EQ(e.stat.mean, 2.0);
  EXPECT_THROW(mser_cut(x, 0), Error);
  EXPECT_THROW(mser_cut(x, 5, 1.0), Error);
  // Constant data: zero spread, nothing discarded.
  EXPECT_EQ(mser_cut(std::vector<double>(100, 4.0), 5).discarded, 0u);
}

}  // namespace
}  // namespace fpk
