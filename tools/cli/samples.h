// The series the summary averages (packing fraction, pressure, temperatures),
// sampled on a fixed schedule of absolute steps over the second half of the run.
// They live next to the checkpoint (FILE.samples) so that a resumed run's
// summary averages the same samples as an uninterrupted run's.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/simulation.h"

namespace cli {

struct Sample {
  uint64_t step = 0;
  double packing_fraction = 0.0, pressure = 0.0, t_trans = 0.0, t_rot = 0.0;
};

// <P2> of the cube edges at a step (live_order.h): on the order schedule, not the samples', so a series
// of its own.
struct OrderSample {
  uint64_t step = 0;
  double p2 = 0.0;
};

class SummarySamples {
 public:
  SummarySamples(uint64_t total_steps, uint64_t every) : total_(total_steps), every_(every) {}

  bool due(uint64_t step) const { return step > total_ / 2 && (step % every_ == 0 || step == total_); }
  void add(const fpk::Observables& o);
  const std::vector<Sample>& samples() const { return samples_; }
  // Order samples are taken over the second half too, whenever the live order is computed there.
  bool in_second_half(uint64_t step) const { return step > total_ / 2; }
  void add_order(uint64_t step, double p2) { order_.push_back({step, p2}); }
  const std::vector<OrderSample>& order_samples() const { return order_; }
  uint64_t total_steps() const { return total_; }

  // Written to a temporary file and renamed; throws fpk::IoError.
  void save(const std::string& path, uint64_t step) const;
  // Restores the samples up to step (the checkpoint's). Returns an empty string,
  // or a sentence saying which samples could not be restored and why.
  std::string restore(const std::string& path, uint64_t step);

 private:
  uint64_t total_, every_;
  std::vector<Sample> samples_;
  std::vector<OrderSample> order_;
};

}  // namespace cli
