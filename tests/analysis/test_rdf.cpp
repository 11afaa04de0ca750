#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/rdf.h"
#include "math/error.h"
#include "model/initial_config.h"

namespace fpk {
namespace {

constexpr double kPi = 3.14159265358979323846;

// n uniform points in [0, box)^3 from the seeded start-up generator.
std::vector<Vec3> ideal_gas(size_t n, double box, uint64_t seed, uint64_t frame) {
  std::vector<Vec3> p(n);
  for (size_t i = 0; i < n; ++i) {
    const uint64_t k = 3 * (frame * n + i);
    p[i] = Vec3(box * start_uniform(seed, 77, k), box * start_uniform(seed, 77, k + 1), box * start_uniform(seed, 77, k + 2));
  }
  return p;
}

TEST(RdfIdealGas, GIsOneWithinErrorBars) {
  const size_t n = 250;
  const double box = 10.0;
  RdfAccumulator acc(1, 5.0, 20);
  const std::vector<int> comp(n, 0);
  for (uint64_t f = 0; f < 100; ++f) acc.add_frame(ideal_gas(n, box, 11, f), comp, box);
  const RdfResult r = acc.result(20);
  ASSERT_EQ(r.frames, 100u);
  ASSERT_EQ(r.blocks, 20u);
  const RdfCurve& g = r.curve(0, 0);
  double chi2 = 0.0;
  for (size_t k = 0; k < g.g.size(); ++k) {
    ASSERT_TRUE(std::isfinite(g.g_err[k]) && g.g_err[k] > 0.0) << k;
    // Statistical: 5 error bars per bin.
    EXPECT_NEAR(g.g[k], 1.0, 5.0 * g.g_err[k]) << "statistical test, bin " << k;
    chi2 += (g.g[k] - 1.0) * (g.g[k] - 1.0) / (g.g_err[k] * g.g_err[k]);
  }
  // Errors from 20 blocks: over 29 seeds chi^2 per bin ranged 0.68..1.91.
  EXPECT_LT(chi2 / g.g.size(), 3.0) << "statistical test: chi^2 per bin";
  // Coordination at r_max: (N - 1) / V * 4 pi r^3 / 3 in the mean.
  const double expect = (n - 1) / (box * box * box) * 4.0 * kPi / 3.0 * 125.0;
  EXPECT_NEAR(g.n_ab.back(), expect, 5.0 * g.n_ab_err.back()) << "statistical test";
}

TEST(RdfIdealGas, LikePairNormalisationIsExactAtSmallN) {
  // N = 8: normalising by N^2 / 2 instead of N (N - 1) / 2 would give 7/8. 3000 frames also exercise the
  // block merging (more frames than stored blocks).
  const size_t n = 8;
  const double box = 4.0;
  RdfAccumulator acc(1, 2.0, 4);
  const std::vector<int> comp(n, 0);
  for (uint64_t f = 0; f < 3000; ++f) acc.add_frame(ideal_gas(n, box, 5, f), comp, box);
  const RdfResult r = acc.result(10);
  EXPECT_EQ(r.blocks, 10u);
  const RdfCurve& g = r.curve(0, 0);
  double num = 0.0, den = 0.0;
  for (size_t k = 0; k < g.g.size(); ++k) {
    const double shell = std::pow(r.r_hi[k], 3) - std::pow(r.r_lo[k], 3);
    num += g.g[k] * shell;
    den += shell;
    EXPECT_TRUE(std::isfinite(g.g_err[k]));
  }
  EXPECT_NEAR(num / den, 1.0, 0.02) << "statistical test (relative error about 0.005)";
}

TEST(RdfIdealGas, CrossPairsAndChangingVolume) {
  // Two components, and the box alternates between two sides (as in NPT): each frame is normalised with
  // its own volume, so g stays 1.
  const size_t na = 150, nb = 250;
  std::vector<int> comp(na + nb, 1);
  for (size_t i = 0; i < na; ++i) comp[i] = 0;
  RdfAccumulator acc(2, 4.5, 15);
  double rho_b = 0.0;
  for (uint64_t f = 0; f < 40; ++f) {
    const double box = f % 2 ? 12.0 : 9.0;
    acc.add_frame(ideal_gas(na + nb, box, 23, f), comp, box);
    rho_b += nb / (box * box * box) / 40.0;
  }
  const RdfResult r = acc.result(10);
  ASSERT_EQ(r.curves.size(), 3u);
  EXPECT_EQ(r.counts, (std::vector<size_t>{na, nb}));
  for (const RdfCurve& c : r.curves)
    for (size_t k = 0; k < c.g.size(); ++k)
      EXPECT_NEAR(c.g[k], 1.0, 5.0 * c.g_err[k]) << "statistical test, pair " << c.a << c.b << " bin " << k;
  const RdfCurve& ab = r.curve(1, 0);
  EXPECT_EQ(ab.a, 0);
  EXPECT_EQ(ab.b, 1);
  const double expect = rho_b * 4.0 * kPi / 3.0 * std::pow(4.5, 3);
  EXPECT_NEAR(ab.n_ab.back(), expect, 5.0 * ab.n_ab_err.back()) << "statistical test";
  // n_ab N_a = n_ba N_b: both count the same pairs.
  for (size_t k = 0; k < ab.n_ab.size(); ++k) EXPECT_NEAR(ab.n_ab[k] * na, ab.n_ba[k] * nb, 1e-9 * (1.0 + ab.n_ab[k] * na));
}

TEST(RdfLattice, SimpleCubicFirstPeakAndCoordinationShells) {
  const int m = 8;
  const double a = 1.0, box = m * a;
  std::vector<Vec3> pos;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k) pos.emplace_back(i * a + 0.3, j * a + 0.3, k * a + 0.3);
  RdfAccumulator acc(1, 4.0, 50);  // dr = 0.08: r = 1 lies in [0.96, 1.04)
  acc.add_frame(pos, std::vector<int>(pos.size(), 0), box);
  const RdfResult r = acc.result();
  const RdfCurve& g = r.curve(0, 0);
  EXPECT_TRUE(std::isnan(g.g_err[0]));  // one frame: no error bar
  size_t first = 0;
  while (first < g.g.size() && g.g[first] == 0.0) ++first;
  ASSERT_LT(first, g.g.size());
  EXPECT_LE(r.r_lo[first], 1.0);
  EXPECT_GT(r.r_hi[first], 1.0);
  EXPECT_NEAR(g.g[first], 6.0 / ((pos.size() - 1) / (box * box * box) * 4.0 * kPi / 3.0 * (std::pow(1.04, 3) - std::pow(0.96, 3))), 1e-9);
  EXPECT_DOUBLE_EQ(g.n_ab[first], 6.0);          // first shell
  EXPECT_DOUBLE_EQ(g.n_ab[17], 18.0);            // + 12 at sqrt(2) (bin [1.36, 1.44))
  EXPECT_DOUBLE_EQ(g.n_ab[21], 26.0);            // + 8 at sqrt(3) (bin [1.68, 1.76))
  EXPECT_DOUBLE_EQ(coordination_at(r, g, 1.2), 6.0);
  // The first shell: its peak is the bin holding r = 1, its minimum a bin of the gap before sqrt(2).
  const RdfShell shell = rdf_first_shell(r, g, 0);
  EXPECT_EQ(shell.peak, static_cast<int>(first));
  EXPECT_GT(shell.r_min, 1.04);
  EXPECT_LT(shell.r_min, 1.36);
  ASSERT_GT(first, 0u);
  const double mid = 0.5 * (r.r_hi[first - 1] + r.r_hi[first]);
  EXPECT_NEAR(value_at_edges(r, g.n_ba, mid), 3.0, 1e-12);  // halfway up the first shell's jump from 0 to 6
  EXPECT_TRUE(std::isnan(value_at_edges(r, std::vector<double>(3, 1.0), 1.2)));  // not one value per bin
}

TEST(RdfErrors, RejectsBadInput) {
  RdfAccumulator acc(2, 3.0, 10);
  const std::vector<Vec3> p = {Vec3(0, 0, 0), Vec3(1, 0, 0)};
  EXPECT_THROW(acc.add_frame(p, {0, 1}, 5.0), Error);      // r_max > L/2
  EXPECT_THROW(acc.add_frame(p, {0, 2}, 10.0), Error);     // label out of range
  EXPECT_THROW(acc.add_frame(p, {0}, 10.0), Error);        // sizes differ
  acc.add_frame(p, {0, 1}, 10.0);
  EXPECT_THROW(acc.add_frame(p, {0, 0}, 10.0), Error);     // composition changed
  EXPECT_THROW(RdfAccumulator(0, 1.0, 1), Error);
  // A like pair with one body has no normalisation: NaN, not a division by zero.
  const RdfResult r = acc.result();
  EXPECT_TRUE(std::isnan(r.curve(0, 0).g[0]));
  EXPECT_DOUBLE_EQ(r.curve(0, 1).n_ab.back(), 1.0);
}

}  // namespace
}  // namespace fpk
