#include <gtest/gtest.h>

#include <cmath>

#include "force/pair_law.h"
#include "io/scene_file.h"
#include "sim/simulation.h"

namespace fpk {
namespace {

double energy_at(const PairCoeff& c, double r) { return pair_terms(c, r, 1.0 / r, 0.0, 0.0, 0.0, 0.0).energy; }

// F^C = -d phi / dr, checked by a central difference whose truncation error is far below the tolerance.
class ForceIsMinusGradient : public ::testing::TestWithParam<int> {};

TEST_P(ForceIsMinusGradient, ConservativeForceMatchesFiniteDifference) {
  PairCoeff c;
  c.n = GetParam();
  c.sigma = 1.1;
  c.epsilon = 0.7;
  c.r_cut = 3.0;
  c.inv_r_cut = 1.0 / 3.0;
  for (double r : {0.9, 0.97, 1.0, 1.05, 1.1, 1.2, 1.5}) {
    const double h = 1e-6 * r;
    const double fd = -(energy_at(c, r + h) - energy_at(c, r - h)) / (2.0 * h);
    const double f = pair_terms(c, r, 1.0 / r, 0.0, 0.0, 0.0, 0.0).conservative;
    // Relative error of the central difference: (n h / r)^2 ~ 1e-8 for n = 200, plus rounding eps phi / h.
    const double tol = 1e-6 * std::fabs(f) + 1e-9 * c.epsilon;
    EXPECT_NEAR(f, fd, tol) << "n = " << c.n << ", r = " << r;
  }
}

INSTANTIATE_TEST_SUITE_P(Exponents, ForceIsMinusGradient, ::testing::Values(12, 48, 200));

// The law's power is pow_int's, product for product, for every exponent the law takes: the guards and the
// theory compute (sigma/r)^n with pow_int.
TEST(PairLaw, PowerIsPowIntForEveryExponent) {
  for (unsigned n = 0; n < (1u << kExponentBits); ++n)
    for (double x : {0.37, 0.9, 1.0, 1.0000001, 1.013, 1.7})
      ASSERT_EQ(pow_bits(x, n, kExponentBits), pow_int(x, static_cast<int>(n))) << x << "^" << n;
}

// An exponent fixed at compile time gives the bits of the same exponent at run time.
TEST(PairLaw, CompileTimeExponentGivesTheRunTimeBits) {
  PairCoeff c;
  c.sigma = 1.1;
  c.epsilon = 0.7;
  c.r_cut = 2.2;
  c.inv_r_cut = 1.0 / 2.2;
  for (double r : {0.93, 1.0, 1.07, 1.5, 2.1}) {
    c.n = 12;
    const PairTerms run = pair_terms(c, r, 1.0 / r, 0.37, -1.2, 4.5, 30.0);
    const PairTerms fixed = pair_terms<12>(c, r, 1.0 / r, 0.37, -1.2, 4.5, 30.0);
    EXPECT_EQ(run.conservative, fixed.conservative) << r;
    EXPECT_EQ(run.total, fixed.total) << r;
    EXPECT_EQ(run.energy, fixed.energy) << r;
    c.n = 48;
    EXPECT_EQ(pair_terms(c, r, 1.0 / r, 0.37, -1.2, 4.5, 30.0).total,
              (pair_terms<48>(c, r, 1.0 / r, 0.37, -1.2, 4.5, 30.0).total)) << r;
  }
}

TEST(PairLaw, DissipativeAndRandomTermsFollowTheWeightFunctions) {
  PairCoeff c;
  c.r_cut = 2.0;
  c.inv_r_cut = 0.5;
  const double r = 1.5, w = 1.0 - r / 2.0;
  const PairTerms none = pair_terms(c, r, 1.0 / r, 0.0, 0.0, 0.0, 0.0);
  const PairTerms diss = pair_terms(c, r, 1.0 / r, 0.3, 0.0, 4.5, 0.0);
  const PairTerms rand = pair_terms(c, r, 1.0 / r, 0.0, 0.8, 0.0, 2.0);
  EXPECT_DOUBLE_EQ(diss.total - none.total, -4.5 * w * w * 0.3);
  EXPECT_DOUBLE_EQ(rand.total - none.total, 2.0 * w * 0.8);
}

// Two free spheres: the fixed-point force on one is exactly minus that on the other, and the same
// pair seen from either side gives the same scalar force.
TEST(PairLaw, NewtonsThirdLawHoldsBitwise) {
  PairCoeff c;
  c.n = 48;
  c.r_cut = 2.1;
  c.inv_r_cut = 1.0 / 2.1;
  const PairTerms ij = pair_terms(c, 1.01, 1.0 / 1.01, 0.37, -1.2, 4.5, 30.0);
  const PairTerms ji = pair_terms(c, 1.01, 1.0 / 1.01, 0.37, -1.2, 4.5, 30.0);
  EXPECT_EQ(ij.total, ji.total);

  Scene sc = parse_scene("n = 48\nsphere_type = s 1 1 1\nbody = sphere s 2\nlattice_spacing = 5\nensemble = nvt\n", "pair");
  sc.system.box = 12.0;
  sc.system.bodies[0].R = Vec3(1.0, 1.0, 1.0);
  sc.system.bodies[1].R = Vec3(1.0 + 0.61, 1.0 - 0.52, 1.0 + 0.57);
  Simulation sim(sc.system, sc.params);
  const PairOutputs& f = sim.sphere_forces();
  EXPECT_NE(f.fx(0), 0);
  EXPECT_EQ(f.fx(0), -f.fx(1));
  EXPECT_EQ(f.fy(0), -f.fy(1));
  EXPECT_EQ(f.fz(0), -f.fz(1));
  const BodyLoads& l = sim.loads();
  EXPECT_EQ(l.force[0].x, -l.force[1].x);
  EXPECT_EQ(l.force[0].y, -l.force[1].y);
  EXPECT_EQ(l.force[0].z, -l.force[1].z);
}

TEST(PairLaw, PairBeyondCutoffContributesNothing) {
  Scene sc = parse_scene("sphere_type = s 1 1 1\nbody = sphere s 2\nensemble = nvt\n", "cut");
  sc.system.box = 12.0;
  sc.system.bodies[0].R = Vec3(1.0, 1.0, 1.0);
  Simulation probe(sc.system, sc.params);
  const double rc = probe.cutoff(0, 0);
  sc.system.bodies[1].R = Vec3(1.0 + rc * (1.0 + 1e-12), 1.0, 1.0);
  Simulation sim(sc.system, sc.params);
  EXPECT_EQ(sim.sphere_forces().fx(0), 0);
  EXPECT_EQ(sim.loads().virial, 0.0);
}

// A deep overlap of hard spheres exceeds the fixed-point range: the run stops and says where.
TEST(FixedPoint, OverflowIsReportedWithStepAndPair) {
  Scene sc = parse_scene("n = 200\nsphere_type = s 1 1 1\nbody = sphere s 2\nensemble = nvt\n", "overflow");
  sc.system.box = 12.0;
  sc.system.bodies[0].R = Vec3(1.0, 1.0, 1.0);
  sc.system.bodies[1].R = Vec3(1.8, 1.0, 1.0);  // r = 0.8 sigma: F = 200 (1/0.8)^201 ~ 6e21 F0
  try {
    Simulation sim(sc.system, sc.params);
    FAIL() << "expected an OverflowError";
  } catch (const OverflowError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("step 0"), std::string::npos) << msg;
    EXPECT_NE(msg.find("spheres 0"), std::string::npos) << msg;
    EXPECT_NE(msg.find("and 1"), std::string::npos) << msg;
  }
  // Just inside the range the same pair is fine.
  sc.system.bodies[1].R = Vec3(2.0, 1.0, 1.0);
  EXPECT_NO_THROW(Simulation(sc.system, sc.params));
}

}  // namespace
}  // namespace fpk
