// Compression protocol (sim/compression.h): the plan, the ramp, its effect and its checkpoint.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "io/scene_file.h"
#include "math/error.h"
#include "sim/compression.h"
#include "sim/simulation.h"
#include "support/test_scenes.h"

namespace fpk {
namespace {

const char* const kLattice = test::kCubesLatticeToPStar20;

Params npt(double pressure) {
  Params p;
  p.constant_pressure = true;
  p.pressure = pressure;
  p.tau_p = 5.0;
  p.dt = 0.005;
  return p;
}

TEST(CompressionPlan, AutoRampsOnlyStartsFarBelowTheTarget) {
  const Params p = npt(2.0);
  const CompressionPlan low = plan_compression(p, 0.05);
  EXPECT_TRUE(low.planned);
  ASSERT_TRUE(low.ramp);
  EXPECT_EQ(low.steps, 20000u);  // 20 tau_p / dt
  EXPECT_EQ(low.p_from, 0.05);
  EXPECT_EQ(low.p_to, 2.0);
  EXPECT_FALSE(plan_compression(p, 0.5).ramp);  // p_0 = p_eq / 4: not far below
  EXPECT_FALSE(plan_compression(p, 3.0).ramp);
  Params off = p;
  off.compression = CompressionMode::Off;
  EXPECT_FALSE(plan_compression(off, 0.05).ramp);
  Params nvt = p;
  nvt.constant_pressure = false;
  EXPECT_FALSE(plan_compression(nvt, 0.05).ramp);
}

TEST(CompressionPlan, RampModeLengthAndFloor) {
  Params p = npt(2.0);
  p.compression = CompressionMode::Ramp;
  p.compression_steps = 1234;
  const CompressionPlan r = plan_compression(p, 1.0);  // p_0 = p_eq / 2: Ramp still ramps
  ASSERT_TRUE(r.ramp);
  EXPECT_EQ(r.steps, 1234u);
  EXPECT_FALSE(plan_compression(p, 2.0).ramp);           // at the target already
  const CompressionPlan zero = plan_compression(p, 0.0);  // no start pressure: from the floor
  ASSERT_TRUE(zero.ramp);
  EXPECT_EQ(zero.p_from, kCompressionFloor * 2.0);
  EXPECT_FALSE(plan_compression(p, std::nan("")).ramp);
}

TEST(CompressionPlan, TargetIsGeometricFromStartToEnd) {
  Params p = npt(8.0);
  p.compression_steps = 1000;
  const CompressionPlan r = plan_compression(p, 0.5);
  ASSERT_TRUE(r.ramp);
  EXPECT_EQ(r.target(0), 0.5);
  EXPECT_NEAR(r.target(500), 2.0, 1e-13);    // sqrt(0.5 x 8)
  EXPECT_NEAR(r.target(250), 1.0, 1e-13);    // 0.5 x 16^(1/4)
  EXPECT_EQ(r.target(1000), 8.0);
  EXPECT_EQ(r.target(123456), 8.0);
  for (uint64_t k = 1; k <= 1000; ++k) EXPECT_LT(r.target(k - 1), r.target(k)) << k;
  Params scratch;
  EXPECT_EQ(&step_params(p, r, 1000, scratch), &p);  // after the ramp: the parameters themselves
  const Params& mid = step_params(p, r, 500, scratch);
  EXPECT_EQ(&mid, &scratch);
  EXPECT_EQ(mid.pressure, r.target(500));
  EXPECT_EQ(mid.tau_p, p.tau_p);
}

TEST(CompressionScene, KeyParsesAndBadValuesNameTheLine) {
  Scene a = parse_scene(std::string(kLattice) + "compression = ramp 5000\n", "a.scene");
  EXPECT_EQ(a.params.compression, CompressionMode::Ramp);
  EXPECT_EQ(a.params.compression_steps, 5000u);
  Scene b = parse_scene(std::string(kLattice) + "compression = off\n", "b.scene");
  EXPECT_EQ(b.params.compression, CompressionMode::Off);
  Scene c = parse_scene(kLattice, "c.scene");
  EXPECT_EQ(c.params.compression, CompressionMode::Auto);
  EXPECT_EQ(c.params.compression_steps, 0u);
  for (const char* bad : {"compression = fast", "compression = off 100", "compression = ramp 0",
                          "compression = ramp 10 20", "compression = ramp -5", "compression ="}) {
    try {
      parse_scene(std::string(kLattice) + bad + "\n", "x.scene");
      ADD_FAILURE() << bad << " was accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("x.scene:10: key 'compression'"), std::string::npos) << e.what();
    }
  }
}

struct Peaks {
  double t_trans = 0.0, eta = 0.0;
};

Peaks run_peaks(Simulation& sim, uint64_t steps) {
  Peaks pk;
  for (uint64_t k = 0; k < steps; ++k) {
    sim.step();
    if (sim.system().step % 10) continue;
    pk.t_trans = std::max(pk.t_trans, sim.observables().temperature_trans);
    pk.eta = std::max(pk.eta, std::fabs(sim.system().eta));
  }
  return pk;
}

// The point of the protocol: straight to p* = 20 the cubes run at tens of T_eq (measured 30), with a
// 5000-step ramp below 4 T_eq (measured 2.5), and the barostat never moves as fast.
TEST(CompressionRun, RampKeepsALatticeStartCool) {
  Scene off = parse_scene(std::string(kLattice) + "compression = off\n", "off");
  off.params.guards = false;  // the temperature guard (5 T_eq) would stop it: that is the point
  Scene ramp = parse_scene(std::string(kLattice) + "compression = ramp 5000\n", "ramp");
  Simulation a(off.system, off.params), b(ramp.system, ramp.params);
  const Peaks pa = run_peaks(a, 6000), pb = run_peaks(b, 6000);
  EXPECT_FALSE(a.compression().ramp);
  EXPECT_TRUE(b.compression().ramp);
  EXPECT_EQ(b.compression().steps, 5000u);
  EXPECT_GT(pa.t_trans, 10.0);
  EXPECT_LT(pb.t_trans, 4.0);
  EXPECT_LT(pb.eta, 0.5 * pa.eta);
  // Both reach the target's density region (the ramp has ended at step 5000).
  EXPECT_GT(b.observables().packing_fraction, 0.6);
}

// A checkpoint in the middle of the ramp resumes on the same ramp: bitwise the uninterrupted run.
TEST(CompressionRun, CheckpointInTheRampResumesBitwise) {
  Scene sc = parse_scene(std::string(kLattice) + "compression = ramp 1000\n", "ck");
  Simulation full(sc.system, sc.params);
  full.run(1500);
  Simulation part(sc.system, sc.params);
  part.run(400);
  const std::string path = ::testing::TempDir() + "fpk_compression_ramp.ckpt";
  part.save_checkpoint(path);
  std::unique_ptr<Simulation> restored = Simulation::load_checkpoint(path, 2);
  std::remove(path.c_str());
  EXPECT_TRUE(restored->compression().ramp);
  EXPECT_EQ(restored->compression().p_from, part.compression().p_from);
  restored->run(1100);
  EXPECT_EQ(restored->state_hash(), full.state_hash());
}

// The plan is made from the start (after the relaxation) and does not depend on when it is asked for.
TEST(CompressionRun, PlanBeforeTheFirstStepIsThePlanOfTheFirstStep) {
  Scene sc = parse_scene(kLattice, "p");
  Simulation a(sc.system, sc.params), b(sc.system, sc.params);
  const CompressionPlan early = a.plan_compression_now();
  EXPECT_TRUE(early.ramp);  // the 2l lattice is at about p* = 0.1
  EXPECT_LT(early.p_start, kCompressionAutoBelow * sc.params.pressure);
  a.run(50);
  b.run(50);
  EXPECT_EQ(b.compression().p_from, early.p_from);
  EXPECT_EQ(a.state_hash(), b.state_hash());
}

}  // namespace
}  // namespace fpk
