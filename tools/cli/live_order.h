// <P2> of the cube edges while a run steps (SPEC section 6, analysis/cube_order.h): only for scenes that
// have cubes, and only every `every` steps, because the director search costs about two time steps of the
// paper's 125 cubes (1.5 ms against 0.8 ms, docs/sweeps.md) and must not slow every step.
#pragma once

#include <cstdint>
#include <vector>

#include "analysis/cube_order.h"
#include "model/system.h"

namespace cli {

class LiveOrder {
 public:
  // The cube templates of s are found once here (template_edge_axes); every = 0 turns it off.
  LiveOrder(const fpk::System& s, uint64_t every, uint64_t total_steps);

  bool active() const { return every_ > 0 && cubes_ > 0; }
  size_t cubes() const { return cubes_; }
  uint64_t every() const { return every_; }
  // On the schedule of absolute steps (so a resumed run computes it at the same steps), and at the last step.
  bool due(uint64_t step) const { return active() && (step % every_ == 0 || step == total_); }
  // <P2> over every cube of every cube template, maximised over the director.
  double p2(const fpk::System& s) const;

 private:
  uint64_t every_, total_;
  size_t cubes_ = 0;
  std::vector<char> is_cube_;          // per template
  std::vector<fpk::CubeAxes> axes_;    // per template, body frame
};

}  // namespace cli
