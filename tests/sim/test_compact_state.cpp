#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <unistd.h>

#include "io/hash.h"
#include "io/scene_file.h"
#include "sim/simulation.h"
#include "support/test_scenes.h"

namespace fpk {
namespace {

// A free-sphere scene runs in the compact state (sim/simulation.h: the bodies live in the slot arrays); giving one
// body another orientation, which moves no sphere of a point body, keeps it in the full form. Both must give the
// same bits for every position, momentum and observable: the compact state is a storage choice, not a model.

// Two sphere types of mass 2 and 1, so that v = P / M is not P's bits for every body.
const char* kTwoMasses = R"(
n = 12
sphere_type = a 1 1 2
sphere_type = b 0.8 1 1
body = sphere a 200
body = sphere b 143
lattice_spacing = 1.4
ensemble = npt
p_star = 2
tau_p = 2
seed = 21
)";

// Spheres far closer than contact: the start-up relaxation runs first.
const char* kOverlapping = R"(
n = 12
sphere_type = s 1 1 1
body = sphere s 216
lattice_spacing = 0.75
ensemble = nvt
seed = 22
)";

Scene scene(const char* text, Integrator integ) {
  Scene sc = parse_scene(text, "compact");
  sc.params.integrator = integ;
  return sc;
}

// The same scene in the full form: body 0 turned half a turn about z (an exactly normalised quaternion).
System full_form(System s) {
  s.bodies[0].q = Quat(0.0, 0.0, 0.0, 1.0);
  return s;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same_state(const Simulation& compact, const Simulation& full, const std::string& what) {
  const System& a = compact.system();
  const System& b = full.system();
  ASSERT_EQ(a.bodies.size(), b.bodies.size()) << what;
  EXPECT_TRUE(same_bits(a.box, b.box)) << what;
  EXPECT_TRUE(same_bits(a.eta, b.eta)) << what;
  size_t differ = 0;
  for (size_t i = 0; i < a.bodies.size(); ++i) {
    const Body &x = a.bodies[i], &y = b.bodies[i];
    for (int k = 0; k < 3; ++k)
      differ += !same_bits((&x.R.x)[k], (&y.R.x)[k]) || !same_bits((&x.P.x)[k], (&y.P.x)[k]);
  }
  EXPECT_EQ(differ, 0u) << what;
  const BodyLoads &la = compact.loads(), &lb = full.loads();
  ASSERT_EQ(la.force.size(), lb.force.size()) << what;
  for (size_t i = 0; i < la.force.size(); ++i)
    differ += !same_bits(la.force[i].x, lb.force[i].x) || !same_bits(la.force[i].z, lb.force[i].z);
  EXPECT_EQ(differ, 0u) << what << ": forces";
  const Observables oa = compact.observables(), ob = full.observables();
  EXPECT_TRUE(same_bits(oa.temperature_trans, ob.temperature_trans)) << what;
  EXPECT_TRUE(same_bits(oa.pressure, ob.pressure)) << what;
  EXPECT_TRUE(same_bits(oa.p_star, ob.p_star)) << what;
  EXPECT_TRUE(same_bits(oa.packing_fraction, ob.packing_fraction)) << what;
}

void expect_same_bits_as_the_full_form(const char* text, const std::string& name, uint64_t steps) {
  for (Integrator integ : {Integrator::NoSquishVerlet, Integrator::FinchamLeapfrog})
    for (int threads : {1, 2}) {
      Scene sc = scene(text, integ);
      sc.params.threads = threads;
      Simulation compact(sc.system, sc.params);
      Simulation full(full_form(sc.system), sc.params);
      compact.run(steps);
      full.run(steps);
      EXPECT_TRUE(compact.compact_state());  // (after the start-up relaxation, where one is due)
      EXPECT_FALSE(full.compact_state());
      expect_same_state(compact, full,
                        name + ", integrator " + std::to_string(static_cast<int>(integ)) + ", " +
                            std::to_string(threads) + " threads");
    }
}

TEST(CompactState, SameBitsAsTheFullFormUnitMass) { expect_same_bits_as_the_full_form(test::kSoftSpheresNpt, "unit mass", 400); }
TEST(CompactState, SameBitsAsTheFullFormTwoMasses) { expect_same_bits_as_the_full_form(kTwoMasses, "two masses", 400); }
// (a dense fluid after the relaxation: a few steps are enough to see the compact state's forces at work)
TEST(CompactState, SameBitsAsTheFullFormAfterARelaxation) {
  expect_same_bits_as_the_full_form(kOverlapping, "overlapping", 40);
}

TEST(CompactState, OverlappingStartRelaxesLikeTheFullForm) {
  Scene sc = scene(kOverlapping, Integrator::NoSquishVerlet);
  Simulation compact(sc.system, sc.params);
  Simulation full(full_form(sc.system), sc.params);
  EXPECT_FALSE(compact.compact_state());  // the relaxation is due: it runs on the full form
  EXPECT_TRUE(compact.relax_start().ran);
  EXPECT_TRUE(full.relax_start().ran);
  EXPECT_TRUE(compact.compact_state());
  expect_same_state(compact, full, "after the relaxation");
}

TEST(CompactState, ThreadChangeAndCheckpointKeepTheBits) {
  char dir[] = "/tmp/fpk_compact_XXXXXX";
  ASSERT_NE(mkdtemp(dir), nullptr);
  const std::string path = std::string(dir) + "/run.ckpt";
  for (Integrator integ : {Integrator::NoSquishVerlet, Integrator::FinchamLeapfrog}) {
    Scene sc = scene(kTwoMasses, integ);
    Simulation straight(sc.system, sc.params);
    straight.run(600);
    Simulation first(sc.system, sc.params);
    first.run(200);
    first.set_threads(2);  // between a force evaluation and the kick that uses it
    first.run(200);
    first.save_checkpoint(path);
    std::unique_ptr<Simulation> resumed = Simulation::load_checkpoint(path, 3);
    EXPECT_EQ(hex64(resumed->state_hash()), hex64(first.state_hash()));
    resumed->run(200);
    EXPECT_EQ(hex64(resumed->state_hash()), hex64(straight.state_hash())) << "integrator " << static_cast<int>(integ);
  }
  std::remove(path.c_str());
  rmdir(dir);
}

TEST(CompactState, SystemIsBuiltOnDemandAndDroppedByTheNextStep) {
  Scene sc = scene(test::kSoftSpheresNpt, Integrator::NoSquishVerlet);
  const size_t n = sc.system.bodies.size();
  Simulation sim(sc.system, sc.params);
  EXPECT_EQ(sim.body_count(), n);
  EXPECT_EQ(sim.sphere_count(), n);
  // x y z, P, force (the mass is 1: v is P), type, template, id; about half of the full form's
  EXPECT_EQ(sim.state_bytes(), n * (6 * sizeof(double) + 3 * sizeof(int64_t) + 3 * sizeof(int32_t)));
  const System& s = sim.system();
  ASSERT_EQ(s.bodies.size(), n);
  const Vec3 r0 = s.bodies[7].R;
  sim.run(50);
  EXPECT_TRUE(s.bodies.empty());  // the stale bodies are gone, not left behind
  const System& again = sim.system();
  ASSERT_EQ(again.bodies.size(), n);
  EXPECT_FALSE(same_bits(again.bodies[7].R.x, r0.x) && same_bits(again.bodies[7].R.y, r0.y));
}

}  // namespace
}  // namespace fpk
