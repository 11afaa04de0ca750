#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/demixing.h"
#include "math/error.h"
#include "model/initial_config.h"

namespace fpk {
namespace {

Vec3 uniform_in(uint64_t seed, uint64_t k, const Vec3& lo, const Vec3& hi) {
  return Vec3(lo.x + (hi.x - lo.x) * start_uniform(seed, 91, 3 * k), lo.y + (hi.y - lo.y) * start_uniform(seed, 91, 3 * k + 1),
              lo.z + (hi.z - lo.z) * start_uniform(seed, 91, 3 * k + 2));
}

TEST(DemixSeparated, FullySeparatedHalvesGiveOne) {
  // A in x in [0.5, 9], B in [10.5, 19]: gaps of 1.5 on both periodic interfaces, cutoff 1.2.
  const double box = 20.0;
  std::vector<Vec3> pos;
  std::vector<int> comp;
  for (int i = 0; i < 200; ++i) {
    const bool a = i < 100;
    pos.push_back(uniform_in(3, i, Vec3(a ? 0.5 : 10.5, 0, 0), Vec3(a ? 9.0 : 19.0, box, box)));
    comp.push_back(a ? 0 : 1);
  }
  DemixingAccumulator acc(2, {1.2});
  const DemixingFrame f = acc.add_frame(pos, comp, box);
  EXPECT_GT(f.total, 20u);
  EXPECT_EQ(f.contacts[1], 0u);
  EXPECT_DOUBLE_EQ(f.like_fraction, 1.0);
  EXPECT_DOUBLE_EQ(f.mixed_reference, (100.0 * 99 + 100.0 * 99) / (200.0 * 199));
  EXPECT_DOUBLE_EQ(f.index, 1.0);
}

TEST(DemixRandom, RandomMixtureMatchesWellMixedReference) {
  const size_t n = 200, na = 60;
  const double box = 10.0;
  std::vector<int> comp(n, 1);
  for (size_t i = 0; i < na; ++i) comp[i] = 0;
  DemixingAccumulator acc(2, {1.5});
  for (uint64_t f = 0; f < 60; ++f) {
    std::vector<Vec3> pos;
    for (size_t i = 0; i < n; ++i) pos.push_back(uniform_in(17, f * n + i, Vec3(), Vec3(box, box, box)));
    acc.add_frame(pos, comp, box);
  }
  const DemixingResult r = acc.result(10);
  const double exact = (60.0 * 59 + 140.0 * 139) / (200.0 * 199);
  EXPECT_DOUBLE_EQ(r.mixed_reference, exact);
  EXPECT_DOUBLE_EQ(r.mixed_reference_large_n, 0.3 * 0.3 + 0.7 * 0.7);
  ASSERT_TRUE(std::isfinite(r.like_fraction.error));
  EXPECT_NEAR(r.like_fraction.mean, exact, 4.0 * r.like_fraction.error) << "statistical test";
  EXPECT_NEAR(r.index.mean, 0.0, 4.0 * r.index.error) << "statistical test";
  EXPECT_LT(r.like_fraction.error, 0.02);
  // Ideal gas: z_ab = N_b / V * 4 pi rc^3 / 3, z_aa = (N_a - 1) / V * 4 pi rc^3 / 3.
  const double shell = 4.0 / 3.0 * 3.14159265358979323846 * 1.5 * 1.5 * 1.5 / (box * box * box);
  EXPECT_NEAR(r.contacts_per_body[1].mean, 140 * shell, 4.0 * r.contacts_per_body[1].error) << "statistical test";
  EXPECT_NEAR(r.contacts_per_body_ba[1].mean, 60 * shell, 4.0 * r.contacts_per_body_ba[1].error) << "statistical test";
  EXPECT_NEAR(r.contacts_per_body[2].mean, 139 * shell, 4.0 * r.contacts_per_body[2].error) << "statistical test";
}

TEST(DemixLattice, CheckerboardHasOnlyUnlikeContacts) {
  const int m = 6;
  std::vector<Vec3> pos;
  std::vector<int> comp;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k) {
        pos.emplace_back(i, j, k);
        comp.push_back((i + j + k) % 2);
      }
  const DemixingFrame f = demixing_frame(pos, comp, m, 2, {1.2});
  EXPECT_EQ(f.total, 3u * m * m * m);
  EXPECT_EQ(f.contacts[1], f.total);
  EXPECT_DOUBLE_EQ(f.like_fraction, 0.0);
  EXPECT_LT(f.index, -0.9);
  // Per-pair cutoffs: only like pairs within 1.5 (the sqrt(2) neighbours, all like) count.
  const DemixingFrame g = demixing_frame(pos, comp, m, 2, {1.5, 0.5, 0.5, 1.5});
  EXPECT_EQ(g.contacts[1], 0u);
  EXPECT_EQ(g.total, 6u * m * m * m);
  EXPECT_DOUBLE_EQ(g.like_fraction, 1.0);
}

TEST(DemixErrors, RejectsBadInput) {
  const std::vector<Vec3> p = {Vec3(0, 0, 0), Vec3(1, 0, 0)};
  EXPECT_THROW(demixing_frame(p, {0, 1}, 10.0, 2, {1.0, 0.5, 0.6, 1.0}), Error);  // not symmetric
  EXPECT_THROW(demixing_frame(p, {0, 1}, 10.0, 2, {1.0, 1.0}), Error);            // wrong size
  EXPECT_THROW(demixing_frame(p, {0, 1}, 1.5, 2, {1.0}), Error);                  // cutoff > L/2
  EXPECT_THROW(demixing_frame(p, {0, 3}, 10.0, 2, {1.0}), Error);                 // label
  const DemixingFrame f = demixing_frame(p, {0, 0}, 10.0, 1, {0.5});
  EXPECT_EQ(f.total, 0u);
  EXPECT_TRUE(std::isnan(f.like_fraction));
  EXPECT_TRUE(std::isnan(f.index));
}

}  // namespace
}  // namespace fpk
