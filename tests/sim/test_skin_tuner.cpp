// The skin tuner (sim/skin_tuner.h) with step times made up as a function of the skin: it must keep the fastest
// candidate, judge each by its best window (one slow window does not sink it), and try again after the volume
// changed by more than kRetuneVolumeChange.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "math/error.h"
#include "sim/skin_tuner.h"

namespace fpk {
namespace {

// Runs steps through the tuner with the step time given by cost(skin) until it settles; returns the steps.
template <class Cost>
uint64_t settle(SkinTuner& tuner, Cost cost, double volume) {
  uint64_t steps = 0;
  while (tuner.tuning() && steps < 100000) {
    tuner.after_step(cost(tuner.skin()), volume);
    ++steps;
  }
  return steps;
}

TEST(SkinTuner, KeepsTheFastestCandidate) {
  const std::vector<double> candidates{0.3, 0.45, 0.6, 0.8};
  for (double fastest : candidates) {
    SkinTuner tuner(candidates, 10, 1000.0);
    EXPECT_EQ(tuner.skin(), 0.3);
    const uint64_t steps = settle(tuner, [&](double s) { return 1e-3 * (1.0 + std::fabs(s - fastest)); }, 1000.0);
    EXPECT_EQ(steps, (2 * candidates.size() + 1) * 10) << "a warm-up window, then every candidate twice";
    EXPECT_EQ(tuner.skin(), fastest);
    EXPECT_EQ(tuner.choices(), 1u);
  }
}

TEST(SkinTuner, JudgesACandidateByItsBestWindow) {
  // Windows of 5 steps: warm-up 0.3, then 0.3, 0.6 (up), 0.6, 0.3 (down). 0.6 is fastest, but its first window is
  // slowed down (a machine that stalled): its second counts.
  SkinTuner tuner({0.3, 0.6}, 5, 1.0);
  for (uint64_t step = 0; tuner.tuning(); ++step) {
    const double s = tuner.skin();
    EXPECT_EQ(s, (step / 5 == 2 || step / 5 == 3) ? 0.6 : 0.3) << "step " << step;
    tuner.after_step(s == 0.6 ? (step / 5 == 2 ? 9e-3 : 1e-3) : 2e-3, 1.0);
  }
  EXPECT_EQ(tuner.skin(), 0.6);
}

TEST(SkinTuner, TriesAgainAfterTheVolumeChanged) {
  SkinTuner tuner({0.3, 0.6}, 4, 1000.0);
  settle(tuner, [](double s) { return s == 0.3 ? 1e-3 : 2e-3; }, 1000.0);
  EXPECT_EQ(tuner.skin(), 0.3);
  tuner.after_step(1e-3, 800.0);  // -20%: within kRetuneVolumeChange
  EXPECT_FALSE(tuner.tuning());
  tuner.after_step(1e-3, 650.0);  // -35%
  EXPECT_TRUE(tuner.tuning());
  settle(tuner, [](double s) { return s == 0.6 ? 1e-3 : 2e-3; }, 650.0);  // denser: the larger skin wins now
  EXPECT_EQ(tuner.skin(), 0.6);
  EXPECT_EQ(tuner.choices(), 2u);
  const std::string text = tuner.summary(1.0, "l");
  EXPECT_NE(text.find("0.6 l (chosen 2 time(s)"), std::string::npos) << text;
}

TEST(SkinTuner, RefusesCandidatesThatAreNotAscendingPositiveLengths) {
  EXPECT_THROW(SkinTuner({}, 10, 1.0), Error);
  EXPECT_THROW(SkinTuner({0.3, 0.3}, 10, 1.0), Error);
  EXPECT_THROW(SkinTuner({0.0, 0.3}, 10, 1.0), Error);
  EXPECT_THROW(SkinTuner({0.3, NAN}, 10, 1.0), Error);
  EXPECT_THROW(SkinTuner({0.3}, 0, 1.0), Error);
}

}  // namespace
}  // namespace fpk
