#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <unistd.h>

#include "io/hash.h"
#include "support/test_scenes.h"

namespace fpk {
namespace {

// SPEC section 5: the same scene and seed give bitwise the same state for any thread count,
// any neighbour-list skin, and across a checkpoint and restart.
const int kSteps = 2000;

uint64_t run_hash(int threads, double skin) {
  auto sim = test::make_sim(test::kCubeSphereNpt, "cube-sphere", threads, skin);
  sim->run(kSteps);
  return sim->state_hash();
}

TEST(Determinism, ThreadCountNeverChangesTheState) {
  const uint64_t reference = run_hash(1, 0.3);
  for (int threads : {2, 3, 4}) EXPECT_EQ(hex64(run_hash(threads, 0.3)), hex64(reference)) << threads << " threads";
}

// With size classes a thread's pairs reach slots below its own range too, which it sums into its spill blocks
// (force/pair_forces.cpp): the same bits on any thread count there too.
TEST(Determinism, ThreadCountNeverChangesTheStateWithSizeClasses) {
  auto hash = [](int threads) {
    auto sim = test::make_sim(test::kBinaryPerPairNpt, "binary", threads);
    sim->run(100);
    EXPECT_FALSE(sim->neighbour_list().lower_slot_first()) << "the list was not built by size class";
    return sim->state_hash();
  };
  const uint64_t reference = hash(1);
  for (int threads : {2, 3}) EXPECT_EQ(hex64(hash(threads)), hex64(reference)) << threads << " threads";
}

// A blend's size classes are sphere types of their own, each pair with its own cutoff: threads, skins and a
// restart must not change its bits either.
TEST(Determinism, ABlendOfEighteenSizeClassesGivesTheSameStateForAnyThreadsSkinOrRestart) {
  const int steps = 300;
  auto hash = [&](int threads, double skin) {
    auto sim = test::make_sim(test::kBlend18Classes, "blend", threads, skin);
    sim->run(steps);
    EXPECT_FALSE(sim->neighbour_list().lower_slot_first()) << "the list was not built by size class";
    return sim->state_hash();
  };
  const Scene sc = parse_scene(test::kBlend18Classes, "blend");
  ASSERT_EQ(sc.components.size(), 2u);
  ASSERT_EQ(sc.components[0].sample.classes.size(), 18u);
  const uint64_t reference = hash(1, 0.3);
  for (int threads : {2, 3}) EXPECT_EQ(hex64(hash(threads, 0.3)), hex64(reference)) << threads << " threads";
  EXPECT_EQ(hex64(hash(2, 0.8)), hex64(reference)) << "skin 0.8";

  char dir[] = "/tmp/fpk_blend_XXXXXX";
  ASSERT_NE(mkdtemp(dir), nullptr);
  const std::string path = std::string(dir) + "/blend.ckpt";
  Simulation first(sc.system, sc.params);
  first.run(steps / 2);
  first.save_checkpoint(path);
  std::unique_ptr<Simulation> resumed = Simulation::load_checkpoint(path, 3);
  resumed->run(steps - steps / 2);
  EXPECT_EQ(hex64(resumed->state_hash()), hex64(reference)) << "restart";
  std::remove(path.c_str());
  rmdir(dir);
}

TEST(Determinism, SkinNeverChangesTheState) {
  auto a = test::make_sim(test::kCubeSphereNpt, "cube-sphere", 2, 0.3);
  auto b = test::make_sim(test::kCubeSphereNpt, "cube-sphere", 2, 0.8);
  a->run(kSteps);
  b->run(kSteps);
  EXPECT_EQ(hex64(a->state_hash()), hex64(b->state_hash()));
  // The two runs really did use different rebuild schedules.
  EXPECT_NE(a->neighbour_list().build_count(), b->neighbour_list().build_count());
}

// skin = auto (sim/skin_tuner.h) switches the skin while it times its trials, then keeps the fastest: whatever
// the timings chose, the bits are those of a fixed skin.
TEST(Determinism, AnAutoSkinNeverChangesTheState) {
  auto fixed = test::make_sim(test::kCubeSphereNpt, "cube-sphere", 2, 0.3);
  auto tuned = test::make_sim(test::kCubeSphereNpt, "cube-sphere", 2, kAutoSkin);
  fixed->run(kSteps);
  tuned->run(kSteps);
  EXPECT_EQ(hex64(tuned->state_hash()), hex64(fixed->state_hash()));
  ASSERT_NE(tuned->skin_tuner(), nullptr);
  EXPECT_GE(tuned->skin_tuner()->choices(), 1u) << "the trials never ended";
}

TEST(Determinism, CheckpointRestartContinuesBitwise) {
  char dir[] = "/tmp/fpk_ckpt_XXXXXX";
  ASSERT_NE(mkdtemp(dir), nullptr);
  const std::string path = std::string(dir) + "/run.ckpt";
  for (Integrator integ : {Integrator::NoSquishVerlet, Integrator::FinchamLeapfrog}) {
    Scene sc = parse_scene(test::kCubeSphereNpt, "cube-sphere");
    sc.params.integrator = integ;
    Simulation straight(sc.system, sc.params);
    straight.run(kSteps);
    Simulation first(sc.system, sc.params);
    first.run(kSteps / 2);
    first.save_checkpoint(path);
    std::unique_ptr<Simulation> resumed = Simulation::load_checkpoint(path, 3);
    EXPECT_EQ(resumed->system().step, static_cast<uint64_t>(kSteps / 2));
    EXPECT_EQ(hex64(resumed->state_hash()), hex64(first.state_hash()));
    resumed->run(kSteps - kSteps / 2);
    EXPECT_EQ(hex64(resumed->state_hash()), hex64(straight.state_hash()))
        << "integrator " << static_cast<int>(integ);
  }
  std::remove(path.c_str());
  rmdir(dir);
}

TEST(Determinism, TruncatedCheckpointIsRefused) {
  char dir[] = "/tmp/fpk_ckpt_XXXXXX";
  ASSERT_NE(mkdtemp(dir), nullptr);
  const std::string path = std::string(dir) + "/run.ckpt";
  auto sim = test::make_sim(test::kCubeSphereNpt, "cube-sphere");
  sim->run(10);
  sim->save_checkpoint(path);
  ASSERT_EQ(truncate(path.c_str(), 1000), 0);
  try {
    Simulation::load_checkpoint(path);
    FAIL() << "a truncated checkpoint was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
  rmdir(dir);
}

}  // namespace
}  // namespace fpk
