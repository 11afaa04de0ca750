// The Verlet skin a scene runs fastest with (`skin = auto`), found by timing it.
//
// A larger skin means fewer list rebuilds and more listed pairs outside their cutoff. Where the balance lies
// depends on the scene: a fluid of one size at p* = 1 runs within 2% of its best at 0.3 l, a log-normal over
// 20:1 (lognormal05.scene) 23% faster at 0.7 l than at 0.3 l (its rebuild costs 2.5 times a fluid's per
// sphere). So the skin is chosen by trials, as HOOMD-blue tunes its buffer: each candidate runs a window of
// steps, twice (candidates up, then down, so that a machine that drifts favours none), and the one whose best
// window was fastest is kept. The window's first step rebuilds the list for the new skin; that rebuild
// stands for the one the window would otherwise have met, so the window's mean cost is that of the skin in
// a steady run. The trials run again when the box volume has changed by more than kRetuneVolumeChange since
// the last choice (a compression: the rebuild rate and the list change with the density).
//
// The skin never changes a result (pairs beyond their cutoff contribute nothing; the force sums are exact),
// so neither do the timings that choose it: runs with auto skin have the bits of runs with any fixed skin.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fpk {

constexpr uint64_t kSkinTrialSteps = 30;
constexpr double kRetuneVolumeChange = 0.3;
// The candidates, in units of the smallest contact length of the scene (the fixed-point force unit's length).
inline const std::vector<double>& skin_candidates_in_contact_lengths() {
  static const std::vector<double> c{0.3, 0.45, 0.6, 0.8};
  return c;
}

class SkinTuner {
 public:
  // candidates in length units, ascending and > 0; the first is the skin to start with.
  SkinTuner(std::vector<double> candidates, uint64_t trial_steps, double volume);

  double skin() const { return skin_; }
  bool tuning() const { return trial_ < order_.size(); }

  // After every step: the wall seconds it took and the box volume after it. Returns the skin for the next step
  // (the current one unless a trial ends or the tuning starts again).
  double after_step(double step_seconds, double volume);

  // "0.6 l (chosen 1 time(s); last trials, fastest mean step: 0.3 l 1.21 ms, ...)": the last choice, in the
  // caller's length unit, with each candidate's fastest window at that choice.
  std::string summary(double length_unit, const std::string& length_name) const;
  uint64_t choices() const { return choices_; }
  const std::vector<double>& candidates() const { return candidates_; }
  // Steps one tuning takes: a warm-up window, then every candidate up and down.
  uint64_t steps_per_tuning() const { return (2 * candidates_.size() + 1) * trial_steps_; }

 private:
  void start_trials(double volume);

  std::vector<double> candidates_;
  uint64_t trial_steps_;
  std::vector<size_t> order_;  // candidate of each trial
  std::vector<double> best_;   // per candidate: its fastest window's mean step seconds (+inf: not yet run)
  size_t trial_ = 0;           // the trial running (== order_.size(): settled)
  uint64_t steps_in_trial_ = 0;
  double seconds_in_trial_ = 0.0;
  double skin_;
  double tuned_volume_ = 0.0;
  double chosen_ = 0.0;               // the last choice
  std::vector<double> chosen_best_;   // best_ at the last choice
  uint64_t choices_ = 0;
};

}  // namespace fpk
