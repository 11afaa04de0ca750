// PairForces::set_coefficients: the start-up relaxation swaps the coefficients at every ramp step without
// rebuilding the threads' buffers; the forces must be those of a PairForces configured afresh with them.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "force/pair_forces.h"
#include "model/initial_config.h"

namespace fpk {
namespace {

struct Cloud {
  std::vector<double> x, y, z, v;
  std::vector<int32_t> body, type;
  double box = 7.0;
};

Cloud cloud(size_t n) {  // n <= 343
  Cloud c;
  for (size_t i = 0; i < n; ++i) {  // a jittered lattice of spacing 1: no pair closer than 0.7
    auto site = [&](size_t k, uint64_t axis) { return static_cast<double>(k % 7) + 0.5 + 0.3 * (start_uniform(5, axis, i) - 0.5); };
    c.x.push_back(site(i, 1));
    c.y.push_back(site(i / 7, 2));
    c.z.push_back(site(i / 49, 3));
    c.v.push_back(start_uniform(5, 4, i) - 0.5);
    c.body.push_back(static_cast<int32_t>(i));
    c.type.push_back(static_cast<int32_t>(i % 2));
  }
  return c;
}

std::vector<PairCoeff> coefficients(double epsilon_scale) {
  std::vector<PairCoeff> cf(4);
  for (size_t k = 0; k < cf.size(); ++k) {
    cf[k].epsilon = (1.0 + 0.5 * static_cast<double>(k == 3)) * epsilon_scale;
    cf[k].n = 12;
  }
  return cf;
}

PairOutputs forces(PairForces& pf, const Cloud& c, ThreadPool& pool) {
  VerletList list;
  list.configure({2.0, 2.0, 2.0, 2.0}, 2, 0.3);
  const SphereCoords coords{c.x.data(), c.y.data(), c.z.data(), c.body.data(), c.type.data(), c.x.size(), nullptr};
  list.build(coords, c.box, &pool);
  PairInputs in{coords, nullptr, nullptr, nullptr, c.v.data(), c.v.data(), c.v.data(), false, c.box, 3, 11};
  PairOutputs out;
  pf.compute(in, list, pool, out);
  return out;
}

TEST(PairForces, NewCoefficientsGiveTheForcesOfAFreshConfiguration) {
  const Cloud c = cloud(300);
  ThreadPool pool(2);
  const FixedPointScale scale = FixedPointScale::make(1.0, 1.0);
  PairForces reused, fresh;
  reused.configure(coefficients(1.0), 2, 4.5, 1.0, 0.005, scale, true, 2);
  const PairOutputs before = forces(reused, c, pool);
  reused.set_coefficients(coefficients(0.01));
  fresh.configure(coefficients(0.01), 2, 4.5, 1.0, 0.005, scale, true, 2);
  const PairOutputs after = forces(reused, c, pool), expected = forces(fresh, c, pool);
  EXPECT_EQ(after.f, expected.f);
  EXPECT_TRUE(after.virial == expected.virial);
  EXPECT_TRUE(after.energy == expected.energy);
  EXPECT_NE(after.f, before.f);  // the new epsilon is in use, not the old one
  EXPECT_EQ(reused.coeff(1, 1).epsilon, 0.015);
}

// The pair loop splits the list between its threads by their measured speeds: every split must give the same
// bits, as every thread count does.
TEST(PairForces, AnySplitOfThePairsBetweenThreadsGivesTheSameBits) {
  const Cloud c = cloud(343);
  const FixedPointScale scale = FixedPointScale::make(1.0, 1.0);
  auto run = [&](int threads, std::vector<double> share) {
    ThreadPool pool(threads);
    PairForces pf;
    pf.configure(coefficients(1.0), 2, 4.5, 1.0, 0.005, scale, true, threads);
    if (!share.empty()) pf.fix_shares(share);
    PairOutputs out = forces(pf, c, pool);
    return std::make_pair(out, pf.thread_bounds());
  };
  const PairOutputs one = run(1, {}).first;
  const std::vector<size_t> even = run(2, {}).second;
  for (const std::vector<double>& share : {std::vector<double>{0.15, 0.85}, std::vector<double>{4.0, 1.0},
                                           std::vector<double>{0.5, 0.1, 0.4}}) {
    const auto [out, bounds] = run(static_cast<int>(share.size()), share);
    EXPECT_EQ(out.f, one.f);
    EXPECT_TRUE(out.virial == one.virial);
    EXPECT_TRUE(out.energy == one.energy);
    EXPECT_EQ(out.min_r2, one.min_r2);
    if (share.size() == 2) {
      EXPECT_NE(bounds, even);  // the split asked for, not the even one
    }
  }
}

// A thread that has finished its share takes chunks of the other's: whoever sums a pair, the bits are those of
// one thread. The skewed split makes the second thread finish long before the first, step after step.
TEST(PairForces, PairsTakenFromAnotherThreadsShareGiveTheSameBits) {
  const Cloud c = cloud(343);
  const FixedPointScale scale = FixedPointScale::make(1.0, 1.0);
  VerletList list;
  list.configure({2.0, 2.0, 2.0, 2.0}, 2, 0.3);
  const SphereCoords coords{c.x.data(), c.y.data(), c.z.data(), c.body.data(), c.type.data(), c.x.size(), nullptr};
  ThreadPool one_pool(1), two_pool(2);
  list.build(coords, c.box, &two_pool);
  PairForces one, two;
  one.configure(coefficients(1.0), 2, 4.5, 1.0, 0.005, scale, true, 1);
  two.configure(coefficients(1.0), 2, 4.5, 1.0, 0.005, scale, true, 2);
  two.fix_shares({0.95, 0.05});
  for (uint64_t step = 1; step <= 2000 && (step < 3 || two.stolen_chunks() == 0); ++step) {
    PairInputs in{coords, nullptr, nullptr, nullptr, c.v.data(), c.v.data(), c.v.data(), false, c.box, step, 11};
    PairOutputs expected, out;
    one.compute(in, list, one_pool, expected);
    two.compute(in, list, two_pool, out);
    ASSERT_EQ(out.f, expected.f) << "step " << step;
    ASSERT_TRUE(out.virial == expected.virial) << "step " << step;
    ASSERT_TRUE(out.energy == expected.energy) << "step " << step;
    ASSERT_EQ(out.min_r2, expected.min_r2) << "step " << step;
  }
  EXPECT_GT(two.stolen_chunks(), 0u);
  EXPECT_EQ(one.stolen_chunks(), 0u);
}

TEST(PairForces, SharesThatAreNotPositiveOrDoNotMatchTheThreadsAreRefused) {
  PairForces pf;
  pf.configure(coefficients(1.0), 2, 4.5, 1.0, 0.005, FixedPointScale::make(1.0, 1.0), false, 2);
  EXPECT_THROW(pf.fix_shares({0.5, 0.0}), Error);
  EXPECT_THROW(pf.fix_shares({0.5, std::nan("")}), Error);
  pf.fix_shares({0.2, 0.3, 0.5});
  ThreadPool pool(2);
  EXPECT_THROW(forces(pf, cloud(100), pool), Error);
}

TEST(PairForces, CoefficientsForAnotherNumberOfTypesAreRefused) {
  PairForces pf;
  pf.configure(coefficients(1.0), 2, 4.5, 1.0, 0.005, FixedPointScale::make(1.0, 1.0), false, 1);
  EXPECT_THROW(pf.set_coefficients(std::vector<PairCoeff>(9)), Error);
  EXPECT_EQ(pf.coeff(1, 1).epsilon, 1.5);  // unchanged
}

}  // namespace
}  // namespace fpk
