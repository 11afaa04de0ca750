// Guard rails, start-up relaxation and the recommended time step.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "io/scene_file.h"
#include "sim/guards.h"
#include "sim/simulation.h"
#include "support/test_scenes.h"

namespace fpk {
namespace {

const char* kSpheres = R"(
n = 12
sphere_type = s 1 1 1
body = sphere s 64
lattice_spacing = 1.2
ensemble = nvt
seed = 5
)";

// 64 spheres at spacing 1.6; overlap() puts sphere 1 at r = 0.6 from sphere 0 (force 9.4e3 F0).
const char* kDilute = R"(
n = 12
sphere_type = s 1 1 1
body = sphere s 64
lattice_spacing = 1.6
ensemble = nvt
seed = 6
)";

Scene overlap() {
  Scene sc = parse_scene(kDilute, "o");
  sc.system.bodies[1].R = sc.system.bodies[0].R + Vec3(0.6, 0.0, 0.0);
  return sc;
}

TEST(RecommendedDt, FormulaForTheReducedDefaults) {
  Scene sc = parse_scene(kSpheres, "s");
  // sigma = eps = kT = m = 1, n = 12: contact length 1, k = 156, mu = 1/2, omega = sqrt(312).
  EXPECT_NEAR(recommended_dt(sc.system, sc.params), 0.1 / std::sqrt(312.0), 1e-12);
  sc.params.kappa = 100.0;  // the damping bound 0.1 mu / kappa takes over
  EXPECT_NEAR(recommended_dt(sc.system, sc.params), 0.1 * 0.5 / 100.0, 1e-12);
  sc.params.kappa = 4.5;
  sc.params.n = 48;  // harder spheres need a smaller step: 0.1 / sqrt(2 * 48 * 49)
  EXPECT_NEAR(recommended_dt(sc.system, sc.params), 0.1 / std::sqrt(2.0 * 48 * 49), 1e-12);
}

TEST(Guards, ContactScanFindsTheClosestPairForAnyThreadCount) {
  Scene sc = parse_scene(kSpheres, "s");
  sc.params.threads = 1;
  Simulation a(sc.system, sc.params);
  sc.params.threads = 3;
  Simulation b(sc.system, sc.params);
  const ContactScan sa = a.contact_scan(), sb = b.contact_scan();
  ASSERT_NE(sa.stiffest(), nullptr);
  EXPECT_EQ(sa.stiffest()->r, sb.stiffest()->r);
  EXPECT_EQ(sa.stiffest()->i, sb.stiffest()->i);
  EXPECT_EQ(sa.stiffest()->j, sb.stiffest()->j);
  EXPECT_NEAR(sa.stiffest()->r, 1.2, 1e-12);  // lattice neighbours
  const double k = 12.0 * 13.0 / std::pow(1.2, 14);
  EXPECT_NEAR(sa.stiffest()->omega, std::sqrt(2.0 * k), 1e-9 * std::sqrt(2.0 * k));
  EXPECT_NEAR(sa.largest_force()->force, 12.0 / std::pow(1.2, 13), 1e-12);
}

// The periodic guard judges from the pair loop's per-type-pair minima of r^2 and scans the list only to name
// the spheres: both must give the same closest distances, forces and omegas.
TEST(Guards, PairLoopMinimaGiveTheListScansContacts) {
  const char* mixture = R"(
n = 12
sphere_type = a 1 1 1
sphere_type = b 1.4 1 2
body = sphere a 40
body = sphere b 24
lattice_spacing = 1.5
ensemble = nvt
seed = 8
)";
  Scene sc = parse_scene(mixture, "m");
  sc.params.threads = 2;
  Simulation sim(sc.system, sc.params);
  sim.run(200);
  const ContactScan full = sim.contact_scan(), quick = sim.contacts_at_last_forces();
  EXPECT_FALSE(quick.ids_known);
  ASSERT_EQ(quick.pair.size(), 4u);
  int filled = 0;
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(quick.pair[k].r, full.pair[k].r) << k;
    EXPECT_EQ(quick.pair[k].force, full.pair[k].force) << k;
    EXPECT_EQ(quick.pair[k].omega, full.pair[k].omega) << k;
    filled += full.pair[k].r > 0.0;
  }
  EXPECT_EQ(filled, 3);  // a-a, a-b, b-b
  EXPECT_EQ(quick.max_omega, full.max_omega);
  EXPECT_EQ(quick.max_force, full.max_force);
}

TEST(Guards, NonFiniteStateStopsWithTheQuantityAndStep) {
  Scene sc = parse_scene(kSpheres, "s");
  System s = sc.system;
  s.step = 1234;
  s.bodies[7].P.y = std::numeric_limits<double>::quiet_NaN();
  try {
    guard_state(s, sc.params, 2.1);
    FAIL() << "expected a GuardError";
  } catch (const GuardError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("step 1234"), std::string::npos) << m;
    EXPECT_NE(m.find("body 7: momentum is not finite"), std::string::npos) << m;
    EXPECT_NE(m.find("smaller dt"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
  s.bodies[7].P.y = 0.0;
  EXPECT_NO_THROW(guard_state(s, sc.params, 2.1));
  s.box = 4.0;  // below 2 x 2.1
  EXPECT_THROW(guard_state(s, sc.params, 2.1), GuardError);
}

TEST(Guards, TemperatureAndTimeStepLimits) {
  Scene sc = parse_scene(kSpheres, "s");
  Simulation sim(sc.system, sc.params);
  const ContactScan scan = sim.contact_scan();
  SphereCoords coords{nullptr, nullptr, nullptr, nullptr, nullptr, 0, nullptr};
  System s = sc.system;
  s.step = 2000;
  EXPECT_NO_THROW(guard_periodic(s, sc.params, scan, coords, 1.1, 189, 0.0, 0));
  // The window is 0.1 to 5 T_eq (kT = 1 here), for either temperature.
  EXPECT_NO_THROW(guard_periodic(s, sc.params, scan, coords, 4.99, 189, 0.101, 189));
  EXPECT_THROW(guard_periodic(s, sc.params, scan, coords, 5.01, 189, 0.0, 0), GuardError);
  EXPECT_THROW(guard_periodic(s, sc.params, scan, coords, 1.0, 189, 5.01, 189), GuardError);
  EXPECT_THROW(guard_periodic(s, sc.params, scan, coords, 0.099, 189, 0.0, 0), GuardError);
  EXPECT_NO_THROW(guard_periodic(s, sc.params, scan, coords, 60.0, 20, 0.0, 0));  // too few dof to judge
  s.step = 900;  // before the settling step nothing is judged
  EXPECT_NO_THROW(guard_periodic(s, sc.params, scan, coords, 60.0, 189, 0.0, 0));
  // A time step far too large for the closest contact (omega dt = 2.4 at r = 1.2 with dt = 0.5).
  s.step = 2000;
  Params big = sc.params;
  big.dt = 0.5;
  std::vector<int32_t> body(sc.system.bodies.size()), type(sc.system.bodies.size(), 0);
  for (size_t i = 0; i < body.size(); ++i) body[i] = static_cast<int32_t>(i);
  const SphereCoords bc{nullptr, nullptr, nullptr, body.data(), type.data(), body.size(), nullptr};
  try {
    guard_periodic(s, big, scan, bc, 1.0, 189, 0.0, 0);
    FAIL() << "expected a GuardError";
  } catch (const GuardError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("step 2000"), std::string::npos) << m;
    EXPECT_NE(m.find("omega dt"), std::string::npos) << m;
    EXPECT_NE(m.find("smaller dt"), std::string::npos) << m;
  }
}

// 27 cubes from the 2l lattice straight to p* = 20 without the compression ramp run at about 30 T_eq after
// step 1000 (docs/hard-cases.md): the temperature guard stops them and names the ramp as a remedy; with the
// default protocol the same scene passes the guards.
TEST(Guards, LatticeCompressionWithoutTheRampIsStopped) {
  const std::string scene = test::kCubesLatticeToPStar20;
  Scene off = parse_scene(scene + "compression = off\n", "off");
  Simulation a(off.system, off.params);
  try {
    a.run(1500);
    FAIL() << "expected a GuardError";
  } catch (const GuardError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("temperature"), std::string::npos) << m;
    EXPECT_NE(m.find("x T_eq (allowed 0.1 to 5 x T_eq"), std::string::npos) << m;
    EXPECT_NE(m.find("'compression = ramp STEPS'; now off"), std::string::npos) << m;
  }
  Scene ramp = parse_scene(scene, "auto");
  Simulation b(ramp.system, ramp.params);
  EXPECT_NO_THROW(b.run(1500));
}

TEST(StartRelaxation, LatticeStartsDoNotTrigger) {
  Scene sc = parse_scene(kSpheres, "s");
  Simulation sim(sc.system, sc.params);
  sim.step();
  EXPECT_TRUE(sim.start_relaxation().examined);
  EXPECT_FALSE(sim.start_relaxation().ran);
}

TEST(StartRelaxation, ResolvesOverlapsDeterministically) {
  Scene sc = overlap();
  sc.params.threads = 1;
  Simulation a(sc.system, sc.params);
  EXPECT_TRUE(a.start_relaxation_pending());
  const RelaxationReport& r = a.relax_start();
  EXPECT_TRUE(r.ran);
  EXPECT_EQ(r.steps, kRelaxSteps);
  EXPECT_GT(r.force_before, kRelaxTriggerForce);
  EXPECT_LT(r.force_after, kRelaxTriggerForce);
  EXPECT_EQ(a.system().step, 0u);
  EXPECT_NE(r.summary().find("start-up relaxation: 1000 steps"), std::string::npos) << r.summary();
  a.run(20);
  sc.params.threads = 3;
  Simulation b(sc.system, sc.params);
  b.run(20);  // relaxes inside the first step
  EXPECT_EQ(a.state_hash(), b.state_hash());
  // Off: the run starts from the overlapping lattice.
  sc.params.start_relaxation = false;
  Simulation c(sc.system, sc.params);
  c.step();
  EXPECT_FALSE(c.start_relaxation().ran);
}

}  // namespace
}  // namespace fpk
