// Size classes from a size distribution: the sample's volume distribution follows the PSD within the distance
// it reports, every form; the counts add up; the tails and the coarse classes rounded away are what
// constructed cases say they must be.
#include "model/size_classes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "math/error.h"

namespace fpk {
namespace {

// The reported distance, recomputed here from the classes: max |Q3 asked - Q3 sampled| over the class edges.
double ks_of(const SizeDistribution& psd, const SizeSample& s) {
  double volume = 0.0;
  for (const SizeClass& c : s.classes) volume += static_cast<double>(c.count) * c.diameter * c.diameter * c.diameter;
  double given = 0.0, ks = psd.cdf(s.classes.front().d_lo);
  for (const SizeClass& c : s.classes) {
    given += static_cast<double>(c.count) * c.diameter * c.diameter * c.diameter / volume;
    ks = std::max(ks, std::fabs(psd.cdf(c.d_hi) - given));
  }
  return ks;
}

TEST(SizeClasses, EveryFormIsSampledWithinItsReportedDistance) {
  const SizeDistribution forms[] = {
      SizeDistribution::log_normal(25.0, 1.35),  // glass beads, sigma_ln 0.3
      SizeDistribution::rosin_rammler(12.0, 1.2),  // a ground quartz
      SizeDistribution::power_law(2.0, 40.0, 0.37),
      SizeDistribution::table({1, 2, 4, 8, 16, 32}, {5, 20, 40, 25, 10})};
  for (const SizeDistribution& psd : forms) {
    const SizeSample s = sample_size_classes(psd, 5000);
    EXPECT_EQ(s.bodies(), 5000u) << psd.describe();
    EXPECT_NEAR(s.ks_distance, ks_of(psd, s), 1e-12) << psd.describe();
    // 5000 bodies hold these distributions to within the tails left out and a share for the rounding.
    EXPECT_LT(s.ks_distance, std::max(s.fine_tail, s.coarse_tail) + 0.01) << psd.describe();
    EXPECT_GE(s.fine_tail, 0.005 - 1e-9) << psd.describe();
    EXPECT_NEAR(s.coarse_tail, 0.005, 1e-9) << psd.describe();
    EXPECT_GE(s.classes.back().count, 1u) << psd.describe();
    EXPECT_EQ(s.rounded_away, 0.0) << psd.describe();
    for (size_t k = 0; k < s.classes.size(); ++k) {
      const SizeClass& c = s.classes[k];
      EXPECT_GE(c.diameter, c.d_lo) << psd.describe() << " class " << k;
      EXPECT_LE(c.diameter, c.d_hi) << psd.describe() << " class " << k;
      if (k > 0) {
        EXPECT_EQ(c.d_lo, s.classes[k - 1].d_hi);
      }
      EXPECT_LE(c.d_hi / c.d_lo, 1.12 * (1 + 1e-12));  // the automatic class width
    }
    // The same numbers give the same classes.
    const SizeSample again = sample_size_classes(psd, 5000);
    for (size_t k = 0; k < s.classes.size(); ++k) {
      EXPECT_EQ(again.classes[k].count, s.classes[k].count);
      EXPECT_EQ(again.classes[k].diameter, s.classes[k].diameter);
    }
  }
}

TEST(SizeClasses, AClassSizeConservesItsVolumeAndItsNumber) {
  // Bin [1, 2] holding half the volume, log-uniform: number = (0.5 / ln 2) (1 - 2^-3) / 3, d^3 = 0.5 / number.
  const SizeDistribution psd = SizeDistribution::table({1, 2, 10, 20}, {50, 0, 50});
  SizeSampling how;
  how.fine_tail = how.coarse_tail = 0.0;
  how.classes = 3;  // edges 1, 20^(1/3), 20^(2/3), 20: the middle class holds nothing
  how.keep_fine_tail = true;
  const SizeSample s = sample_size_classes(psd, 100, how);
  const double d_fine = std::cbrt(0.5 / ((0.5 / std::log(2.0)) * 0.875 / 3.0));
  EXPECT_NEAR(s.classes[0].diameter, d_fine, 2e-4 * d_fine);  // the midpoint rule's error at 32 sub-intervals
  EXPECT_NEAR(s.classes[2].diameter, 10.0 * d_fine, 2e-3 * d_fine);
  EXPECT_EQ(s.classes[1].count, 0u);
  EXPECT_EQ(s.classes[1].share_asked, 0.0);
}

TEST(SizeClasses, TooFewBodiesRoundTheCoarseTailAwayWhenTheFineTailIsKept) {
  // Two equal volume shares a size ratio of 10 apart: a coarse body stands for 1000 fine ones, so 100 bodies
  // hold no coarse particle (half the volume lost) and about 1001 are needed for one.
  const SizeDistribution psd = SizeDistribution::table({1, 2, 10, 20}, {50, 0, 50});
  SizeSampling how;
  how.fine_tail = how.coarse_tail = 0.0;
  how.classes = 3;
  how.keep_fine_tail = true;
  const SizeSample few = sample_size_classes(psd, 100, how);
  EXPECT_EQ(few.classes[0].count, 100u);
  EXPECT_EQ(few.classes[2].count, 0u);
  EXPECT_NEAR(few.rounded_away, 0.5, 1e-12);
  EXPECT_NEAR(static_cast<double>(few.bodies_for_asked_tails), 1001.0, 2.0);
  EXPECT_NEAR(few.ks_distance, 0.5, 1e-12);
  // With enough bodies both classes are held and the sample follows the PSD.
  const SizeSample enough = sample_size_classes(psd, few.bodies_for_asked_tails * 4, how);
  EXPECT_EQ(enough.bodies_for_asked_tails, 0u);
  EXPECT_EQ(enough.rounded_away, 0.0);
  EXPECT_GE(enough.classes[2].count, 3u);
  EXPECT_LT(enough.ks_distance, 0.1);
}

TEST(SizeClasses, TooFewBodiesRaiseTheFineCutUntilTheCoarsestIsHeld) {
  // The same two shares and 100 bodies. The coarse class gets one body when the fine particles kept number
  // at most 99 times the coarse ones: with the fine bin [c, 2] log-uniform, (0.5 / ln 2) (c^-3 - 1/8) / 3 =
  // 99 x 0.5 / (1000 d_fine^3) gives c = 1.678, so the fine tail dropped is 0.5 ln(c) / ln 2 = 0.3736.
  const SizeDistribution psd = SizeDistribution::table({1, 2, 10, 20}, {50, 0, 50});
  SizeSampling how;
  how.fine_tail = how.coarse_tail = 0.0;
  how.classes = 3;
  const SizeSample s = sample_size_classes(psd, 100, how);
  EXPECT_EQ(s.bodies(), 100u);
  EXPECT_GE(s.classes.back().count, 1u);
  EXPECT_NEAR(s.fine_tail, 0.3736, 0.002);  // the midpoint rule's and the bisection's errors
  EXPECT_NEAR(static_cast<double>(s.bodies_for_asked_tails), 1001.0, 2.0);
  EXPECT_EQ(s.rounded_away, 0.0);
}

TEST(SizeClasses, TheTailsLeftOutAreReported) {
  const SizeDistribution psd = SizeDistribution::log_normal(10.0, 2.0);
  SizeSampling how;
  how.fine_tail = 0.02;
  how.coarse_tail = 0.05;
  const SizeSample s = sample_size_classes(psd, 20000, how);
  EXPECT_NEAR(s.fine_tail, 0.02, 1e-12);
  EXPECT_NEAR(s.coarse_tail, 0.05, 1e-12);
  EXPECT_NEAR(s.classes.front().d_lo, psd.quantile(0.02), 1e-12);
  EXPECT_NEAR(s.classes.back().d_hi, psd.quantile(0.95), 1e-12);
  EXPECT_GE(s.ks_distance, 0.05);  // the coarse tail alone is that far from the PSD
}

TEST(SizeClasses, BadRequestsAreNamed) {
  const SizeDistribution psd = SizeDistribution::log_normal(10.0, 1.5);
  EXPECT_THROW(sample_size_classes(psd, 0), Error);
  SizeSampling how;
  how.coarse_tail = 0.3;
  EXPECT_THROW(sample_size_classes(psd, 10, how), Error);
  how.coarse_tail = 0.005;
  how.classes = 1000;
  EXPECT_THROW(sample_size_classes(psd, 10, how), Error);
}

}  // namespace
}  // namespace fpk
