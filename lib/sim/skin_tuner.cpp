#include "sim/skin_tuner.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "math/error.h"

namespace fpk {

SkinTuner::SkinTuner(std::vector<double> candidates, uint64_t trial_steps, double volume)
    : candidates_(std::move(candidates)), trial_steps_(trial_steps) {
  if (candidates_.empty() || trial_steps_ == 0) throw Error("skin tuner: needs candidates and a window of >= 1 step");
  for (size_t k = 0; k < candidates_.size(); ++k)
    if (!(candidates_[k] > 0.0) || !std::isfinite(candidates_[k]) || (k > 0 && !(candidates_[k] > candidates_[k - 1])))
      throw Error("skin tuner: the candidates must be finite, > 0 and ascending");
  skin_ = candidates_[0];
  start_trials(volume);
}

void SkinTuner::start_trials(double volume) {
  // A warm-up window first (not recorded: the first steps of a run, or the first after a retune, carry
  // transients), then the candidates up and down.
  const size_t m = candidates_.size();
  order_.assign(1, 0);
  for (size_t k = 0; k < m; ++k) order_.push_back(k);
  for (size_t k = m; k-- > 0;) order_.push_back(k);
  best_.assign(m, std::numeric_limits<double>::infinity());
  trial_ = 0;
  steps_in_trial_ = 0;
  seconds_in_trial_ = 0.0;
  tuned_volume_ = volume;
  skin_ = candidates_[order_[0]];
}

double SkinTuner::after_step(double step_seconds, double volume) {
  if (!tuning()) {
    if (std::fabs(volume / tuned_volume_ - 1.0) > kRetuneVolumeChange) start_trials(volume);
    return skin_;
  }
  seconds_in_trial_ += step_seconds;
  if (++steps_in_trial_ < trial_steps_) return skin_;
  if (trial_ > 0) {
    double& b = best_[order_[trial_]];
    b = std::fmin(b, seconds_in_trial_ / static_cast<double>(trial_steps_));
  }
  steps_in_trial_ = 0;
  seconds_in_trial_ = 0.0;
  if (++trial_ < order_.size()) {
    skin_ = candidates_[order_[trial_]];
    return skin_;
  }
  size_t pick = 0;  // the fastest; of equal ones the smallest skin (the smaller list)
  for (size_t k = 1; k < best_.size(); ++k)
    if (best_[k] < best_[pick]) pick = k;
  skin_ = chosen_ = candidates_[pick];
  chosen_best_ = best_;
  tuned_volume_ = volume;
  ++choices_;
  return skin_;
}

std::string SkinTuner::summary(double length_unit, const std::string& length_name) const {
  char buf[96];
  if (choices_ == 0) return "not chosen yet (the trials take " + std::to_string(steps_per_tuning()) + " steps)";
  std::snprintf(buf, sizeof buf, "%g %s", chosen_ / length_unit, length_name.c_str());
  std::string s = buf;
  s += " (chosen " + std::to_string(choices_) + " time(s); last trials, fastest mean step:";
  for (size_t k = 0; k < candidates_.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%s %g %s %.3g ms", k ? "," : "", candidates_[k] / length_unit, length_name.c_str(),
                  1e3 * chosen_best_[k]);
    s += buf;
  }
  return s + ")";
}

}  // namespace fpk
