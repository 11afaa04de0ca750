// The files a run appends to while it steps: the thermodynamics CSV and the body
// (and optionally sphere) trajectories, each on its own schedule of absolute
// steps, so an interrupted and resumed run writes exactly the rows and frames
// an uninterrupted one would.
#pragma once

#include <string>
#include <vector>

#include "io/units.h"
#include "run_plan.h"
#include "sim/simulation.h"
#include "text_output.h"

namespace cli {

class RunOutputs {
 public:
  // Rows and frames are written in units (the scene file's). order_column: the thermo CSV has the
  // P2_cubes column (scenes with cubes).
  RunOutputs(const RunPlan& plan, const fpk::Simulation& sim, double size_volume_mean, const fpk::UnitSystem& units,
             bool order_column);

  // A fresh run empties the files and writes the start (step 0).
  void open_fresh(const fpk::Simulation& sim, double p2);
  // A resumed run keeps what belongs to steps <= the checkpoint's and appends.
  // Returns notes about files that were missing.
  std::vector<std::string> open_resumed(uint64_t checkpoint_step);

  bool thermo_due(uint64_t step) const { return thermo_.is_open() && due(step, plan_.thermo_every); }
  bool frames_due(uint64_t step) const {
    return (trajectory_.is_open() || spheres_.is_open()) && due(step, plan_.trajectory_every);
  }
  // p2: <P2> of the cubes at this step, NaN where it was not computed (ignored without the column).
  void write_thermo(const fpk::Observables& o, double p2);
  void write_frames(const fpk::System& s);
  void flush();
  void close();

 private:
  bool due(uint64_t step, uint64_t every) const { return step % every == 0 || step == plan_.total_steps; }
  RunPlan plan_;
  double kT_, dt_, size_volume_mean_;
  bool order_column_;
  fpk::UnitSystem units_;
  std::vector<std::string> species_;
  std::vector<double> radius_of_type_;
  TextOutput thermo_, trajectory_, spheres_;
};

}  // namespace cli
